// The cylinder wall (pins of a bending test, physics.md section 5) against the closed form of
// oracles.md, Contact. Following LIGGGHTS, the wall is treated as flat at the contact: R* = R_i,
// not the mixed 1/R* = 1/R_i + 1/R_c of a strict Hertz contact with a convex cylinder.
#include "dem/wall/cylinder_wall.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe::dem;

namespace
{
  constexpr double radius          = 0.01;  // R of the particle [m]
  constexpr double density         = 900.0; // [kg/m^3]
  constexpr double cylinder_radius = 0.05;  // Rc [m]
  constexpr double half_length     = 0.3;   // [m]
  const Material   ice{"ice", 1.0e8, 0.3, 900.0};
  const Material   steel{"steel", 2.0e11, 0.3, 7850.0};

  /// F = 4/3 Y* sqrt(R_i) delta^(3/2) with 1/Y* = (1-nu_1^2)/Y_1 + (1-nu_2^2)/Y_2.
  double
  hertz_force(const double overlap)
  {
    const double y_star =
      1.0 / ((1.0 - 0.09) / ice.youngs_modulus + (1.0 - 0.09) / steel.youngs_modulus);
    return 4.0 / 3.0 * y_star * std::sqrt(radius) * std::pow(overlap, 1.5);
  }

  CylinderWall
  make_pin()
  {
    CylinderWallParameters p;
    p.name        = "pin";
    p.axis_point  = Vec3(0.2, 0.1, -0.3);
    p.axis        = Vec3(0.0, 3.0, 0.0); // any length
    p.radius      = cylinder_radius;
    p.half_length = half_length;
    p.material    = steel;
    CylinderWall wall(p);
    wall.prepare(MaterialTable({ice}, p.interaction));
    return wall;
  }
} // namespace

TEST(CylinderWall, RadialPressIsHertzWithTheParticleRadius)
{
  CylinderWall  pin     = make_pin();
  const double  overlap = 1.0e-5;
  ParticleStore particles;
  const double  angle = 0.7; // [rad] round the axis
  const Vec3    outward(std::cos(angle), 0.0, std::sin(angle));
  particles.add(pin.shape().axis_point + 0.1 * Vec3::UnitY() +
                  (cylinder_radius + radius - overlap) * outward,
                radius, density, 0);
  pin.update_candidates(particles, 0.5 * radius, {});
  pin.add_forces(particles, 1.0e-6);
  // Oracle: oracles.md Contact with R* = R_i (LIGGGHTS' flat-wall convention), radially
  // outward. Tolerance: delta from positions of order 0.3 m, rounding 1e-11 of delta.
  const Vec3 expected = hertz_force(overlap) * outward;
  EXPECT_LT((particles.force[0] - expected).norm(), 1.0e-9 * expected.norm());
  // Oracle: Newton's third law, to rounding.
  EXPECT_LT((pin.total_force() + particles.force[0]).norm(), 1.0e-12 * expected.norm());
}

TEST(CylinderWall, BeyondAnEndTheRimIsTouched)
{
  CylinderWall  pin     = make_pin();
  const double  overlap = 2.0e-5;
  ParticleStore particles;
  // Straight beyond the rim circle along the axis: the nearest point is the rim.
  particles.add(pin.shape().axis_point + cylinder_radius * Vec3::UnitX() +
                  (half_length + radius - overlap) * Vec3::UnitY(),
                radius, density, 0);
  pin.update_candidates(particles, 0.5 * radius, {});
  pin.add_forces(particles, 1.0e-6);
  // Oracle: oracles.md Contact along the axis, overlap R - distance to the rim. Tolerance as above.
  const Vec3 expected = hertz_force(overlap) * Vec3::UnitY();
  EXPECT_LT((particles.force[0] - expected).norm(), 1.0e-9 * expected.norm());
}

TEST(CylinderWall, ParticlesAwayFromItAreNoCandidates)
{
  CylinderWall  pin = make_pin();
  ParticleStore particles;
  const double  skin = 0.2 * radius;
  particles.add(pin.shape().axis_point + (cylinder_radius + radius + 0.9 * skin) * Vec3::UnitZ(), radius,
                density, 0);
  particles.add(pin.shape().axis_point + (cylinder_radius + radius + 1.1 * skin) * Vec3::UnitZ(), radius,
                density, 0);
  particles.add(pin.shape().axis_point + (half_length + radius + 1.1 * skin) * Vec3::UnitY(), radius,
                density, 0);
  pin.update_candidates(particles, skin, {});
  // Oracle: the definition of the candidate list (surface within skin of the lateral surface).
  EXPECT_EQ(pin.n_candidates(), 1u);
}

TEST(CylinderWall, RejectsANonPositiveRadius)
{
  CylinderWallParameters p;
  p.name   = "pin";
  p.radius = 0.0;
  try
    {
      CylinderWall wall(p);
      FAIL() << "a zero radius was accepted";
    }
  catch (const InputError &e)
    {
      // Oracle: style.md, the message names the wall, the parameter, its unit and the range.
      const std::string message = e.what();
      EXPECT_NE(message.find("cylinder wall 'pin': radius' = 0 m"), std::string::npos) << message;
    }
}
