#include <grainczm/base/exceptions.h>
#include <grainczm/model/vector_entries.h>
#include <grainczm/solvers/path_following.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/vector.hpp>

#include <istream>
#include <ostream>

namespace grainczm
{
  namespace Solvers
  {
    template <int dim>
    double
    PathFollowing<dim>::load_factor() const
    {
      return lambda;
    }

    template <int dim>
    double
    PathFollowing<dim>::relaxation_dissipation() const
    {
      return relaxation_work;
    }

    template <int dim>
    template <class Archive>
    void
    PathFollowing<dim>::transfer_state(Archive &archive)
    {
      // Everything advance() reads that an earlier step wrote. The
      // parameters come from the run file, which a resume compares.
      archive &displacement_increment;
      archive &active;
      archive &lambda;
      archive &dissipation_increment;
      archive &minimum_dissipation;
      archive &maximum_dissipation;
      archive &arc_length;
      archive &last_load_increment;
      archive &last_constraint;
      archive &step_fraction;
      archive &relaxation_factor;
      archive &last_relaxation;
      archive &last_imbalance;
      archive &viscous_loading;
      archive &committed_reaction;
      archive &peak_reaction;
      archive &n_accepted;
      archive &relaxation_work;
      archive &jump_target;
      archive &lateral_pace;
      archive &holds_lateral;
      archive &lateral_nominal;
      archive &point_integration;
    }

    template <int dim>
    void
    PathFollowing<dim>::write_state(std::ostream            &out,
                                    const Model::VectorType &u) const
    {
      boost::archive::binary_oarchive archive(out);
      // One code path for both directions: saving only reads the members.
      const_cast<PathFollowing<dim> *>(this)->transfer_state(archive);
      archive << Model::owned_entries(u)
              << Model::owned_entries(last_increment);
    }

    template <int dim>
    void
    PathFollowing<dim>::read_state(std::istream      &in,
                                   const std::string &source,
                                   Model::VectorType &u)
    {
      std::vector<double> displacement, increment;
      try
        {
          boost::archive::binary_iarchive archive(in);
          transfer_state(archive);
          archive >> displacement >> increment;
        }
      catch (const std::exception &error)
        {
          throw InputError("'" + source +
                           "' is not a readable solver state (truncated or "
                           "corrupt: " +
                           error.what() + ").");
        }
      Model::restore_owned_entries(displacement, u, source, "displacements");
      Model::restore_owned_entries(increment,
                                   last_increment,
                                   source,
                                   "increments");
    }

    // The members defined here only (the class is instantiated in
    // path_following.cc).
    template double
    PathFollowing<2>::load_factor() const;
    template double
    PathFollowing<2>::relaxation_dissipation() const;
    template void
    PathFollowing<2>::write_state(std::ostream &,
                                  const Model::VectorType &) const;
    template void
    PathFollowing<2>::read_state(std::istream &,
                                 const std::string &,
                                 Model::VectorType &);
  } // namespace Solvers
} // namespace grainczm
