#ifndef grainczm_run_statistics_columns_h
#define grainczm_run_statistics_columns_h

#include <grainczm/cohesive_law/cohesive_law.h>

#include <algorithm>
#include <array>
#include <string>

namespace grainczm
{
  namespace Run
  {
    /**
     * The names of the statistics columns every run writes (before its
     * solver's own), for the postprocessors that write them and for
     * whoever reads statistics.csv back (Lab::read_curve), so that the two
     * cannot drift apart.
     */
    namespace Columns
    {
      inline constexpr const char *step = "step";
      inline constexpr const char *platen_displacement =
        "platen_displacement_m";
      inline constexpr const char *axial_stress       = "axial_stress_Pa";
      inline constexpr const char *axial_strain       = "axial_strain";
      inline constexpr const char *lateral_strain     = "lateral_strain";
      inline constexpr const char *volumetric_strain  = "volumetric_strain";
      inline constexpr const char *gauge_axial_strain = "gauge_axial_strain";
      /// The load (top reaction, or the force conjugate to the load
      /// parameter without platens) times Model/Thickness [N].
      inline constexpr const char *load = "load_N";
      inline constexpr const char *gauge_lateral_strain =
        "gauge_lateral_strain";
      inline constexpr const char *top_reaction    = "top_reaction_N_per_m";
      inline constexpr const char *bottom_reaction = "bottom_reaction_N_per_m";
      inline constexpr const char *external_work   = "external_work_J_per_m";
      inline constexpr const char *grain_energy    = "grain_energy_J_per_m";
      inline constexpr const char *interface_work  = "interface_work_J_per_m";
      inline constexpr const char *elastic_energy  = "elastic_energy_J_per_m";
      /// The explicit stepper's equilibrium measures at a stage's end.
      inline constexpr const char *unbalanced_force_ratio =
        "unbalanced_force_ratio";
      inline constexpr const char *platen_force_difference =
        "platen_force_difference";
      inline constexpr const char *dissipated_energy =
        "dissipated_energy_J_per_m";

      /// The modes of the crack-length columns.
      inline constexpr std::array<const char *, 3> crack_modes = {
        {"tensile", "shear", "mixed"}};

      /// The length of interface cracked in @p mode [m].
      inline std::string
      crack_length(const char *mode)
      {
        return std::string("crack_length_") + mode + "_m";
      }

      /// The interface points in crack state @p state.
      inline std::string
      points_in(const CohesiveLaw::CrackState state)
      {
        std::string name = CohesiveLaw::to_string(state);
        std::replace(name.begin(), name.end(), ' ', '_');
        return "points_" + name;
      }

      /// The cracked interface points of interface type @p type (from 1).
      inline std::string
      cracked_points_of_type(const unsigned int type)
      {
        return "cracked_points_type_" + std::to_string(type);
      }
    } // namespace Columns
  }   // namespace Run
} // namespace grainczm

#endif
