#pragma once
// The coupling of the DEM and the structure (section "Coupling"): the exchange window.
#include "coupling/coupling_parameters.h"

#include <deal.II/base/parameter_handler.h>

namespace floe::cases
{
  /// Declares and parses coupling::CouplingParameters, with its defaults.
  struct CouplingTopic
  {
    static void declare(dealii::ParameterHandler &prm);
    static void parse(dealii::ParameterHandler &prm, coupling::CouplingParameters &parameters);
  };
} // namespace floe::cases
