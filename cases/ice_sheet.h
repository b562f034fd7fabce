#pragma once
// The ice of a scene as the DEM sees it at t = 0: the HCP sheet placed in front of the structure
// and set drifting, and the DEM's integration settings that follow from it (the box outside
// which a particle is lost, the impact speed the Hertz time-step limit must allow for).
#include "cases/parameters/ice_parameters.h"
#include "cases/parameters/run_parameters.h"
#include "cases/parameters/water_parameters.h"
#include "dem/particles.h"
#include "dem/system.h"
#include "structure/cone_geometry.h"

namespace floe::cases
{
  /// The sheet of @p ice: floating at the equilibrium draft of its packing (in @p water: its
  /// spheres' buoyancy equals its weight; its bottom at z = 0 in a dry scene), its front initial_gap off the cone's waterline, spanning y in [-width/2, width/2]
  /// and x over its length behind the front; every particle drifts at the drift speed along +x,
  /// and the back strip of pusher depth is prescribed to keep doing so.
  dem::ParticleStore make_ice_sheet(const IceParameters &ice, const WaterParameters &water,
                                    const structure::ConeGeometry &cone);

  /// The DEM's settings for that sheet: the run's time step, the impact speed of the Hertz
  /// limit, and the domain (the sheet's back to one sheet length past the cone, the cone's
  /// depth and height, with a margin) outside which a particle is dropped.
  dem::SystemParameters ice_system_parameters(const RunParameters &run, const IceParameters &ice,
                                              const structure::ConeGeometry &cone);
} // namespace floe::cases
