#include "structure/structure_parameters.h"

#include "structure/parameter_error.h"

#include <cmath>
#include <string>

namespace floe::structure
{
  StructureMode
  parse_structure_mode(const std::string &name)
  {
    if (name == "rigid")
      return StructureMode::rigid;
    if (name == "elastic")
      return StructureMode::elastic;
    if (name == "modal")
      return StructureMode::modal;
    throw ParameterError("parameter 'Structure/mode' = '" + name +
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
    check_parameter(section + "/youngs modulus", youngs_modulus, "Pa", ValidRange::positive());
    check_parameter(section + "/poisson ratio", poisson_ratio, "", ValidRange::open(-1.0, 0.5));
    check_parameter(section + "/density", density, "kg/m^3", ValidRange::positive());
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
          throw ParameterError("parameters 'Structure/damping ratio 1' and '2' differ (" + std::to_string(ratio_1) +
                               ", " + std::to_string(ratio_2) + ") at one frequency (" + std::to_string(f_1) +
                               " Hz); set 'Structure/damping frequency 1' and '2' apart");
        return {ratio_1 * w1, ratio_1 / w1}; // equal shares of mass and stiffness damping
      }
    const double b = 2.0 * (ratio_2 * w2 - ratio_1 * w1) / (w2 * w2 - w1 * w1);
    const double a = 2.0 * ratio_1 * w1 - b * w1 * w1;
    if (a < 0.0 || b < 0.0)
      throw ParameterError("Rayleigh damping for 'Structure/damping ratio 1' = " + std::to_string(ratio_1) + " at " +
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
      {
        check_parameter(section + "/wall thickness", wall_thickness,
                        "m (thinner than the shaft's radius)", ValidRange::open(0.0, neck_radius));
        // The wall's inside turns at the neck's mitre, t (1 - sin a) / cos a above the outer
        // corner: it must stay below the waterline, or the cells between them turn inside out.
        const double angle = cone.cone_angle_degrees * M_PI / 180.0;
        const double mitre = wall_thickness * (1.0 - std::sin(angle)) / std::cos(angle);
        check_parameter(section + "/neck depth", cone.neck_depth,
                        "m (below the inside's mitre at the neck, (wall thickness) (1 - sin a) / cos a)",
                        ValidRange::open(mitre, HUGE_VAL));
      }
    check_parameter(section + "/cells around", cells_around, "", ValidRange::closed(6, 4096));
    if (solid && cells_around % 4 != 0)
      throw ParameterError("parameter '" + section + "/cells around' = " + std::to_string(cells_around) +
                           " must be a multiple of 4 for a solid cone (the core of each section is a square)");
    check_parameter(section + "/cells through thickness", cells_through_thickness, "", ValidRange::closed(1, 16));
    check_parameter(section + "/fe degree", fe_degree, "", ValidRange::closed(1, 4));
    check_parameter(section + "/surface subdivisions", surface_subdivisions, "", ValidRange::closed(1, 64));
    // A cell must not be much longer than the shortest segment of the profile it meshes, nor so
    // short that the wall's cells become needles.
    const double shortest_segment = std::min(cone.neck_depth, cone.shaft_depth - cone.neck_depth);
    const double wall = solid ? neck_radius : wall_thickness;
    check_parameter(section + "/cell length", cell_length, "m (at most the shaft or neck length)",
                    ValidRange::closed(0.05 * wall, shortest_segment));
    // Cells round the neck at most this many wall thicknesses wide [-], or they turn into plates.
    constexpr double max_cell_width_per_wall = 50.0;
    const double     min_cells_around        = std::ceil(2.0 * M_PI * neck_radius / (max_cell_width_per_wall * wall));
    check_parameter(section + "/cells around", cells_around,
                    "(cells round the neck at most 50 wall thicknesses wide)", ValidRange::closed(min_cells_around, 4096));
    material.check(section);
    check_parameter(section + "/foundation stiffness", foundation_stiffness, "Pa/m",
                    ValidRange::non_negative());
    check_parameter(section + "/top mass", top_mass, "kg", ValidRange::non_negative());
    check_parameter(section + "/added mass coefficient", water.added_mass_coefficient, "", ValidRange::closed(0.0, 10.0));
    if (solid && water.flooded)
      throw ParameterError("parameter '" + section + "/flooded' = true needs a hollow structure ('" + section +
                           "/solid' = false): a solid has no inside to flood");
    check_parameter(section + "/damping ratio 1", damping.ratio_1, "", ValidRange::closed_open(0.0, 1.0));
    check_parameter(section + "/damping ratio 2", damping.ratio_2, "", ValidRange::closed_open(0.0, 1.0));
    check_parameter(section + "/damping frequency 1", damping.frequency_1, "Hz", ValidRange::non_negative());
    check_parameter(section + "/damping frequency 2", damping.frequency_2, "Hz", ValidRange::non_negative());
    check_parameter(section + "/hht alpha", integration.hht_alpha, "", ValidRange::closed(0.0, 1.0 / 3.0));
    for (const double zeta : modal_damping_ratios)
      check_parameter(section + "/modal damping ratios", zeta, "", ValidRange::closed_open(0.0, 1.0));
    if (!modal_damping_ratios.empty() && mode != StructureMode::modal)
      throw ParameterError("parameter '" + section + "/modal damping ratios' is set, but '" + section + "/mode' = " +
                           to_string(mode) + (mode == StructureMode::elastic
                                                ? ": the elastic model takes Rayleigh damping ('" + section +
                                                    "/damping ratio 1' and '2')"
                                                : ": a rigid structure has no modes"));
    check_parameter(section + "/modes", n_modes, "", ValidRange::closed(1, 200));
  }
} // namespace floe::structure
