// How the ice starts (Ice/drift ramp time). A sheet set moving at full speed meets the cone with
// an impact: the stress wave it sends back, about rho c v = 900 x 333 x 0.2 = 60 kPa at 0.2 m/s
// (c = sqrt(E / rho) in the study's ice), is twice the bond strength, and it breaks bonds far
// behind the front within a few wave transits of the sheet. Brought up to speed from rest,
// touching the cone, the same sheet pushed further into the cone takes the load with no bond
// broken away from it. The sheet is 1 m long, three flexural lengths (0.32 m), so that the
// clamped pusher at its back does not take the cone's bending moment.
#include "cases/scene.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

using namespace floe;

namespace
{
  struct Start
  {
    double drift;     ///< how far the ice drifted into the cone [m]
    double peak_fx;   ///< the largest Fx on the cone [N]
    int    far_broken; ///< bonds broken more than 0.1 m behind the sheet's front
  };

  Start
  start(const double ramp_time, const double end_time)
  {
    dealii::ParameterHandler prm;
    const cases::Scene scene = cases::Scene::read(
      "", {"Ice/width=0.25", "Ice/length=1", "Ice/drift speed=0.2", "Ice/drift ramp time=" + std::to_string(ramp_time)},
      prm);
    dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
    cases::Simulation   simulation = scene.build(timer);
    const dem::ParticleStore &p = simulation.system->particles();
    const dem::Vec3 front = *std::max_element(p.position.begin(), p.position.end(),
                                           [](const dem::Vec3 &a, const dem::Vec3 &b) { return a.x() < b.x(); });
    Start result{0.0, 0.0, 0};
    while (simulation.system->time() < end_time)
      {
        simulation.step();
        result.peak_fx = std::max(result.peak_fx, simulation.wall().total_force().x());
      }
    result.drift = scene.ice.drift().drift_at(simulation.system->time());
    for (const dem::BrokenBond &b : simulation.system->broken_bonds())
      result.far_broken += b.position.x() < front.x() - 0.1;
    return result;
  }
} // namespace

TEST(DriftStart, AnImpactAtFullSpeedCracksTheSheetFarFromTheConeARampedStartDoesNot)
{
  const Start impact = start(0.0, 0.015);
  const Start ramped = start(0.2, 0.1);
  EXPECT_GT(impact.far_broken, 10) << "peak Fx " << impact.peak_fx << " N";
  EXPECT_EQ(ramped.far_broken, 0) << "peak Fx " << ramped.peak_fx << " N";
  // The ramped sheet went further into the cone and loaded it: the test compares like with like.
  EXPECT_GT(ramped.drift, impact.drift);
  EXPECT_GT(ramped.peak_fx, 1.0);
}
