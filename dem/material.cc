#include "dem/material.h"

#include "dem/input_error.h"

#include <cmath>

namespace floe::dem
{
  void
  Material::check() const
  {
    const std::string prefix = "material '" + name + "': ";
    require_positive(prefix + "youngs_modulus", youngs_modulus, "Pa");
    require_in_range(prefix + "poisson_ratio", poisson_ratio, "", -1.0, Bound::open, 0.5,
                     Bound::open);
    require_positive(prefix + "density", density, "kg/m^3");
  }

  double
  Material::shear_modulus() const
  {
    return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  }

  void
  InteractionProperties::check(const std::string &pair_name) const
  {
    const std::string prefix = "interaction '" + pair_name + "': ";
    require_in_range(prefix + "restitution", restitution, "", 0.0, Bound::open, 1.0,
                     Bound::closed);
    require_non_negative(prefix + "friction", friction, "");
    require_non_negative(prefix + "rolling_friction", rolling_friction, "");
  }

  double
  effective_youngs_modulus(const Material &a, const Material &b)
  {
    const auto term = [](const Material &m) {
      return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
    };
    return 1.0 / (term(a) + term(b));
  }

  double
  effective_shear_modulus(const Material &a, const Material &b)
  {
    const auto term = [](const Material &m) {
      return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
    };
    return 1.0 / (term(a) + term(b));
  }

  double
  restitution_damping_beta(const double restitution)
  {
    const double log_e = std::log(restitution);
    return log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
  }
} // namespace floe::dem
