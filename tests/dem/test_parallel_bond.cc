// Potyondy–Cundall parallel bond (physics.md section 3) against oracles.md, Parallel bond.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/particle_contact.h"
#include "dem/lattice.h"
#include "dem/system.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace floe::dem;
using floe::dem::test_helpers::hertz_pairs;

namespace
{
  constexpr double radius  = 0.00615; // the study's 12.3 mm spheres [m]
  constexpr double density = 900.0;

  ParallelBondParameters
  bond_parameters()
  {
    ParallelBondParameters b;
    b.youngs_modulus   = 1.0e8;
    b.poisson_ratio    = 0.3;
    b.tensile_strength = 33.0e3;
    b.shear_strength   = 40.0e3; // different from sigma_max, so that the modes are told apart
    return b;
  }

  /// Two touching particles along x, one bond between them.
  struct BondPair
  {
    ParticleStore           particles;
    BondStore               bonds;
    ParallelBondModel       model{bond_parameters()};
    MaterialTable           materials{{Material{"ice", 1.0e8, 0.3, density}}, {0.1, 0.3, 0.0}};

    explicit BondPair(const ParallelBondParameters &parameters = bond_parameters())
      : model(parameters)
    {
      particles.add(Vec3(0, 0, 0), radius, density, 0);
      particles.add(Vec3(2 * radius, 0, 0), radius, density, 0);
      bonds.add(0, 1, particles, model.parameters());
    }

    /// One step of relative motion: the velocities are set, the positions moved by dt, then the
    /// bond is applied. Returns true when it broke.
    bool
    step(const Vec3 &v0, const Vec3 &w0, const Vec3 &v1, const Vec3 &w1, const double dt)
    {
      particles.velocity[0] = v0, particles.angular_velocity[0] = w0;
      particles.velocity[1] = v1, particles.angular_velocity[1] = w1;
      for (int i : {0, 1})
        {
          particles.position[i] += dt * particles.velocity[i];
          particles.force[i].setZero();
          particles.torque[i].setZero();
        }
      std::vector<BrokenBond> broken;
      model.apply(bonds, 0, 1, particles, hertz_pairs(materials), dt, 0.0, broken);
      return !broken.empty();
    }
  };

  constexpr double area    = pi * radius * radius;
  constexpr double inertia = pi * radius * radius * radius * radius / 4.0;
  constexpr double polar   = 2.0 * inertia;
} // namespace

TEST(ParallelBond, PureTensionBreaksAtStrengthTimesArea)
{
  BondPair pair;
  const double dt = 1.0e-6, speed = 1.0e-3; // 1 nm per step
  double last_intact_force = 0.0;
  for (int n = 0; n < 100000; ++n)
    {
      if (pair.step(Vec3::Zero(), Vec3::Zero(), Vec3(speed, 0, 0), Vec3::Zero(), dt))
        break;
      last_intact_force = -pair.particles.force[1].x(); // tension pulls particle 1 back
    }
  ASSERT_EQ(pair.bonds.state[0], BondState::broken_tension);
  // oracles.md: breaks at F = sigma_max A. The load grows by kn A v dt per step (0.0076 % of the
  // strength here), so the last intact force lies within one increment below it.
  const double strength = bond_parameters().tensile_strength * area;
  const double increment = bond_parameters().youngs_modulus / (2 * radius) * area * speed * dt;
  EXPECT_LE(last_intact_force, strength);
  EXPECT_GT(last_intact_force, strength - 1.01 * increment);
}

TEST(ParallelBond, PureCompressionBreaksOnlyUnderTheAbsoluteCriterion)
{
  // Two bonds pressed together at the same rate, one per criterion of the normal force.
  ParallelBondParameters absolute = bond_parameters();
  absolute.absolute_normal_force  = true;
  BondPair signed_pair, absolute_pair(absolute);
  const double dt = 1.0e-6, speed = 1.0e-3; // 1 nm per step
  const double strength = bond_parameters().tensile_strength * area;
  double last_intact_force = 0.0;
  int    n = 0;
  for (; n < 100000 && !absolute_pair.step(Vec3::Zero(), Vec3::Zero(), Vec3(-speed, 0, 0), Vec3::Zero(), dt); ++n)
    {
      signed_pair.step(Vec3::Zero(), Vec3::Zero(), Vec3(-speed, 0, 0), Vec3::Zero(), dt);
      last_intact_force = absolute_pair.particles.force[1].x(); // compression pushes particle 1 back
    }
  ASSERT_EQ(absolute_pair.bonds.state[0], BondState::broken_tension);
  // oracles.md (pure tension, with |F_n|): breaks at |F_n| = sigma_max A. The particles also
  // feel the pair's Hertz contact (they overlap), so the bond's own force is taken from its
  // stiffness: |F_n| = kn A n v dt after the n intact steps. Here the strength is 4059 increments
  // kn A v dt exactly, so the bond breaks at that step or, by the rounding of the positions, the
  // next: within one increment (0.025 % of the strength), 1.01 for the rounding.
  const double increment  = bond_parameters().youngs_modulus / (2 * radius) * area * speed * dt;
  const double bond_force = n * increment;
  EXPECT_NEAR(bond_force, strength, 1.01 * increment);
  EXPECT_GT(last_intact_force, 0.0);
  // Signed (Potyondy & Cundall): compression lowers sigma, and no shear or twist arises, so the
  // same compression (and three times more) leaves the bond intact.
  for (int k = 0; k < 2 * n; ++k)
    signed_pair.step(Vec3::Zero(), Vec3::Zero(), Vec3(-speed, 0, 0), Vec3::Zero(), dt);
  EXPECT_EQ(signed_pair.bonds.state[0], BondState::intact);
}

TEST(ParallelBond, PureBendingBreaksAtStrengthTimesInertiaOverRadius)
{
  BondPair pair;
  const double dt = 1.0e-6, spin = 0.01; // opposite spins: pure relative rotation about y
  double last_moment = 0.0;
  for (int n = 0; n < 10000000; ++n)
    {
      if (pair.step(Vec3::Zero(), Vec3(0, -0.5 * spin, 0), Vec3::Zero(), Vec3(0, 0.5 * spin, 0), dt))
        break;
      last_moment = -pair.particles.torque[1].y();
    }
  ASSERT_EQ(pair.bonds.state[0], BondState::broken_tension);
  // oracles.md: M = sigma_max I / Rb; one step adds kn I spin dt (1e-6 relative).
  const double strength = bond_parameters().tensile_strength * inertia / radius;
  EXPECT_NEAR(last_moment, strength, 1e-5 * strength);
  // Pure bending moves no bond centre: no shear force.
  EXPECT_NEAR(pair.bonds.shear_force_on_second[0].norm(), 0.0, 1e-12 * strength / radius);
}

TEST(ParallelBond, PureTwistBreaksAtShearStrengthTimesPolarOverRadius)
{
  BondPair pair;
  const double dt = 1.0e-6, spin = 0.01;
  double last_moment = 0.0;
  for (int n = 0; n < 10000000; ++n)
    {
      if (pair.step(Vec3::Zero(), Vec3(-0.5 * spin, 0, 0), Vec3::Zero(), Vec3(0.5 * spin, 0, 0), dt))
        break;
      last_moment = -pair.particles.torque[1].x();
    }
  ASSERT_EQ(pair.bonds.state[0], BondState::broken_shear);
  // oracles.md: M_t = tau_max J / Rb, to one increment (1e-6 relative).
  const double strength = bond_parameters().shear_strength * polar / radius;
  EXPECT_NEAR(last_moment, strength, 1e-5 * strength);
}

TEST(ParallelBond, PureShearBreaksAtShearStrengthTimesArea)
{
  BondPair pair;
  const double dt = 1.0e-6, speed = 1.0e-3;
  double last_force = 0.0;
  for (int n = 0; n < 100000; ++n)
    {
      // Particle 1 slides in z without rotating: no relative rotation, so no bending moment.
      if (pair.step(Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, speed), Vec3::Zero(), dt))
        break;
      last_force = pair.bonds.shear_force_on_second[0].norm();
    }
  ASSERT_EQ(pair.bonds.state[0], BondState::broken_shear);
  // oracles.md: F = tau_max A. The axis turns by 1e-3 rad before failure, which changes the
  // stretch only to second order (5e-7); one increment is 8e-5 of the strength: 2e-4 covers both.
  const double strength = bond_parameters().shear_strength * area;
  EXPECT_NEAR(last_force, strength, 2e-4 * strength);
}

TEST(ParallelBond, ABrokenBondsPairFeelsTheContactLawOfAnyPair)
{
  // A broken bond keeps only its pair's Hertz contact until the next rebuild, computed lane by
  // lane in the bond kernel. Over more pairs than one block, with two materials, rolling
  // resistance, pairs apart and pairs overlapping, sticking and sliding (a history of up to 3e-5 m
  // against the ~1.4e-5 m at which these contacts reach the Coulomb cap), the kernel must give
  // what the contact kernel of unbonded pairs gives.
  MaterialTable materials({Material{"ice", 1.0e8, 0.3, 900.0}, Material{"dense ice", 3.0e8, 0.25, 1000.0}},
                          {0.1, 0.3, 0.05});
  materials.set_interaction(0, 1, {0.5, 0.4, 0.02});
  const ParallelBondModel model(bond_parameters());
  ParticleStore           particles;
  BondStore               bonds;
  std::mt19937            random(7);
  const auto uniform = [&](const double a, const double b) {
    return std::uniform_real_distribution<double>(a, b)(random);
  };
  const auto vector = [&](const double size) {
    return Vec3(uniform(-size, size), uniform(-size, size), uniform(-size, size));
  };
  const std::uint32_t n_pairs = 150;
  for (std::uint32_t k = 0; k < n_pairs; ++k)
    {
      const double radius_a = radius * uniform(0.8, 1.2), radius_b = radius * uniform(0.8, 1.2);
      const Vec3   axis     = vector(1.0).normalized();
      const Vec3   centre(0.05 * k, 0.0, 0.0);
      particles.add(centre, radius_a, density, k % 2, vector(0.1));
      particles.add(centre + (radius_a + radius_b) * uniform(0.97, 1.01) * axis, radius_b, density,
                    (k / 2) % 2, vector(0.1));
      particles.angular_velocity[2 * k]     = vector(5.0);
      particles.angular_velocity[2 * k + 1] = vector(5.0);
      bonds.add(2 * k, 2 * k + 1, particles, model.parameters());
      bonds.state.back()           = BondState::broken_tension;
      bonds.contact_history.back() = tangential_part(vector(3.0e-5), axis);
    }
  for (std::size_t i = 0; i < particles.size(); ++i)
    particles.force[i] = particles.torque[i] = Vec3::Zero();
  ParticleStore     expected = particles;
  std::vector<Vec3> expected_history = bonds.contact_history;

  const double            dt = 1.0e-6;
  std::vector<BrokenBond> broken;
  model.apply(bonds, 0, bonds.size(), particles, hertz_pairs(materials), dt, 0.0, broken);
  EXPECT_TRUE(broken.empty());

  std::size_t n_touching = 0;
  for (std::size_t b = 0; b < bonds.size(); ++b)
    {
      const std::uint32_t i = bonds.first[b], j = bonds.second[b];
      const Vec3   separation = expected.position[j] - expected.position[i];
      const double distance   = separation.norm();
      if (distance < expected.radius[i] + expected.radius[j])
        {
          ++n_touching;
          add_particle_contact(expected, i, j, separation, distance, HertzMindlin(),
                               hertz_pairs(materials)(expected.material[i], expected.material[j]),
                               dt, expected_history[b]);
        }
      else
        expected_history[b].setZero();
      EXPECT_LT((bonds.contact_history[b] - expected_history[b]).norm(),
                1e-12 * (expected_history[b].norm() + 1e-30)) << "bond " << b;
      EXPECT_EQ(bonds.shear_force_on_second[b], Vec3::Zero()) << "a broken bond carries no shear";
    }
  EXPECT_GT(n_touching, n_pairs / 4);
  EXPECT_LT(n_touching, 3 * n_pairs / 4);
  for (std::size_t i = 0; i < particles.size(); ++i)
    {
      const double force_scale  = expected.force[i].norm() + 1e-30;
      const double torque_scale = expected.torque[i].norm() + 1e-30;
      EXPECT_LT((particles.force[i] - expected.force[i]).norm(), 1e-12 * force_scale) << i;
      EXPECT_LT((particles.torque[i] - expected.torque[i]).norm(), 1e-12 * torque_scale) << i;
    }
}

TEST(ParallelBond, OneCallOverManyBlocksEqualsOneCallPerBond)
{
  // The kernel works on blocks of bonds and sums the loads on a first particle over its run of
  // bonds. On a disturbed lattice (bonds stretched and compressed, pairs overlapping, some bonds
  // broken) with more bonds than several blocks, one call over all bonds must give what one call
  // per bond gives, to rounding.
  HcpSheetParameters sheet;
  sheet.width             = 0.1;
  sheet.length            = 0.1;
  sheet.particle_diameter = 2 * radius;
  sheet.n_layers          = 2;
  ParticleStore particles;
  add_hcp_sheet(particles, sheet);
  const ParallelBondModel model(bond_parameters());
  BondStore               bonds;
  for (std::uint32_t i = 0; i < particles.size(); ++i)
    for (std::uint32_t j = i + 1; j < particles.size(); ++j)
      if ((particles.position[j] - particles.position[i]).norm() < 2 * radius * (1 + 1e-6))
        bonds.add(i, j, particles, model.parameters());
  ASSERT_GT(bonds.size(), 3u * 128u);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto vector = [&](const double size) {
    return Vec3(size * unit(random), size * unit(random), size * unit(random));
  };
  for (std::size_t i = 0; i < particles.size(); ++i)
    {
      particles.position[i] += vector(0.02 * radius);
      particles.velocity[i]         = vector(0.1);
      particles.angular_velocity[i] = vector(5.0);
      particles.force[i] = particles.torque[i] = Vec3::Zero();
    }
  for (std::size_t b = 0; b < bonds.size(); b += 7)
    bonds.state[b] = BondState::broken_shear;
  const MaterialTable materials({Material{"ice", 1.0e8, 0.3, density}}, {0.1, 0.3, 0.0});
  ParticleStore particles_by_bond = particles;
  BondStore     bonds_by_bond     = bonds;

  const double            dt = 1.0e-6;
  std::vector<BrokenBond> broken;
  model.apply(bonds, 0, bonds.size(), particles, hertz_pairs(materials), dt, 0.0, broken);
  for (std::size_t b = 0; b < bonds.size(); ++b)
    model.apply(bonds_by_bond, b, b + 1, particles_by_bond, hertz_pairs(materials), dt, 0.0,
                broken);

  double force_scale = 0.0, torque_scale = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    {
      force_scale  = std::max(force_scale, particles_by_bond.force[i].norm());
      torque_scale = std::max(torque_scale, particles_by_bond.torque[i].norm());
    }
  ASSERT_GT(force_scale, 0.0);
  for (std::size_t i = 0; i < particles.size(); ++i)
    {
      EXPECT_LT((particles.force[i] - particles_by_bond.force[i]).norm(), 1e-12 * force_scale) << i;
      EXPECT_LT((particles.torque[i] - particles_by_bond.torque[i]).norm(), 1e-12 * torque_scale)
        << i;
    }
  // The vector loop and its scalar remainder contract multiply-adds differently: equal to
  // rounding, not bit for bit.
  const auto close = [](const Vec3 &a, const Vec3 &b) {
    return (a - b).norm() <= 1e-12 * (b.norm() + 1e-300);
  };
  for (std::size_t b = 0; b < bonds.size(); ++b)
    {
      EXPECT_TRUE(close(bonds.shear_force_on_second[b], bonds_by_bond.shear_force_on_second[b])) << b;
      EXPECT_TRUE(close(bonds.bending_moment_on_second[b], bonds_by_bond.bending_moment_on_second[b]))
        << b;
      EXPECT_TRUE(close(bonds.contact_history[b], bonds_by_bond.contact_history[b])) << b;
      EXPECT_EQ(bonds.state[b], bonds_by_bond.state[b]) << b;
    }
}

TEST(ParallelBond, SwappingTheParticlesChangesNoForceOrMoment)
{
  // The same physical motion with the particles stored in the two orders: every force and
  // torque on each physical particle must agree to rounding.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto vec = [&](double scale) -> Vec3 {
    return Vec3(u(random), u(random), u(random)) * scale;
  };

  BondPair forward;
  BondPair swapped;
  swapped.particles = ParticleStore();
  swapped.particles.add(Vec3(2 * radius, 0, 0), radius, density, 0);
  swapped.particles.add(Vec3(0, 0, 0), radius, density, 0);
  swapped.bonds = BondStore();
  swapped.bonds.add(0, 1, swapped.particles, swapped.model.parameters());

  const double dt = 1.0e-6;
  for (int n = 0; n < 200; ++n)
    {
      const Vec3 va = vec(1e-2), wa = vec(1.0), vb = vec(1e-2), wb = vec(1.0);
      forward.step(va, wa, vb, wb, dt);
      swapped.step(vb, wb, va, wa, dt);
      for (int k : {0, 1})
        {
          const double scale_f = forward.particles.force[k].norm() + 1e-30;
          const double scale_t = forward.particles.torque[k].norm() + 1e-30;
          EXPECT_LT((forward.particles.force[k] - swapped.particles.force[1 - k]).norm(), 1e-10 * scale_f);
          EXPECT_LT((forward.particles.torque[k] - swapped.particles.torque[1 - k]).norm(), 1e-10 * scale_t);
        }
    }
}

TEST(ParallelBond, ChainCantileverDeflectsAsTimoshenkoBeam)
{
  // oracles.md Parallel bond: N bonds, particle 0 clamped, transverse tip load P;
  // delta = P l^3 / (3 E I) (1 - 1/(4 N^2)) + P l / (G A), l = N L, with E = kb_n L, G = kb_s L.
  const int    n_bonds = 8;
  const double load    = 1.0e-3; // [N], small: deflection ~1e-4 of the length
  ParticleStore particles;
  for (int k = 0; k <= n_bonds; ++k)
    particles.add(Vec3(2 * radius * k, 0, 0), radius, density, 0);
  particles.motion[0] = Motion::prescribed;
  SystemParameters parameters;
  parameters.gravity       = Vec3::Zero();
  parameters.local_damping = 0.3; // quasi-static relaxation to the static deflection
  System system(std::move(particles),
                MaterialTable({Material{"ice", 1.0e8, 0.3, density}}, {0.1, 0.3, 0.0}), parameters);
  system.add_bonds(bond_parameters());
  system.add_point_load(n_bonds, Vec3(0, 0, -load));
  system.initialize();
  ASSERT_EQ(system.bonds().size(), static_cast<std::size_t>(n_bonds));

  double previous = 0.0, deflection = 0.0;
  for (int block = 0; block < 400; ++block)
    {
      for (int n = 0; n < 500; ++n)
        system.step();
      deflection = -system.particles().position[system.slot_of(n_bonds)].z();
      if (block > 10 && std::abs(deflection - previous) < 1e-7 * deflection)
        break;
      previous = deflection;
    }
  const double length = n_bonds * 2 * radius;
  const double e = 1.0e8, g = e / (2 * 1.3);
  const double expected = load * std::pow(length, 3) / (3 * e * inertia) * (1 - 1.0 / (4 * n_bonds * n_bonds)) +
                          load * length / (g * area);
  // Small deflection (1e-4 rad): geometric nonlinearity ~1e-8; relaxed to 1e-7 per 500 steps.
  EXPECT_NEAR(deflection, expected, 1e-3 * expected);
}
