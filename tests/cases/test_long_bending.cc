// Validation (label long): the four-point bending test of the cone scenes' ice is quasi-static at
// its scene's pin speed: halving the speed changes the peak flexural strength by less than the
// calibration's tolerance (2 %), so that the calibration measures the beam and not the loading.
#include "cases/bending/bending_curve.h"
#include "cases/bending/bending_parameters.h"
#include "cases/bending/four_point_bending.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

using namespace floe::cases::bending;

namespace
{
  /// The peak flexural strength [Pa] of the scene @p name of cases/ at its pin speed times @p factor.
  double
  peak_at_speed(const std::string &name, const double factor)
  {
    dealii::ParameterHandler prm;
    BendingParameters        p = BendingParameters::read(std::string(FLOE_CASES_DIR) + "/" + name, {}, prm);
    p.loading.pin_speed *= factor;
    FourPointBending test(p);
    return find_peak(test.run()).stress;
  }
} // namespace

TEST(FourPointBending, HalvingThePinSpeedChangesThePeakByLessThanTheTolerance)
{
  for (const char *name : {"bending_cone_ice.prm", "bending_baltic.prm"})
    {
      const double full = peak_at_speed(name, 1.0), half = peak_at_speed(name, 0.5);
      std::printf("%s: peak %.6g Pa at the scene's pin speed, %.6g Pa at half of it (%+.3f %%)\n", name, full, half,
                  100.0 * (half - full) / full);
      EXPECT_LT(std::abs(half - full), 0.02 * full) << name;
    }
}
