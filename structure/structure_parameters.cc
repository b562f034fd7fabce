#include "structure/structure_parameters.h"

#include "dem/input_error.h"

#include <cmath>
#include <string>

namespace floe::structure
{
  using dem::Bound;
  using dem::require_in_range;
  using dem::require_positive;

  StructureMode
  parse_structure_mode(const std::string &name)
  {
    if (name == "rigid")
      return StructureMode::rigid;
    if (name == "elastic")
      return StructureMode::elastic;
    if (name == "modal")
      return StructureMode::modal;
    throw dem::InputError("parameter 'Structure/mode' = '" + name +
                          "' is not one of rigid, elastic, modal");
  }

  std::string
  to_string(const StructureMode mode)
  {
    switch (mode)
      {
        case StructureMode::rigid:
          return "rigid";
        case StructureMode::elastic:
          return "elastic";
        case StructureMode::modal:
          return "modal";
      }
    return "unknown";
  }

  void
  ElasticMaterial::check(const std::string &section) const
  {
    require_positive(section + "/youngs modulus", youngs_modulus, "Pa");
    require_in_range(section + "/poisson ratio", poisson_ratio, "", -1.0, Bound::open, 0.5, Bound::open);
    require_positive(section + "/density", density, "kg/m^3");
  }

  double
  ElasticMaterial::lame_lambda() const
  {
    return youngs_modulus * poisson_ratio / ((1.0 + poisson_ratio) * (1.0 - 2.0 * poisson_ratio));
  }

  double
  ElasticMaterial::shear_modulus() const
  {
    return youngs_modulus / (2.0 * (1.0 + poisson_ratio));
  }

  std::pair<double, double>
  RayleighDamping::coefficients(const double f_1, const double f_2) const
  {
    // zeta(omega) = a / (2 omega) + b omega / 2, matched at omega_1 and omega_2.
    const double w1 = 2.0 * M_PI * f_1, w2 = 2.0 * M_PI * f_2;
    if (ratio_1 == 0.0 && ratio_2 == 0.0)
      return {0.0, 0.0};
    if (std::abs(w2 - w1) < 1e-3 * w1)
      {
        if (ratio_1 != ratio_2)
          throw dem::InputError("parameters 'Structure/damping ratio 1' and '2' differ (" + std::to_string(ratio_1) +
                                ", " + std::to_string(ratio_2) + ") at one frequency (" + std::to_string(f_1) +
                                " Hz); set 'Structure/damping frequency 1' and '2' apart");
        return {ratio_1 * w1, ratio_1 / w1}; // equal shares of mass and stiffness damping
      }
    const double b = 2.0 * (ratio_2 * w2 - ratio_1 * w1) / (w2 * w2 - w1 * w1);
    const double a = 2.0 * ratio_1 * w1 - b * w1 * w1;
    if (a < 0.0 || b < 0.0)
      throw dem::InputError("Rayleigh damping for 'Structure/damping ratio 1' = " + std::to_string(ratio_1) + " at " +
                            std::to_string(f_1) + " Hz and 'damping ratio 2' = " + std::to_string(ratio_2) + " at " +
                            std::to_string(f_2) + " Hz needs a negative coefficient (a = " + std::to_string(a) +
                            " 1/s, b = " + std::to_string(b) + " s): choose ratios closer to each other");
    return {a, b};
  }

  void
  StructureParameters::check(const std::string &section) const
  {
    cone.check();
    const double neck_radius = 0.5 * cone.neck_diameter();
    if (!solid)
      require_in_range(section + "/wall thickness", wall_thickness,
                       "m (thinner than the shaft's radius)", 0.0, Bound::open, neck_radius, Bound::open);
    require_in_range(section + "/cells around", cells_around, "", 6, Bound::closed, 4096, Bound::closed);
    if (solid && cells_around % 4 != 0)
      throw dem::InputError("parameter '" + section + "/cells around' = " + std::to_string(cells_around) +
                            " must be a multiple of 4 for a solid cone (the core of each section is a square)");
    require_in_range(section + "/cells through thickness", cells_through_thickness, "", 1,
                     Bound::closed, 16, Bound::closed);
    require_in_range(section + "/fe degree", fe_degree, "", 1, Bound::closed, 4, Bound::closed);
    require_in_range(section + "/surface subdivisions", surface_subdivisions, "", 1, Bound::closed,
                     64, Bound::closed);
    // A cell must not be much longer than the shortest segment of the profile it meshes, nor so
    // short that the wall's cells become needles.
    const double shortest_segment = std::min(cone.neck_depth, cone.shaft_depth - cone.neck_depth);
    const double wall = solid ? neck_radius : wall_thickness;
    require_in_range(section + "/cell length", cell_length, "m (at most the shaft or neck length)",
                     0.05 * wall, Bound::closed, shortest_segment, Bound::closed);
    const double circumferential = 2.0 * M_PI * neck_radius / cells_around;
    require_in_range(section + "/cells around (the ratio of the cell width round the neck to the wall "
                               "thickness; raise cells around)",
                     circumferential / wall, "", 0.0, Bound::open, 50.0, Bound::closed);
    material.check(section);
    dem::require_non_negative(section + "/foundation stiffness", foundation_stiffness, "Pa/m");
    dem::require_non_negative(section + "/top mass", top_mass, "kg");
    require_in_range(section + "/damping ratio 1", damping.ratio_1, "", 0.0, Bound::closed, 1.0, Bound::open);
    require_in_range(section + "/damping ratio 2", damping.ratio_2, "", 0.0, Bound::closed, 1.0, Bound::open);
    dem::require_non_negative(section + "/damping frequency 1", damping.frequency_1, "Hz");
    dem::require_non_negative(section + "/damping frequency 2", damping.frequency_2, "Hz");
    require_in_range(section + "/hht alpha", integration.hht_alpha, "", 0.0, Bound::closed,
                     1.0 / 3.0, Bound::closed);
    require_in_range(section + "/modes", n_modes, "", 1, Bound::closed, 200, Bound::closed);
  }
} // namespace floe::structure
