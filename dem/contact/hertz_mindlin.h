#pragma once
// The Hertz–Mindlin spring–dashpot contact law of physics.md section 2, in the form of LIGGGHTS's
// `hertz` model (which the study used), with tangential history, the Coulomb cap on spring and
// dashpot together (as physics.md has it; LIGGGHTS caps the spring alone: contact_force.h) and
// optional constant-torque rolling resistance. It serves every contact of a scene that chose it
// (keyword `hertz`, the default): particle–particle, the contact part of a bonded pair, and
// particle–wall (R*, m* of the wall infinite). The attractive normal force at the very end of a
// contact is kept, not clipped, so the restitution of a collision is the input e (oracles.md,
// Contact). HertzMindlin is one alternative of ContactLaw (contact_law.h).
#include "dem/contact/contact_force.h"
#include "dem/material.h"
#include "dem/vector.h"

#include <cmath>

namespace floe::dem
{
  /// Hertz–Mindlin coefficients of one pair of materials (physics.md section 2):
  /// Y*, G*, friction, and the dashpot scales from the restitution's beta. Plain doubles only
  /// (the bond kernel keeps them one array per field).
  struct HertzMindlinCoefficients
  {
    double effective_youngs_modulus = 0.0; ///< Y* [Pa]
    double effective_shear_modulus  = 0.0; ///< G* [Pa]
    double friction                 = 0.0; ///< mu [-]
    double rolling_friction         = 0.0; ///< mu_r [-]
    /// -2 sqrt(5/6) beta (>= 0) times sqrt(2 Y*) and sqrt(8 G*) [Pa^1/2]: with them the normal and
    /// tangential dashpots share one square root per contact (gamma = scale sqrt(sqrt(R* d) m*)).
    double normal_damping_scale     = 0.0;
    double tangential_damping_scale = 0.0;
  };

  /// The Hertz–Mindlin law as a ContactLaw alternative: its keyword, the mixing of its per-pair
  /// coefficients, the force of one contact, and what the time step and the energy account need
  /// of it. It has no parameters of its own.
  struct HertzMindlin
  {
    static constexpr const char *keyword             = "hertz";
    static constexpr const char *name                = "Hertz";
    static constexpr const char *contact_time_symbol = "t_H";
    using Coefficients                               = HertzMindlinCoefficients;

    /// Nothing to check: the law has no parameters.
    void check() const {}

    /// The coefficients of materials @p a and @p b with their @p interaction (physics.md 2).
    Coefficients coefficients(const Material              &a,
                              const Material              &b,
                              const InteractionProperties &interaction) const;

    /// Hertz–Mindlin force on body i of a contact (physics.md section 2).
    /// @param overlap            delta_n >= 0 [m] (0, a pair apart in a lane loop, gives no force)
    /// @param effective_radius   R* [m]
    /// @param effective_mass     m* [kg]
    /// @param normal             unit normal from i towards the other body
    /// @param relative_velocity  velocity of i's contact point minus the other's [m/s]
    /// @param dt                 time step [s]
    /// @param tangential_displacement  delta_t [m], the contact history (see contact_force())
    template <class V>
    [[gnu::always_inline]] ContactForceOf<V>
    operator()(const Coefficients &c,
               const double        overlap,
               const double        effective_radius,
               const double        effective_mass,
               const V            &normal,
               const V            &relative_velocity,
               const double        dt,
               V                  &tangential_displacement) const
    {
      const double sqrt_radius_overlap = std::sqrt(effective_radius * overlap);
      // k_n = 4/3 Y* sqrt(R* d),  S_n = 2 Y* sqrt(R* d),  gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)
      const double normal_stiffness =
        (4.0 / 3.0) * c.effective_youngs_modulus * sqrt_radius_overlap;
      const double damping_root   = std::sqrt(sqrt_radius_overlap * effective_mass);
      const double normal_damping = c.normal_damping_scale * damping_root;
      const double approach_speed = relative_velocity.dot(normal);
      const double normal_force   = normal_stiffness * overlap + normal_damping * approach_speed;
      // k_t = S_t = 8 G* sqrt(R* d),  gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*)
      const double tangential_stiffness = 8.0 * c.effective_shear_modulus * sqrt_radius_overlap;
      return contact_force(normal, relative_velocity, approach_speed, normal_force,
                           tangential_stiffness, c.tangential_damping_scale * damping_root,
                           c.friction, dt, tangential_displacement);
    }

    /// t_H = 2.87 (m*^2 / (R* Y*^2 v))^0.2 [s] (physics.md section 6), the duration of an impact
    /// at @p impact_speed v [m/s] of bodies of effective mass m* [kg] and radius R* [m].
    double
    contact_time(const Coefficients &c,
                 const double        effective_mass,
                 const double        effective_radius,
                 const double        impact_speed) const
    {
      const double modulus = c.effective_youngs_modulus;
      return 2.87 * std::pow(effective_mass * effective_mass /
                               (effective_radius * modulus * modulus * impact_speed),
                             0.2);
    }

    /// (8/15) Y* sqrt(R*) d^(5/2) [J]: the work of the normal force 4/3 Y* sqrt(R*) d^(3/2) over
    /// the overlap d [m].
    double
    normal_energy(const Coefficients &c,
                  const double        effective_radius,
                  const double        effective_mass,
                  const double        overlap) const
    {
      return (8.0 / 15.0) * c.effective_youngs_modulus * std::sqrt(effective_radius) *
             std::pow(overlap, 2.5);
    }
  };
} // namespace floe::dem
