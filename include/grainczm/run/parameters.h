#ifndef grainczm_run_parameters_h
#define grainczm_run_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <grainczm/solvers/stepper.h>

#include <string>

namespace grainczm
{
  namespace Run
  {
    /// A peak counts as one once a later step or stage has ended this
    /// fraction of it below it, for the stop rule past the peak and for the
    /// lab's measurements alike (Lab::find_peak) [-].
    constexpr double peak_confirmation_drop = 0.05;

    /// Subsection "Run": the mesh, the solver, the loading, the stop rules
    /// and the output of a run.
    struct Parameters
    {
      std::string  mesh_file; ///< empty: generate from the grain sections
      std::string  solver;    ///< a name of Solvers::solver_registry()
      double       final_shortening; ///< [m], negative pulls
      unsigned int n_steps;
      unsigned int max_cut_backs;
      unsigned int max_steps;     ///< 0: ten times n_steps
      double       stop_fraction; ///< of the peak stress; 0: never
      double       stop_drop;     ///< fall within a step, of the peak; 0: never
      /// Platen travel from the peak without a higher stress [m]; 0: never.
      double       stop_past_peak;
      std::string  output_directory;
      unsigned int output_every;
      unsigned int checkpoint_every; ///< stages or steps; 0: never
      bool         resume;
      std::string  progress;          ///< auto|terminal|lines|off
      double       progress_interval; ///< [s] between plain lines

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// What the solver is asked to do.
      Solvers::Loading
      loading() const;
      /// The steps (stages) after which the run stops to be resumed.
      unsigned int
      step_limit() const;
    };
  } // namespace Run
} // namespace grainczm

#endif
