// The DEM system as a whole: conservation laws (oracles.md, Parallel bond), the contact search
// against brute force, independence of the thread count, refusal of bad scenes, and what an
// unstable run names.
#include "dem/input_error.h"
#include "dem/system.h"
#include "dem/wall/plane_wall.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

using namespace floe::dem;

namespace
{
  constexpr double radius  = 0.00615;
  constexpr double density = 900.0;

  const Material ice{"ice", 1.0e8, 0.3, density};

  /// A simple-cubic block of touching spheres with small random velocities and spins.
  ParticleStore
  block(const int nx, const int ny, const int nz, const double speed, const unsigned seed = 3)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleStore p;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j)
        for (int k = 0; k < nz; ++k)
          {
            const std::size_t s = p.add(Vec3(i, j, k) * 2 * radius, radius, density, 0,
                                        Vec3(u(random), u(random), u(random)) * speed);
            p.angular_velocity[s] = Vec3(u(random), u(random), u(random)) * speed / radius;
          }
    return p;
  }

  System
  bonded_block(ParticleStore p, const double dt, const double restitution = 1.0, const double friction = 0.0)
  {
    SystemParameters parameters;
    parameters.gravity   = Vec3::Zero();
    parameters.time_step = dt;
    System system(std::move(p), MaterialTable({ice}, {restitution, friction, 0.0}), parameters);
    ParallelBondParameters bonds;
    bonds.tensile_strength = bonds.shear_strength = 1.0e9; // intact throughout
    system.add_bonds(bonds);
    system.initialize();
    return system;
  }

  /// Largest relative energy error over @p steps.
  double
  energy_error(System &system, const int steps)
  {
    const double initial = system.energy().total();
    double worst = 0.0;
    for (int n = 0; n < steps; ++n)
      {
        system.step();
        worst = std::max(worst, std::abs(system.energy().total() - initial) / initial);
      }
    return worst;
  }

  Vec3
  linear_momentum(const ParticleStore &p)
  {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
      sum += p.mass[i] * p.velocity[i];
    return sum;
  }

  Vec3
  angular_momentum(const ParticleStore &p)
  {
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
      sum += p.mass[i] * p.position[i].cross(p.velocity[i]) +
             p.angular_velocity[i] / p.inverse_inertia[i];
    return sum;
  }
} // namespace

TEST(System, UndampedBondedLatticeConservesEnergyToSecondOrder)
{
  // oracles.md Parallel bond: an undamped intact lattice conserves kinetic + bond strain (+ Hertz
  // normal) energy to the integrator's order. Velocity Verlet: the error is O(dt^2), so halving
  // the step must cut it by about 4 (3.5 to 4.5 allows for the non-smooth Hertz onset). Its size
  // is that of the Verlet energy fluctuation of the stiffest mode, (omega dt)^2 / 8 with
  // omega ~ 1.4e5 rad/s here: about 1e-2 at this step (measured 3.4e-3).
  const double dt = 2.0e-6, time = 4.0e-3;
  System coarse = bonded_block(block(4, 4, 3, 1.0e-3), dt);
  System fine   = bonded_block(block(4, 4, 3, 1.0e-3), 0.5 * dt);
  ASSERT_GT(coarse.bonds().size(), 100u);
  const double coarse_error = energy_error(coarse, time / dt);
  const double fine_error   = energy_error(fine, 2 * time / dt);
  EXPECT_LT(coarse_error, 1e-2);
  EXPECT_GT(coarse_error / fine_error, 3.5);
  EXPECT_LT(coarse_error / fine_error, 4.5);
}

TEST(System, MomentumIsConservedWithoutExternalForces)
{
  // Newton's third law in every pair force and bond: linear and angular momentum are conserved
  // to rounding (relative to the sum of |m v|) with contact damping and friction on.
  System system = bonded_block(block(4, 4, 3, 1.0e-2), 2.0e-6, 0.1, 0.3);
  const Vec3 p0 = linear_momentum(system.particles()), l0 = angular_momentum(system.particles());
  double scale_p = 0.0, scale_l = 0.0;
  for (std::size_t i = 0; i < system.particles().size(); ++i)
    {
      const ParticleStore &p = system.particles();
      scale_p += p.mass[i] * p.velocity[i].norm();
      scale_l += p.mass[i] * p.position[i].norm() * p.velocity[i].norm() +
                 p.angular_velocity[i].norm() / p.inverse_inertia[i];
    }
  for (int n = 0; n < 2000; ++n)
    system.step();
  EXPECT_LT((linear_momentum(system.particles()) - p0).norm(), 1e-12 * scale_p);
  EXPECT_LT((angular_momentum(system.particles()) - l0).norm(), 1e-10 * scale_l);
}

TEST(System, ResultDoesNotDependOnTheThreadCount)
{
  // The slab colouring fixes the order of every sum: 1 and 2 threads give identical bits.
  const auto run = [](const int threads) {
    omp_set_num_threads(threads);
    System system = bonded_block(block(24, 20, 10, 5.0e-2), 2.0e-6, 0.1, 0.3);
    for (int n = 0; n < 30; ++n)
      system.step();
    return system.particles().position;
  };
  const std::vector<Vec3> one = run(1), two = run(2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i)
    ASSERT_EQ(one[i], two[i]) << "slot " << i;
}

TEST(System, NeighbourListHoldsEveryCloseUnbondedPair)
{
  // Every pair closer than R_i + R_j + skin is in the list exactly once (brute force check),
  // for a random polydisperse cloud.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.0, 0.2), r(0.002, 0.006);
  ParticleStore p;
  for (int k = 0; k < 2000; ++k)
    p.add(Vec3(u(random), u(random), 0.5 * u(random)), r(random), density, 0);
  SystemParameters parameters;
  parameters.gravity = Vec3::Zero();
  parameters.skin    = 0.001;
  System system(std::move(p), MaterialTable({ice}, {0.1, 0.3, 0.0}), parameters);
  system.initialize();
  const ParticleStore &q = system.particles();
  const NeighbourList &list = system.neighbour_list();
  std::size_t expected = 0;
  for (std::uint32_t i = 0; i < q.size(); ++i)
    for (std::uint32_t j = i + 1; j < q.size(); ++j)
      if ((q.position[j] - q.position[i]).norm() < q.radius[i] + q.radius[j] + parameters.skin)
        {
          ++expected;
          int found = 0;
          for (std::uint32_t k = list.pair_begin[i]; k < list.pair_begin[i + 1]; ++k)
            found += list.partner[k] == j;
          ASSERT_EQ(found, 1) << "pair " << i << ", " << j;
        }
  EXPECT_EQ(list.n_pairs(), expected);
}

TEST(System, RefusesAnEmptySceneAndAnUnsafeTimeStep)
{
  System empty(ParticleStore(), MaterialTable({ice}, {0.1, 0.3, 0.0}), SystemParameters());
  EXPECT_THROW(empty.initialize(), InputError);

  SystemParameters parameters;
  parameters.time_step = 1.0e-3; // far above 0.2 dt_R = 2e-5 s for these spheres
  System unsafe(block(2, 2, 2, 0.0), MaterialTable({ice}, {0.1, 0.3, 0.0}), parameters);
  try
    {
      unsafe.initialize();
      FAIL() << "a time step above the bound was accepted";
    }
  catch (const InputError &e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find("time_step"), std::string::npos) << message;
      EXPECT_NE(message.find("Rayleigh"), std::string::npos) << message;
    }
}

TEST(System, SphereThrownOnARoughFloorSlidesAtMuGThenRolls)
{
  // A sphere set down sliding at v0 on a floor with friction mu: while it slips its speed falls
  // at mu g and its spin grows at 5 mu g / (2 R); it rolls without slipping from t = 2 v0 / (7 mu g),
  // at 5/7 v0 (a solid sphere), and then keeps that speed.
  const double radius = 0.01, v0 = 0.5, mu = 0.3, g = 9.81;
  const Material ice{"ice", 1.0e8, 0.3, 900.0};
  ParticleStore particles;
  // Resting on the floor at its equilibrium overlap (a few micrometres), so that it does not bounce.
  const double weight = 900.0 * 4.0 / 3.0 * M_PI * std::pow(radius, 3) * g;
  const double y_star = 1.0 / ((1.0 - 0.09) / 1.0e8 + (1.0 - 0.09) / 2.0e11);
  const double overlap = std::pow(weight / (4.0 / 3.0 * y_star * std::sqrt(radius)), 2.0 / 3.0);
  particles.add(Vec3(0.0, 0.0, radius - overlap), radius, 900.0, 0);
  particles.velocity[0] = Vec3(v0, 0.0, 0.0);
  SystemParameters parameters;
  parameters.time_step = 2e-6;
  System system(std::move(particles), MaterialTable({ice}, {0.1, mu, 0.0}), parameters);
  PlaneWallParameters floor;
  floor.interaction = {0.1, mu, 0.0};
  system.add_wall(PlaneWall(floor));
  system.initialize();
  const double slip_time = 2.0 * v0 / (7.0 * mu * g);
  while (system.time() < 0.5 * slip_time)
    system.step();
  // Oracle: oracles.md Contact, a sliding sphere decelerates at mu g. While it slips the
  // tangential force sits on the cap, mu F_n, at every step from the first (spring and dashpot
  // together reach it at once), and F_n = m g at the static overlap, so the speed falls by
  // mu g dt a step to rounding: 1e-12 of v0 over the 12,000 steps. 1e-9 of v0 is far below one
  // step's deceleration (1.2e-5 of v0), which a step of sticking would miss.
  EXPECT_NEAR(system.particles().velocity[0].x(), v0 - mu * g * system.time(), 1.0e-9 * v0);
  while (system.time() < 1.5 * slip_time)
    system.step();
  EXPECT_NEAR(system.particles().velocity[0].x(), 5.0 / 7.0 * v0, 0.01 * v0);
  // Rolling: the contact point is at rest, v = omega R.
  EXPECT_NEAR(system.particles().angular_velocity[0].y() * radius, system.particles().velocity[0].x(), 0.01 * v0);
}

TEST(System, APrescribedParticleKeepsItsVelocityAPushedOneOnlyItsDrift)
{
  // Three spheres far apart under gravity and a load along +x: the free one accelerates in x and
  // z, the prescribed one keeps its velocity, the pushed one its x velocity while it falls freely.
  // Velocity Verlet is exact for constant forces: v and x to rounding.
  ParticleStore p;
  const Vec3    drift(0.2, 0.0, 0.0);
  for (int k = 0; k < 3; ++k)
    p.add(Vec3(k * 10 * radius, 0.0, 0.0), radius, density, 0, drift);
  p.motion[1] = Motion::prescribed;
  p.motion[2] = Motion::pushed;
  SystemParameters parameters;
  parameters.time_step = 1e-5;
  System system(std::move(p), MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
  const Vec3 load(1e-3, 0.0, 0.0);
  for (std::uint32_t id = 0; id < 3; ++id)
    system.add_point_load(id, load);
  system.initialize();
  const int steps = 1000;
  for (int n = 0; n < steps; ++n)
    system.step();
  const double t = steps * parameters.time_step, g = 9.81;
  const ParticleStore &q = system.particles();
  const double ax = load.x() / q.mass[system.slot_of(0)];
  const auto   velocity = [&](const std::uint32_t id) { return q.velocity[system.slot_of(id)]; };
  const auto   position = [&](const std::uint32_t id) { return q.position[system.slot_of(id)]; };
  EXPECT_NEAR(velocity(0).x(), 0.2 + ax * t, 1e-12);
  EXPECT_NEAR(velocity(0).z(), -g * t, 1e-12);
  EXPECT_EQ(velocity(1), drift);
  EXPECT_NEAR(position(1).z(), 0.0, 1e-15);
  EXPECT_EQ(velocity(2).x(), drift.x());
  EXPECT_NEAR(velocity(2).z(), -g * t, 1e-12);
  EXPECT_NEAR(position(2).x(), 20 * radius + 0.2 * t, 1e-12);
  EXPECT_NEAR(position(2).z(), -0.5 * g * t * t, 1e-12);
}

TEST(System, AParticleBehindAPlateIsPushedByItButNeverPulled)
{
  // Three spheres far apart, no gravity, each behind its plate moving at 0.2 m/s and starting
  // on it at its speed. Pressed back by a load -F, the first moves with its plate, exactly; pulled
  // by +F, the second leaves it, as a free sphere does (x = x0 + v t + a t^2 / 2, velocity Verlet
  // exact to rounding). The third is pulled for T and then pressed back: it comes back to its plate
  // after (1 + sqrt 2) T more (the gap a T^2 / 2 + a T s - a s^2 / 2 closes), never goes behind it,
  // and moves with it from then on. A checkpoint taken while it is ahead holds the plates: the run
  // restarted from it, its plates' speed not set again, ends where the uninterrupted one does.
  const double plate_speed = 0.2, dt = 1e-5;
  const auto   make_system = [&] {
    ParticleStore p;
    for (int k = 0; k < 3; ++k)
      {
        p.add(Vec3(0.0, k * 10 * radius, 0.0), radius, density, 0, Vec3(plate_speed, 0.0, 0.0));
        p.drive(k, Motion::plate);
      }
    SystemParameters parameters;
    parameters.time_step = dt;
    parameters.gravity   = Vec3::Zero();
    System system(std::move(p), MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
    const Vec3 load(1e-3, 0.0, 0.0);
    system.add_point_load(0, -load);
    system.add_point_load(1, load);
    system.add_point_load(2, load);
    system.initialize();
    system.set_plate_speed(plate_speed);
    return system;
  };
  System       system = make_system();
  const double a      = 1e-3 * system.particles().inverse_mass[0];
  const int    pull_steps = 400;
  const double T = pull_steps * dt, back_at = T * (2.0 + std::sqrt(2.0));
  const auto   x = [&](const System &s, const std::uint32_t id) { return s.particles().position[s.slot_of(id)].x(); };
  const auto   v = [&](const System &s, const std::uint32_t id) { return s.particles().velocity[s.slot_of(id)].x(); };
  double       furthest_behind = 0.0;
  std::string  checkpoint;
  for (int n = 1; system.time() < back_at + 200 * dt; ++n)
    {
      system.step();
      const double t = system.time(), plate = plate_speed * t;
      ASSERT_NEAR(x(system, 0), plate, 1e-15);
      ASSERT_EQ(v(system, 0), plate_speed);
      ASSERT_NEAR(x(system, 1), plate + 0.5 * a * t * t, 1e-13);
      ASSERT_NEAR(v(system, 1), plate_speed + a * t, 1e-12);
      furthest_behind = std::max(furthest_behind, plate - x(system, 2));
      if (n == pull_steps)
        system.add_point_load(2, Vec3(-2e-3, 0.0, 0.0));
      if (n == 2 * pull_steps)
        checkpoint = [&] { std::ostringstream out; system.save_state(out); return out.str(); }();
      // The reversed load acts from half a step after the pull's end (the step's first half kick
      // has the pull's force): the return is within a few steps of back_at.
      if (t < back_at - 5 * dt)
        ASSERT_GT(x(system, 2) - plate, 0.0) << "t = " << t;
      if (t > back_at + 5 * dt)
        {
          ASSERT_NEAR(x(system, 2), plate, 1e-15) << "t = " << t;
          ASSERT_EQ(v(system, 2), plate_speed) << "t = " << t;
        }
    }
  EXPECT_LE(furthest_behind, 1e-15);
  EXPECT_GT(x(system, 1) - plate_speed * system.time(), 1e-6); // the pulled one is well ahead

  System restarted = make_system();
  restarted.set_plate_speed(0.0); // the checkpoint's speed must come back with it
  std::istringstream in(checkpoint);
  restarted.load_state(in);
  while (restarted.n_steps() < system.n_steps())
    restarted.step();
  for (std::uint32_t id = 0; id < 3; ++id)
    {
      EXPECT_EQ(x(restarted, id), x(system, id)) << id;
      EXPECT_EQ(v(restarted, id), v(system, id)) << id;
    }
}

TEST(System, AnAddedParticleIsLeftOutOfTheSheetsPlaceAndReplacesALoosePiece)
{
  // A row of four bonded spheres at rest (ids 0 to 3: the sheet, a piece as large as the batch),
  // a bonded pair far off (ids 4, 5: a loose piece, smaller than the batch) and a bond-less
  // sphere beside sphere 0 (id 6). A batch of four: one 5 % of the radii into sphere 0 (and into
  // sphere 6), one 0.5 % into sphere 0 (within the named-bond limit of touching), one in the place
  // of sphere 4 (not of 5), one far off. The first is left out (its id used up, its pair refused),
  // and sphere 6 stays, nothing having replaced it; sphere 4 leaves, replaced by the third, and 5
  // stays; the second goes in bonded to sphere 0. The pairs named with the first and with sphere
  // 4 are refused as missing a particle, and one of sphere 1 with the far one as apart; the record
  // says which, where and how far. A checkpoint taken then restarts the run.
  const Vec3 loose_piece(0.0, 0.0, 20 * radius), left_out(-0.95 * 2 * radius, 0.0, 0.0);
  const auto make_system = [&] {
    ParticleStore p;
    for (int k = 0; k < 4; ++k)
      p.add(Vec3(2 * k * radius, 0.0, 0.0), radius, density, 0);
    p.add(loose_piece, radius, density, 0);
    p.add(loose_piece + Vec3(2 * radius, 0.0, 0.0), radius, density, 0);
    p.add(left_out + Vec3(0.0, 0.0, -0.95 * 2 * radius), radius, density, 0);
    SystemParameters parameters;
    parameters.time_step = 1e-6;
    parameters.gravity   = Vec3::Zero();
    parameters.domain    = DomainBox{Vec3(-1.0, -1.0, -1.0), Vec3(1.0, 1.0, 1.0)};
    System system(std::move(p), MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
    system.add_bonds(ParallelBondParameters{});
    system.initialize();
    return system;
  };
  System system = make_system();
  ASSERT_EQ(system.bonds().size(), 4u);
  ParticleStore batch;
  batch.add(left_out, radius, density, 0);                                   // id 7
  batch.add(Vec3(0.0, 0.995 * 2 * radius, 0.0), radius, density, 0);         // id 8
  batch.add(loose_piece - Vec3(0.1 * radius, 0.0, 0.0), radius, density, 0); // id 9
  batch.add(Vec3(0.0, -10 * radius, 0.0), radius, density, 0);               // id 10
  system.add_particles(batch, {{0, 7}, {0, 8}, {4, 9}, {1, 10}});
  EXPECT_EQ(system.particles().size(), 9u);
  EXPECT_EQ(system.n_particles_added(), 4u);
  EXPECT_EQ(system.n_particles_left_out(), 1u);
  EXPECT_EQ(system.n_particles_replaced(), 1u);
  EXPECT_EQ(system.particles().next_id(), 11u);
  EXPECT_EQ(system.slot_of(4), invalid_slot);
  EXPECT_EQ(system.slot_of(7), invalid_slot);
  for (const std::uint32_t id : {0u, 1u, 2u, 3u, 5u, 6u, 8u, 9u, 10u})
    ASSERT_NE(system.slot_of(id), invalid_slot) << id;
  EXPECT_EQ(system.particles().position[system.slot_of(9)], loose_piece - Vec3(0.1 * radius, 0.0, 0.0));
  EXPECT_EQ(system.n_bonds_added(), 1u);
  EXPECT_EQ(system.n_bonds_refused(), 3u);
  EXPECT_EQ(system.bonds().size(), 4u); // the sheet's three and the new one; the piece's went with 4
  const std::vector<RefusedBond> &refused = system.refused_bonds();
  ASSERT_EQ(refused.size(), 3u);
  const auto position_of = [&](const std::uint32_t id) { return system.particles().position[system.slot_of(id)]; };
  EXPECT_EQ(refused[0].particle_id_b, 7u);
  EXPECT_TRUE(std::isnan(refused[0].gap_strain));
  EXPECT_EQ(refused[0].position, position_of(0)); // where the particle there is
  EXPECT_EQ(refused[1].particle_id_a, 4u);
  EXPECT_EQ(refused[1].position, position_of(9));
  EXPECT_EQ(refused[2].particle_id_a, 1u);
  EXPECT_EQ(refused[2].particle_id_b, 10u);
  EXPECT_NEAR(refused[2].gap_strain, std::sqrt(1.0 + 25.0) - 1.0, 1e-12); // (2, -10) radii apart
  EXPECT_EQ(refused[2].position, 0.5 * (position_of(1) + position_of(10)));
  for (const RefusedBond &r : refused)
    EXPECT_EQ(r.time, system.time());
  std::stringstream checkpoint;
  system.save_state(checkpoint);
  for (int n = 0; n < 10; ++n)
    system.step(); // and the run goes on with them
  EXPECT_EQ(system.n_dropped_particles(), 0u); // the replaced sphere is not counted as lost
  EXPECT_EQ(system.particles().size() + system.n_dropped_particles() + system.n_particles_left_out() +
              system.n_particles_replaced(),
            7u + system.n_particles_added());

  System restarted = make_system();
  restarted.load_state(checkpoint);
  for (int n = 0; n < 10; ++n)
    restarted.step();
  EXPECT_EQ(restarted.n_particles_replaced(), 1u);
  ASSERT_EQ(restarted.refused_bonds().size(), 3u);
  EXPECT_EQ(restarted.refused_bonds()[2].gap_strain, system.refused_bonds()[2].gap_strain);
  ASSERT_EQ(restarted.particles().size(), system.particles().size());
  for (const std::uint32_t id : {0u, 5u, 6u, 8u, 9u})
    EXPECT_EQ(restarted.particles().position[restarted.slot_of(id)], system.particles().position[system.slot_of(id)])
      << id;
}

TEST(System, WithoutABondModelAnAddedParticleIsLeftOutOfAnyTakenPlace)
{
  // No bonds, so no sphere is a loose piece of a sheet: each is the scene's, and a batch particle
  // 5 % of the radii into one is left out rather than put in its place.
  ParticleStore p;
  p.add(Vec3::Zero(), radius, density, 0);
  SystemParameters parameters;
  parameters.time_step = 1e-6;
  parameters.gravity   = Vec3::Zero();
  System system(std::move(p), MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
  system.initialize();
  ParticleStore batch;
  batch.add(Vec3(0.95 * 2 * radius, 0.0, 0.0), radius, density, 0);
  system.add_particles(batch, {});
  EXPECT_EQ(system.particles().size(), 1u);
  EXPECT_NE(system.slot_of(0), invalid_slot);
  EXPECT_EQ(system.n_particles_left_out(), 1u);
  EXPECT_EQ(system.n_particles_replaced(), 0u);
}

TEST(System, AnUnstableRunNamesItsFirstNonFiniteParticleAndItsBonds)
{
  // The centre of a 3 x 3 x 3 block (id 13) goes non-finite: the run stops at that step, naming
  // it, where it was, and its six bonds, formed touching.
  System system = bonded_block(block(3, 3, 3, 0.0), 1e-7);
  system.particles().velocity[system.slot_of(13)].x() = std::nan("");
  try
    {
      system.step();
      FAIL() << "a non-finite particle went unnoticed";
    }
  catch (const InstabilityError &e)
    {
      const std::string message = e.what();
      EXPECT_NE(message.find("unstable run at step 1,"), std::string::npos) << message;
      EXPECT_NE(message.find("1 particle(s) reached a non-finite position, the first particle 13 (at 0.0123, 0.0123, "
                             "0.0123 m"),
                std::string::npos)
        << message;
      EXPECT_NE(message.find("6 intact bond(s), the shortest formed at 1 of the sum of the radii"), std::string::npos)
        << message;
    }
}

// Particles leaving the domain are counted by the face they cross: six spheres flying apart from
// the box's centre, one towards each face (one of them also drifting sideways, less than it flies
// out), leave through their own faces, and the others stay.
TEST(System, ParticlesLeavingTheDomainAreCountedByTheFaceTheyCross)
{
  ParticleStore p;
  const double  speed = 1.0; // [m/s]
  for (std::size_t face = 0; face < n_box_faces; ++face)
    {
      Vec3 velocity = Vec3::Zero();
      velocity[face / 2] = face % 2 == 0 ? -speed : speed;
      if (face == static_cast<std::size_t>(BoxFace::upper_z))
        velocity.x() = 0.1 * speed;
      p.add(Vec3(0, 0, 0) + velocity.normalized() * 0.05, radius, density, 0, velocity);
    }
  p.add(Vec3(0.0, 0.0, 0.0), radius, density, 0, Vec3::Zero()); // stays at the centre
  SystemParameters parameters;
  parameters.gravity   = Vec3::Zero();
  parameters.time_step = 1.0e-5;
  parameters.domain    = DomainBox{Vec3(-0.1, -0.2, -0.3), Vec3(0.1, 0.2, 0.3)};
  System system(std::move(p), MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
  system.initialize();
  while (system.time() < 0.5)
    system.step();
  system.step(); // one more rebuild check past the last exit
  EXPECT_EQ(system.particles().size(), 1u);
  EXPECT_EQ(system.n_dropped_particles(), n_box_faces);
  for (std::size_t face = 0; face < n_box_faces; ++face)
    {
      EXPECT_EQ(system.n_dropped_through(BoxFace(face)), 1u) << "face " << face;
      // Each as it left: its id, its velocity, and past the face it left through.
      const std::optional<DroppedParticle> &last = system.last_dropped_through(BoxFace(face));
      ASSERT_TRUE(last.has_value()) << "face " << face;
      EXPECT_EQ(last->id, face);
      EXPECT_NEAR(std::abs(last->velocity[face / 2]), speed, 1e-12) << "face " << face;
      const double beyond = face % 2 == 0 ? parameters.domain->lower[face / 2] - last->position[face / 2]
                                          : last->position[face / 2] - parameters.domain->upper[face / 2];
      EXPECT_GT(beyond, 0.0) << "face " << face;
      EXPECT_GT(last->time, 0.0);
    }
  EXPECT_EQ(parameters.domain->face_left(Vec3(0.15, 0.0, 0.36)), BoxFace::upper_z); // 0.06 beyond it, 0.05 beyond +x
  EXPECT_EQ(parameters.domain->face_left(Vec3(-0.25, 0.21, 0.0)), BoxFace::lower_x);
}

// Beside a channel the domain may end sooner: four spheres drift along +x, two in the channel
// (|y - 0.1| <= 0.05) and two beside it. Those beside leave as they pass x = 0.2, those in it at
// the box's end, x = 0.5, all through upper_x; a sphere beyond a side is still counted there.
TEST(System, TheDomainEndsSoonerBesideItsChannel)
{
  DomainBox domain{Vec3(-1.0, -1.0, -1.0), Vec3(0.5, 1.0, 1.0)};
  domain.beside_upper_x     = 0.2;
  domain.channel_centre_y   = 0.1;
  domain.channel_half_width = 0.05;
  EXPECT_TRUE(domain.contains(Vec3(0.3, 0.14, 0.0)));
  EXPECT_FALSE(domain.contains(Vec3(0.3, 0.04, 0.0)));
  EXPECT_TRUE(domain.contains(Vec3(0.19, 0.9, 0.0)));
  EXPECT_EQ(domain.face_left(Vec3(0.3, 0.04, 0.0)), BoxFace::upper_x);
  EXPECT_EQ(domain.face_left(Vec3(0.3, 0.95, 0.0)), BoxFace::upper_x); // nearer the side than the end, in the box
  EXPECT_EQ(domain.face_left(Vec3(0.3, 1.2, 0.0)), BoxFace::upper_y);

  ParticleStore p;
  const double  speed = 1.0; // [m/s]
  for (const double y : {0.06, 0.14, 0.04, -0.5})
    p.add(Vec3(0.0, y, 0.0), radius, density, 0, Vec3(speed, 0.0, 0.0));
  SystemParameters parameters;
  parameters.gravity   = Vec3::Zero();
  parameters.time_step = 1.0e-5;
  parameters.domain    = domain;
  System system(std::move(p), MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
  system.initialize();
  while (system.time() < 0.35)
    system.step();
  EXPECT_EQ(system.n_dropped_through(BoxFace::upper_x), 2u);
  ASSERT_EQ(system.particles().size(), 2u);
  for (const Vec3 &x : system.particles().position)
    EXPECT_LE(std::abs(x.y() - 0.1), 0.05) << x.transpose();
  while (system.time() < 0.6)
    system.step();
  EXPECT_EQ(system.n_dropped_through(BoxFace::upper_x), 4u);
  EXPECT_EQ(system.n_dropped_particles(), 4u);

  domain.beside_upper_x = -1.5; // upstream of the box: refused, named
  parameters.domain     = domain;
  try
    {
      parameters.check();
      ADD_FAILURE() << "a domain ending beside its channel before it begins was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("domain's end beside the channel"), std::string::npos) << e.what();
    }
}
