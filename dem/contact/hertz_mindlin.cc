#include "dem/contact/hertz_mindlin.h"

#include <cmath>

namespace floe::dem
{
  HertzMindlinCoefficients
  HertzMindlin::coefficients(const Material              &a,
                             const Material              &b,
                             const InteractionProperties &interaction) const
  {
    HertzMindlinCoefficients c;
    c.effective_youngs_modulus = effective_youngs_modulus(a, b);
    c.effective_shear_modulus  = effective_shear_modulus(a, b);
    // gamma = -2 sqrt(5/6) beta sqrt(S m*), S_n = 2 Y* sqrt(R* d), S_t = 8 G* sqrt(R* d)
    const double damping_factor =
      -2.0 * std::sqrt(5.0 / 6.0) * restitution_damping_beta(interaction.restitution);
    c.normal_damping_scale     = damping_factor * std::sqrt(2.0 * c.effective_youngs_modulus);
    c.tangential_damping_scale = damping_factor * std::sqrt(8.0 * c.effective_shear_modulus);
    c.friction         = interaction.friction;
    c.rolling_friction = interaction.rolling_friction;
    return c;
  }
} // namespace floe::dem
