#pragma once
// The linear spring–dashpot contact law (keyword `hooke`), in the form of LIGGGHTS's `hooke`
// normal model with its `history` tangential model (src/normal_model_hooke.h,
// src/tangential_model_history.h of LIGGGHTS-PUBLIC 3.8), the law that LIGGGHTS and LAMMPS users
// run besides Hertz. The stiffness is constant through a contact; it is set from the materials
// and a characteristic velocity V so that an impact at speed V reaches the peak overlap of the
// Hertz contact of the same pair (oracles.md, Contact: delta_max = V sqrt(m*/k_n)). With overlap
// delta_n > 0, approach speed v_n and tangential velocity v_t (physics.md section 2 otherwise):
//
//     F_n = k_n delta_n + gamma_n v_n ,   F_t = -k_t delta_t - gamma_t v_t  (capped at mu |F_n|)
//     k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5)          (normal_model_hooke.h)
//     gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)) = 2 |beta| sqrt(m* k_n) [kg/s]
//     k_t = k_n ,  gamma_t = gamma_n     (LIGGGHTS's defaults: ktToKn off, tangential_damping on)
//
// The damping rate gamma = gamma_n / (2 m*) [1/s] makes a collision an underdamped oscillator of
// m* that lasts t_c = pi / sqrt(k_n/m* - gamma^2) and rebounds with exp(-gamma t_c) = e of the
// approach speed, independent of the speed; as with Hertz, the normal force may pull at the very
// end of a contact (LIGGGHTS's limitForce off), so the restitution is the input e. The history
// delta_t, the Coulomb cap and the rolling resistance are those of every law (contact_force.h):
// the cap bounds spring and dashpot together, where LIGGGHTS's `history` caps the spring alone.
// Hooke is one alternative of ContactLaw (contact_law.h).
#include "dem/contact/contact_force.h"
#include "dem/material.h"
#include "dem/vector.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace floe::dem
{
  /// Hooke coefficients of one pair of materials. Plain doubles only (the bond kernel keeps them
  /// one array per field).
  struct HookeCoefficients
  {
    double effective_youngs_modulus = 0.0; ///< Y* [Pa], as for Hertz (physics.md section 2)
    double friction                 = 0.0; ///< mu [-]
    double rolling_friction         = 0.0; ///< mu_r [-]
    double damping_factor           = 0.0; ///< 4 beta^2 = 4 / (1 + (pi / ln e)^2) [-]
  };

  /// x^(1/5) for a normal x > 0, to within a few units in the last place: Newton's iteration
  /// y <- (4 y + x / y^4) / 5 from a first guess that divides the exponent of x by five (its bits
  /// read as an integer are nearly a scaled log2 x). Five steps from the guess's few per cent
  /// (each squares the error, times 2) reach the double's precision. Unlike std::pow it is
  /// arithmetic that a lane loop vectorises, so the bond kernel stays vectorised under Hooke.
  [[gnu::always_inline]] inline double
  fifth_root(const double x)
  {
    constexpr double one_bits = 4607182418800017408.0; // the bits of 1.0 as an integer
    std::uint64_t    bits;
    std::memcpy(&bits, &x, sizeof bits);
    std::uint64_t guess = static_cast<std::uint64_t>(0.2 * static_cast<double>(bits) + 0.8 * one_bits);
    double        y;
    std::memcpy(&y, &guess, sizeof y);
    for (int k = 0; k < 5; ++k)
      {
        const double y2 = y * y;
        y               = 0.8 * y + 0.2 * x / (y2 * y2);
      }
    return y;
  }

  /// The Hooke law as a ContactLaw alternative: its keyword and parameter, the mixing of its
  /// per-pair coefficients, the force, and what the time step and the energy account need.
  struct Hooke
  {
    static constexpr const char *keyword             = "hooke";
    static constexpr const char *name                = "Hooke";
    static constexpr const char *contact_time_symbol = "t_c";
    using Coefficients                               = HookeCoefficients;

    /// V [m/s], > 0: the impact speed at which the Hooke contact's peak overlap is Hertz's
    /// (LIGGGHTS's characteristicVelocity).
    double characteristic_velocity = 1.0;

    /// Throws InputError naming the parameter when characteristic_velocity is out of range.
    void check() const;

    /// The coefficients of materials @p a and @p b with their @p interaction.
    Coefficients coefficients(const Material              &a,
                              const Material              &b,
                              const InteractionProperties &interaction) const;

    /// k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5) [N/m], for effective radius
    /// R* [m] and mass m* [kg] (normal_model_hooke.h).
    double
    normal_stiffness(const Coefficients &c,
                     const double        effective_radius,
                     const double        effective_mass) const
    {
      const double sqrt_radius = std::sqrt(effective_radius);
      const double v           = characteristic_velocity;
      const double modulus     = c.effective_youngs_modulus;
      return 16.0 / 15.0 * sqrt_radius * modulus *
             fifth_root(15.0 * effective_mass * v * v / (16.0 * sqrt_radius * modulus));
    }

    /// gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2)) [kg/s], for mass m* [kg] and stiffness
    /// @p stiffness k_n [N/m] (normal_model_hooke.h).
    static double
    normal_damping(const Coefficients &c, const double effective_mass, const double stiffness)
    {
      return std::sqrt(c.damping_factor * effective_mass * stiffness);
    }

    /// The force on body i of a contact (the parameters as for HertzMindlin::operator()); always
    /// inlined, as Hertz's, so that the pair loop and the bond kernel's lane loop keep it in line.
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
      const double stiffness      = normal_stiffness(c, effective_radius, effective_mass);
      const double damping        = normal_damping(c, effective_mass, stiffness);
      const double approach_speed = relative_velocity.dot(normal);
      const double normal_force   = stiffness * overlap + damping * approach_speed;
      // k_t = k_n, gamma_t = gamma_n (tangential_model_history.h with LIGGGHTS's defaults)
      return contact_force(normal, relative_velocity, approach_speed, normal_force, stiffness,
                           damping, c.friction, dt, tangential_displacement);
    }

    /// t_c = pi / sqrt(k_n/m* - gamma^2) [s], the duration of a collision of bodies of effective
    /// mass m* [kg] and radius R* [m]; it does not depend on the impact speed [m/s].
    double
    contact_time(const Coefficients &c,
                 const double        effective_mass,
                 const double        effective_radius,
                 double /*impact_speed*/) const
    {
      const double stiffness = normal_stiffness(c, effective_radius, effective_mass);
      const double rate      = normal_damping(c, effective_mass, stiffness) / (2.0 * effective_mass);
      return pi / std::sqrt(stiffness / effective_mass - rate * rate);
    }

    /// k_n d^2 / 2 [J], the elastic energy of the normal spring at overlap d [m].
    double
    normal_energy(const Coefficients &c,
                  const double        effective_radius,
                  const double        effective_mass,
                  const double        overlap) const
    {
      return 0.5 * normal_stiffness(c, effective_radius, effective_mass) * overlap * overlap;
    }
  };
} // namespace floe::dem
