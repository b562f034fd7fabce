#pragma once
// The Hertz–Mindlin spring–dashpot contact law of physics.md section 2, in the form of LIGGGHTS's
// `hertz` model (which the study used), with tangential history, the Coulomb cap and optional
// constant-torque rolling resistance. One inline function serves every contact in the DEM:
// particle–particle, the Hertz part of a bonded pair, and particle–wall (R*, m* of the wall
// infinite). The attractive normal force at the very end of a contact is kept, not clipped, so
// the restitution of a collision is the input e (oracles.md, Contact). The functions are templates
// over the vector type (Vec3, or LaneVec3 in the bond kernel's lane loop; see vector.h).
#include "dem/material.h"
#include "dem/vector.h"

#include <cmath>

namespace floe::dem
{
  /// What one contact exerts on its first body, i.
  template <class V>
  struct ContactForceOf
  {
    V      force;                  ///< on i [N]; the second body gets -force
    double normal_force_magnitude; ///< |F_n| [N], the Coulomb and rolling-resistance scale
  };
  using ContactForce = ContactForceOf<Vec3>;

  /// Hertz–Mindlin force on body i of a contact (physics.md section 2).
  /// @param overlap            delta_n >= 0 [m] (0, a pair apart in a lane loop, gives no force)
  /// @param effective_radius   R* [m]
  /// @param effective_mass     m* [kg]
  /// @param normal             unit normal from i towards the other body
  /// @param relative_velocity  velocity of i's contact point minus the other's [m/s]
  /// @param dt                 time step [s]
  /// @param tangential_displacement  delta_t [m], the contact history: rotated into the current
  ///                           tangent plane, incremented, and truncated at the Coulomb cap
  template <class V>
  inline ContactForceOf<V>
  hertz_mindlin_force(const HertzMindlinCoefficients &c,
                      const double                    overlap,
                      const double                    effective_radius,
                      const double                    effective_mass,
                      const V                        &normal,
                      const V                        &relative_velocity,
                      const double                    dt,
                      V                              &tangential_displacement)
  {
    const double sqrt_radius_overlap = std::sqrt(effective_radius * overlap);
    // k_n = 4/3 Y* sqrt(R* d),  S_n = 2 Y* sqrt(R* d),  gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)
    const double normal_stiffness = (4.0 / 3.0) * c.effective_youngs_modulus * sqrt_radius_overlap;
    const double damping_root     = std::sqrt(sqrt_radius_overlap * effective_mass);
    const double normal_damping   = c.normal_damping_scale * damping_root;
    const double approach_speed = relative_velocity.dot(normal);
    const double normal_force   = normal_stiffness * overlap + normal_damping * approach_speed;

    // k_t = S_t = 8 G* sqrt(R* d),  gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*)
    const double tangential_stiffness = 8.0 * c.effective_shear_modulus * sqrt_radius_overlap;
    const V      tangential_velocity  = relative_velocity - approach_speed * normal;
    tangential_displacement =
      rotate_into_plane(tangential_displacement, normal) + tangential_velocity * dt;

    // Sliding: the force sits on the Coulomb cap (the spring force scaled down, no dashpot), and
    // the history, -capped force / k_t, is scaled as the force was; sticking, the scale is 1 and
    // the dashpot adds to the spring. Selects of scalars only, so that a lane loop runs it
    // branch-free and a scalar caller computes the cap only when it slides.
    const V      elastic_force   = -tangential_stiffness * tangential_displacement;
    const double coulomb_limit   = c.friction * std::abs(normal_force);
    const double elastic_squared = elastic_force.squaredNorm();
    const bool   sliding         = elastic_squared > coulomb_limit * coulomb_limit;
    const double cap_scale       = sliding ? coulomb_limit / std::sqrt(elastic_squared) : 1.0;
    const double dashpot         = sliding ? 0.0 : c.tangential_damping_scale * damping_root;
    const V      tangential_force = elastic_force * cap_scale - dashpot * tangential_velocity;
    tangential_displacement *= cap_scale;
    return {V(tangential_force - normal_force * normal), std::abs(normal_force)};
  }

  /// Constant-torque rolling resistance on body i: -mu_r R* |F_n| w_rel / |w_rel|, with w_rel the
  /// angular velocity of i relative to the other body. Zero when mu_r is zero or w_rel vanishes.
  template <class V>
  inline V
  rolling_resistance_torque(const HertzMindlinCoefficients &c,
                            const double                    effective_radius,
                            const double                    normal_force_magnitude,
                            const V                        &relative_angular_velocity)
  {
    const double speed = relative_angular_velocity.norm();
    const double scale = c.rolling_friction != 0.0 && speed != 0.0
                           ? -c.rolling_friction * effective_radius * normal_force_magnitude / speed
                           : 0.0;
    return relative_angular_velocity * scale;
  }
} // namespace floe::dem
