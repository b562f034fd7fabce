#pragma once
// The Hertz–Mindlin contact between two particles of the store, applied to both. Used by the
// contact kernel for unbonded pairs and by the bond kernel for the contact part of a bonded pair,
// so that the one law of hertz_mindlin.h is the only place its formulas live.
#include "dem/contact/hertz_mindlin.h"
#include "dem/particles.h"

namespace floe::dem
{
  /// Adds the contact of slots i and j to their forces and torques (physics.md section 2).
  /// @param separation        x_j - x_i [m]
  /// @param distance          |x_j - x_i| [m], below R_i + R_j
  /// @param history           the pair's tangential displacement [m], updated
  inline void
  add_particle_contact(ParticleStore                  &p,
                       const std::uint32_t             i,
                       const std::uint32_t             j,
                       const Vec3                     &separation,
                       const double                    distance,
                       const HertzMindlinCoefficients &c,
                       const double                    dt,
                       Vec3                           &history)
  {
    const double radius_i = p.radius[i];
    const double radius_j = p.radius[j];
    const double overlap  = radius_i + radius_j - distance;
    const Vec3   normal   = separation / distance;
    // The contact point lies half the overlap inside each surface.
    const Vec3 arm_i = (radius_i - 0.5 * overlap) * normal;
    const Vec3 arm_j = (radius_j - 0.5 * overlap) * normal;

    const double effective_radius = radius_i * radius_j / (radius_i + radius_j);
    const double effective_mass   = 1.0 / (p.inverse_mass[i] + p.inverse_mass[j]);
    const Vec3   relative_velocity = p.velocity[i] - p.velocity[j] +
                                   p.angular_velocity[i].cross(arm_i) +
                                   p.angular_velocity[j].cross(arm_j);

    const ContactForce f = hertz_mindlin_force(c, overlap, effective_radius, effective_mass, normal,
                                               relative_velocity, dt, history);
    p.force[i] += f.force;
    p.force[j] -= f.force;
    p.torque[i] += arm_i.cross(f.force);
    p.torque[j] += arm_j.cross(f.force);

    if (c.rolling_friction > 0.0)
      {
        const Vec3 rolling = rolling_resistance_torque(c, effective_radius, f.normal_force_magnitude,
                                                       Vec3(p.angular_velocity[i] - p.angular_velocity[j]));
        p.torque[i] += rolling;
        p.torque[j] -= rolling;
      }
  }
} // namespace floe::dem
