#include "dem/contact/hooke.h"

#include "dem/input_error.h"

namespace floe::dem
{
  void
  Hooke::check() const
  {
    require_positive("contact law 'hooke': characteristic_velocity", characteristic_velocity,
                     "m/s");
  }

  HookeCoefficients
  Hooke::coefficients(const Material              &a,
                      const Material              &b,
                      const InteractionProperties &interaction) const
  {
    HookeCoefficients c;
    c.effective_youngs_modulus = effective_youngs_modulus(a, b);
    c.friction                 = interaction.friction;
    c.rolling_friction         = interaction.rolling_friction;
    // 4 / (1 + (pi / ln e)^2) = 4 ln(e)^2 / (ln(e)^2 + pi^2) = 4 beta^2, which stays finite
    // (0) for e = 1, where pi / ln e does not.
    const double beta = restitution_damping_beta(interaction.restitution);
    c.damping_factor  = 4.0 * beta * beta;
    return c;
  }
} // namespace floe::dem
