// The plane wall (physics.md section 5 with the contact law of section 2, R* = R_i, m* = m_i)
// against the closed forms of oracles.md, Contact, and against Newton's third law.
#include "dem/wall/plane_wall.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe::dem;
using floe::dem::test_helpers::clear_forces;

namespace
{
  constexpr double radius  = 0.01;  // R [m]
  constexpr double density = 900.0; // [kg/m^3]
  const Material   ice{"ice", 1.0e8, 0.3, 900.0};
  const Material   steel{"steel", 2.0e11, 0.3, 7850.0};

  /// Y* of ice on steel, from 1/Y* = (1-nu_1^2)/Y_1 + (1-nu_2^2)/Y_2 (physics.md section 2).
  double
  effective_youngs()
  {
    return 1.0 / ((1.0 - 0.09) / ice.youngs_modulus + (1.0 - 0.09) / steel.youngs_modulus);
  }

  /// F = 4/3 Y* sqrt(R) delta^(3/2), the undamped Hertz force of a sphere on a wall.
  double
  hertz_force(const double overlap)
  {
    return 4.0 / 3.0 * effective_youngs() * std::sqrt(radius) * std::pow(overlap, 1.5);
  }

  PlaneWall
  make_plane(const Vec3 &normal, const InteractionProperties &interaction,
             const Vec3 &velocity = Vec3::Zero())
  {
    PlaneWallParameters p;
    p.name        = "floor";
    p.point       = Vec3(0.5, -0.25, 0.125);
    p.normal      = normal;
    p.material    = steel;
    p.interaction = interaction;
    p.velocity    = velocity;
    PlaneWall wall(p);
    wall.prepare(MaterialTable({ice}, interaction));
    return wall;
  }
} // namespace

TEST(PlaneWall, ForceAtAGivenOverlapIsHertz)
{
  // A tilted plane (non-unit normal) and a sphere at rest pressed delta into it.
  const InteractionProperties interaction{0.1, 0.3, 0.0};
  const Vec3                  normal(1.0, 2.0, 2.0);
  PlaneWall                   wall    = make_plane(normal, interaction);
  const double                overlap = 1.0e-5;
  ParticleStore               particles;
  particles.add(wall.shape().point + (radius - overlap) * wall.shape().normal, radius, density, 0);
  wall.update_candidates(particles, 0.5 * radius, {});
  wall.add_forces(particles, 1.0e-6);
  // Oracle: oracles.md Contact, F = 4/3 Y* sqrt(R) delta^(3/2) along the unit normal (no
  // velocity, so no damping or friction). Tolerance: delta comes from positions of order 1 m, so
  // rounding of 1e-16 m is 1e-11 of delta; 1e-9 leaves room for the 3/2 power.
  const Vec3 expected = hertz_force(overlap) * normal.normalized();
  EXPECT_LT((particles.force[0] - expected).norm(), 1.0e-9 * expected.norm());
  // Oracle: a force along the normal through the centre exerts no torque (up to rounding).
  EXPECT_LT(particles.torque[0].norm(), 1.0e-12 * expected.norm() * radius);
}

TEST(PlaneWall, SphereRestsAtTheStaticHertzOverlap)
{
  // A sphere dropped from touching onto a floor under gravity, integrated with velocity Verlet
  // until the damped oscillation (e = 0.1) has died out.
  const InteractionProperties interaction{0.1, 0.3, 0.0};
  PlaneWall                   wall = make_plane(Vec3::UnitZ(), interaction);
  ParticleStore               particles;
  particles.add(wall.shape().point + radius * Vec3::UnitZ(), radius, density, 0);
  wall.update_candidates(particles, 0.5 * radius, {});
  const double gravity = 9.81;        // [m/s^2]
  const double dt      = 1.0e-5;      // ~200 steps per contact period (about 2 ms)
  Vec3         acceleration = -gravity * Vec3::UnitZ();
  for (int step = 0; step < 20000; ++step)
    {
      particles.velocity[0] += 0.5 * dt * acceleration;
      particles.position[0] += dt * particles.velocity[0];
      clear_forces(particles);
      wall.add_forces(particles, dt);
      acceleration = particles.force[0] / particles.mass[0] - gravity * Vec3::UnitZ();
      particles.velocity[0] += 0.5 * dt * acceleration;
    }
  // Oracle: oracles.md Contact, m g = 4/3 Y* sqrt(R) delta^(3/2). The damping ratio is about
  // 0.6, so after 0.2 s (about 100 periods) the residual oscillation is below 1e-30 of delta;
  // the tolerance covers rounding of the 1e-2 m position at a 2e-6 m overlap (1e-11 relative).
  const double expected = std::pow(3.0 * particles.mass[0] * gravity /
                                     (4.0 * effective_youngs() * std::sqrt(radius)),
                                   2.0 / 3.0);
  const double overlap = radius - (particles.position[0] - wall.shape().point).z();
  EXPECT_NEAR(overlap, expected, 1.0e-9 * expected);
  // Oracle: at rest the wall carries the weight (Newton's third law), to the same tolerance.
  EXPECT_NEAR(wall.total_force().z(), -particles.mass[0] * gravity,
              1.0e-9 * particles.mass[0] * gravity);
}

TEST(PlaneWall, WallFeelsMinusTheForceAndItsMomentAboutTheOrigin)
{
  // A spinning, sliding sphere: the contact has normal, tangential and rolling parts.
  const InteractionProperties interaction{0.5, 0.3, 0.1};
  PlaneWall                   wall = make_plane(Vec3::UnitZ(), interaction);
  ParticleStore               particles;
  particles.add(wall.shape().point + Vec3(1.0, 2.0, radius - 2.0e-5), radius, density, 0,
                Vec3(0.2, -0.1, -0.05));
  particles.angular_velocity[0] = Vec3(3.0, -1.0, 2.0);
  wall.update_candidates(particles, 0.5 * radius, {});
  for (int step = 0; step < 10; ++step)
    {
      clear_forces(particles);
      wall.add_forces(particles, 1.0e-6);
    }
  const Vec3 f = particles.force[0];
  const Vec3 moment_on_particle = particles.position[0].cross(f) + particles.torque[0];
  // Oracle: Newton's third law and conservation of angular momentum: the wall gets minus the
  // force and minus the moment about the origin. Tolerance: the same sums in another order.
  EXPECT_LT((wall.total_force() + f).norm(), 1.0e-12 * f.norm());
  EXPECT_LT((wall.total_moment() + moment_on_particle).norm(),
            1.0e-12 * f.norm() * particles.position[0].norm());
}

TEST(PlaneWall, SlidingFrictionIsCappedAtCoulomb)
{
  const InteractionProperties interaction{0.5, 0.3, 0.0};
  PlaneWall                   wall    = make_plane(Vec3::UnitZ(), interaction);
  const double                overlap = 1.0e-5;
  ParticleStore               particles;
  particles.add(wall.shape().point + Vec3(0.0, 0.0, radius - overlap), radius, density, 0,
                Vec3(0.5, 0.0, 0.0));
  wall.update_candidates(particles, 0.5 * radius, {});
  // Held in place (velocity prescribed, position fixed): delta_t grows by v dt a step until the
  // elastic force k_t delta_t passes mu F_n after a few hundred steps.
  for (int step = 0; step < 2000; ++step)
    {
      clear_forces(particles);
      wall.add_forces(particles, 1.0e-6);
    }
  const Vec3 f = particles.force[0];
  // Oracle: physics.md section 2, |F_t| = mu F_n while sliding, F_t against the slip velocity.
  // Tolerance: the cap is one multiplication; 1e-12 is rounding.
  EXPECT_NEAR(std::hypot(f.x(), f.y()), 0.3 * f.z(), 1.0e-12 * f.z());
  EXPECT_LT(f.x(), 0.0);
  EXPECT_NEAR(f.z(), hertz_force(overlap), 1.0e-9 * hertz_force(overlap));
}

TEST(PlaneWall, DampedStickingContactStaysWithinCoulomb)
{
  // A sphere pressed delta into the plane and rocked along it, v_t = V cos(omega t), position held:
  // its spring alone stays at half the Coulomb limit, k_t V / omega = mu F_n / 2, but its dashpot
  // reaches 1.5 of it, gamma_t V = 1.5 mu F_n (e = 0.1: heavy damping). Capping the spring alone
  // (LIGGGHTS's history model) would let |F_t| reach 1.6 mu F_n while the contact sticks.
  const InteractionProperties interaction{0.1, 0.3, 0.0};
  PlaneWall                   wall    = make_plane(Vec3::UnitZ(), interaction);
  const double                overlap = 1.0e-5, dt = 1.0e-6;
  // physics.md section 2 with R* = R, m* = m: k_t = 8 G* sqrt(R delta), gamma_t = -2 sqrt(5/6)
  // beta sqrt(k_t m), and the Coulomb limit of F_n = 4/3 Y* sqrt(R) delta^(3/2).
  const double shear_modulus =
    1.0 / (2.0 * 1.7 * 1.3 / ice.youngs_modulus + 2.0 * 1.7 * 1.3 / steel.youngs_modulus);
  const double mass          = density * 4.0 / 3.0 * M_PI * std::pow(radius, 3);
  const double stiffness     = 8.0 * shear_modulus * std::sqrt(radius * overlap);
  const double beta          = std::log(0.1) / std::sqrt(std::pow(std::log(0.1), 2) + M_PI * M_PI);
  const double damping       = -2.0 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(stiffness * mass);
  const double limit         = interaction.friction * hertz_force(overlap);
  const double amplitude     = 1.5 * limit / damping;            // V [m/s]
  const double frequency     = 2.0 * stiffness * amplitude / limit; // omega [rad/s]
  ParticleStore particles;
  particles.add(wall.shape().point + Vec3(0.0, 0.0, radius - overlap), radius, density, 0);
  wall.update_candidates(particles, 0.5 * radius, {});

  // Oracle: physics.md section 2, F_t = -k_t delta_t - gamma_t v_t with |F_t| <= mu |F_n|, the
  // history truncated so that it gives the capped force. With the normal fixed, each step then
  // adds -k_t v dt - gamma_t (v - v_previous) to the last force, and the sum is cut back to the
  // cap where it passes it. Tolerance: delta, from positions of 0.1 m, is rounded to 3e-12 of
  // itself, which k_t, gamma_t and the limit feel to that order; 1e-9 of the limit is far above
  // that and far below the 0.6 of it that a spring-only cap would add, or one step's spring
  // increment (5e-3 of it).
  Vec3   expected = Vec3::Zero(), velocity = Vec3::Zero();
  int    n_capped = 0;
  for (int step = 1; step <= 2000; ++step)
    {
      const Vec3 previous_velocity = velocity;
      velocity                     = Vec3(amplitude * std::cos(frequency * step * dt), 0.0, 0.0);
      particles.velocity[0]        = velocity;
      clear_forces(particles);
      wall.add_forces(particles, dt);
      const Vec3 tangential = Vec3(particles.force[0].x(), particles.force[0].y(), 0.0);
      expected += -stiffness * dt * velocity - damping * (velocity - previous_velocity);
      if (expected.norm() > limit)
        {
          expected *= limit / expected.norm();
          ++n_capped;
        }
      // The cap itself against the law's own F_n (along z), to its rounding.
      ASSERT_LE(tangential.norm(), interaction.friction * particles.force[0].z() * (1.0 + 1.0e-12))
        << "step " << step;
      ASSERT_LT((tangential - expected).norm(), 1.0e-9 * limit) << "step " << step;
    }
  // Both regimes were run through: the dashpot holds the force on the cap for two fifths of the
  // steps (816 of 2000).
  EXPECT_GT(n_capped, 200);
  EXPECT_LT(n_capped, 1800);
}

TEST(PlaneWall, OnlyTheRelativeVelocityMatters)
{
  // Galilean invariance: a plane moving up at v against a resting sphere pushes like a resting
  // plane against a sphere moving down at v (damping and friction both engaged).
  const InteractionProperties interaction{0.1, 0.3, 0.0};
  const Vec3                  v(0.05, -0.02, 0.1);
  PlaneWall                   moving = make_plane(Vec3::UnitZ(), interaction, v);
  PlaneWall                   still  = make_plane(Vec3::UnitZ(), interaction);
  ParticleStore               a, b;
  const Vec3 start = moving.shape().point + Vec3(0.0, 0.0, radius - 1.0e-6);
  a.add(start, radius, density, 0);
  b.add(start, radius, density, 0, -v);
  moving.update_candidates(a, 0.5 * radius, {});
  still.update_candidates(b, 0.5 * radius, {});
  const double dt = 1.0e-6;
  for (int step = 0; step < 50; ++step)
    {
      clear_forces(a);
      clear_forces(b);
      moving.add_forces(a, dt);
      still.add_forces(b, dt);
      moving.move(dt);
      b.position[0] -= v * dt;
      // Oracle: Galilean invariance. Tolerance: the two gaps are computed from differently
      // rounded positions, 1e-16 m of a gap of about 1e-6 m, amplified by the 3/2 power.
      EXPECT_LT((a.force[0] - b.force[0]).norm(), 1.0e-8 * b.force[0].norm()) << "step " << step;
    }
}

TEST(PlaneWall, HistoryFollowsTheParticlesThroughAReordering)
{
  const InteractionProperties interaction{0.5, 0.3, 0.0};
  PlaneWall     reference = make_plane(Vec3::UnitZ(), interaction);
  PlaneWall     reordered = make_plane(Vec3::UnitZ(), interaction);
  ParticleStore a;
  for (int i = 0; i < 3; ++i)
    a.add(reference.shape().point + Vec3(0.05 * i, 0.0, radius - 1.0e-5 * (i + 1)), radius, density, 0,
          Vec3(0.01 * (i + 1), 0.02, 0.0));
  ParticleStore b = a;
  reference.update_candidates(a, 0.5 * radius, {});
  reordered.update_candidates(b, 0.5 * radius, {});
  const double dt = 1.0e-6;
  for (int step = 0; step < 100; ++step)
    {
      if (step == 50)
        {
          // New slot 0 holds old slot 2, new slot 1 old slot 0; old slot 1 is dropped.
          b.reorder({2, 0});
          reordered.update_candidates(b, 0.5 * radius, {1, invalid_slot, 0});
        }
      clear_forces(a);
      clear_forces(b);
      reference.add_forces(a, dt);
      reordered.add_forces(b, dt);
      // Oracle: a reordering changes no physics. Exact: the same operations on the same numbers.
      for (std::size_t k = 0; k < b.size(); ++k)
        EXPECT_EQ(b.force[k], a.force[b.id[k]]) << "step " << step << ", particle " << b.id[k];
    }
}

TEST(PlaneWall, NeedsUpdateOnceItHasMovedHalfTheSkin)
{
  const double skin = 0.01;
  PlaneWall    wall = make_plane(Vec3::UnitZ(), {0.1, 0.3, 0.0}, Vec3(1.0, 0.0, 0.0));
  ParticleStore particles;
  EXPECT_TRUE(wall.needs_update(skin)); // never updated
  wall.update_candidates(particles, skin, {});
  wall.move(0.004);
  // Oracle: the rebuild criterion, displacement > skin / 2 (0.004 m < 0.005 m < 0.006 m).
  EXPECT_FALSE(wall.needs_update(skin));
  wall.move(0.002);
  EXPECT_TRUE(wall.needs_update(skin));
}

TEST(PlaneWall, CandidatesAreTheParticlesWithinTheSkin)
{
  PlaneWall     wall = make_plane(Vec3::UnitZ(), {0.1, 0.3, 0.0});
  ParticleStore particles;
  const double  skin = 0.2 * radius;
  particles.add(wall.shape().point + Vec3(0, 0, radius + 0.9 * skin), radius, density, 0); // inside
  particles.add(wall.shape().point + Vec3(0, 0, radius + 1.1 * skin), radius, density, 0); // outside
  particles.add(wall.shape().point - Vec3(0, 0, 0.5 * radius), radius, density, 0); // behind: pushed out
  wall.update_candidates(particles, skin, {});
  // Oracle: the definition of the candidate list (surface within skin of the solid half-space).
  EXPECT_EQ(wall.n_candidates(), 2u);
}

TEST(PlaneWall, RejectsAZeroNormal)
{
  PlaneWallParameters p;
  p.name   = "floor";
  p.normal = Vec3::Zero();
  try
    {
      PlaneWall wall(p);
      FAIL() << "a zero normal was accepted";
    }
  catch (const InputError &e)
    {
      // Oracle: style.md, the message names the wall, the parameter and the valid range.
      EXPECT_NE(std::string(e.what()).find("plane wall 'floor': normal length"), std::string::npos)
        << e.what();
    }
}
