#include "cases/parameters/entries.h"

#include <cstdio>
#include <cstdlib>

namespace floe::cases
{
  using dealii::Patterns::Double;

  std::string
  default_text(const double x)
  {
    char text[32];
    for (int digits = 6; digits <= 17; ++digits)
      {
        std::snprintf(text, sizeof text, "%.*g", digits, x);
        if (std::strtod(text, nullptr) == x)
          break;
      }
    return text;
  }

  void
  declare_material(dealii::ParameterHandler &prm, const dem::Material &defaults)
  {
    prm.declare_entry("youngs modulus", default_text(defaults.youngs_modulus), Double(0), "E [Pa], > 0");
    prm.declare_entry("poisson ratio", default_text(defaults.poisson_ratio), Double(-1, 0.5),
                      "nu [-], in (-1, 0.5)");
    prm.declare_entry("density", default_text(defaults.density), Double(0), "rho [kg/m^3], > 0");
  }

  void
  parse_material(dealii::ParameterHandler &prm, dem::Material &material)
  {
    material.youngs_modulus = prm.get_double("youngs modulus");
    material.poisson_ratio  = prm.get_double("poisson ratio");
    material.density        = prm.get_double("density");
  }

  void
  declare_interaction(dealii::ParameterHandler &prm, const dem::InteractionProperties &defaults)
  {
    prm.declare_entry("restitution", default_text(defaults.restitution), Double(0, 1), "e [-], in (0, 1]");
    prm.declare_entry("friction", default_text(defaults.friction), Double(0), "mu [-], >= 0");
    prm.declare_entry("rolling friction", default_text(defaults.rolling_friction), Double(0),
                      "mu_r [-], >= 0; 0 switches rolling resistance off (the study gives no value)");
  }

  void
  parse_interaction(dealii::ParameterHandler &prm, dem::InteractionProperties &interaction)
  {
    interaction.restitution      = prm.get_double("restitution");
    interaction.friction         = prm.get_double("friction");
    interaction.rolling_friction = prm.get_double("rolling friction");
  }
} // namespace floe::cases
