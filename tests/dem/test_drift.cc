// The drift's start-up ramp (dem/drift.h): its speed and drift in closed form, the time to a
// drift as their inverse, and a ramp that moves driven particles by exactly the schedule's drift
// while free ones go their own way, and leaves them at the full speed when it ends.
#include "dem/drift.h"
#include "dem/input_error.h"
#include "dem/system.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe::dem;

TEST(DriftSchedule, TheRampRisesWithoutAJumpAndDriftsHalfItsTimeAtFullSpeed)
{
  const DriftSchedule drift{0.2, 0.5};
  // Speed v (1 - cos(pi t / T)) / 2: at rest at 0, half at T / 2, full at T, no jump there.
  EXPECT_EQ(drift.speed_at(0.0), 0.0);
  EXPECT_NEAR(drift.speed_at(0.25), 0.1, 1e-15);
  EXPECT_NEAR(drift.speed_at(0.5 - 1e-9), 0.2, 1e-12);
  EXPECT_EQ(drift.speed_at(2.0), 0.2);
  // Its integral: v (t - T sin(pi t / T) / pi) / 2, v T / 2 at T, then v (t - T / 2).
  EXPECT_NEAR(drift.drift_at(0.25), 0.1 * (0.25 - 0.5 / M_PI), 1e-15);
  EXPECT_NEAR(drift.drift_at(0.5), 0.05, 1e-15);
  EXPECT_NEAR(drift.drift_at(3.0), 0.2 * 2.75, 1e-15);
  // The drift's rate is the speed (a centred difference).
  for (const double t : {0.05, 0.2, 0.45})
    EXPECT_NEAR((drift.drift_at(t + 1e-6) - drift.drift_at(t - 1e-6)) / 2e-6, drift.speed_at(t), 1e-9);
  // time_to_drift() inverts drift_at(), inside the ramp and after it.
  for (const double t : {0.0, 0.01, 0.3, 0.5, 4.0})
    EXPECT_NEAR(drift.time_to_drift(drift.drift_at(t)), t, 1e-9);
  // Without a ramp the ice drifts at v from the start.
  const DriftSchedule steady{0.2, 0.0};
  EXPECT_EQ(steady.speed_at(0.0), 0.2);
  EXPECT_DOUBLE_EQ(steady.time_to_drift(1.6), 8.0);
}

TEST(DriftSchedule, ANegativeSpeedOrRampIsRefusedByName)
{
  EXPECT_THROW((DriftSchedule{-0.1, 0.2}.check("Ice")), InputError);
  try
    {
      DriftSchedule{0.1, -1.0}.check("Ice");
      FAIL();
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("Ice/drift ramp time"), std::string::npos) << e.what();
    }
  EXPECT_THROW(DriftSchedule{}.time_to_drift(1.0), InputError); // at rest, no drift is ever reached
}

TEST(DriftRamp, DrivenParticlesFollowTheScheduleFreeOnesTheirOwnWayAndTheCurrentTheIce)
{
  // Three spheres far apart, at rest, no gravity: one prescribed, one pushed, one free. Through
  // the ramp the driven ones move by the schedule's drift (each step at its mean speed: exact to
  // rounding at every step); the free one stays put in still water. After the ramp the driven
  // keep the full speed by themselves.
  ParticleStore p;
  const double  radius = 0.005;
  for (int k = 0; k < 3; ++k)
    p.add(Vec3(0.0, k * 10 * radius, 0.0), radius, 900.0, 0, Vec3::Zero());
  p.motion[0] = Motion::prescribed;
  p.motion[1] = Motion::pushed;
  SystemParameters parameters;
  parameters.time_step = 1e-5;
  parameters.gravity   = Vec3::Zero();
  System system(std::move(p), MaterialTable({Material{"ice", 1.0e8, 0.3, 900.0}}, {0.5, 0.3, 0.0}), parameters);
  WaterParameters water;
  water.surface_level = 1.0; // all under water, so that the current's drag acts on the free one
  system.set_water(water);
  system.initialize();
  const DriftSchedule drift{0.2, 0.05};
  DriftRamp           ramp(drift, water);
  const auto x = [&](const std::uint32_t id) { return system.particles().position[system.slot_of(id)]; };
  const auto v = [&](const std::uint32_t id) { return system.particles().velocity[system.slot_of(id)]; };
  double worst = 0.0;
  while (system.time() < 0.1)
    {
      ramp.drive(system);
      system.step();
      for (const std::uint32_t id : {0u, 1u})
        worst = std::max(worst, std::abs(x(id).x() - drift.drift_at(system.time())));
    }
  EXPECT_LT(worst, 1e-14);
  EXPECT_DOUBLE_EQ(v(0).x(), 0.2);
  EXPECT_DOUBLE_EQ(v(1).x(), 0.2);
  // The free sphere, in a current that came up with the ice, was dragged along behind it.
  EXPECT_GT(x(2).x(), 0.0);
  EXPECT_LT(x(2).x(), drift.drift_at(system.time()));
}
