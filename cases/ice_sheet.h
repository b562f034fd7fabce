#pragma once
// The ice of a scene as the DEM sees it at t = 0: the HCP sheet placed in front of the structure
// and set drifting, what holds it (the pusher strip or the inflow boundary at its back, the
// walls or driven strips at its sides), and the DEM's integration settings that follow from it
// (the box outside which a particle is dropped, and why it was, the impact speed the Hertz time-step limit must
// allow for).
#include "cases/parameters/ice_parameters.h"
#include "cases/parameters/run_parameters.h"
#include "cases/parameters/water_parameters.h"
#include "dem/inflow.h"
#include "dem/particles.h"
#include "dem/wall/plane_wall.h"
#include "dem/system.h"
#include "structure/cone_geometry.h"

#include <string>
#include <vector>

namespace floe::cases
{
  /// The sheet of @p ice: floating at the equilibrium draft of its packing (in @p water: its
  /// spheres' buoyancy equals its weight; its bottom at z = 0 in a dry scene), its nearest sphere
  /// initial_gap off the cone's surface, spanning y in [-width/2, width/2] and x over its length
  /// (IceParameters::sheet_length()) behind the front; every particle moves at the drift
  /// schedule's speed at t = 0 along +x (at rest where there is a ramp), and the back strip of
  /// pusher depth (and with driven sides the side strips) is driven (IceParameters::pusher_motion).
  dem::ParticleStore make_ice_sheet(const IceParameters &ice, const WaterParameters &water,
                                    const structure::ConeGeometry &cone);

  /// The inflow boundary of the windowed sheet (IceParameters::window_length > 0) that
  /// make_ice_sheet() makes of the same parameters: the lattice's period along x is the particle
  /// diameter (rows across the drift: d sqrt(3)), the batch one more particle at the back of each
  /// line of centres along x at t = 0, the
  /// release line the pusher depth from the sheet's back at t = 0.
  dem::InflowParameters ice_inflow(const IceParameters &ice, const WaterParameters &water,
                                   const structure::ConeGeometry &cone);

  /// The basin's walls at the sides of @p sheet (SideBoundary::walls): planes across y touching
  /// its outermost spheres at t = 0, facing it, with the ice's restitution and friction.
  std::vector<dem::PlaneWall::Parameters> ice_side_walls(const IceParameters &ice, const dem::ParticleStore &sheet);

  /// The DEM's settings for that sheet: the run's time step, the impact speed of the Hertz
  /// limit, and the domain outside which a particle is dropped: the sheet's back to one sheet
  /// length past the cone (with an inflow: the rubble clearance past the cone's back, where the
  /// rubble has left the structure's reach), the cone's depth and height, with a margin; with a
  /// channel width, the ice beside the channel ends at the cone's back.
  dem::SystemParameters ice_system_parameters(const RunParameters &run, const IceParameters &ice,
                                              const structure::ConeGeometry &cone);

  /// The particles that domain has dropped, by why: rubble (or the sheet passing beside the
  /// cone) cleared downstream, or sunk below the shaft, both the boundary doing its work; and the
  /// rest, lost through the sides, the upstream end or the top, which a sound run does not do.
  struct DroppedParticles
  {
    std::size_t cleared_downstream = 0;
    std::size_t cleared_below      = 0;
    std::size_t lost_upstream      = 0;
    std::size_t lost_sides         = 0; ///< through either side
    std::size_t lost_above         = 0;
    std::size_t lost               = 0; ///< the three above
  };
  DroppedParticles dropped_particles(const dem::System &system);

  /// A warning for the particles lost since @p reported (the counts last warned of, updated):
  /// how many through each face, and the last one through each face whose count grew, where it
  /// was and how it moved. Empty if none was lost since.
  std::string lost_particles_warning(const dem::System &system, DroppedParticles &reported);
} // namespace floe::cases
