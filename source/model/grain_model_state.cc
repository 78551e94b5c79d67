#include <grainczm/base/exceptions.h>
#include <grainczm/model/grain_model.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/array.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <istream>
#include <ostream>

namespace grainczm
{
  namespace Model
  {
    namespace
    {
      template <class Archive, int dim>
      void
      transfer_history(Archive &archive, CohesiveLaw::History<dim> &history)
      {
        archive &history.max_damage;
        archive &history.frictional_slip;
        archive &history.mode_I_peaked;
        archive &history.mode_II_peaked;
        archive &history.on_damage_surface;
      }

      /**
       * What identifies the model a state belongs to: the sizes, and the
       * DoFs of every interface point, contact node and prescribed DoF in
       * this process's order. A state read into a model built from other
       * parameters, or on another number of processes, differs here.
       */
      template <int dim>
      std::vector<unsigned long>
      identity_of(const std::vector<InterfacePoint<dim>> &points,
                  const std::vector<ContactNode>         &contact_nodes,
                  const std::vector<unsigned long>       &prescribed_dofs,
                  const unsigned int                      n_dofs)
      {
        std::vector<unsigned long> identity = {n_dofs,
                                               points.size(),
                                               contact_nodes.size(),
                                               prescribed_dofs.size()};
        for (const auto &point : points)
          {
            identity.push_back(point.dofs_a[0][0]);
            identity.push_back(point.dofs_b[0][0]);
            identity.push_back(point.law);
            identity.push_back(point.owned);
          }
        for (const auto &node : contact_nodes)
          {
            identity.push_back(node.dof_x);
            identity.push_back(node.owned);
          }
        identity.insert(identity.end(),
                        prescribed_dofs.begin(),
                        prescribed_dofs.end());
        return identity;
      }
    } // namespace

    template <int dim>
    template <class Archive>
    void
    GrainModel<dim>::transfer_state(Archive &archive)
    {
      std::vector<unsigned long> prescribed_dofs;
      for (const auto &entry : prescribed_work)
        prescribed_dofs.push_back(entry.dof);
      const std::vector<unsigned long> own =
        identity_of(points, contact_nodes, prescribed_dofs, n_dofs());
      std::vector<unsigned long> identity = own;
      archive                   &identity;
      if (Archive::is_loading::value && identity != own)
        throw InputError(
          "the state was written by a model with other interface points, "
          "platen nodes or prescribed DoFs (" +
          std::to_string(identity.size() > 1 ? identity[1] : 0) +
          " interface points there, " + std::to_string(points.size()) +
          " here): other mesh or model parameters, or another number of "
          "MPI processes");

      for (auto &point : points)
        {
          transfer_history(archive, point.committed);
          transfer_history(archive, point.trial);
          archive &point.committed_jump;
          archive &point.trial_jump;
          archive &point.committed_traction;
          archive &point.trial_traction;
          archive &point.work;
          archive &point.trial_work;
          archive &point.committed_stored_energy;
          archive &point.trial_stored_energy;
          archive &point.dissipated;
          archive &point.trial_dissipation;
        }
      for (auto &node : contact_nodes)
        {
          archive &node.committed_anchor;
          archive &node.trial_anchor;
          archive &node.normal_force;
          archive &node.committed_u;
          archive &node.trial_u;
          archive &node.committed_force;
          archive &node.trial_force;
        }
      for (auto &entry : prescribed_work)
        {
          archive &entry.committed_force;
          archive &entry.trial_force;
          archive &entry.committed_displacement;
          archive &entry.trial_displacement;
        }
      archive &committed_interface_work;
      archive &boundary_work;
      archive &trial_confinement_work;
      archive &committed_confinement_work;
      archive &committed_load_work;
      archive &trial_load_work;
      archive &committed_load_lambda;
      archive &committed_load_dot;
      archive &trial_load_dot;
      archive &current_shortening;
      archive &trial_dissipation_local;
      archive &trial_release_local;
      // (The IMPL-EX and relaxation state is the implicit solver's.)
      archive &trial_relaxation_local;
    }

    template <int dim>
    void
    GrainModel<dim>::write_state(std::ostream &out) const
    {
      boost::archive::binary_oarchive archive(out);
      // One code path for both directions: saving only reads the members.
      const_cast<GrainModel<dim> *>(this)->transfer_state(archive);
    }

    template <int dim>
    void
    GrainModel<dim>::read_state(std::istream &in, const std::string &source)
    {
      try
        {
          boost::archive::binary_iarchive archive(in);
          transfer_state(archive);
        }
      catch (const InputError &error)
        {
          throw InputError("'" + source +
                           "' does not belong to this run: " + error.what());
        }
      catch (const std::exception &error)
        {
          throw InputError("'" + source +
                           "' is not a readable model state (truncated or "
                           "corrupt: " +
                           error.what() + ").");
        }
      // The platen's prescribed values follow the restored position.
      set_platen_shortening(current_shortening);
    }

    // The members defined here only (the class is instantiated in
    // grain_model.cc).
    template void
    GrainModel<2>::write_state(std::ostream &) const;
    template void
    GrainModel<2>::read_state(std::istream &, const std::string &);
  } // namespace Model
} // namespace grainczm
