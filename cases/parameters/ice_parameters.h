#pragma once
// The level ice (section "Ice"): an HCP sheet of bonded spheres, its material, its contact with
// itself, its bonds, its drift along +x towards the structure, and how it is held: at its back
// by the pusher strip (or fed in through an inflow boundary that keeps a window of fixed
// length in the domain), at its sides free, by the basin's walls or by strips driven with it.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/contact_law.h"
#include "dem/drift.h"
#include "dem/material.h"
#include "dem/particles.h"

#include <deal.II/base/parameter_handler.h>

#include <cmath>

namespace floe::cases
{
  /// How the sheet's sides (y = +-width/2) are held.
  enum class SideBoundary
  {
    free,   ///< nothing holds them (the study's set-up)
    walls,  ///< a basin's walls: frictional planes the sheet slides along
    driven, ///< strips of the side strip width prescribed at the drift speed, as more ice would hold them
  };

  /// Which way the HCP lattice's rows of touching spheres run (they also run at +-60 degrees to
  /// these): a straight crack can follow a row without breaking a bond across its path.
  enum class LatticeRows
  {
    along_drift,  ///< rows along x (the drift) and at +-60 degrees to it
    across_drift, ///< rows along y and at +-30 degrees to the drift
  };

  struct IceParameters
  {
    double       width             = 0.6;    ///< across the drift (y) [m]
    double       length            = 0.6;    ///< along the drift (x) [m]
    double       particle_diameter = 0.0123; ///< d [m]
    unsigned int n_layers          = 2;      ///< HCP layers [-]
    LatticeRows  lattice_rows      = LatticeRows::along_drift;
    dem::Material               material;    ///< dem::Material's defaults: the study's model ice
    dem::InteractionProperties  interaction; ///< ice on ice: e, mu, mu_r
    dem::ContactLaw             contact_law; ///< of every contact, ice on ice and on the structure
    double       drift_speed  = 0.1;   ///< [m/s], along +x, after the ramp
    /// The ice starts at rest and comes up to the drift speed over this time (dem::DriftSchedule) [s].
    double       drift_ramp_time = 0.2;
    double       initial_gap  = 0.0;   ///< the nearest sphere's surface to the cone's surface at t = 0 [m]
    double       pusher_depth = 0.025; ///< the back strip driven at the drift speed [m]
    /// How the pusher strip and driven side strips are driven: clamped (prescribed in every
    /// component, the study's), floating (only the drift, along x; heave, sway and spin free) or
    /// behind a plate (pushed along x, never pulled).
    dem::Motion  pusher_motion = dem::Motion::prescribed;
    /// The length of sheet kept in the domain by an inflow boundary at its back [m]; 0: no
    /// inflow, the sheet is `length` long and its back drifts with it.
    double       window_length = 0.0;
    /// With a window: particles this far past the cone's back (downstream, x) are cleared [m].
    double       rubble_clearance = 0.5;
    /// With a window and > 0: the ice farther than half this from the cone's axis is cleared as
    /// it passes the cone's back, and only this channel goes on to the rubble clearance [m].
    double       channel_width = 0.0;
    SideBoundary side_boundary    = SideBoundary::free;
    double       side_strip_width = 0.025; ///< of the driven side strips [m]
    dem::ParallelBondParameters bonds; ///< E and nu are the ice's

    /// The sheet's length at t = 0: the window where there is one, else `length` [m].
    double sheet_length() const { return window_length > 0.0 ? window_length : length; }
    /// The lattice's period along the drift [m]: its rows' spacing d along them, or two rows of
    /// d sqrt(3) / 2 across them.
    double lattice_period() const
    {
      return lattice_rows == LatticeRows::across_drift ? std::sqrt(3.0) * particle_diameter : particle_diameter;
    }
    /// The drift speed against time: the ramp, then the drift speed.
    dem::DriftSchedule drift() const { return {drift_speed, drift_ramp_time}; }

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
