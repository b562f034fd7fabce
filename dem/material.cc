#include "dem/material.h"

#include "dem/input_error.h"

#include <algorithm>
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
  restitution_damping_beta(const double restitution)
  {
    const double log_e = std::log(restitution);
    return log_e / std::sqrt(log_e * log_e + M_PI * M_PI);
  }

  HertzMindlinCoefficients
  HertzMindlinCoefficients::mix(const Material              &a,
                                const Material              &b,
                                const InteractionProperties &interaction)
  {
    // 1/Y* = (1-nu_1^2)/Y_1 + (1-nu_2^2)/Y_2
    // 1/G* = 2(2-nu_1)(1+nu_1)/Y_1 + 2(2-nu_2)(1+nu_2)/Y_2          (physics.md section 2)
    const auto youngs_term = [](const Material &m) {
      return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
    };
    const auto shear_term = [](const Material &m) {
      return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus;
    };
    HertzMindlinCoefficients c;
    c.effective_youngs_modulus = 1.0 / (youngs_term(a) + youngs_term(b));
    c.effective_shear_modulus  = 1.0 / (shear_term(a) + shear_term(b));
    // gamma = -2 sqrt(5/6) beta sqrt(S m*), S_n = 2 Y* sqrt(R* d), S_t = 8 G* sqrt(R* d)
    const double damping_factor =
      -2.0 * std::sqrt(5.0 / 6.0) * restitution_damping_beta(interaction.restitution);
    c.normal_damping_scale     = damping_factor * std::sqrt(2.0 * c.effective_youngs_modulus);
    c.tangential_damping_scale = damping_factor * std::sqrt(8.0 * c.effective_shear_modulus);
    c.friction         = interaction.friction;
    c.rolling_friction = interaction.rolling_friction;
    return c;
  }

  MaterialTable::MaterialTable(std::vector<Material> materials, const InteractionProperties &interaction)
    : materials_(std::move(materials))
  {
    if (materials_.empty())
      throw InputError("the scene defines no particle material");
    if (materials_.size() > 255)
      throw InputError("the scene defines " + std::to_string(materials_.size()) +
                       " particle materials; at most 255 are supported");
    for (const Material &m : materials_)
      m.check();
    pair_coefficients_.resize(materials_.size() * materials_.size());
    for (unsigned int a = 0; a < materials_.size(); ++a)
      for (unsigned int b = 0; b < materials_.size(); ++b)
        set_interaction(a, b, interaction);
  }

  void
  MaterialTable::set_interaction(const unsigned int a, const unsigned int b, const InteractionProperties &interaction)
  {
    interaction.check(materials_.at(a).name + "-" + materials_.at(b).name);
    const HertzMindlinCoefficients c = HertzMindlinCoefficients::mix(materials_.at(a), materials_.at(b), interaction);
    pair_coefficients_[a * materials_.size() + b] = c;
    pair_coefficients_[b * materials_.size() + a] = c;
  }

  bool
  MaterialTable::has_rolling_friction() const
  {
    return std::any_of(pair_coefficients_.begin(), pair_coefficients_.end(),
                       [](const HertzMindlinCoefficients &c) { return c.rolling_friction > 0.0; });
  }

  HertzMindlinCoefficients
  MaterialTable::with_wall(const unsigned int a, const Material &wall, const InteractionProperties &interaction) const
  {
    wall.check();
    interaction.check(materials_.at(a).name + "-" + wall.name);
    return HertzMindlinCoefficients::mix(materials_.at(a), wall, interaction);
  }
} // namespace floe::dem
