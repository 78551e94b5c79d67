#ifndef grainczm_run_side_by_side_h
#define grainczm_run_side_by_side_h

#include <grainczm/base/process_groups.h>

#include <functional>
#include <string>

namespace grainczm
{
  namespace Run
  {
    /**
     * Collective over the groups' whole communicator: runs @p run_item(i) on
     * this process's group for each item i it owns, in order (a suite's
     * tests, a study's cases). One group of all processes passes every
     * exception straight on. Side by side, an item's error (an InputError,
     * named by @p item_name) or a signal's stop (Interrupted) is kept while
     * the other groups finish their current items, so that no group waits
     * for one that stopped; then every process throws it, a stop with
     * @p how_to_resume appended.
     */
    void
    run_side_by_side(const ProcessGroups                            &groups,
                     const unsigned int                              n_items,
                     const std::function<void(unsigned int)>        &run_item,
                     const std::function<std::string(unsigned int)> &item_name,
                     const std::string &how_to_resume);
  } // namespace Run
} // namespace grainczm

#endif
