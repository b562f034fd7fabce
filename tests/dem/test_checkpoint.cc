// Checkpoint and restart of the DEM state (dem/checkpoint.h): a run interrupted, saved, loaded
// into a freshly built system and continued ends bit for bit where the uninterrupted run ends;
// a checkpoint of another scene, or one that is no checkpoint, is refused with a clear message.
#include "dem/input_error.h"
#include "dem/system.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using namespace floe::dem;

namespace
{
  constexpr double radius  = 0.00615;
  constexpr double density = 900.0;
  constexpr double speed   = 1.5; ///< of the blocks towards the plate [m/s]

  const Material              ice{"ice", 1.0e8, 0.3, density};
  const Material              steel{"steel", 2.0e11, 0.3, 7850.0};
  const InteractionProperties interaction{0.3, 0.3, 0.0};

  /// A vertical plate of 2 n^2 triangles in the plane x = @p x, over y, z in [-0.05, 0.15] m.
  TriangleMeshWallParameters
  plate(const double x, const int n)
  {
    TriangleMeshWallParameters p;
    p.name = "plate";
    const double h = 0.2 / n;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        p.vertices.emplace_back(x, i * h - 0.05, j * h - 0.05);
    p.triangles = test_helpers::grid_triangles(n);
    p.material    = steel;
    p.interaction = interaction;
    return p;
  }

  /// Two weakly bonded nx x 4 x 2 blocks side by side, resting on a floor and sliding obliquely
  /// into a plate of 2 n^2 triangles, the second 1.5 mm behind the first. The first hits the
  /// plate and breaks (about steps 55 to 160) before the second does (about steps 215 to 330);
  /// the small skin makes rebuilds come every few steps.
  System
  scene(const int nx, const int n = 16)
  {
    constexpr double lag = 1.5e-3; // [m]
    ParticleStore    p;
    for (int block = 0; block < 2; ++block)
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < 4; ++j)
          for (int k = 0; k < 2; ++k)
            p.add(Vec3(2 * i * radius - block * lag, (2 * j + 9 * block) * radius,
                       (2 * k + 1) * radius),
                  radius, density, 0, Vec3(speed, 0.2 * speed, 0.0));
    SystemParameters parameters;
    parameters.skin      = 0.02 * radius;
    parameters.time_step = 6.0e-6; // [s]; the step numbers above are counted in this step
    System system(std::move(p), MaterialTable({ice}, interaction), parameters);
    ParallelBondParameters bonds;
    bonds.tensile_strength = bonds.shear_strength = 2.0e4;
    system.add_bonds(bonds);
    PlaneWallParameters floor;
    floor.material    = steel;
    floor.interaction = interaction;
    system.add_wall(PlaneWall(floor));
    system.add_wall(TriangleMeshWall(plate((2 * nx - 1) * radius + 0.5e-3, n)));
    system.initialize();
    return system;
  }

  Vec3
  wall_force(const System &system, const std::size_t w)
  {
    return std::visit([](const auto &wall) { return wall.total_force(); }, system.walls()[w]);
  }

  /// Runs @p steps steps; returns the sum over them of |force on the plate| [N].
  double
  run(System &system, const int steps)
  {
    double plate_force = 0.0;
    for (int n = 0; n < steps; ++n)
      {
        system.step();
        plate_force += wall_force(system, 1).norm();
      }
    return plate_force;
  }

  /// The message of the InputError that loading @p checkpoint into @p system throws.
  std::string
  load_error(System &system, const std::string &checkpoint)
  {
    std::istringstream in(checkpoint);
    try
      {
        system.load_state(in);
      }
    catch (const InputError &error)
      {
        return error.what();
      }
    return "no InputError";
  }

  std::string
  checkpoint_of(const System &system)
  {
    std::ostringstream out;
    system.save_state(out);
    return out.str();
  }
} // namespace

TEST(Checkpoint, RestartedRunEndsBitForBitWhereTheUninterruptedOneEnds)
{
  // k falls while the second block presses on the plate, between the two blocks' failures.
  constexpr int n_steps = 500, k = 260;
  System            uninterrupted = scene(6);
  const double      plate_before  = run(uninterrupted, k);
  const std::size_t rebuilds_at_k = uninterrupted.n_rebuilds();
  const std::size_t broken_at_k   = uninterrupted.broken_bonds().size();
  const double      plate_after   = run(uninterrupted, n_steps - k);

  System first = scene(6);
  run(first, k);
  std::stringstream checkpoint;
  first.save_state(checkpoint);
  System restarted = scene(6);
  restarted.load_state(checkpoint);
  const double plate_after_restart = run(restarted, n_steps - k);

  // The interruption falls amid the action: rebuilds, bond failures and plate contacts on
  // both sides of it.
  const System &a = uninterrupted, &b = restarted;
  EXPECT_GT(rebuilds_at_k, 10u);
  EXPECT_GT(a.n_rebuilds(), rebuilds_at_k + 10);
  EXPECT_GT(broken_at_k, 0u);
  EXPECT_GT(a.broken_bonds().size(), broken_at_k);
  EXPECT_GT(a.bonds().size(), 0u);
  EXPECT_GT(plate_before, 0.0);
  EXPECT_GT(plate_after, 0.0);

  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.n_steps(), b.n_steps());
  EXPECT_EQ(a.n_rebuilds(), b.n_rebuilds());
  const ParticleStore &pa = a.particles(), &pb = b.particles();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i)
    {
      ASSERT_EQ(pa.id[i], pb.id[i]) << "slot " << i;
      for (int d = 0; d < 3; ++d)
        {
          EXPECT_EQ(pa.position[i][d], pb.position[i][d]) << "slot " << i;
          EXPECT_EQ(pa.velocity[i][d], pb.velocity[i][d]) << "slot " << i;
          EXPECT_EQ(pa.angular_velocity[i][d], pb.angular_velocity[i][d]) << "slot " << i;
        }
      EXPECT_EQ(pa.n_broken_bonds[i], pb.n_broken_bonds[i]) << "slot " << i;
    }
  ASSERT_EQ(a.bonds().size(), b.bonds().size());
  for (std::size_t n = 0; n < a.bonds().size(); ++n)
    {
      EXPECT_EQ(a.bonds().first[n], b.bonds().first[n]) << "bond " << n;
      EXPECT_EQ(a.bonds().second[n], b.bonds().second[n]) << "bond " << n;
      EXPECT_EQ(a.bonds().state[n], b.bonds().state[n]) << "bond " << n;
      EXPECT_EQ(a.bonds().twisting_moment[n], b.bonds().twisting_moment[n]) << "bond " << n;
      for (int d = 0; d < 3; ++d)
        {
          EXPECT_EQ(a.bonds().shear_force_on_second[n][d], b.bonds().shear_force_on_second[n][d]);
          EXPECT_EQ(a.bonds().bending_moment_on_second[n][d],
                    b.bonds().bending_moment_on_second[n][d]);
        }
    }
  ASSERT_EQ(a.broken_bonds().size(), b.broken_bonds().size());
  for (std::size_t n = 0; n < a.broken_bonds().size(); ++n)
    {
      EXPECT_EQ(a.broken_bonds()[n].particle_id_a, b.broken_bonds()[n].particle_id_a);
      EXPECT_EQ(a.broken_bonds()[n].particle_id_b, b.broken_bonds()[n].particle_id_b);
      EXPECT_EQ(a.broken_bonds()[n].time, b.broken_bonds()[n].time);
    }
  for (std::size_t w = 0; w < a.walls().size(); ++w)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(wall_force(a, w)[d], wall_force(b, w)[d]) << "wall " << w;
  EXPECT_GT(wall_force(a, 0).norm(), 0.0); // the floor carries the blocks
  EXPECT_EQ(plate_after, plate_after_restart);
}

TEST(Checkpoint, CheckpointOfAnotherSceneIsRefused)
{
  System small = scene(5);
  run(small, 10);
  System large = scene(6);
  EXPECT_EQ(load_error(large, checkpoint_of(small)),
            "the checkpoint is of another scene: the number of particles at the start is 80 in the "
            "checkpoint, 96 in this scene");
  // Nothing changed: the system still takes its own kind of checkpoint.
  EXPECT_EQ(large.n_steps(), 0u);
  const std::string own = checkpoint_of(large);
  EXPECT_EQ(load_error(large, own), "no InputError");

  System coarse_plate = scene(6, 8);
  EXPECT_EQ(load_error(coarse_plate, own),
            "the checkpoint is of another scene: the number of vertices of wall 1 ('plate') is "
            "289 in the checkpoint, 81 in this scene");
}

TEST(Checkpoint, OtherFilesAreRefused)
{
  System system = scene(5);
  EXPECT_EQ(load_error(system, "particles.csv"),
            "not a floe DEM checkpoint (the file does not begin with its magic bytes)");
  const std::string checkpoint = checkpoint_of(system);
  EXPECT_NE(load_error(system, checkpoint.substr(0, checkpoint.size() / 2)).find("ends early"),
            std::string::npos);
}
