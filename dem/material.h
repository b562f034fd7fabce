#pragma once
// Materials and the properties of their interaction (physics.md section 2). A scene names a few
// materials (the ice, the structure's steel, a test plate); the contact law mixes the
// coefficients of each pair from them once, at set-up (dem/material_table.h).
#include <string>

namespace floe::dem
{
  /// Elastic and inertial properties of a solid, in SI units.
  struct Material
  {
    std::string name = "ice";
    double      youngs_modulus = 1.0e8; ///< E [Pa], > 0
    double      poisson_ratio  = 0.3;   ///< nu [-], in (-1, 0.5)
    double      density        = 900.0; ///< rho [kg/m^3], > 0

    /// Throws InputError naming the parameter when a value is out of range.
    void check() const;

    /// Shear modulus G = E / (2 (1 + nu)) [Pa].
    double shear_modulus() const;
  };

  /// Interaction properties of a pair of materials: restitution, friction, rolling friction.
  struct InteractionProperties
  {
    double restitution      = 0.1; ///< e [-], in (0, 1]
    double friction         = 0.3; ///< mu [-], >= 0
    double rolling_friction = 0.0; ///< mu_r [-], >= 0; 0 switches rolling resistance off

    void check(const std::string &pair_name) const;
  };

  /// Y* of a pair of materials: 1/Y* = (1-nu_1^2)/Y_1 + (1-nu_2^2)/Y_2 [Pa] (physics.md 2).
  double effective_youngs_modulus(const Material &a, const Material &b);

  /// G* of a pair of materials: 1/G* = 2(2-nu_1)(1+nu_1)/Y_1 + 2(2-nu_2)(1+nu_2)/Y_2 [Pa].
  double effective_shear_modulus(const Material &a, const Material &b);

  /// beta = ln(e) / sqrt(ln(e)^2 + pi^2) (physics.md section 2); beta <= 0.
  double restitution_damping_beta(double restitution);
} // namespace floe::dem
