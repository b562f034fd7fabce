#include "cases/parameters/entries.h"

#include "dem/input_error.h"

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
    // The upper ends leave room for a model material far stiffer or heavier than any solid
    // (diamond 1.2e12 Pa, osmium 22,600 kg/m^3: a structure stiff and heavy enough to stand for a
    // rigid one) and keep the time-step bounds and masses finite.
    prm.declare_entry("youngs modulus", default_text(defaults.youngs_modulus), Double(0, 1e15),
                      "E [Pa], in (0, 1e15]");
    prm.declare_entry("poisson ratio", default_text(defaults.poisson_ratio), Double(-1, 0.5),
                      "nu [-], in (-1, 0.5)");
    prm.declare_entry("density", default_text(defaults.density), Double(0, 1e6), "rho [kg/m^3], in (0, 1e6]");
  }

  void
  parse_material(dealii::ParameterHandler &prm, const std::string &section, dem::Material &material)
  {
    material.youngs_modulus = prm.get_double("youngs modulus");
    material.poisson_ratio  = prm.get_double("poisson ratio");
    material.density        = prm.get_double("density");
    dem::require_positive(section + "/youngs modulus", material.youngs_modulus, "Pa");
    dem::require_positive(section + "/density", material.density, "kg/m^3");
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

  void
  declare_contact_law(dealii::ParameterHandler &prm, const dem::ContactLaw &defaults)
  {
    const std::string keyword = std::visit([](const auto &law) { return std::string(law.keyword); }, defaults);
    prm.declare_entry("contact law", keyword, dealii::Patterns::Selection("hertz|hooke"),
                      "hertz: Hertz-Mindlin (the study's, LIGGGHTS's hertz); hooke: linear spring-dashpot "
                      "(LIGGGHTS's hooke), every contact of the scene");
    prm.declare_entry("characteristic velocity", default_text(dem::Hooke().characteristic_velocity), Double(0),
                      "contact law = hooke: V [m/s], the impact speed at which the Hooke contact's peak overlap "
                      "is Hertz's (LIGGGHTS's characteristicVelocity)");
  }

  dem::ContactLaw
  parse_contact_law(dealii::ParameterHandler &prm)
  {
    dem::ContactLaw law = dem::parse_contact_law(prm.get("contact law"));
    if (auto *hooke = std::get_if<dem::Hooke>(&law))
      {
        hooke->characteristic_velocity = prm.get_double("characteristic velocity");
        dem::require_positive("Ice/characteristic velocity", hooke->characteristic_velocity, "m/s");
      }
    return law;
  }

  void
  declare_bonds(dealii::ParameterHandler &prm, const dem::ParallelBondParameters &defaults)
  {
    prm.enter_subsection("Bonds");
    prm.declare_entry("tensile strength", default_text(defaults.tensile_strength), Double(0),
                      "sigma_max [Pa] (the study's calibration)");
    prm.declare_entry("shear strength", default_text(defaults.shear_strength), Double(0), "tau_max [Pa]");
    prm.declare_entry("radius ratio", default_text(defaults.radius_ratio), Double(0, 1),
                      "lambda [-]: Rb = lambda min(R_i, R_j)");
    prm.declare_entry("failure criterion", defaults.absolute_normal_force ? "absolute" : "signed",
                      dealii::Patterns::Selection("signed|absolute"),
                      "the normal force in sigma = F_n / A + |M_b| Rb / I: signed (Potyondy & Cundall: "
                      "compression lowers sigma) or absolute, |F_n| (the study's Eq. 8)");
    prm.declare_entry("damping ratio", default_text(defaults.damping_ratio), Double(0, 1),
                      "zeta [-]: a dashpot 2 zeta sqrt(k m*) beside each of the bond's springs (normal, shear, "
                      "bending, twist); 0, the elastic bond of Potyondy & Cundall");
    prm.leave_subsection();
  }

  void
  parse_bonds(dealii::ParameterHandler &prm, const std::string &section, const dem::Material &material,
              dem::ParallelBondParameters &bonds)
  {
    prm.enter_subsection("Bonds");
    bonds.youngs_modulus        = material.youngs_modulus;
    bonds.poisson_ratio         = material.poisson_ratio;
    bonds.tensile_strength      = prm.get_double("tensile strength");
    bonds.shear_strength        = prm.get_double("shear strength");
    bonds.radius_ratio          = prm.get_double("radius ratio");
    bonds.absolute_normal_force = prm.get("failure criterion") == "absolute";
    bonds.damping_ratio         = prm.get_double("damping ratio");
    prm.leave_subsection();
    dem::require_positive(section + "/Bonds/tensile strength", bonds.tensile_strength, "Pa");
    dem::require_positive(section + "/Bonds/shear strength", bonds.shear_strength, "Pa");
    dem::require_in_range(section + "/Bonds/radius ratio", bonds.radius_ratio, "", 0.0, dem::Bound::open, 1.0,
                          dem::Bound::closed);
  }
} // namespace floe::cases
