#pragma once
// What every contact law of the DEM shares (physics.md section 2): the load one contact exerts,
// the tangential spring–dashpot with its history and Coulomb cap, and the constant-torque rolling
// resistance. A law (hertz_mindlin.h, hooke.h) gives its normal force and its tangential
// stiffness and damping; contact_force() does the rest, so that the history is handled the same
// way whatever the law. Templates over the vector type (Vec3, or LaneVec3 in the bond kernel's
// lane loop; see vector.h). The cap bounds the whole tangential force, spring and dashpot
// together, as physics.md writes it (|F_t| <= mu |F_n| for F_t = -k_t delta_t - gamma_t v_t) and
// as LAMMPS's granular tangential models do (Luding 2008, Granular Matter 10:235, eqs. 17-18): a
// contact slides once the sum reaches the cap. LIGGGHTS's `history` model caps the spring alone
// and adds the dashpot while the spring is below the cap, so that a damped contact that sticks
// passes mu |F_n| by up to gamma_t |v_t|; in the default scene that raised the peak ice load on
// the cone by a fifth (56 N against 46 N in its first 0.1 s).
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
  /// @p tangential_damping (gamma_t [kg/s]): F_t = -k_t delta_t - gamma_t v_t, the sum capped
  /// at mu |F_n| (physics.md section 2). k_t > 0 wherever the trial force is not zero.
  /// @param normal             unit normal from i towards the other body
  /// @param relative_velocity  velocity of i's contact point minus the other's [m/s]
  /// @param approach_speed     relative_velocity . normal [m/s]
  /// @param friction           mu [-]
  /// @param dt                 time step [s]
  /// @param tangential_displacement  delta_t [m], the contact history: rotated into the current
  ///                           tangent plane, incremented, and, while sliding, set to what gives
  ///                           the capped force with this step's dashpot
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

    // The trial force, spring and dashpot, is capped as a whole. Sliding, the force is the trial
    // force scaled by s onto the cap, and the history is what gives that force with this step's
    // dashpot: -k_t delta_t' - gamma_t v_t = s (-k_t delta_t - gamma_t v_t), so delta_t' =
    // s delta_t - (1 - s) (gamma_t / k_t) v_t (Luding's eq. 18). Sticking, s = 1 and the history
    // stands. Selects of scalars only, so that a lane loop runs it branch-free (where the trial
    // force is zero, k_t may be too, and the slip term is not selected) and a scalar caller
    // computes the cap only when it slides.
    const V tangential_force =
      -tangential_stiffness * tangential_displacement - tangential_damping * tangential_velocity;
    const double coulomb_limit = friction * std::abs(normal_force);
    const double trial_squared = tangential_force.squaredNorm();
    const bool   sliding       = trial_squared > coulomb_limit * coulomb_limit;
    const double cap_scale     = sliding ? coulomb_limit / std::sqrt(trial_squared) : 1.0;
    const double slip_scale    = sliding ? (1.0 - cap_scale) * tangential_damping / tangential_stiffness : 0.0;
    tangential_displacement    = cap_scale * tangential_displacement - slip_scale * tangential_velocity;
    return {V(cap_scale * tangential_force - normal_force * normal), std::abs(normal_force)};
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
