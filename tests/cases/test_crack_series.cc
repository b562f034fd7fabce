// The crack series (cases/monitors/crack_series.h): a bond that breaks appears in cracks.csv with
// the time, place and mode of its failure, and in summary.json's counts. Oracle: oracles.md,
// Parallel bond: one bond breaks in pure tension at F_n = sigma_max A, in pure shear at
// |F_s| = tau_max A. Two spheres, one held still and one moved at a constant speed (both
// prescribed, so that nothing else moves), load their bond at a known rate: F_n = E A v t / L
// pulled apart, |F_s| = G A v t / L sheared, so the bond breaks at t = sigma_max L / (E v) or
// tau_max L / (G v).
#include "cases/monitors/crack_series.h"

#include "tests/cases/csv_rows.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

using namespace floe;

namespace
{
  constexpr double radius   = 0.01;   // R [m]; the bond's length L = 2 R
  constexpr double density  = 900.0;  // [kg/m^3]
  constexpr double youngs   = 1.0e8;  // E of the spheres and the bond [Pa]
  constexpr double poisson  = 0.3;    // nu [-]
  constexpr double strength = 33.0e3; // sigma_max of the tension case, tau_max of the shear case [Pa]
  constexpr double speed    = 0.01;   // v [m/s]
  constexpr double dt       = 1.0e-6; // [s], far below the bond's 2 / omega = 7e-5 s

  /// What one run of the two spheres left behind.
  struct CrackRun
  {
    std::vector<std::vector<std::string>> rows; ///< cracks.csv, header first, split at commas
    dem::BrokenBond                        crack;
    nlohmann::ordered_json                 summary;
    std::size_t                            n_frames = 0;
  };

  /// The bond between sphere 0 (held at the origin) and sphere 1 (at x = 2 R, moving at
  /// @p velocity) until @p end_time [s], with the crack series sampling every step; the bond's
  /// strength in tension and in shear from @p tensile and @p shear [Pa].
  CrackRun
  run(const dem::Vec3 &velocity, const double tensile, const double shear, const double end_time)
  {
    dem::ParticleStore particles;
    particles.add(dem::Vec3::Zero(), radius, density, 0);
    particles.add(dem::Vec3(2.0 * radius, 0.0, 0.0), radius, density, 0, velocity);
    particles.motion.assign(2, dem::Motion::prescribed);
    dem::SystemParameters parameters;
    parameters.gravity   = dem::Vec3::Zero();
    parameters.time_step = dt;
    cases::Simulation simulation;
    simulation.system = std::make_unique<dem::System>(
      std::move(particles),
      dem::MaterialTable({dem::Material{"ice", youngs, poisson, density}}, {0.1, 0.3, 0.0}), parameters);
    dem::ParallelBondParameters bond;
    bond.youngs_modulus   = youngs;
    bond.poisson_ratio    = poisson;
    bond.tensile_strength = tensile;
    bond.shear_strength   = shear;
    simulation.system->add_bonds(bond);
    simulation.system->initialize();

    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                         ("floe_test_cracks_" + std::to_string(getpid()));
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    CrackRun result;
    {
      cases::CrackSeries cracks(simulation, folder, 1.0e-4, 5.0e-4);
      cracks.start();
      while (simulation.system->time() < end_time)
        {
          simulation.system->step();
          cracks.sample();
        }
      cracks.finish(result.summary);
    }
    result.rows = test::csv_rows(folder / "cracks.csv");
    if (!simulation.system->broken_bonds().empty())
      result.crack = simulation.system->broken_bonds().front();
    std::ifstream pvd(folder / "cracks.pvd");
    for (std::string line; std::getline(pvd, line);)
      result.n_frames += line.find("<DataSet") != std::string::npos;
    std::filesystem::remove_all(folder);
    return result;
  }

  /// Checks the one row of @p r against the crack the System recorded and the expected @p mode
  /// and failure time @p expected_time [s], within @p time_tolerance [s].
  void
  expect_one_crack(const CrackRun &r, const std::string &mode, const double expected_time,
                   const double time_tolerance)
  {
    ASSERT_EQ(r.rows.size(), 2u) << "a header and one crack";
    EXPECT_EQ(r.rows[0],
              (std::vector<std::string>{"t_s", "x_m", "y_m", "z_m", "mode", "particle_a", "particle_b"}));
    const std::vector<std::string> &row = r.rows[1];
    ASSERT_EQ(row.size(), 7u);
    // The row is the System's record, printed to read back bit for bit (17 digits).
    EXPECT_EQ(std::strtod(row[0].c_str(), nullptr), r.crack.time);
    EXPECT_EQ(std::strtod(row[1].c_str(), nullptr), r.crack.position.x());
    EXPECT_EQ(std::strtod(row[2].c_str(), nullptr), r.crack.position.y());
    EXPECT_EQ(std::strtod(row[3].c_str(), nullptr), r.crack.position.z());
    EXPECT_EQ(row[4], mode);
    EXPECT_EQ(row[5], "0");
    EXPECT_EQ(row[6], "1");
    // Oracle: oracles.md, Parallel bond (see the file comment). The bond breaks in the first step
    // at or after the closed-form time, so within one step of it, plus time_tolerance.
    EXPECT_NEAR(r.crack.time, expected_time, dt + time_tolerance);
    EXPECT_EQ(r.summary["cracks"]["tension"], mode == "tension" ? 1 : 0);
    EXPECT_EQ(r.summary["cracks"]["shear"], mode == "shear" ? 1 : 0);
  }
} // namespace

TEST(CrackSeries, BondPulledApartIsOneTensionCrackAtItsTimeAndCentre)
{
  const double length        = 2.0 * radius;
  const double expected_time = strength * length / (youngs * speed);
  const double end_time      = 1.5 * expected_time;
  const CrackRun r = run(dem::Vec3(speed, 0.0, 0.0), strength, 1.0e3 * strength, end_time);
  // F_n = E A v t / L is exact for the stretch of a straight pull: only rounding, 1e-9 of t.
  expect_one_crack(r, "tension", expected_time, 1.0e-9 * expected_time);
  // The bond's centre, halfway between the spheres at the time it broke (to rounding).
  EXPECT_NEAR(r.crack.position.x(), 0.5 * (length + speed * r.crack.time), 1.0e-12);
  EXPECT_EQ(r.crack.position.y(), 0.0);
  // Frames at t = 0 and every 5e-4 s up to the end time.
  EXPECT_EQ(r.n_frames, 1 + static_cast<std::size_t>(end_time / 5.0e-4 + 1e-9));
}

TEST(CrackSeries, BondShearedIsOneShearCrackAtItsTime)
{
  const double length        = 2.0 * radius;
  const double shear_modulus = youngs / (2.0 * (1.0 + poisson));
  const double expected_time = strength * length / (shear_modulus * speed);
  const CrackRun r = run(dem::Vec3(0.0, speed, 0.0), 1.0e3 * strength, strength, 1.5 * expected_time);
  // The shear displacement is v t only to first order in the bond's tilt theta = v t / L
  // (8.6e-4 rad at failure): the tilt shortens it by theta^2 / 2, 4e-7 of t; 1e-6 of t covers it.
  expect_one_crack(r, "shear", expected_time, 1.0e-6 * expected_time);
}

TEST(CrackSeries, AnIntactBondLeavesOnlyTheHeader)
{
  const CrackRun r = run(dem::Vec3(0.0, 0.0, 0.0), strength, strength, 1.0e-3);
  EXPECT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.summary["cracks"]["tension"], 0);
  EXPECT_EQ(r.summary["cracks"]["shear"], 0);
}
