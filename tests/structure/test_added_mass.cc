// The water's added mass on the structure's submerged part: a rigid horizontal translation of the
// cone and shaft carries the water of the submerged profile (outside and, flooded, inside); a
// submerged clamped tube's first bending frequency falls by the square root of its mass ratio,
// and the modes in air are those of the same model built dry; the structure of a scene takes the
// water's density, C_a and the flooding from its parameters.
#include "structure/elastic_model.h"
#include "structure/modal.h"
#include "structure/shell_mesh.h"
#include "structure/structure_model.h"
#include "tube.h"

#include <deal.II/base/function.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace floe::structure;
using namespace dealii;

namespace
{
  constexpr double water_density = 1000.0; // [kg/m^3]

  /// u^T M_a u for the unit rigid translation along @p axis (0, 1, 2) [kg].
  double
  added_mass_in_translation(const ElasticModel &model, const Mapping<3> &mapping, const unsigned int axis)
  {
    std::vector<double> direction(3, 0.0);
    direction[axis] = 1.0;
    FeVector translation = model.make_vector();
    VectorTools::interpolate(mapping, model.dof_handler(), Functions::ConstantFunction<3>(direction), translation);
    return quadratic_form(model.added_mass_matrix(), translation);
  }

  /// Volume of a frustum of height @p h between radii @p a and @p b [m^3].
  double
  frustum(const double h, const double a, const double b)
  {
    return M_PI * h * (a * a + a * b + b * b) / 3.0;
  }
} // namespace

TEST(AddedMass, ARigidTranslationCarriesTheWaterOfTheSubmergedProfile)
{
  // The default cone (waterline diameter 0.381 m, 55 degrees, neck at 0.135 m, shaft to 0.5 m,
  // wall 0.01 m): per unit height rho_w pi r^2, so the submerged profile's volume times rho_w.
  StructureParameters p;
  Triangulation<3> triangulation;
  make_shell_mesh(cone_shell(p), triangulation);
  const MappingQ<3> mapping(2);
  const double angle = p.cone.cone_angle_degrees * M_PI / 180.0, t = p.wall_thickness;
  const double r_neck = 0.5 * p.cone.neck_diameter(), r_waterline = 0.5 * p.cone.waterline_diameter;
  const double outside = M_PI * r_neck * r_neck * (p.cone.shaft_depth - p.cone.neck_depth) +
                         frustum(p.cone.neck_depth, r_neck, r_waterline);
  // The inner surface lies t inside, normal to the wall: t / sin(angle) inside the cone's
  // horizontally, mitred with the shaft's at the height where the two meet.
  const double mitre = p.cone.neck_depth - t * (1.0 / std::sin(angle) - 1.0) * std::tan(angle); // depth [m]
  const double inside = M_PI * std::pow(r_neck - t, 2) * (p.cone.shaft_depth - mitre) +
                        frustum(mitre, r_neck - t, r_waterline - t / std::sin(angle));

  Supports outer, flooded;
  outer.added_mass   = {{boundary::wetted, 1.0 * water_density}};
  flooded.added_mass = {{boundary::wetted, 1.0 * water_density}, {boundary::inner, water_density}};
  const ElasticModel outer_model(triangulation, mapping, 2, p.material, outer);
  const ElasticModel flooded_model(triangulation, mapping, 2, p.material, flooded);
  const double out_x = added_mass_in_translation(outer_model, mapping, 0);
  const double flooded_y = added_mass_in_translation(flooded_model, mapping, 1);
  std::printf("added mass: outside %.5f kg (rho_w V = %.5f kg), flooded %.5f kg (%.5f kg)\n", out_x,
              water_density * outside, flooded_y, water_density * (outside + inside));
  EXPECT_NEAR(out_x, water_density * outside, 1e-3 * water_density * outside);
  EXPECT_NEAR(added_mass_in_translation(outer_model, mapping, 1), out_x, 1e-9 * out_x); // round the axis
  EXPECT_NEAR(flooded_y, water_density * (outside + inside), 1e-3 * water_density * (outside + inside));
  // Above the waterline nothing: with the water down at the neck only the shaft carries water.
  Supports at_neck = outer;
  at_neck.waterline = -p.cone.neck_depth;
  const ElasticModel at_neck_model(triangulation, mapping, 2, p.material, at_neck);
  const double shaft = M_PI * r_neck * r_neck * (p.cone.shaft_depth - p.cone.neck_depth);
  EXPECT_NEAR(added_mass_in_translation(at_neck_model, mapping, 0), water_density * shaft, 1e-3 * water_density * shaft);
}

TEST(AddedMass, ASubmergedClampedTubeFallsInFrequencyByTheRootOfItsMassRatio)
{
  // A steel tube, r 0.1 m, wall 0.01 m, 2 m, clamped at z = 0 and wholly under water: per unit
  // length m = rho A and m_a = rho_w pi r^2 (+ rho_w pi r_i^2 flooded), uniform, so every
  // bending frequency is the dry one times sqrt(m / (m + m_a)).
  const test_shapes::Tube tube;
  Triangulation<3> triangulation;
  make_shell_mesh(tube.shell(16, 8), triangulation);
  const MappingQ<3> mapping(2);
  Supports dry;
  dry.clamped = boundary::foundation;
  const double f_dry = compute_modes(ElasticModel(triangulation, mapping, 2, tube.material, dry), 2).frequencies_hz()[0];
  const double m = tube.material.density * tube.area();
  for (const bool flooded : {false, true})
    {
      Supports wet = dry;
      wet.waterline  = tube.length + 1.0;
      wet.added_mass = {{boundary::wetted, water_density}};
      if (flooded)
        wet.added_mass.push_back({boundary::inner, water_density});
      const ElasticModel model(triangulation, mapping, 2, tube.material, wet);
      const double f_wet = compute_modes(model, 2).frequencies_hz()[0];
      const double f_air = compute_modes(model, 2, ModeMass::in_air).frequencies_hz()[0];
      const double m_a = water_density * M_PI *
                         (std::pow(tube.outer_radius, 2) + (flooded ? std::pow(tube.inner_radius(), 2) : 0.0));
      const double expected = std::sqrt(m / (m + m_a));
      std::printf("%s: f1 in water %.4f Hz, in air %.4f Hz: ratio %.5f (sqrt(m / (m + m_a)) = %.5f, %+.3f %%)\n",
                  flooded ? "flooded" : "outside", f_wet, f_air, f_wet / f_air, expected,
                  100.0 * (f_wet / f_air / expected - 1.0));
      EXPECT_NEAR(f_air, f_dry, 1e-6 * f_dry);
      EXPECT_NEAR(f_wet / f_air, expected, 2e-3 * expected);
    }
}

TEST(AddedMass, TheStructureOfASceneCarriesTheWaterItsParametersGive)
{
  // The default cone in elastic mode: in air (no water density) the frequencies in water and in
  // air are one; with water they fall, further with C_a = 2 and further with the inside flooded,
  // while the frequencies in air stay those of the dry structure.
  StructureParameters p;
  p.mode    = StructureMode::elastic;
  p.n_modes = 2;
  const double dry = Structure::make(p)->natural_frequencies()[0];
  EXPECT_EQ(Structure::make(p)->natural_frequencies_in_air()[0], dry);
  p.water.density = water_density;
  double previous = dry;
  for (const auto &[coefficient, flooded] : {std::pair{1.0, false}, std::pair{2.0, false}, std::pair{2.0, true}})
    {
      p.water.added_mass_coefficient = coefficient;
      p.water.flooded                = flooded;
      const std::unique_ptr<Structure> s = Structure::make(p);
      std::printf("C_a %.0f, %s: f1 %.2f Hz (in air %.2f Hz)\n", coefficient, flooded ? "flooded" : "dry inside",
                  s->natural_frequencies()[0], s->natural_frequencies_in_air()[0]);
      EXPECT_LT(s->natural_frequencies()[0], 0.999 * previous);
      EXPECT_NEAR(s->natural_frequencies_in_air()[0], dry, 1e-6 * dry);
      previous = s->natural_frequencies()[0];
    }
}
