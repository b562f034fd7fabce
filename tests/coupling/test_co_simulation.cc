// The two-way coupling on the simplest scene that exercises it: an ice sphere thrown at the
// cone's waterline, with the cone rigid, elastic or modal. Checked: momentum and energy across
// the interface (the sphere's losses are the structure's gains, measured on both sides), the
// stiff elastic structure converging to the rigid one, and exchange every n steps converging to
// exchange every step.
#include "coupling/co_simulation.h"
#include "coupling/structure_wall.h"

#include <deal.II/base/timer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace floe;
using dem::Vec3;

namespace
{
  constexpr double sphere_radius = 0.05, sphere_speed = 1.0, dt = 2e-5, duration = 8e-3;

  struct Impact
  {
    Vec3   velocity_after;   ///< the sphere's [m/s]
    double kinetic_loss;     ///< the sphere's kinetic energy lost [J]
    Vec3   momentum_loss;    ///< m (v_before - v_after) [N s]
    Vec3   impulse_on_wall;  ///< sum of the wall's vertex loads x dt [N s]
    coupling::InterfaceEnergy energy;
  };

  structure::StructureParameters
  soft_cone(const structure::StructureMode mode, const double youngs_modulus)
  {
    structure::StructureParameters p;
    p.mode                    = mode;
    p.cells_around            = 12;
    p.surface_subdivisions    = 3;
    p.n_modes                 = 6;
    p.material.youngs_modulus = youngs_modulus; // a model material: the cone gives way visibly
    p.damping.ratio_1 = p.damping.ratio_2 = 0.0; // undamped: the structure keeps what it is given
    return p;
  }

  /// The sphere thrown at @p speed [m/s] against the cone of @p p.
  /// The sphere's scene: the sphere at @p speed [m/s] off the waterline of the cone @p cone.
  dem::System
  sphere_scene(const structure::Structure &cone, const structure::StructureParameters &p, const double speed)
  {
    dem::ParticleStore particles;
    // At the waterline, 1 mm off the 55-degree wall along its normal at 1 m/s, closer in
    // proportion when slower; the run lasts as much longer as the Hertz contact, v^(-1/5).
    const double slope = p.cone.cone_angle_degrees * M_PI / 180.0;
    const double gap   = 1e-3 * speed / sphere_speed;
    const Vec3 start(-0.5 * p.cone.waterline_diameter - (sphere_radius + gap) / std::sin(slope), 0.0, 0.0);
    particles.add(start, sphere_radius, 900.0, 0);
    particles.velocity[0] = Vec3(speed, 0.0, 0.0);
    dem::SystemParameters parameters;
    parameters.gravity   = Vec3::Zero();
    parameters.time_step = dt;
    const dem::Material ice{"ice", 1.0e8, 0.3, 900.0};
    dem::System system(std::move(particles), dem::MaterialTable({ice}, {1.0, 0.0, 0.0}), parameters);
    // Elastic, frictionless: the interface's energy is exact.
    system.add_wall(dem::TriangleMeshWall(coupling::structure_wall(
      {cone.surface_vertices().begin(), cone.surface_vertices().end()}, cone.surface_triangles(),
      structure::ElasticMaterial{}, // steel, the wall's contact stiffness whatever the cone's modulus
      {1.0, 0.0, 0.0}, Vec3::Zero())));
    system.initialize();
    return system;
  }

  /// The sphere thrown at @p speed [m/s] against the cone of @p p, coupled by @p coupling, for
  /// @p time [s] at 1 m/s (longer when slower).
  Impact
  throw_sphere(const structure::StructureParameters &p, const coupling::CouplingParameters &coupling,
               const double speed = sphere_speed, coupling::ImplicitIterations *iterations = nullptr,
               const double time = duration)
  {
    const auto             cone   = structure::Structure::make(p);
    dem::System            system = sphere_scene(*cone, p, speed);
    const double           end    = time * std::pow(sphere_speed / speed, 0.2);
    dealii::TimerOutput    timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    coupling::CoSimulation loop(system, 0, cone.get(), coupling, timer);

    const double mass = system.particles().mass[0];
    Vec3 impulse = Vec3::Zero();
    while (system.time() < end - 0.5 * dt)
      {
        loop.step();
        impulse += loop.wall().total_force() * dt;
      }
    const Vec3 v = system.particles().velocity[0];
    EXPECT_EQ(loop.wall().n_contacts(), 0u) << "the sphere must have left the cone";
    if (iterations)
      *iterations = loop.iterations();
    return {v, 0.5 * mass * (speed * speed - v.squaredNorm()), mass * (Vec3(speed, 0, 0) - v), impulse,
            loop.energy()};
  }

  /// The same, exchanging explicitly every @p steps_per_exchange steps; @p refuse: whether a
  /// window beyond the stability bound is refused.
  Impact
  throw_sphere(const structure::StructureParameters &p, const unsigned int steps_per_exchange,
               const double speed = sphere_speed, const bool refuse = true)
  {
    coupling::CouplingParameters coupling;
    coupling.steps_per_exchange            = steps_per_exchange;
    coupling.refuse_beyond_stability_bound = refuse;
    return throw_sphere(p, coupling, speed);
  }
} // namespace

TEST(CoSimulation, SphereOnAFlexibleConeKeepsMomentumAndEnergyAcrossTheInterface)
{
  const Impact impact = throw_sphere(soft_cone(structure::StructureMode::elastic, 1.0e9), 1);
  const coupling::InterfaceEnergy &e = impact.energy;
  std::printf("sphere lost %.5g J; work on the structure: DEM side %.5g J, structure side %.5g J; "
              "structure energy %.5g J\n", impact.kinetic_loss, e.work_by_ice_dem_side,
              e.work_by_ice_structure_side, e.structure_kinetic + e.structure_strain);
  // The sphere's momentum went into the wall.
  EXPECT_LT((impact.momentum_loss - impact.impulse_on_wall).norm(), 1e-9 * impact.momentum_loss.norm());
  // The flexible cone took a visible share of the sphere's energy ...
  const double kinetic_before = 0.5 * (4.0 / 3.0 * M_PI * std::pow(sphere_radius, 3) * 900.0);
  EXPECT_GT(e.work_by_ice_dem_side, 0.01 * kinetic_before);
  // ... and what the sphere lost is what the structure was given, seen from either side.
  EXPECT_NEAR(e.work_by_ice_dem_side, impact.kinetic_loss, 0.03 * impact.kinetic_loss);
  EXPECT_NEAR(e.work_by_ice_structure_side, e.work_by_ice_dem_side, 0.03 * e.work_by_ice_dem_side);
  // Undamped Newmark: the structure keeps all it was given.
  EXPECT_NEAR(e.structure_kinetic + e.structure_strain, e.work_by_ice_structure_side,
              1e-6 * e.work_by_ice_structure_side);
}

TEST(CoSimulation, StiffElasticConeConvergesToTheRigidOne)
{
  const Vec3 rigid = throw_sphere(soft_cone(structure::StructureMode::rigid, 2.0e11), 1).velocity_after;
  double previous = HUGE_VAL;
  for (const double youngs_modulus : {1.0e9, 1.0e10, 1.0e11, 1.0e12})
    {
      const Vec3 v = throw_sphere(soft_cone(structure::StructureMode::elastic, youngs_modulus), 1).velocity_after;
      const double difference = (v - rigid).norm() / rigid.norm();
      std::printf("E = %.0e Pa: rebound differs from the rigid cone's by %.3f %%\n", youngs_modulus, 100 * difference);
      EXPECT_LT(difference, previous);
      previous = difference;
    }
  EXPECT_LT(previous, 0.005);
}

TEST(CoSimulation, ExchangeEveryNStepsConvergesToEveryStep)
{
  const auto p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  const Impact every_step = throw_sphere(p, 1);
  double previous = HUGE_VAL;
  for (const unsigned int n : {8u, 4u, 2u})
    {
      const Impact impact = throw_sphere(p, n);
      const double difference = (impact.velocity_after - every_step.velocity_after).norm() /
                                every_step.velocity_after.norm();
      std::printf("exchange every %u steps: rebound differs by %.4f %%, interface work mismatch %.2f %%\n",
                  n, 100 * difference, 100 * impact.energy.mismatch() / impact.energy.work_by_ice_dem_side);
      EXPECT_LT(difference, previous);
      previous = difference;
    }
}

TEST(CoSimulation, ModalConeKeepsTheInterfaceEnergy)
{
  // The modal model (six modes) misses the local give of the wall under the sphere, so its
  // rebound is not the elastic one; what it must keep is the energy account.
  const Impact impact = throw_sphere(soft_cone(structure::StructureMode::modal, 1.0e9), 1);
  const coupling::InterfaceEnergy &e = impact.energy;
  EXPECT_GT(e.work_by_ice_dem_side, 0.0);
  EXPECT_NEAR(e.work_by_ice_dem_side, impact.kinetic_loss, 0.03 * impact.kinetic_loss);
  EXPECT_NEAR(e.work_by_ice_structure_side, e.work_by_ice_dem_side, 0.03 * e.work_by_ice_dem_side);
  EXPECT_NEAR(e.structure_kinetic + e.structure_strain, e.work_by_ice_structure_side,
              1e-9 * e.work_by_ice_structure_side);
}

TEST(CoSimulation, UnstableCouplingStopsWithTheBoundCrossedWhateverTheScaleOfItsEnergies)
{
  // A cone a hundred times lighter than its sphere's contact can hold steady over a window of
  // 40 steps: the lagged load pumps energy into it, and the loop says so, for a sphere of 0.24 J
  // as for one of 24 microjoules, a hundred times slower (a small scene's energies, far below
  // the 10 mJ the checks once ignored).
  structure::StructureParameters p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  p.material.density = 10.0;
  for (const double speed : {sphere_speed, 1e-2 * sphere_speed})
    try
      {
        const Impact impact = throw_sphere(p, 40, speed, false);
        ADD_FAILURE() << "the unstable run at " << speed << " m/s was not stopped: sphere lost "
                      << impact.kinetic_loss << " J, work " << impact.energy.work_by_ice_dem_side << " / "
                      << impact.energy.work_by_ice_structure_side << " J, structure holds "
                      << impact.energy.structure_kinetic + impact.energy.structure_strain;
      }
    catch (const dem::InstabilityError &e)
      {
        const std::string message = e.what();
        std::printf("%g m/s: %s\n", speed, message.c_str());
        EXPECT_NE(message.find("steps per exchange"), std::string::npos);
      }
}

TEST(CoSimulation, SteelConeExchangingEveryStepKeepsItsInterfaceWorkAtAnyScale)
{
  // The steel-dense soft cone exchanging every step passes the checks with both sides' work
  // together at the small scale too: the checks are relative, not loose. (The light cone does
  // not, even every step: its contact is faster than one DEM step can follow, the added-mass
  // limit of a partitioned scheme.)
  const structure::StructureParameters p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  for (const double speed : {sphere_speed, 1e-2 * sphere_speed})
    {
      const Impact impact = throw_sphere(p, 1, speed);
      const coupling::InterfaceEnergy &e = impact.energy;
      EXPECT_GT(e.work_by_ice_dem_side, 0.0) << speed;
      EXPECT_NEAR(e.work_by_ice_structure_side, e.work_by_ice_dem_side, 0.03 * e.work_by_ice_dem_side) << speed;
      EXPECT_NEAR(e.work_by_ice_dem_side, impact.kinetic_loss, 0.03 * impact.kinetic_loss) << speed;
    }
}

TEST(CouplingStability, StaggeredContactGrowsOnlyWhereAPartitionedSchemeIsKnownToFail)
{
  constexpr double contact_time = 1.0, step = 0.01 * contact_time, zeta_ice = 0.59; // e = 0.1
  // A structure a million times the sphere is a rigid wall: nothing grows.
  EXPECT_LT(coupling::staggered_contact_growth(1e6, 0.0, contact_time, step, 1), 1e-5);
  // An undamped contact gains the energy the lag adds, in proportion to the structure's motion,
  // 1 / mu, at a short window ...
  const double heavy = coupling::staggered_contact_growth(100.0, 0.0, contact_time, step, 1);
  const double light = coupling::staggered_contact_growth(10.0, 0.0, contact_time, step, 1);
  EXPECT_GT(heavy, 0.0);
  EXPECT_NEAR(light / heavy, 10.0, 0.5);
  // ... and more over a longer one.
  EXPECT_GT(coupling::staggered_contact_growth(10.0, 0.0, contact_time, step, 10), 5.0 * light);
  // The ice's damped contact does not grow on a structure as heavy as the ice in contact, at
  // any window from one step to twice the contact time ...
  for (const unsigned int n : {1u, 2u, 5u, 10u, 20u, 50u, 100u, 200u})
    EXPECT_LT(coupling::staggered_contact_growth(1.0, zeta_ice, contact_time, step, n), 1e-4) << n;
  // ... and more than doubles per contact on one a hundred times lighter, at every window: the
  // added-mass instability, which no shorter window cures.
  for (const unsigned int n : {1u, 2u, 5u, 10u})
    EXPECT_GT(coupling::staggered_contact_growth(0.01, zeta_ice, contact_time, step, n), 1.0) << n;
}

namespace
{
  /// The explicit exchange's stability for the sphere on the cone of @p p, exchanging every
  /// @p steps_per_exchange steps, as the loop assesses it.
  coupling::CouplingStability
  stability(const structure::StructureParameters &p, const unsigned int steps_per_exchange)
  {
    const auto             cone   = structure::Structure::make(p);
    dem::System            system = sphere_scene(*cone, p, sphere_speed);
    dealii::TimerOutput    timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    coupling::CoSimulation loop(system, 0, cone.get(), {steps_per_exchange, false}, timer);
    std::printf("density %g, %s, every %u steps: %s\n", p.material.density, structure::to_string(p.mode).c_str(),
                steps_per_exchange, loop.stability().describe(steps_per_exchange).c_str());
    return loop.stability();
  }

  /// The message of the dem::InputError the loop refuses the sphere's scene with ("" if it runs).
  std::string
  refusal(const structure::StructureParameters &p, const unsigned int steps_per_exchange)
  {
    const auto          cone   = structure::Structure::make(p);
    dem::System         system = sphere_scene(*cone, p, sphere_speed);
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    try
      {
        coupling::CoSimulation loop(system, 0, cone.get(), {steps_per_exchange}, timer);
      }
    catch (const dem::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(CouplingStability, ModalConesApparentMassIsItsDensitys)
{
  // Over a window short against its modes, the modal cone moves as the mass its modes carry:
  // mass-normalised shapes scale as rho^(-1/2), so the apparent mass goes as the density.
  structure::StructureParameters p = soft_cone(structure::StructureMode::modal, 1.0e9);
  const coupling::CouplingStability steel = stability(p, 1);
  p.material.density = 10.0;
  const coupling::CouplingStability light = stability(p, 1);
  EXPECT_NEAR(steel.mass_ratio / light.mass_ratio, 785.0, 0.02 * 785.0);
  // The sphere's ice, as its first layer on the surface: m / (2 sqrt(3) R^2).
  EXPECT_NEAR(steel.ice_areal_mass, 900.0 * 4.0 / 3.0 * M_PI * std::pow(sphere_radius, 3) /
                                      (2.0 * std::sqrt(3.0) * sphere_radius * sphere_radius), 1e-9);
  EXPECT_TRUE(steel.within_bound());
  EXPECT_FALSE(light.within_bound());
}

TEST(CouplingStability, LightConeIsRefusedAtAnyWindowALateOrASlowOnePastItsBound)
{
  structure::StructureParameters p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  EXPECT_EQ(refusal(p, 1), "") << "the steel-dense cone exchanging every step";
  p.material.density = 10.0;
  const std::string light = refusal(p, 1);
  std::printf("%s\n", light.c_str());
  EXPECT_NE(light.find("Coupling/steps per exchange = 1 "), std::string::npos);
  EXPECT_NE(light.find("added-mass"), std::string::npos);
  // Exchanging every 30 steps of 20 us, a quarter of the sphere's contact time (2.35 ms) is
  // past: the structure answers the contact too late.
  p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  const std::string late = refusal(p, 30);
  std::printf("%s\n", late.c_str());
  EXPECT_NE(late.find("at most 29 steps per exchange"), std::string::npos);
  // The modal steel cone's highest mode (718 Hz) turns 2 rad in 22 steps, before the contact's bound.
  p = soft_cone(structure::StructureMode::modal, 2.0e11);
  const coupling::CouplingStability kept = stability(p, 22);
  EXPECT_NEAR(kept.highest_frequency, 718.0, 8.0);
  EXPECT_EQ(refusal(p, 22), "");
  const std::string slow = refusal(p, 23);
  std::printf("%s\n", slow.c_str());
  EXPECT_NE(slow.find("at most 22 steps per exchange"), std::string::npos);
  EXPECT_NE(slow.find("Structure/modes"), std::string::npos);
}

TEST(AitkenRelaxation, ConvergesWherePlainSubstitutionDiverges)
{
  // x = A x~ + b with one direction amplified threefold and flipped (the added-mass effect: the
  // structure's answer overshoots the guess) and one damped: substitution diverges, Aitken's
  // relaxation finds the fixed point.
  Eigen::MatrixXd A(2, 2);
  A << -3.0, 0.4, 0.1, 0.5;
  const Eigen::VectorXd b = Eigen::VectorXd::Constant(2, 1.0);
  const Eigen::VectorXd fixed_point = (Eigen::MatrixXd::Identity(2, 2) - A).inverse() * b;
  Eigen::VectorXd substituted = Eigen::VectorXd::Zero(2), relaxed = substituted;
  coupling::AitkenRelaxation aitken(0.5);
  aitken.begin_window();
  for (int i = 0; i < 30; ++i)
    {
      substituted = A * substituted + b;
      relaxed     = aitken.next_input(relaxed, A * relaxed + b);
    }
  EXPECT_GT((substituted - fixed_point).norm(), 1e6);
  EXPECT_LT((relaxed - fixed_point).norm(), 1e-10 * fixed_point.norm());
}

TEST(ImplicitExchange, LightConeBeyondTheExplicitBoundKeepsItsEnergyAndConvergesWithTheWindow)
{
  // The cone of density 150, whose apparent mass at the contact is 0.027 of the sphere's, is
  // refused at every explicit window (the added-mass instability).
  // Iterated, every window converges in a few iterations; the sphere's losses are the
  // structure's gains, seen from both sides; the undamped structure keeps them; and the rebound
  // converges to the every-step one as the window shortens.
  structure::StructureParameters p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  p.material.density = 150.0;
  EXPECT_NE(refusal(p, 1).find("added-mass"), std::string::npos);
  for (const unsigned int n : {2u, 4u, 8u})
    EXPECT_NE(refusal(p, n).find("beyond the explicit exchange's stability bound"), std::string::npos) << n;
  coupling::CouplingParameters coupling;
  coupling.exchange = coupling::Exchange::implicit;
  // Past a quarter of the contact time the window is refused all the same: the structure takes
  // its mean load.
  const auto          cone   = structure::Structure::make(p);
  dem::System         system = sphere_scene(*cone, p, sphere_speed);
  dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
  coupling.steps_per_exchange = 30;
  try
    {
      coupling::CoSimulation loop(system, 0, cone.get(), coupling, timer);
      ADD_FAILURE() << "an implicit window of 30 steps, past a quarter of the contact time, was accepted";
    }
  catch (const dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("beyond the implicit exchange's bound"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("at most 29 DEM steps per structural step"), std::string::npos)
        << e.what();
    }
  Vec3   every_step = Vec3::Zero();
  double previous   = HUGE_VAL;
  for (const unsigned int n : {1u, 8u, 4u, 2u})
    {
      coupling.steps_per_exchange = n;
      coupling::ImplicitIterations iterations;
      const Impact impact = throw_sphere(p, coupling, sphere_speed, &iterations, 2.0 * duration);
      const coupling::InterfaceEnergy &e = impact.energy;
      const double difference = (impact.velocity_after - every_step).norm() / sphere_speed;
      std::printf("every %u steps: sphere lost %.5g J; work DEM side %.5g J, structure side %.5g J, held %.5g J; "
                  "%lu windows, %.3g iterations each, at most %u; rebound differs by %.3f %%\n",
                  n, impact.kinetic_loss, e.work_by_ice_dem_side, e.work_by_ice_structure_side,
                  e.structure_kinetic + e.structure_strain, iterations.windows,
                  static_cast<double>(iterations.iterations) / iterations.windows, iterations.most_in_a_window,
                  n == 1 ? 0.0 : 100.0 * difference);
      EXPECT_EQ(iterations.not_converged, 0u) << n;
      EXPECT_LE(iterations.most_in_a_window, 6u) << n;
      EXPECT_LT((impact.momentum_loss - impact.impulse_on_wall).norm(), 1e-9 * impact.momentum_loss.norm()) << n;
      EXPECT_GT(e.work_by_ice_dem_side, 0.1 * impact.kinetic_loss) << n;
      EXPECT_NEAR(e.work_by_ice_dem_side, impact.kinetic_loss, 0.03 * impact.kinetic_loss) << n;
      EXPECT_NEAR(e.work_by_ice_structure_side, e.work_by_ice_dem_side, 0.03 * e.work_by_ice_dem_side) << n;
      EXPECT_NEAR(e.structure_kinetic + e.structure_strain, e.work_by_ice_structure_side,
                  1e-6 * e.work_by_ice_structure_side) << n;
      if (n == 1)
        {
          every_step = impact.velocity_after;
          continue;
        }
      EXPECT_LT(difference, previous) << n;
      EXPECT_LT(difference, 0.02) << n;
      previous = difference;
    }
}

TEST(ImplicitExchange, SubstepsGiveALongWindowTheAnswerOfItsShortSteps)
{
  // The light cone of the test above, iterated over windows of 8 DEM steps. With one structural
  // step a window, the structure takes the window's mean load and the DEM a straight path of the
  // surface across it: the rebound is a few tenths of a percent off every step's. With the
  // structure stepping inside the window (waveform iteration), 4 substeps of 2 DEM steps give the
  // rebound of windows of 2 steps and 8 substeps that of every step: the same discrete equations,
  // solved a window at a time, to the iterations' tolerance.
  structure::StructureParameters p = soft_cone(structure::StructureMode::elastic, 1.0e9);
  p.material.density = 150.0;
  coupling::CouplingParameters coupling;
  coupling.exchange           = coupling::Exchange::implicit;
  coupling.implicit_tolerance = 1e-7;
  const auto impact = [&](const unsigned int steps, const unsigned int substeps) {
    coupling.steps_per_exchange = steps;
    coupling.structure_substeps = substeps;
    coupling::ImplicitIterations iterations;
    const Impact i = throw_sphere(p, coupling, sphere_speed, &iterations, 2.0 * duration);
    EXPECT_EQ(iterations.not_converged, 0u) << steps << " in " << substeps;
    EXPECT_NEAR(i.energy.work_by_ice_structure_side, i.energy.work_by_ice_dem_side,
                0.03 * i.energy.work_by_ice_dem_side) << steps << " in " << substeps;
    std::printf("every %u steps in %u substeps: rebound (%.8f, %.8f, %.8f) m/s; %.3g iterations a window, at most %u\n",
                steps, substeps, i.velocity_after.x(), i.velocity_after.y(), i.velocity_after.z(),
                static_cast<double>(iterations.iterations) / iterations.windows, iterations.most_in_a_window);
    return i.velocity_after;
  };
  const Vec3 every_step = impact(1, 1), windows_of_two = impact(2, 1);
  const Vec3 one_step = impact(8, 1), substeps_of_two = impact(8, 4), substeps_of_one = impact(8, 8);
  EXPECT_GT((one_step - every_step).norm(), 1e-3 * sphere_speed);
  EXPECT_LT((substeps_of_two - windows_of_two).norm(), 1e-6 * sphere_speed);
  EXPECT_LT((substeps_of_one - every_step).norm(), 1e-6 * sphere_speed);

  // The bound is on the structural step: a window of 30 steps, refused in one, is taken in 30.
  const auto          cone   = structure::Structure::make(p);
  dem::System         system = sphere_scene(*cone, p, sphere_speed);
  dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
  coupling.steps_per_exchange = coupling.structure_substeps = 30;
  EXPECT_NO_THROW(coupling::CoSimulation(system, 0, cone.get(), coupling, timer));
}

TEST(ImplicitExchange, SubstepsAreRefusedWhereTheyDoNotDivideTheWindowOrTheExchangeIsExplicit)
{
  coupling::CouplingParameters coupling;
  coupling.steps_per_exchange = 10;
  coupling.structure_substeps = 2;
  const auto refused = [&] {
    try
      {
        coupling.check();
      }
    catch (const dem::InputError &e)
      {
        return std::string(e.what());
      }
    return std::string();
  };
  EXPECT_NE(refused().find("needs 'Coupling/exchange' = implicit"), std::string::npos) << refused();
  coupling.exchange = coupling::Exchange::implicit;
  EXPECT_EQ(refused(), "");
  coupling.structure_substeps = 3;
  EXPECT_NE(refused().find("'Coupling/structure substeps' = 3 does not divide 'Coupling/steps per exchange' = 10"),
            std::string::npos) << refused();
  coupling.structure_substeps = 0;
  EXPECT_NE(refused().find("'Coupling/structure substeps' = 0 is outside"), std::string::npos) << refused();
}
