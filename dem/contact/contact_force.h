#pragma once
// What every contact law of the DEM shares (physics.md section 2): the load one contact exerts,
// the tangential spring–dashpot with its history and Coulomb cap, and the constant-torque rolling
// resistance. A law (hertz_mindlin.h, hooke.h) gives its normal force and its tangential stiffness
// and damping for the contact; contact_force() does the rest, so that the history is handled the
// same way whatever the law. Templates over the vector type (Vec3, or LaneVec3 in the bond
// kernel's lane loop; see vector.h).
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

  /// The force on body i of a contact whose law gave @p normal_force (F_n [N], > 0 pushing the
  /// two apart) and the tangential stiffness @p tangential_stiffness (k_t [N/m]) and damping
  /// @p tangential_damping (gamma_t [kg/s]): F_t = -k_t delta_t - gamma_t v_t, capped at
  /// mu |F_n| (physics.md section 2).
  /// @param normal             unit normal from i towards the other body
  /// @param relative_velocity  velocity of i's contact point minus the other's [m/s]
  /// @param approach_speed     relative_velocity . normal [m/s]
  /// @param friction           mu [-]
  /// @param dt                 time step [s]
  /// @param tangential_displacement  delta_t [m], the contact history: rotated into the current
  ///                           tangent plane, incremented, and truncated at the Coulomb cap
  /// Always inlined, as the laws that call it: the pair loop and the bond kernel's lane loop
  /// need the whole contact in their body (GCC left it out of the pair loop once the System's
  /// file held a second law, and the bed ran 10 % slower).
  template <class V>
  [[gnu::always_inline]] inline ContactForceOf<V>
  contact_force(const V     &normal,
                const V     &relative_velocity,
                const double approach_speed,
                const double normal_force,
                const double tangential_stiffness,
                const double tangential_damping,
                const double friction,
                const double dt,
                V           &tangential_displacement)
  {
    const V tangential_velocity = relative_velocity - approach_speed * normal;
    tangential_displacement =
      rotate_into_plane(tangential_displacement, normal) + tangential_velocity * dt;

    // Sliding: the force sits on the Coulomb cap (the spring force scaled down, no dashpot), and
    // the history, -capped force / k_t, is scaled as the force was; sticking, the scale is 1 and
    // the dashpot adds to the spring. Selects of scalars only, so that a lane loop runs it
    // branch-free and a scalar caller computes the cap only when it slides.
    const V      elastic_force   = -tangential_stiffness * tangential_displacement;
    const double coulomb_limit   = friction * std::abs(normal_force);
    const double elastic_squared = elastic_force.squaredNorm();
    const bool   sliding         = elastic_squared > coulomb_limit * coulomb_limit;
    const double cap_scale       = sliding ? coulomb_limit / std::sqrt(elastic_squared) : 1.0;
    const double dashpot         = sliding ? 0.0 : tangential_damping;
    const V      tangential_force = elastic_force * cap_scale - dashpot * tangential_velocity;
    tangential_displacement *= cap_scale;
    return {V(tangential_force - normal_force * normal), std::abs(normal_force)};
  }

  /// Constant-torque rolling resistance on body i: -mu_r R* |F_n| w_rel / |w_rel|, with w_rel the
  /// angular velocity of i relative to the other body and mu_r the `rolling_friction` of the
  /// law's coefficients @p c. Zero when mu_r is zero or w_rel vanishes.
  template <class Coefficients, class V>
  inline V
  rolling_resistance_torque(const Coefficients &c,
                            const double        effective_radius,
                            const double        normal_force_magnitude,
                            const V            &relative_angular_velocity)
  {
    const double speed = relative_angular_velocity.norm();
    const double scale = c.rolling_friction != 0.0 && speed != 0.0
                           ? -c.rolling_friction * effective_radius * normal_force_magnitude / speed
                           : 0.0;
    return relative_angular_velocity * scale;
  }
} // namespace floe::dem
