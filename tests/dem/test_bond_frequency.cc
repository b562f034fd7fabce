// The highest frequency of a bonded lattice (dem/bond/bond_frequency.h, physics.md section 6):
// the Lanczos estimate and the bond-by-bond bound against a closed form and against a dense
// eigen-solve of the stiffness assembled by finite differences of the bond law itself, and the
// stability limit 2 / omega_max of velocity Verlet that they predict, run on a lattice.
#include "dem/bond/bond_frequency.h"
#include "dem/lattice.h"
#include "dem/time_step.h"

#include "test_helpers.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace floe::dem;
using floe::dem::test_helpers::hertz_pairs;

namespace
{
  constexpr double radius  = 0.00615; // the study's 12.3 mm spheres [m]
  constexpr double density = 900.0;
  /// The particles are set this fraction of R_i + R_j apart from touching [-], so that no Hertz
  /// contact of a bonded pair acts and the lattice is the bonds alone.
  constexpr double relative_gap = 1.0e-5;

  const MaterialTable ice_table{{Material{"ice", 1.0e8, 0.3, density}}, {1.0, 0.0, 0.0}};

  /// Particles and the bonds between every pair closer than twice the relative gap.
  struct BondedLattice
  {
    ParticleStore     particles;
    BondStore         bonds;
    ParallelBondModel model;

    /// Bond parameters of the cone case, strong enough never to break, damped at @p damping_ratio.
    static ParallelBondParameters
    strong_bonds(const double damping_ratio = 0.0)
    {
      ParallelBondParameters parameters;
      parameters.tensile_strength = parameters.shear_strength = 1.0e12;
      parameters.damping_ratio    = damping_ratio;
      return parameters;
    }

    /// Spreads the particles about the origin so that neighbours gain the relative gap, then
    /// bonds the neighbours, their dashpots at @p damping_ratio.
    explicit BondedLattice(ParticleStore p, const double damping_ratio = 0.0)
      : particles(std::move(p))
      , model(strong_bonds(damping_ratio))
    {
      for (Vec3 &x : particles.position)
        x *= 1.0 + relative_gap;
      for (std::uint32_t i = 0; i < particles.size(); ++i)
        for (std::uint32_t j = i + 1; j < particles.size(); ++j)
          if ((particles.position[j] - particles.position[i]).norm() <
              (1.0 + 2.0 * relative_gap) * (particles.radius[i] + particles.radius[j]))
            bonds.add(i, j, particles, model.parameters());
    }

    /// Generalised forces (force, torque per particle) of the bonds after one step of dt that
    /// moves the particles by the displacement @p x (translations and rotations), from rest.
    Eigen::VectorXd
    bond_load(const Eigen::VectorXd &x) const
    {
      constexpr double dt = 1.0;
      ParticleStore p = particles;
      BondStore     b = bonds;
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          p.velocity[i]         = x.segment<3>(6 * i) / dt;
          p.angular_velocity[i] = x.segment<3>(6 * i + 3) / dt;
          p.position[i] += dt * p.velocity[i];
          p.force[i].setZero();
          p.torque[i].setZero();
        }
      std::vector<BrokenBond> broken;
      model.apply(b, 0, b.size(), p, hertz_pairs(ice_table), dt, 0.0, broken);
      Eigen::VectorXd load(6 * p.size());
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          load.segment<3>(6 * i)     = p.force[i];
          load.segment<3>(6 * i + 3) = p.torque[i];
        }
      return load;
    }

    /// omega_max [rad/s] by a dense eigen-solve of M^-1/2 K M^-1/2, K by central differences of
    /// the bond law (steps of 1e-9 m and 1e-7 rad: the law's nonlinear terms are 1e-7 of the
    /// linear ones there, and rounding of the positions 1e-8).
    double
    dense_frequency() const
    {
      const Eigen::Index n = 6 * particles.size();
      Eigen::MatrixXd    a(n, n);
      Eigen::VectorXd    scale(n);
      for (Eigen::Index k = 0; k < n; ++k)
        {
          const bool   rotation = k % 6 >= 3;
          const double step     = rotation ? 1.0e-7 : 1.0e-9;
          const Eigen::VectorXd e = step * Eigen::VectorXd::Unit(n, k);
          a.col(k) = (bond_load(-e) - bond_load(e)) / (2.0 * step);
          const std::size_t i = k / 6;
          scale(k) = std::sqrt(rotation ? particles.inverse_inertia[i] : particles.inverse_mass[i]);
        }
      const Eigen::MatrixXd symmetric = 0.5 * (a + a.transpose());
      const Eigen::MatrixXd scaled    = scale.asDiagonal() * symmetric * scale.asDiagonal();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(scaled, Eigen::EigenvaluesOnly);
      return std::sqrt(solver.eigenvalues().maxCoeff());
    }

    /// Bond strain energy plus kinetic energy [J].
    double
    energy() const
    {
      double sum = 0.0;
      for (std::size_t i = 0; i < particles.size(); ++i)
        sum += 0.5 * (particles.velocity[i].squaredNorm() / particles.inverse_mass[i] +
                      particles.angular_velocity[i].squaredNorm() / particles.inverse_inertia[i]);
      for (std::size_t b = 0; b < bonds.size(); ++b)
        sum += model.strain_energy(bonds, b, particles);
      return sum;
    }

    /// One velocity Verlet step of @p dt (System::step(), physics.md section 1), bonds only.
    void
    step(const double dt)
    {
      ParticleStore &p = particles;
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          p.velocity[i] += (0.5 * dt * p.inverse_mass[i]) * p.force[i];
          p.angular_velocity[i] += (0.5 * dt * p.inverse_inertia[i]) * p.torque[i];
          p.position[i] += dt * p.velocity[i];
          p.force[i].setZero();
          p.torque[i].setZero();
        }
      std::vector<BrokenBond> broken;
      model.apply(bonds, 0, bonds.size(), p, hertz_pairs(ice_table), dt, 0.0, broken);
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          p.velocity[i] += (0.5 * dt * p.inverse_mass[i]) * p.force[i];
          p.angular_velocity[i] += (0.5 * dt * p.inverse_inertia[i]) * p.torque[i];
        }
    }
  };

  /// A chain of @p n spheres along a direction off every axis, radii alternating by @p ratio.
  ParticleStore
  chain(const int n, const double ratio)
  {
    const Vec3 axis = Vec3(1.0, 2.0, 3.0).normalized();
    ParticleStore p;
    double at = 0.0, previous = 0.0;
    for (int k = 0; k < n; ++k)
      {
        const double r = k % 2 ? ratio * radius : radius;
        at += k ? previous + r : 0.0;
        p.add(at * axis, r, density, 0);
        previous = r;
      }
    return p;
  }

  /// A small HCP block of the study's spheres: @p n_layers layers of about @p n_side x @p n_side.
  ParticleStore
  hcp_block(const int n_side, const unsigned int n_layers)
  {
    HcpSheetParameters sheet;
    sheet.particle_diameter = 2.0 * radius;
    sheet.width = sheet.length = (n_side - 1) * 2.0 * radius;
    sheet.n_layers          = n_layers;
    ParticleStore p;
    add_hcp_sheet(p, sheet);
    return p;
  }
} // namespace

TEST(BondFrequency, TwoEqualSpheresMatchTheClosedForm)
{
  // Two equal spheres, I = 2/5 m R^2, arms R: the highest mode is the bond centre's shear with
  // both spheres counter-rotating, omega^2 = kb_s A (2/m + 2 R^2/I) = 7 kb_s A / m, above the
  // stretch 2 kb_n A / m (kb_s / kb_n = 1 / (2 (1 + nu)) = 1 / 2.6), the twist
  // 2.5 kb_s A / m and the bending 1.25 kb_n A / m. The arms are R (1 + relative_gap): 1e-5.
  const BondedLattice pair(chain(2, 1.0));
  ASSERT_EQ(pair.bonds.size(), 1u);
  const double closed_form =
    std::sqrt(7.0 * pair.bonds.stiffness(0, pair.particles).shear * pair.particles.inverse_mass[0]);
  EXPECT_NEAR(estimate_bond_frequency(pair.particles, pair.bonds), closed_form, 1e-4 * closed_form);
  EXPECT_NEAR(bond_frequency_bound(pair.particles, pair.bonds), closed_form, 1e-4 * closed_form);
  // The finite differences of the bond law agree with the linearisation (their error 1e-7).
  EXPECT_NEAR(pair.dense_frequency(), closed_form, 1e-4 * closed_form);
}

TEST(BondFrequency, ChainOfUnequalSpheresMatchesTheDenseEigenSolve)
{
  // A chain of 8 spheres of radii R and R/2 along a skew axis: the coupling of shear and rotation
  // differs at the two ends of each bond. One bond alone: its closed-form eigenvalue is exact, so
  // the bound equals the dense value; in the chain the Lanczos estimate is within 2 % of it (it
  // converges from below to 0.1 %) and the bound lies above.
  const BondedLattice one(chain(2, 0.5));
  const double one_dense = one.dense_frequency();
  EXPECT_NEAR(bond_frequency_bound(one.particles, one.bonds), one_dense, 1e-4 * one_dense);
  EXPECT_NEAR(estimate_bond_frequency(one.particles, one.bonds), one_dense, 1e-4 * one_dense);

  const BondedLattice line(chain(8, 0.5));
  ASSERT_EQ(line.bonds.size(), 7u);
  const double dense = line.dense_frequency();
  EXPECT_NEAR(estimate_bond_frequency(line.particles, line.bonds), dense, 0.02 * dense);
  EXPECT_LE(estimate_bond_frequency(line.particles, line.bonds), dense * (1.0 + 1e-6));
  EXPECT_GE(bond_frequency_bound(line.particles, line.bonds), dense * (1.0 - 1e-6));
}

TEST(BondFrequency, HcpBlockEstimateIsSharpAndBelowTheBound)
{
  // Three HCP layers of about 5 x 5 spheres (every bond direction of the sheet, surface and
  // interior particles): the estimate is within 2 % of the dense eigen-solve, never above it
  // (a Ritz value), and the bond-by-bond bound is above both.
  const BondedLattice block(hcp_block(5, 3));
  ASSERT_GT(block.bonds.size(), 200u);
  const double dense    = block.dense_frequency();
  const double estimate = estimate_bond_frequency(block.particles, block.bonds);
  const double bound    = bond_frequency_bound(block.particles, block.bonds);
  EXPECT_NEAR(estimate, dense, 0.02 * dense);
  EXPECT_LE(estimate, dense * (1.0 + 1e-6));
  EXPECT_GT(bound, dense);
  RecordProperty("dense_omega", std::to_string(dense));
  RecordProperty("estimate_over_dense", std::to_string(estimate / dense));
  RecordProperty("bound_over_dense", std::to_string(bound / dense));
}

TEST(BondFrequency, VerletIsStableBelowTwoOverOmegaAndBlowsUpAbove)
{
  // Velocity Verlet on a linear system is stable for dt < 2 / omega_max and grows without bound
  // above (oracles.md, Parallel bond: the undamped lattice conserves energy). Random velocities
  // excite every mode. At 0.95 x the bond limit 2 / omega_max of compute_time_step_limits() (its
  // omega_max 1.05 x the estimate), omega dt <= 1.81 for every mode: the measured energy
  // oscillates below 1 / (1 - (omega dt / 2)^2) = 5.5 x its initial value, so 10 bounds it over
  // the run. At 1.2 x, omega dt = 2.29 for the top mode, which grows 2.9-fold a step: above 1e6 x
  // within the 300 steps.
  const auto run = [](const double fraction, const int n_steps) {
    BondedLattice block(hcp_block(5, 3));
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < block.particles.size(); ++i)
      {
        block.particles.velocity[i]         = 1.0e-4 * Vec3(u(random), u(random), u(random));
        block.particles.angular_velocity[i] =
          1.0e-4 / radius * Vec3(u(random), u(random), u(random));
      }
    const TimeStepLimits limits =
      compute_time_step_limits(block.particles, ice_table, &block.bonds, {}, 1.0);
    const double initial = block.energy();
    double       largest = initial;
    for (int n = 0; n < n_steps && largest < 1e6 * initial; ++n)
      {
        block.step(fraction * limits.bond);
        largest = std::max(largest, block.energy());
      }
    return largest / initial;
  };
  const double stable = run(0.95, 5000), unstable = run(1.2, 300);
  EXPECT_LT(stable, 10.0);
  EXPECT_GE(unstable, 1e6);
  RecordProperty("largest_energy_ratio_at_0.95", std::to_string(stable));
}

TEST(BondFrequency, DampedBondsDecayAtTheirRatioAndLeaveADriftAlone)
{
  // Two equal spheres, one bond with dashpots of ratio zeta. The stretch (reduced mass m/2) and
  // the twist (reduced inertia I/2) are single-coordinate oscillators of ratio zeta: successive
  // peaks of each fall by exp(-2 pi zeta / sqrt(1 - zeta^2)). A common drift and spin about the
  // bond's axis stretch and twist nothing, so they keep their energy.
  constexpr double zeta = 0.1;
  const double     ratio_per_period = std::exp(-2.0 * pi * zeta / std::sqrt(1.0 - zeta * zeta));
  const Vec3       axis             = Vec3(1.0, 2.0, 3.0).normalized();
  for (const bool twist : {false, true})
    {
      BondedLattice pair(chain(2, 1.0), zeta);
      const double  dt = 0.05 * compute_time_step_limits(pair.particles, ice_table, &pair.bonds, {}, 1.0).bond;
      // 1e-3 rad/s of twist (1e-5 of the spin that would break the bond), 1e-5 m/s of stretch.
      if (twist)
        pair.particles.angular_velocity[1] = 1.0e-3 * axis;
      else
        pair.particles.velocity[1] = 1.0e-5 * axis;
      const auto coordinate = [&]() {
        return twist ? pair.particles.angular_velocity[1].dot(axis) - pair.particles.angular_velocity[0].dot(axis)
                     : (pair.particles.position[1] - pair.particles.position[0]).dot(axis);
      };
      // The peaks of the relative speed's (or the spin's) oscillation about its mean, each half
      // period apart in magnitude: the series of |extrema|.
      std::vector<double> extrema;
      double              before = coordinate(), now = before;
      const double        mean   = twist ? 0.0 : now;
      pair.step(dt);
      now = coordinate();
      for (int n = 0; n < 4000 && extrema.size() < 6; ++n)
        {
          pair.step(dt);
          const double next = coordinate();
          if ((now - before) * (next - now) < 0.0)
            extrema.push_back(std::abs(now - (twist ? 0.0 : mean)));
          before = now;
          now    = next;
        }
      ASSERT_GE(extrema.size(), 5u) << (twist ? "twist" : "stretch");
      // Two extrema of the same sign are one period apart.
      for (std::size_t k = 2; k < extrema.size(); ++k)
        EXPECT_NEAR(extrema[k] / extrema[k - 2], ratio_per_period, 0.01 * ratio_per_period)
          << (twist ? "twist" : "stretch") << " extremum " << k;
    }

  BondedLattice drifting(chain(2, 1.0), 0.5);
  for (std::size_t i = 0; i < 2; ++i)
    {
      drifting.particles.velocity[i]         = Vec3(0.2, -0.1, 0.05);
      drifting.particles.angular_velocity[i] = 3.0 * axis;
    }
  const double energy = drifting.energy();
  const double dt = 0.5 * compute_time_step_limits(drifting.particles, ice_table, &drifting.bonds, {}, 1.0).bond;
  for (int n = 0; n < 1000; ++n)
    drifting.step(dt);
  EXPECT_NEAR(drifting.energy(), energy, 1e-9 * energy);
}

TEST(BondFrequency, ADampedLatticeLosesEnergyAndIsStableToItsDampedEdge)
{
  // Random velocities excite every mode of an HCP block whose bonds are damped at zeta = 0.3.
  // The bond limit of compute_time_step_limits() is the damped edge of velocity Verlet; at 0.95
  // of it the energy only falls, and after 2000 steps (about 300 periods of the top mode) the
  // lowest modes, damped least, hold a small part of it. Beyond the undamped edge's 2/omega_max
  // scaled by the same factor the top mode grows.
  const auto run = [](const double fraction, const int n_steps) {
    BondedLattice block(hcp_block(5, 3), 0.3);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < block.particles.size(); ++i)
      {
        block.particles.velocity[i]         = 1.0e-4 * Vec3(u(random), u(random), u(random));
        block.particles.angular_velocity[i] = 1.0e-4 / radius * Vec3(u(random), u(random), u(random));
      }
    const TimeStepLimits limits = compute_time_step_limits(block.particles, ice_table, &block.bonds, {}, 1.0);
    const double initial = block.energy();
    double       largest = initial, last = initial;
    for (int n = 0; n < n_steps && largest < 1e6 * initial; ++n)
      {
        block.step(fraction * limits.bond);
        last    = block.energy();
        largest = std::max(largest, last);
      }
    return std::pair{largest / initial, last / initial};
  };
  const auto [largest, last] = run(0.95, 2000);
  EXPECT_LT(largest, 1.0 + 1e-9);
  EXPECT_LT(last, 0.2);
  EXPECT_GE(run(1.5, 300).first, 1e6);
  RecordProperty("energy_left_at_0.95", std::to_string(last));
}
