#include "cases/ice_sheet.h"

#include "dem/lattice.h"

#include <algorithm>

namespace floe::cases
{
  using dem::Vec3;

  namespace
  {
    /// The Hertz time-step limit is judged at the fastest impact expected: a broken piece the
    /// cone throws off at up to twice the drift speed, and never below this [m/s].
    constexpr double min_impact_speed = 1.0;
    constexpr double impact_speed_per_drift_speed = 2.0;
    /// The domain's margin round the scene [m]: a piece this far from the ice and the cone has
    /// left the scene (it rode far over the cone or sank far below its foundation).
    constexpr double domain_margin = 0.5;

    /// The x of the sheet's back row of centres [m]: the front stands initial_gap off the
    /// cone's waterline (the particles' surfaces, hence one radius more for the centres).
    double
    sheet_back(const IceParameters &ice, const structure::ConeGeometry &cone)
    {
      const double front =
        cone.centre.x() - 0.5 * cone.waterline_diameter - ice.initial_gap - 0.5 * ice.particle_diameter;
      return front - ice.length;
    }
  } // namespace

  dem::ParticleStore
  make_ice_sheet(const IceParameters &ice, const WaterParameters &water, const structure::ConeGeometry &cone)
  {
    dem::HcpSheetParameters sheet;
    // The lattice's x is the drift direction: its "width" (x) is the ice's length along the
    // drift, its "length" (y) the ice's width across it.
    sheet.width             = ice.length;
    sheet.length            = ice.width;
    sheet.particle_diameter = ice.particle_diameter;
    sheet.n_layers          = ice.n_layers;
    sheet.density           = ice.material.density;
    sheet.origin            = Vec3(sheet_back(ice, cone), -0.5 * ice.width, 0.0);
    sheet.check();

    dem::ParticleStore particles;
    dem::add_hcp_sheet(particles, sheet);
    const double shift = water.enabled ? dem::floating_shift(particles, water.model) : 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      {
        particles.position[i].z() += shift;
        particles.velocity[i] = Vec3(ice.drift_speed, 0.0, 0.0);
        if (particles.position[i].x() < sheet.origin.x() + ice.pusher_depth)
          particles.motion[i] = dem::Motion::prescribed;
      }
    return particles;
  }

  dem::SystemParameters
  ice_system_parameters(const RunParameters &run, const IceParameters &ice, const structure::ConeGeometry &cone)
  {
    dem::SystemParameters parameters;
    parameters.time_step        = run.time_step;
    parameters.max_impact_speed = std::max(min_impact_speed, impact_speed_per_drift_speed * ice.drift_speed);
    const double back = sheet_back(ice, cone);
    parameters.domain = dem::DomainBox{
      Vec3(back - domain_margin, -0.5 * ice.width - domain_margin, -cone.shaft_depth - domain_margin),
      Vec3(cone.centre.x() + 0.5 * cone.waterline_diameter + ice.length + domain_margin,
           0.5 * ice.width + domain_margin, cone.height_above_waterline + domain_margin)};
    return parameters;
  }
} // namespace floe::cases
