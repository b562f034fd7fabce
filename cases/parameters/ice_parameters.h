#pragma once
// The level ice (section "Ice"): an HCP sheet of bonded spheres, its material, its contact with
// itself, its bonds, and its drift along +x towards the structure.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/contact_law.h"
#include "dem/material.h"

#include <deal.II/base/parameter_handler.h>

namespace floe::cases
{
  struct IceParameters
  {
    double       width             = 0.6;    ///< across the drift (y) [m]
    double       length            = 0.6;    ///< along the drift (x) [m]
    double       particle_diameter = 0.0123; ///< d [m]
    unsigned int n_layers          = 2;      ///< HCP layers [-]
    dem::Material               material;    ///< dem::Material's defaults: the study's model ice
    dem::InteractionProperties  interaction; ///< ice on ice: e, mu, mu_r
    dem::ContactLaw             contact_law; ///< of every contact, ice on ice and on the structure
    double       drift_speed  = 0.1;   ///< [m/s], along +x
    double       initial_gap  = 0.005; ///< sheet front to the structure at the waterline [m]
    double       pusher_depth = 0.025; ///< the back strip driven at the drift speed [m]
    dem::ParallelBondParameters bonds; ///< E and nu are the ice's

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
