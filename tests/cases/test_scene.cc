// The scene's parameters and what the scene builds from them, without running: every default
// comes from the solvers' own structs (stated once), bad values are refused by name, the sheet
// stands where the scene says, and the monitors' sample times do not drift.
#include "cases/ice_sheet.h"
#include "cases/monitor.h"
#include "cases/monitors/penetration_check.h"
#include "cases/parameters/entries.h"
#include "cases/run.h"
#include "cases/scene.h"
#include "dem/input_error.h"
#include "dem/lattice.h"
#include "dem/wall/plane_wall.h"
#include "dem/water/water.h"
#include "structure/parameter_error.h"

#include <gtest/gtest.h>

#include <deal.II/base/timer.h>

#include <cstdlib>
#include <iostream>
#include <set>
#include <fstream>
#include <string>
#include <variant>
#include <vector>

using namespace floe;

namespace
{
  cases::Scene
  read(const std::vector<std::string> &overrides = {})
  {
    dealii::ParameterHandler prm;
    return cases::Scene::read("", overrides, prm);
  }

  /// The message of what reading the scene with @p override throws, or "" when it does not.
  template <class Error>
  std::string
  refusal(const std::string &override)
  {
    try
      {
        read({override});
      }
    catch (const Error &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(SceneParameters, DefaultsAreTheSolversOwn)
{
  // A scene file that says nothing runs the solvers' defaults: each is stated once, in its struct.
  const cases::Scene scene = read();
  const structure::StructureParameters model;
  EXPECT_EQ(scene.structure.model.damping.ratio_1, model.damping.ratio_1);
  EXPECT_EQ(scene.structure.model.damping.ratio_2, model.damping.ratio_2);
  EXPECT_EQ(scene.structure.model.cone.waterline_diameter, model.cone.waterline_diameter);
  EXPECT_EQ(scene.structure.model.cone.cone_angle_degrees, model.cone.cone_angle_degrees);
  EXPECT_EQ(scene.structure.model.wall_thickness, model.wall_thickness);
  EXPECT_EQ(scene.structure.model.cell_length, model.cell_length);
  EXPECT_EQ(scene.structure.model.material.youngs_modulus, model.material.youngs_modulus);
  EXPECT_EQ(scene.structure.model.n_modes, model.n_modes);
  EXPECT_EQ(scene.structure.model.mode, model.mode);
  const dem::WaterParameters water;
  EXPECT_EQ(scene.water.model.density, water.density);
  EXPECT_EQ(scene.water.model.drag_coefficient, water.drag_coefficient);
  EXPECT_EQ(scene.water.model.rotational_drag_coefficient, water.rotational_drag_coefficient);
  const dem::ParallelBondParameters bonds;
  EXPECT_EQ(scene.ice.bonds.tensile_strength, bonds.tensile_strength);
  EXPECT_EQ(scene.ice.bonds.shear_strength, bonds.shear_strength);
  EXPECT_EQ(scene.ice.bonds.radius_ratio, bonds.radius_ratio);
  const dem::Material ice;
  EXPECT_EQ(scene.ice.material.youngs_modulus, ice.youngs_modulus);
  EXPECT_EQ(scene.ice.material.density, ice.density);
  const dem::InteractionProperties interaction;
  EXPECT_EQ(scene.ice.interaction.restitution, interaction.restitution);
  EXPECT_EQ(scene.structure.interaction.friction, interaction.friction);
  const cases::RunParameters run;
  EXPECT_EQ(scene.run.force_interval, run.force_interval);
  EXPECT_EQ(scene.run.checkpoint_interval, run.checkpoint_interval);
  EXPECT_EQ(scene.coupling.steps_per_exchange, coupling::CouplingParameters().steps_per_exchange);
}

TEST(SceneParameters, TheContactLawIsTheScenesChoice)
{
  // Hertz by default (the study's); hooke with its characteristic velocity, range-checked by name.
  EXPECT_TRUE(std::holds_alternative<dem::HertzMindlin>(read().ice.contact_law));
  const cases::Scene hooke = read({"Ice/contact law=hooke", "Ice/characteristic velocity=0.2"});
  ASSERT_TRUE(std::holds_alternative<dem::Hooke>(hooke.ice.contact_law));
  EXPECT_EQ(std::get<dem::Hooke>(hooke.ice.contact_law).characteristic_velocity, 0.2);
  const std::string zero = refusal<dem::InputError>("Ice/characteristic velocity=0");
  EXPECT_EQ(zero, ""); // unused by Hertz
  dealii::ParameterHandler prm;
  try
    {
      cases::Scene::read("", {"Ice/contact law=hooke", "Ice/characteristic velocity=0"}, prm);
      FAIL() << "a zero characteristic velocity was taken";
    }
  catch (const dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Ice/characteristic velocity"), std::string::npos) << e.what();
    }
  EXPECT_NE(refusal<dem::InputError>("Ice/contact law=linear").find("contact law"), std::string::npos);
}

TEST(SceneParameters, ADefaultReadsBackToTheSameDouble)
{
  for (const double x : {0.0123, 1.0 / 3.0, 2.0e11, 2e-4, 0.1 + 0.2, 5.99033263191448e-06})
    EXPECT_EQ(std::strtod(cases::default_text(x).c_str(), nullptr), x) << cases::default_text(x);
  EXPECT_EQ(cases::default_text(0.0123), "0.0123");
}

TEST(SceneParameters, ABadValueIsRefusedWithItsNameAndRange)
{
  // Out of the pattern's range: deal.II's own check, named by the override.
  EXPECT_NE(refusal<dem::InputError>("Ice/width=-1").find("Ice/width=-1"), std::string::npos);
  EXPECT_NE(refusal<dem::InputError>("Coupling/steps per exchange=0").find("steps per exchange"), std::string::npos);
  EXPECT_NE(refusal<dem::InputError>("Run/no such key=1").find("no such key"), std::string::npos);
  // A parameter that moved says where to.
  EXPECT_NE(refusal<dem::InputError>("Structure/steps per exchange=2").find("is now 'Coupling/steps per exchange'"),
            std::string::npos);
  EXPECT_EQ(refusal<dem::InputError>("Coupling/steps per exchange=0").find("is now"), std::string::npos);
  // In the pattern but impossible for the model: the solver's check names the parameter and range.
  const std::string channel = refusal<dem::InputError>("Ice/channel width=0.8"); // without a window
  EXPECT_NE(channel.find("'Ice/channel width' = 0.8 m"), std::string::npos) << channel;
  EXPECT_NE(channel.find("needs 'Ice/window length' > 0"), std::string::npos) << channel;
  const std::string pusher = refusal<dem::InputError>("Ice/pusher depth=0.001");
  EXPECT_NE(pusher.find("Ice/pusher depth"), std::string::npos) << pusher;
  EXPECT_NE(pusher.find("valid range"), std::string::npos) << pusher;
  const std::string wall = refusal<structure::ParameterError>("Structure/wall thickness=0.5");
  EXPECT_NE(wall.find("Structure/wall thickness"), std::string::npos) << wall;
  EXPECT_NE(wall.find("valid range"), std::string::npos) << wall;
  EXPECT_NE(refusal<dem::InputError>("Structure/rigid velocity=0.1, 0").find("rigid velocity"), std::string::npos);
  // The ice's material and bonds by the names a scene gives them, not the solver's own.
  for (const std::string entry : {"Ice/youngs modulus", "Ice/density", "Ice/Bonds/tensile strength",
                                  "Ice/Bonds/shear strength", "Ice/Bonds/radius ratio"})
    {
      const std::string message = refusal<dem::InputError>(entry + "=0");
      EXPECT_NE(message.find("parameter '" + entry + "' = 0"), std::string::npos) << message;
    }
}

TEST(SceneParameters, APrescribedMotionIsForTheRigidModeOnly)
{
  const std::vector<std::string> elastic_moving{"Structure/mode=elastic", "Structure/rigid velocity=0.1, 0, 0"};
  dealii::ParameterHandler prm;
  EXPECT_THROW(cases::Scene::read("", elastic_moving, prm), dem::InputError);
}

TEST(SceneParameters, TheStructureIsInTheScenesWaterOrInAir)
{
  // The added mass's water is Water/density, and none in a dry scene.
  EXPECT_EQ(read().structure.model.water.density, read().water.model.density);
  EXPECT_EQ(read({"Water/density=1025"}).structure.model.water.density, 1025.0);
  EXPECT_EQ(read({"Water/enabled=false"}).structure.model.water.density, 0.0);
  const cases::Scene flooded = read({"Structure/added mass coefficient=0.8", "Structure/flooded=true"});
  EXPECT_EQ(flooded.structure.model.water.added_mass_coefficient, 0.8);
  EXPECT_TRUE(flooded.structure.model.water.flooded);
}

TEST(IceSheet, NearestSphereStandsTheGapOffTheConeAtRestAndFloatsAtItsDraft)
{
  const cases::Scene scene = read({"Ice/width=0.3", "Ice/length=0.2", "Ice/initial gap=0.004"});
  const structure::ConeGeometry &cone = scene.structure.model.cone;
  const dem::ParticleStore p = cases::make_ice_sheet(scene.ice, scene.water, cone);
  // The clearance of a sphere above the neck: the distance of its centre from the cone's face,
  // the line r = r_w + z / tan(alpha) in the (r, z) plane, less its radius.
  const double alpha = cone.cone_angle_degrees * M_PI / 180.0;
  double front = -HUGE_VAL, bottom = HUGE_VAL, y_min = HUGE_VAL, y_max = -HUGE_VAL;
  double prescribed_back = -HUGE_VAL, free_front = HUGE_VAL, nearest = HUGE_VAL, nearest_y = HUGE_VAL;
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      const dem::Vec3 &x = p.position[i];
      const double clearance =
        (std::hypot(x.x(), x.y()) - 0.5 * cone.waterline_diameter - x.z() / std::tan(alpha)) * std::sin(alpha) -
        p.radius[i];
      if (clearance < nearest)
        nearest = clearance, nearest_y = x.y();
      front  = std::max(front, x.x() + p.radius[i]);
      bottom = std::min(bottom, x.z() - p.radius[i]);
      y_min = std::min(y_min, x.y()), y_max = std::max(y_max, x.y());
      EXPECT_EQ(p.velocity[i], dem::Vec3::Zero()); // the drift's ramp starts from rest
      if (p.motion[i] == dem::Motion::prescribed)
        prescribed_back = std::max(prescribed_back, x.x());
      else
        free_front = std::min(free_front, x.x());
    }
  // The gap is the clearance of the nearest sphere, one on the cone's axis.
  EXPECT_NEAR(nearest, scene.ice.initial_gap, 1e-9);
  EXPECT_LT(std::abs(nearest_y), scene.ice.particle_diameter);
  // At the waterline the front stands further off: the spheres' tops are above it, where the cone
  // is wider, and its face leans away from their bottoms.
  EXPECT_LT(front, -0.5 * cone.waterline_diameter - scene.ice.initial_gap);
  // Archimedes for the packing: the spheres' summed buoyancy is the sheet's weight (to the
  // bisection's nanometre of draft: a relative 1e-9 / 18.8 mm, and 1e-6 bounds it), so the sheet
  // starts with no heave. A solid slab's draft rho_i / rho_w h would be 6 % too deep: two layers
  // of 12.3 mm float 18.8 mm deep, not 20.1 mm.
  double weight = 0.0, buoyancy = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      weight += p.mass[i] * 9.81;
      buoyancy += scene.water.model.density * 9.81 *
                  dem::submerged_volume(p.radius[i], p.position[i].z(), scene.water.model.surface_level);
    }
  EXPECT_NEAR(buoyancy / weight, 1.0, 1e-6);
  const double thickness = dem::hcp_sheet_thickness(scene.ice.particle_diameter, scene.ice.n_layers);
  const double slab_draft = scene.ice.material.density / scene.water.model.density * thickness;
  EXPECT_NEAR(-bottom, 0.0188, 0.0001);
  EXPECT_NEAR(slab_draft, 0.0201, 0.0001);
  // Centred across the drift, within one particle of the width asked for.
  EXPECT_NEAR(y_min + y_max, 0.0, scene.ice.particle_diameter);
  EXPECT_LE(y_max - y_min, scene.ice.width + 1e-12);
  // Only the back strip is driven: its last row lies before every free particle.
  EXPECT_LT(prescribed_back, free_front);
  EXPECT_LT(prescribed_back - (front - scene.ice.length), scene.ice.pusher_depth + scene.ice.particle_diameter);
  // Every particle starts inside the domain.
  const dem::SystemParameters system = cases::ice_system_parameters(scene.run, scene.ice, cone);
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_TRUE(system.domain->contains(p.position[i]));
}

TEST(IceSheet, TheLatticeRowsRunAlongTheDriftOrAcrossIt)
{
  // The directions in plan of the touching pairs within a layer, in degrees from the drift
  // (modulo 180): the triangular layer's three row directions, 0, 60 and 120 along the drift,
  // 30, 90 and 150 across it. Either way the sheet is as long and wide, and as dense.
  const auto row_directions = [](const std::string &rows) {
    const cases::Scene scene = read({"Ice/width=0.2", "Ice/length=0.15", "Ice/lattice rows=" + rows});
    const dem::ParticleStore p = cases::make_ice_sheet(scene.ice, scene.water, scene.structure.model.cone);
    const double d = scene.ice.particle_diameter;
    std::set<long> directions;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j)
        {
          const dem::Vec3 r = p.position[j] - p.position[i];
          if (std::abs(r.z()) < 1e-9 && std::abs(r.norm() - d) < 1e-9)
            directions.insert(std::lround(std::fmod(std::atan2(r.y(), r.x()) * 180.0 / M_PI + 360.0, 180.0)) % 180);
        }
    double x_min = HUGE_VAL, x_max = -HUGE_VAL, y_min = HUGE_VAL, y_max = -HUGE_VAL;
    for (const dem::Vec3 &x : p.position)
      x_min = std::min(x_min, x.x()), x_max = std::max(x_max, x.x()), y_min = std::min(y_min, x.y()),
      y_max = std::max(y_max, x.y());
    EXPECT_NEAR(x_max - x_min, scene.ice.length, d);
    EXPECT_NEAR(y_max - y_min, scene.ice.width, d);
    return std::make_pair(directions, p.size());
  };
  const auto [along, n_along]   = row_directions("along drift");
  const auto [across, n_across] = row_directions("across drift");
  EXPECT_EQ(along, (std::set<long>{0, 60, 120}));
  EXPECT_EQ(across, (std::set<long>{30, 90, 150}));
  EXPECT_NEAR(static_cast<double>(n_across) / n_along, 1.0, 0.1);
}

TEST(IceSheet, AWaterCurrentOfTheDriftLeavesTheIntactSheetWithoutDrag)
{
  // At t = 0 the sheet is unstressed and off the cone, so its particles' force along the drift is
  // the water's drag alone. With the current of the default (the drift) it is zero; in still
  // water it is the form drag of every submerged cap, -1/2 rho_w C_d A_sub v^2 each. The sheet
  // drifts at full speed from t = 0 (no ramp).
  const std::vector<std::string> sheet{"Ice/width=0.1", "Ice/length=0.1", "Ice/drift speed=0.2",
                                       "Ice/drift ramp time=0"};
  const cases::Scene moving = read(sheet);
  EXPECT_EQ(moving.water.model.current_velocity, dem::Vec3(0.2, 0.0, 0.0));
  std::vector<std::string> still_water = sheet;
  still_water.push_back("Water/current velocity=0");
  const cases::Scene still = read(still_water);
  EXPECT_EQ(still.water.model.current_velocity, dem::Vec3::Zero());
  EXPECT_THROW(read({"Water/current velocity=fast"}), dem::InputError);

  const auto drag_along_drift = [](const cases::Scene &scene) {
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    const cases::Simulation   simulation = scene.build(timer);
    const dem::ParticleStore &p          = simulation.system->particles();
    double                    drag = 0.0, expected = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        drag += p.force[i].x();
        const double area = dem::submerged_projected_area(p.radius[i], p.position[i].z(), 0.0);
        expected -= 0.5 * scene.water.model.density * scene.water.model.drag_coefficient * area * 0.2 * 0.2;
      }
    return std::make_pair(drag, expected);
  };
  EXPECT_NEAR(drag_along_drift(moving).first, 0.0, 1e-12);
  const auto [drag, expected] = drag_along_drift(still);
  EXPECT_LT(drag, 0.0);
  EXPECT_NEAR(drag, expected, 1e-9 * std::abs(expected));
}

TEST(IceSheet, TheSidesAreHeldByWallsTouchingTheOuterSpheresOrByDrivenStrips)
{
  const std::vector<std::string> sheet{"Ice/width=0.2", "Ice/length=0.15"};
  dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);

  // Walls: two planes facing the sheet, each touching its outermost spheres with no gap and no
  // overlap (the rows need not fill the width evenly), so that the sheet starts unloaded; the
  // structure stays wall 0.
  std::vector<std::string> walls = sheet;
  walls.push_back("Ice/side boundary=walls");
  const cases::Scene      walled     = read(walls);
  const cases::Simulation with_walls = walled.build(timer);
  const dem::System      &system     = *with_walls.system;
  ASSERT_EQ(system.walls().size(), 3u);
  EXPECT_TRUE(std::holds_alternative<dem::TriangleMeshWall>(system.walls()[0]));
  for (std::size_t w = 1; w < 3; ++w)
    {
      const auto &plane = std::get<dem::PlaneWall>(system.walls()[w]);
      double      nearest = HUGE_VAL;
      for (std::size_t i = 0; i < system.particles().size(); ++i)
        nearest = std::min(nearest, plane.shape().geometry(system.particles().position[i]).distance -
                                      system.particles().radius[i]);
      EXPECT_NEAR(nearest, 0.0, 1e-12) << plane.name();
      EXPECT_NEAR(plane.total_force().norm(), 0.0, 1e-12) << plane.name();
    }

  // Driven: the strips of the side strip width are prescribed with the back strip, the rest free.
  std::vector<std::string> driven = sheet;
  driven.insert(driven.end(), {"Ice/side boundary=driven", "Ice/side strip width=0.03"});
  const cases::Scene scene = read(driven);
  const dem::ParticleStore p = cases::make_ice_sheet(scene.ice, scene.water, scene.structure.model.cone);
  double back = HUGE_VAL;
  for (const dem::Vec3 &x : p.position)
    back = std::min(back, x.x());
  std::size_t in_strips = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      const bool strip = std::abs(p.position[i].y()) > 0.1 - 0.03;
      const bool pusher = p.position[i].x() < back + scene.ice.pusher_depth - 1e-12;
      in_strips += strip;
      EXPECT_EQ(p.motion[i] == dem::Motion::prescribed, strip || pusher) << p.position[i].transpose();
    }
  EXPECT_GT(in_strips, 0u);
  // A floating pusher drives the same particles, along the drift only.
  driven.push_back("Ice/pusher=floating");
  const cases::Scene       floating = read(driven);
  const dem::ParticleStore q = cases::make_ice_sheet(floating.ice, floating.water, floating.structure.model.cone);
  ASSERT_EQ(q.size(), p.size());
  for (std::size_t i = 0; i < q.size(); ++i)
    EXPECT_EQ(q.motion[i], p.motion[i] == dem::Motion::prescribed ? dem::Motion::pushed : dem::Motion::free);
  EXPECT_NE(refusal<dem::InputError>("Ice/side strip width=0.001").find("Ice/side strip width"), std::string::npos);
  EXPECT_NE(refusal<dem::InputError>("Ice/side boundary=periodic").find("side boundary"), std::string::npos);
}

TEST(SceneParameters, TheTimeStepIsTheFractionOfTheStableBoundAskedFor)
{
  dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
  for (const double fraction : {0.25, 0.8, 1.0})
    {
      const cases::Scene scene = read({"Ice/width=0.1", "Ice/length=0.1", "Run/time step fraction=" + std::to_string(fraction)});
      const cases::Simulation simulation = scene.build(timer);
      const dem::System      &system     = *simulation.system;
      EXPECT_DOUBLE_EQ(system.time_step(), fraction * system.time_step_limits().bound);
    }
  for (const std::string fraction : {"0", "1.5"})
    EXPECT_NE(refusal<dem::InputError>("Run/time step fraction=" + fraction).find("time step fraction"),
              std::string::npos);
}

TEST(SceneParameters, AnEndDriftEndsEverySpeedAfterTheSameLengthOfIce)
{
  // Runs at several drift speeds cover the same ice: the end time is the drift over the speed,
  // and half the ramp later (the ramp's mean speed is half the drift speed); without an end
  // drift the end time stands.
  for (const double speed : {0.04, 0.2})
    {
      const cases::Scene scene = read({"Ice/drift speed=" + std::to_string(speed), "Run/end drift=1.6",
                                       "Run/end time=3", "Ice/drift ramp time=0.3"});
      EXPECT_DOUBLE_EQ(scene.run.end_time, 1.6 / speed + 0.15);
    }
  EXPECT_EQ(read({"Run/end time=3"}).run.end_time, 3.0);
  EXPECT_NE(refusal<dem::InputError>("Run/end drift=-1").find("Run/end drift=-1"), std::string::npos);
}

TEST(IceSheet, AWindowIsRefusedShorterThanFourPusherDepths)
{
  const std::string message = refusal<dem::InputError>("Ice/window length=0.05");
  EXPECT_NE(message.find("Ice/window length"), std::string::npos) << message;
  EXPECT_NE(message.find("0.1"), std::string::npos) << message;
}

TEST(SampleTimes, EveryPeriodFromTheFirstWithoutDriftEachAtTheNearestStep)
{
  // A period of 2e-4 s sampled at steps of 6e-6 s for 10^5 steps: each sample within half a step
  // of its time, 10^5 x 6e-6 / 2e-4 = 3000 of them after the one at t = 0; the last at the
  // final step, which at_last() knows.
  const double       dt = 6e-6;
  cases::SampleTimes times(2e-4, 2e-4, dt);
  EXPECT_TRUE(times.at_last(0.0));
  int n = 0;
  for (int step = 1; step <= 100000; ++step)
    if (times.due(step * dt))
      {
        ++n;
        EXPECT_LE(std::abs(step * dt - n * 2e-4), 0.5 * dt + 1e-12);
      }
  EXPECT_EQ(n, 3000);
  EXPECT_TRUE(times.at_last(100000 * dt));
  EXPECT_FALSE(times.at_last(100001 * dt));
  cases::SampleTimes never(0.0, 0.0);
  EXPECT_FALSE(never.due(1.0));
}

TEST(SceneParameters, ARunShorterThanHalfItsStepIsRefusedRatherThanDoneWithoutAStep)
{
  dealii::ParameterHandler prm;
  const cases::Scene        scene = cases::Scene::read("", {"Ice/width=0.1", "Ice/length=0.1", "Run/end time=1e-7"}, prm);
  try
    {
      cases::Run run(scene, prm, {"", "unused", false});
      FAIL() << "a run of 1e-7 s was accepted";
    }
  catch (const dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("'Run/end time' = 1e-07 s is shorter than half the time step"),
                std::string::npos)
        << e.what();
    }
}

TEST(PenetrationCheck, BlamesTheStepForAParticleJustThroughTheWallAndAnOpenEdgeForOneDeepInside)
{
  // A particle half a radius through the waterline wall, fast enough to have crossed it since the
  // last check, went through it: the step. One at rest on the axis, 0.19 m inside, came round the
  // surface's open edge (the soft cone's stop of validation/iiv_f1 blamed the step).
  const cases::Scene scene = read({"Ice/width=0.1", "Ice/length=0.1", "Ice/drift speed=0.2"});
  dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
  cases::Simulation simulation = scene.build(timer);
  const structure::ConeGeometry &cone = scene.structure.model.cone;
  const double interval = 1e-3;
  cases::PenetrationCheck check(simulation, cone, interval);
  dem::ParticleStore &p = simulation.system->particles();
  const double        r = p.radius[0];
  const auto message = [&](const dem::Vec3 &position, const dem::Vec3 &velocity) {
    p.position[0] = position, p.velocity[0] = velocity;
    try
      {
        check.start();
      }
    catch (const dem::InstabilityError &e)
      {
        return std::string(e.what());
      }
    return std::string();
  };
  EXPECT_EQ(message(p.position[0], p.velocity[0]), "") << "the sheet as built is outside the cone";
  const std::string through = message(dem::Vec3(cone.centre.x() - cone.radius_at(0.0) + 1.5 * r, cone.centre.y(), 0.0),
                                      dem::Vec3(r / interval, 0.0, 0.0));
  EXPECT_NE(through.find("lower 'Run/time step'"), std::string::npos) << through;
  const std::string deep = message(dem::Vec3(cone.centre.x(), cone.centre.y(), -0.05), dem::Vec3::Zero());
  EXPECT_NE(deep.find("round the surface's open edge"), std::string::npos) << deep;
  EXPECT_NE(deep.find("z = -0.05"), std::string::npos) << deep;
}

TEST(LostParticles, TheWarningSaysHowManyLeftThroughEachFaceAndWhereTheLastOneDid)
{
  // Three spheres leave a box: one upstream, one through a side, one downstream (cleared rubble,
  // not lost). The warning counts the two lost by face and names each one as it left; a second
  // call with nothing new says nothing.
  const dem::Material ice{"ice", 1.0e8, 0.3, 900.0};
  dem::ParticleStore  p;
  const double        speed = 2.0, radius = 0.005; // [m/s], [m]
  p.add(dem::Vec3(-0.05, 0.0, 0.0), radius, ice.density, 0, dem::Vec3(-speed, 0.0, 0.0));
  p.add(dem::Vec3(0.0, 0.05, 0.0), radius, ice.density, 0, dem::Vec3(0.0, speed, 0.0));
  p.add(dem::Vec3(0.05, 0.0, 0.0), radius, ice.density, 0, dem::Vec3(speed, 0.0, 0.0));
  dem::SystemParameters parameters;
  parameters.gravity   = dem::Vec3::Zero();
  parameters.time_step = 1.0e-5;
  parameters.domain    = dem::DomainBox{dem::Vec3(-0.1, -0.1, -0.1), dem::Vec3(0.1, 0.1, 0.1)};
  dem::System system(std::move(p), dem::MaterialTable({ice}, {0.5, 0.3, 0.0}), parameters);
  system.initialize();
  cases::DroppedParticles reported;
  EXPECT_EQ(cases::lost_particles_warning(system, reported), "");
  while (system.particles().size() > 0)
    system.step();
  const std::string warning = cases::lost_particles_warning(system, reported);
  EXPECT_NE(warning.find("2 particles lost"), std::string::npos) << warning;
  EXPECT_NE(warning.find("(upstream 1, through the sides 1, above 0)"), std::string::npos) << warning;
  EXPECT_NE(warning.find("the last through the upstream face: particle 0 at"), std::string::npos) << warning;
  EXPECT_NE(warning.find("moving (-2, 0, 0) m/s"), std::string::npos) << warning;
  EXPECT_NE(warning.find("the last through a side: particle 1 at"), std::string::npos) << warning;
  EXPECT_EQ(warning.find("the top"), std::string::npos) << warning;
  EXPECT_EQ(cases::dropped_particles(system).cleared_downstream, 1u);
  EXPECT_EQ(cases::lost_particles_warning(system, reported), "");
}
