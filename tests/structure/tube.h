#pragma once
// A clamped steel tube for the structure tests: a straight shell (the cone mesh with a vertical
// profile) from z = 0 (the foundation) to z = length, and the closed-form beam values it is
// checked against (oracles.md, Structure).
#include "structure/shell_mesh.h"
#include "structure/structure_parameters.h"

#include <cmath>

namespace floe::structure::test_shapes
{
  struct Tube
  {
    double          length = 2.0, outer_radius = 0.1, thickness = 0.01;
    ElasticMaterial material{2.0e11, 0.3, 7850.0};

    ShellDescription shell(unsigned int cells_around, unsigned int cells_along) const
    {
      ShellDescription s;
      s.outer_profile = {dealii::Point<2>(outer_radius, 0.0), dealii::Point<2>(outer_radius, length)};
      s.cells_along   = {cells_along};
      s.thickness     = thickness;
      s.cells_around  = cells_around;
      s.cells_through = 1;
      return s;
    }
    double inner_radius() const { return outer_radius - thickness; }
    double area() const { return M_PI * (std::pow(outer_radius, 2) - std::pow(inner_radius(), 2)); }
    double second_moment() const { return M_PI * (std::pow(outer_radius, 4) - std::pow(inner_radius(), 4)) / 4.0; }
    /// Euler–Bernoulli first bending frequency of the clamped-free tube [Hz].
    double first_frequency() const
    {
      return 1.8751 * 1.8751 / (2.0 * M_PI) *
             std::sqrt(material.youngs_modulus * second_moment() / (material.density * area() * std::pow(length, 4)));
    }
    /// Deflection at height z under a tip force P [m]: bending plus Timoshenko shear, with the
    /// thin-walled tube's shear coefficient 2 (1 + nu) / (4 + 3 nu).
    double deflection(double z, double force) const
    {
      const double ei = material.youngs_modulus * second_moment();
      const double nu = material.poisson_ratio, kappa = 2.0 * (1.0 + nu) / (4.0 + 3.0 * nu);
      return force * z * z * (3.0 * length - z) / (6.0 * ei) + force * z / (kappa * material.shear_modulus() * area());
    }
  };
} // namespace floe::structure::test_shapes
