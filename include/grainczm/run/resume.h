#ifndef grainczm_run_resume_h
#define grainczm_run_resume_h

#include <deal.II/base/parameter_handler.h>

#include <grainczm/output/checkpoint.h>

#include <filesystem>
#include <string>

namespace grainczm
{
  namespace Run
  {
    /**
     * The resolved parameters that decide a run's path, as text: those a
     * resumed run may change (where it stops, how often it checkpoints,
     * the resume switch, where the folder is) set to fixed values.
     */
    std::string
    path_text(dealii::ParameterHandler &prm);

    /**
     * Why a run with the parameters @p current cannot go on from a
     * checkpoint written with @p checkpoint ("" if it can): an entry of
     * different value, or one the checkpoint has and this version of
     * grainczm not. An entry that this version has and the checkpoint not
     * (a parameter added since) must hold its default, @p defaults: then
     * the run is the one the checkpoint's version ran.
     */
    std::string
    parameter_difference(const std::string &checkpoint,
                         const std::string &current,
                         const std::string &defaults);

    /// Throws InputError unless @p record is a checkpoint that a run with
    /// the parameters @p path_text (@p defaults: the defaults) in @p out
    /// can go on from.
    void
    check_resumable(const Output::RunRecord     &record,
                    const std::string           &path_text,
                    const std::string           &defaults,
                    const std::filesystem::path &out);
  } // namespace Run
} // namespace grainczm

#endif
