#pragma once
// The water under the ice (section "Water"): buoyancy and drag, or none. The current is the
// water's velocity in the structure's frame: by default the drift's, as in a basin or the field,
// where the water moves with the far-field ice (the intact sheet feels no drag, broken pieces are
// carried along); 0 is still water, through which the ice alone is pushed (the study's set-up).
#include "dem/water/water.h"

#include <deal.II/base/parameter_handler.h>

namespace floe::cases
{
  struct WaterParameters
  {
    bool                 enabled = true; ///< false: a dry scene, the ice on nothing but its pushers
    dem::WaterParameters model;          ///< rho_w, C_d, C_r, the current
    bool current_follows_drift = true;   ///< the current is the ice's drift (Scene::read sets it)

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
