#ifndef grainczm_base_parameter_listing_h
#define grainczm_base_parameter_listing_h

#include <deal.II/base/parameter_handler.h>

#include <ostream>

namespace grainczm
{
  /**
   * Prints every declared entry of @p prm as a valid parameter file: each
   * `set name = default` preceded by its documentation and its allowed values
   * (deal.II's PRM style has no patterns, its Description style no defaults).
   */
  void
  print_parameter_listing(const dealii::ParameterHandler &prm,
                          std::ostream                   &out);
} // namespace grainczm

#endif
