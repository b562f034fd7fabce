#pragma once
// The contact between two particles, applied to both. pair_contact_load() is the contact
// geometry of a pair and the scene's contact law (templated over the law, see contact_law.h, and
// over Vec3 and LaneVec3, see vector.h); the contact kernel of unbonded pairs calls it through
// add_particle_contact(), and the bond kernel lane by lane for the contact part of a bonded pair,
// so that its formulas live in one place.
#include "dem/contact/contact_force.h"
#include "dem/particles.h"

namespace floe::dem
{
  /// The contact of particles i and j by @p law with the pair's coefficients @p c (physics.md
  /// section 2): the force on i (j gets minus it)
  /// and the torques on both; the contact point lies half the overlap inside each surface. The
  /// loads come out through references, not as one struct, which the compiler would keep in
  /// memory in the bond kernel's lane loop (and then not vectorise it).
  /// @param normal               unit vector from i to j
  /// @param overlap              R_i + R_j - |x_j - x_i| [m], >= 0 (0 gives no load)
  /// @param velocity_difference  v_j - v_i [m/s]
  /// @param with_rolling         whether to add the rolling resistance of @p c
  /// @param history              the pair's tangential displacement [m], updated
  /// Always inlined: in the bond kernel's lane loop a call would keep the loop from vectorising.
  template <class Law, class V>
  [[gnu::always_inline]] inline void
  pair_contact_load(const Law                        &law,
                    const typename Law::Coefficients &c,
                    const double                      radius_i,
                    const double                      radius_j,
                    const double                      inverse_mass_i,
                    const double                      inverse_mass_j,
                    const V                          &normal,
                    const double                      overlap,
                    const V                          &velocity_difference,
                    const V                          &spin_i,
                    const V                          &spin_j,
                    const bool                        with_rolling,
                    const double                      dt,
                    V                                &history,
                    V                                &force_on_i,
                    V                                &torque_on_i,
                    V                                &torque_on_j)
  {
    // The contact point lies at a_i n from i's centre and at -a_j n from j's.
    const double arm_i            = radius_i - 0.5 * overlap;
    const double arm_j            = radius_j - 0.5 * overlap;
    const double effective_radius = radius_i * radius_j / (radius_i + radius_j);
    const double effective_mass   = 1.0 / (inverse_mass_i + inverse_mass_j);
    // The velocity of i's contact point minus j's: w_i x a_i n + w_j x a_j n - (v_j - v_i).
    const V relative_velocity =
      V(V(arm_i * spin_i + arm_j * spin_j).cross(normal)) - velocity_difference;
    const ContactForceOf<V> f =
      law(c, overlap, effective_radius, effective_mass, normal, relative_velocity, dt, history);
    // a_i n x F on i; j's arm -a_j n and force -F give a_j n x F.
    const V normal_cross_force = normal.cross(f.force);
    force_on_i  = f.force;
    torque_on_i = arm_i * normal_cross_force;
    torque_on_j = arm_j * normal_cross_force;
    if (with_rolling)
      {
        const V rolling = rolling_resistance_torque(c, effective_radius, f.normal_force_magnitude,
                                                    V(spin_i - spin_j));
        torque_on_i += rolling;
        torque_on_j -= rolling;
      }
  }

  /// Adds the contact of slots i and j by @p law with the pair's coefficients @p c to their
  /// forces and torques (physics.md section 2).
  /// @param separation        x_j - x_i [m]
  /// @param distance          |x_j - x_i| [m], below R_i + R_j
  /// @param history           the pair's tangential displacement [m], updated
  template <class Law>
  inline void
  add_particle_contact(ParticleStore                    &p,
                       const std::uint32_t               i,
                       const std::uint32_t               j,
                       const Vec3                       &separation,
                       const double                      distance,
                       const Law                        &law,
                       const typename Law::Coefficients &c,
                       const double                      dt,
                       Vec3                             &history)
  {
    Vec3 force_on_i, torque_on_i, torque_on_j;
    pair_contact_load<Law, Vec3>(law, c, p.radius[i], p.radius[j], p.inverse_mass[i],
                                 p.inverse_mass[j], separation / distance,
                                 p.radius[i] + p.radius[j] - distance,
                                 p.velocity[j] - p.velocity[i], p.angular_velocity[i],
                                 p.angular_velocity[j], c.rolling_friction > 0.0, dt, history,
                                 force_on_i, torque_on_i, torque_on_j);
    p.force[i] += force_on_i;
    p.force[j] -= force_on_i;
    p.torque[i] += torque_on_i;
    p.torque[j] += torque_on_j;
  }
} // namespace floe::dem
