#pragma once
// Still water under the ice (section "Water"): buoyancy and drag, or none.
#include "dem/water/water.h"

#include <deal.II/base/parameter_handler.h>

namespace floe::cases
{
  struct WaterParameters
  {
    bool                 enabled = true; ///< false: a dry scene, the ice on nothing but its pushers
    dem::WaterParameters model;          ///< rho_w, C_d, C_r

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
