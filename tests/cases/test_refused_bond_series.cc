// The refused-bond series (cases/monitors/refused_bond_series.h): each pair the System was asked to
// bond and refused is a row of refused_bonds.csv holding the System's record to the bit, its reason
// in words (apart, overlapping, missing) and nan where a particle is not there; and a series resumed
// from its checkpoint state cuts the file back to the rows it had counted and goes on, so that
// every pair is written once. Two bonded spheres at rest take two batches, whose pairs are set up
// to be bonded, apart, overlapping and missing.
#include "cases/monitors/refused_bond_series.h"

#include "tests/cases/csv_rows.h"

#include <gtest/gtest.h>

#include <cmath>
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
  constexpr double radius  = 0.01;  // R [m]
  constexpr double density = 900.0; // [kg/m^3]

  /// Spheres 0 and 1 bonded along x, touching, at rest, without gravity.
  cases::Simulation
  two_bonded_spheres()
  {
    dem::ParticleStore particles;
    particles.add(dem::Vec3::Zero(), radius, density, 0);
    particles.add(dem::Vec3(2.0 * radius, 0.0, 0.0), radius, density, 0);
    dem::SystemParameters parameters;
    parameters.gravity   = dem::Vec3::Zero();
    parameters.time_step = 1.0e-6;
    cases::Simulation simulation;
    simulation.system = std::make_unique<dem::System>(
      std::move(particles), dem::MaterialTable({dem::Material{"ice", 1.0e8, 0.3, density}}, {0.1, 0.3, 0.0}),
      parameters);
    simulation.system->add_bonds(dem::ParallelBondParameters{});
    simulation.system->initialize();
    return simulation;
  }

  dem::ParticleStore
  batch_of(const std::vector<dem::Vec3> &positions)
  {
    dem::ParticleStore batch;
    for (const dem::Vec3 &x : positions)
      batch.add(x, radius, density, 0);
    return batch;
  }
} // namespace

TEST(RefusedBondSeries, EachRefusedPairIsARowOnceThroughARestart)
{
  cases::Simulation simulation = two_bonded_spheres();
  dem::System      &system     = *simulation.system;
  const std::filesystem::path folder =
    std::filesystem::temp_directory_path() / ("floe_test_refused_" + std::to_string(getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  nlohmann::ordered_json summary;

  // The first batch (ids 2, 3, 4): 2 touches sphere 1 (bonded) and lies 4 R from sphere 0
  // (apart: distance / 2 R - 1 = 1); 3 and 4, far off, overlap each other by 5 % of the radii
  // (a batch's own particles are not checked for place); 9 is no particle (missing).
  cases::RefusedBondSeries series(simulation, folder, 1.0);
  series.start();
  system.add_particles(batch_of({dem::Vec3(4.0 * radius, 0.0, 0.0), dem::Vec3(0.0, 10.0 * radius, 0.0),
                                 dem::Vec3(1.9 * radius, 10.0 * radius, 0.0)}),
                       {{1, 2}, {0, 2}, {3, 4}, {2, 9}});
  ASSERT_EQ(system.n_bonds_refused(), 3u);
  series.finish(summary);
  std::stringstream checkpoint;
  {
    dem::StateArchive archive = dem::StateArchive::writer(checkpoint);
    archive.section("series", [&] { series.archive_state(archive); });
  }
  // After the checkpoint: three steps, a second batch (id 5, far from all) and its one pair,
  // written by the first series, which the restarted one must cut and write again, once.
  for (int n = 0; n < 3; ++n)
    system.step();
  system.add_particles(batch_of({dem::Vec3(0.0, -10.0 * radius, 0.0)}), {{0, 5}});
  series.finish(summary);
  ASSERT_EQ(test::csv_rows(folder / "refused_bonds.csv").size(), 5u);

  cases::RefusedBondSeries restarted(simulation, folder, 1.0);
  {
    dem::StateArchive archive = dem::StateArchive::reader(checkpoint);
    archive.section("series", [&] { restarted.archive_state(archive); });
  }
  EXPECT_EQ(test::csv_rows(folder / "refused_bonds.csv").size(), 4u) << "cut back to the checkpoint's three rows";
  restarted.finish(summary);
  const std::vector<std::vector<std::string>> rows = test::csv_rows(folder / "refused_bonds.csv");
  std::filesystem::remove_all(folder);

  ASSERT_EQ(rows.size(), 5u) << "a header and the four pairs refused, each once";
  EXPECT_EQ(rows[0], (std::vector<std::string>{"t_s", "x_m", "y_m", "z_m", "particle_a", "particle_b", "gap_strain",
                                               "reason"}));
  const std::vector<dem::RefusedBond> &record = system.refused_bonds();
  ASSERT_EQ(record.size(), 4u);
  const std::vector<std::string> reasons{"apart", "overlapping", "missing", "apart"};
  for (std::size_t k = 0; k < record.size(); ++k)
    {
      const std::vector<std::string> &row = rows[k + 1];
      ASSERT_EQ(row.size(), 8u) << k;
      const dem::RefusedBond &r = record[k];
      EXPECT_EQ(std::strtod(row[0].c_str(), nullptr), r.time) << k;
      EXPECT_EQ(std::strtod(row[1].c_str(), nullptr), r.position.x()) << k;
      EXPECT_EQ(std::strtod(row[2].c_str(), nullptr), r.position.y()) << k;
      EXPECT_EQ(std::strtod(row[4].c_str(), nullptr), r.particle_id_a) << k;
      EXPECT_EQ(std::strtod(row[5].c_str(), nullptr), r.particle_id_b) << k;
      EXPECT_EQ(row[7], reasons[k]) << k;
    }
  // The pairs' geometry, from the set-up above.
  EXPECT_NEAR(std::strtod(rows[1][6].c_str(), nullptr), 1.0, 1e-12);
  EXPECT_NEAR(std::strtod(rows[1][1].c_str(), nullptr), 2.0 * radius, 1e-15); // midway from 0 to 4 R
  EXPECT_NEAR(std::strtod(rows[2][6].c_str(), nullptr), -0.05, 1e-12);
  EXPECT_EQ(rows[3][6], "nan");
  EXPECT_EQ(std::strtod(rows[3][1].c_str(), nullptr), 4.0 * radius); // where particle 2 is
  EXPECT_EQ(record[0].time, 0.0);
  EXPECT_EQ(record[3].time, 3 * system.time_step());
}
