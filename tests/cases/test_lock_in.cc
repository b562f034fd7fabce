// The lock-in indicator on synthetic signals whose answer is known: a single-degree-of-freedom
// structure (f1 = 1.6 Hz, 2 % damping) driven by a saw-tooth ice load whose teeth come at f1 is
// captured and locked; the same structure under teeth at 2.7 f1 is neither: it follows the teeth.
#include "cases/analysis/lock_in.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace floe::cases::analysis;

namespace
{
  constexpr double f1 = 1.6, damping_ratio = 0.02, rate = 500.0, duration = 60.0, settled = 20.0;

  struct Signals
  {
    std::vector<double> load, velocity; ///< [N], [m/s], after the transient
  };

  /// A saw-tooth load rising at 10 N per tooth, its teeth @p tooth_frequency [Hz] apart on
  /// average with a 5 % random jitter of each period, and the velocity of a unit mass on a spring
  /// and dashpot (f1, damping_ratio) under it, integrated by the semi-implicit Euler step at
  /// rate (omega dt = 0.02); both sampled at rate after the transient has decayed.
  Signals
  structure_under_teeth(const double tooth_frequency, const unsigned seed)
  {
    std::mt19937                     random(seed);
    std::uniform_real_distribution<> jitter(0.95, 1.05);
    const double                     omega = 2.0 * M_PI * f1, dt = 1.0 / rate;
    double                           x = 0.0, v = 0.0, tooth_start = 0.0, period = 1.0 / tooth_frequency;
    Signals                          s;
    for (int i = 0; i < static_cast<int>(duration * rate); ++i)
      {
        const double t = i * dt;
        if (t - tooth_start >= period)
          tooth_start += period, period = jitter(random) / tooth_frequency;
        const double load = 10.0 * (t - tooth_start) / period;
        v += dt * (load - 2.0 * damping_ratio * omega * v - omega * omega * x);
        x += dt * v;
        if (t >= settled)
          s.load.push_back(load), s.velocity.push_back(v);
      }
    return s;
  }

  constexpr std::size_t segment = static_cast<std::size_t>(8.0 * rate); // 8 s: 0.125 Hz resolution
} // namespace

TEST(BandShare, ASineHasAllItsVarianceInTheBandRoundItsFrequencyAndNoneElsewhere)
{
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i)
    x.push_back(3.0 + std::sin(2.0 * M_PI * 2.3 * i / rate));
  const PowerSpectrum s = welch_spectrum(x, rate, segment);
  EXPECT_GT(band_share(s, 2.3, 0.25), 0.99);
  EXPECT_LT(band_share(s, 4.6, 0.25), 1e-3);
}

TEST(LockInIndicator, TeethAtTheNaturalFrequencyAreCapturedAndLocked)
{
  const Signals         s = structure_under_teeth(f1, 1);
  const LockInIndicator r = lock_in_indicator(s.load, s.velocity, rate, segment, f1, 0.2);
  EXPECT_NEAR(r.resolution, 0.125, 1e-12);
  EXPECT_NEAR(r.band_half_width, 0.16, 1e-12);
  EXPECT_TRUE(r.resolved);
  EXPECT_NEAR(r.load_frequency, f1, 0.05);
  EXPECT_NEAR(r.response_frequency, f1, 0.05);
  EXPECT_GT(r.response_share, 0.9);
  EXPECT_TRUE(r.captured);
  EXPECT_TRUE(r.locked);
  double peak = 0.0;
  for (const double v : s.velocity)
    peak = std::max(peak, std::abs(v));
  EXPECT_DOUBLE_EQ(r.peak_velocity, peak);
  EXPECT_DOUBLE_EQ(r.peak_velocity_over_drift, peak / 0.2);
}

TEST(LockInIndicator, TeethAwayFromTheNaturalFrequencyAreNeitherCapturedNorLockedTheStructureFollowsThem)
{
  const Signals         s = structure_under_teeth(2.7 * f1, 2);
  const LockInIndicator r = lock_in_indicator(s.load, s.velocity, rate, segment, f1, 0.2);
  EXPECT_NEAR(r.load_frequency, 2.7 * f1, 0.1);
  EXPECT_LT(r.load_share, 0.05);
  EXPECT_FALSE(r.captured);
  EXPECT_FALSE(r.locked);
  EXPECT_NEAR(r.response_frequency, 2.7 * f1, 0.1);
  EXPECT_LT(r.response_share, 0.2); // the teeth's jitter rings it at f1 a little
}

TEST(LockInIndicator, SegmentsTooShortForTheNaturalFrequencyWidenTheBandAndAreNotResolved)
{
  // 1 s segments: a 1 Hz resolution, coarser than f1 / 10, so the band is the resolution
  const Signals         s = structure_under_teeth(f1, 1);
  const LockInIndicator r = lock_in_indicator(s.load, s.velocity, rate, static_cast<std::size_t>(rate), f1, 0.2);
  EXPECT_NEAR(r.resolution, 1.0, 1e-12);
  EXPECT_NEAR(r.band_half_width, 1.0, 1e-12);
  EXPECT_FALSE(r.resolved);
}

TEST(LockInIndicator, SeriesTooShortForASpectrumGiveNoIndicator)
{
  const LockInIndicator r = lock_in_indicator({1.0, 2.0}, {0.1, 0.2}, rate, segment, f1, 0.2);
  EXPECT_EQ(r.resolution, 0.0);
  EXPECT_FALSE(r.resolved);
  EXPECT_FALSE(r.captured);
  EXPECT_FALSE(r.locked);
}
