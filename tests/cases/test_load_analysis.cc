// The load analysis against signals whose answers are known: Welch's spectrum finds the
// frequency of a noisy saw-tooth, the statistics and their batch-means uncertainty are those of
// the signal, the breaking events are the saw-tooth's teeth, and the depth and polar profiles of a
// real cone run add up to the total force on the structure at every step.
#include "cases/analysis/breaking_events.h"
#include "cases/analysis/load_profiles.h"
#include "cases/analysis/load_statistics.h"
#include "cases/analysis/spectrum.h"
#include "cases/scene.h"

#include <deal.II/base/timer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

using namespace floe;
using namespace floe::cases::analysis;

namespace
{
  /// A saw-tooth of @p frequency [Hz] rising from 0 to @p amplitude, sampled at @p rate [Hz] for
  /// @p duration [s], plus Gaussian noise of standard deviation @p noise.
  std::vector<double>
  saw_tooth(const double frequency, const double amplitude, const double noise, const double rate,
            const double duration, std::mt19937 &random)
  {
    std::normal_distribution<double> gauss(0.0, noise);
    std::vector<double>              x;
    for (int i = 0; i < static_cast<int>(duration * rate); ++i)
      {
        const double phase = std::fmod(i / rate * frequency, 1.0);
        x.push_back(amplitude * phase + gauss(random));
      }
    return x;
  }

  /// Bins of @p per_bin consecutive values of @p x.
  std::vector<StepSums>
  binned(const std::vector<double> &x, const std::size_t per_bin)
  {
    std::vector<StepSums> bins((x.size() + per_bin - 1) / per_bin);
    for (std::size_t i = 0; i < x.size(); ++i)
      bins[i / per_bin].add(x[i]);
    return bins;
  }
} // namespace

TEST(Spectrum, WelchFindsTheFrequencyOfANoisySawTooth)
{
  // 1.43 Hz (the study's 7.15 Hz per m/s at 0.2 m/s), 40 N teeth, noise of 5 N, 1 kHz for 20 s:
  // four segments of 5 s resolve 0.2 Hz; the parabola through the peak must land within half a
  // bin of the true frequency.
  std::mt19937              random(7);
  const double              f = 1.43, rate = 1000.0;
  const std::vector<double> x = saw_tooth(f, 40.0, 5.0, rate, 20.0, random);
  const PowerSpectrum       s = welch_spectrum(x, rate, x.size() / 4);
  EXPECT_EQ(s.n_segments, 7u);
  EXPECT_DOUBLE_EQ(s.resolution, 0.2);
  EXPECT_NEAR(dominant_frequency(s), f, 0.5 * s.resolution);
}

TEST(Spectrum, DensityIntegratesToTheVariance)
{
  // Parseval with the Hann window's power normalisation: the one-sided density's integral is the
  // variance of a stationary signal (a sine of amplitude A: A^2 / 2), to the leakage of the
  // window (a few per cent for a tone between bins).
  const double        rate = 200.0, amplitude = 3.0;
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i)
    x.push_back(amplitude * std::sin(2.0 * M_PI * 7.3 * i / rate));
  const PowerSpectrum s        = welch_spectrum(x, rate, 2000);
  double              integral = 0.0;
  for (const double p : s.density)
    integral += p * s.resolution;
  EXPECT_NEAR(integral, amplitude * amplitude / 2.0, 0.02 * amplitude * amplitude / 2.0);
  EXPECT_NEAR(dominant_frequency(s), 7.3, 0.5 * s.resolution);
}

TEST(Spectrum, APeakAtTheLowerEdgeOfTheSearchIsNotExtrapolatedBelowIt)
{
  // A slow drift of the load (most power in bin 1, below the band searched) and a weak tone:
  // the dominant frequency stays within half a bin of a searched bin, never below 1.5 bins.
  const double        rate = 100.0;
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i)
    x.push_back(10.0 * std::sin(2.0 * M_PI * 0.05 * i / rate) + 0.1 * std::sin(2.0 * M_PI * 9.0 * i / rate));
  const PowerSpectrum s = welch_spectrum(x, rate, 1000);
  EXPECT_GE(dominant_frequency(s), 1.5 * s.resolution);
}

TEST(LoadStatistics, ASineHasItsKnownMomentsAndExtremes)
{
  // 10 periods of A sin: mean 0, std A / sqrt 2, max A, min -A (sampled finely enough that the
  // extremes are within 1e-6 of A).
  const double        amplitude = 2.5;
  std::vector<double> x;
  for (int i = 0; i < 100000; ++i)
    x.push_back(amplitude * std::sin(2.0 * M_PI * 10.0 * i / 100000.0));
  const SeriesStatistics s = batch_statistics(binned(x, 100), 10);
  EXPECT_NEAR(s.mean.value, 0.0, 1e-9);
  EXPECT_NEAR(s.standard_deviation.value, amplitude / std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(s.max.value, amplitude, 1e-6);
  EXPECT_NEAR(s.min.value, -amplitude, 1e-6);
  // every batch holds one whole period: the batches agree, and so the uncertainties vanish
  EXPECT_LT(s.mean.uncertainty, 1e-9);
  EXPECT_LT(s.standard_deviation.uncertainty, 1e-6);
  EXPECT_EQ(s.n_steps, 100000u);
}

TEST(LoadStatistics, TheUncertaintyOfTheMeanOfWhiteNoiseIsSigmaOverRootN)
{
  // Independent Gaussian values (mean 13.6, sigma 8): the batch-means standard error must be
  // sigma / sqrt(N); with 32 batches its own relative spread is 1 / sqrt(2 * 31) = 13 %, so 40 %
  // (3 of those) bounds it; the mean itself lies within 4 standard errors.
  std::mt19937                     random(11);
  std::normal_distribution<double> gauss(13.6, 8.0);
  std::vector<double>              x(64000);
  for (double &v : x)
    v = gauss(random);
  const SeriesStatistics s        = batch_statistics(binned(x, 100), 32);
  const double           expected = 8.0 / std::sqrt(64000.0);
  EXPECT_NEAR(s.mean.uncertainty, expected, 0.4 * expected);
  EXPECT_NEAR(s.mean.value, 13.6, 4.0 * expected);
  EXPECT_NEAR(s.standard_deviation.value, 8.0, 0.05);
  EXPECT_EQ(s.n_batches, 32);
}

TEST(BreakingEvents, EveryToothOfANoisySawToothIsOneEvent)
{
  // 20 s of a 1.43 Hz saw-tooth (28 teeth, 40 N) with 2 N of noise, binned to 1 ms: with a
  // prominence of one standard deviation of the signal (about 12 N) every tooth is found once
  // and no noise peak is, and the mean period is 1 / 1.43 s within its standard error.
  std::mt19937              random(3);
  const double              f = 1.43, rate = 1000.0;
  const std::vector<double> x = saw_tooth(f, 40.0, 2.0, rate, 20.0, random);
  std::vector<double>       t;
  for (std::size_t i = 0; i < x.size(); ++i)
    t.push_back(i / rate);
  const double         sigma  = batch_statistics(binned(x, 1), 2).standard_deviation.value;
  const BreakingEvents events = find_breaking_events(t, x, sigma);
  const int            teeth  = static_cast<int>(std::floor(20.0 * f)); // the last is cut at 20 s
  EXPECT_NEAR(static_cast<int>(events.times.size()), teeth, 1);
  EXPECT_NEAR(events.period.value, 1.0 / f, 3.0 * events.period.uncertainty + 1.0 / rate);
}

TEST(LoadProfiles, TheirBinsSumToTheTotalForceAtEveryStepOfAConeRun)
{
  // A small sheet on the study's rigid cone for 300 steps after the first contact: at every step
  // the depth bins and the polar sectors each add up to the total force on the wall; their
  // time means add up to the mean total force.
  dealii::ParameterHandler prm;
  const cases::Scene       scene =
    cases::Scene::read("", {"Ice/width=0.15", "Ice/length=0.1", "Ice/initial gap=0.0005", "Ice/drift speed=0.2"}, prm);
  dealii::TimerOutput timer(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times);
  cases::Simulation   simulation = scene.build(timer);
  const dem::TriangleMeshWall &wall = simulation.wall();
  LoadProfiles profiles(wall.vertices(), wall.triangles(), dem::Vec3::Zero(), 0.005, 10.0);
  std::vector<dem::Vec3> depth, polar;
  dem::Vec3              total_sum = dem::Vec3::Zero();
  int                    steps     = 0;
  while (steps < 300 && simulation.system->n_steps() < 20000)
    {
      simulation.step();
      if (wall.n_contacts() == 0 && steps == 0)
        continue;
      profiles.add_step(wall.triangle_forces(), wall.loaded_triangles());
      profiles.bin_forces(wall.triangle_forces(), wall.loaded_triangles(), depth, polar);
      dem::Vec3 depth_sum = dem::Vec3::Zero(), polar_sum = dem::Vec3::Zero();
      for (const dem::Vec3 &f : depth)
        depth_sum += f;
      for (const dem::Vec3 &f : polar)
        polar_sum += f;
      const dem::Vec3 total = wall.total_force();
      // every triangle outside the loaded list carries nothing
      dem::Vec3 all_triangles = dem::Vec3::Zero();
      for (const dem::Vec3 &f : wall.triangle_forces())
        all_triangles += f;
      ASSERT_LE((all_triangles - total).norm(), 1e-9 * (1.0 + total.norm())) << "step " << steps;
      ASSERT_LE((depth_sum - total).norm(), 1e-9 * (1.0 + total.norm())) << "step " << steps;
      ASSERT_LE((polar_sum - total).norm(), 1e-9 * (1.0 + total.norm())) << "step " << steps;
      total_sum += total;
      ++steps;
    }
  ASSERT_EQ(steps, 300) << "the ice never touched the cone";
  EXPECT_GT(total_sum.x(), 0.0);
  for (const ProfileSums *p : {&profiles.depth(), &profiles.polar()})
    {
      dem::Vec3 mean = dem::Vec3::Zero();
      for (const dem::Vec3 &f : p->force_sum)
        mean += f;
      EXPECT_LE((mean - total_sum).norm(), 1e-9 * total_sum.norm());
    }
  // the ice meets the cone at the waterline on its upstream side: the largest mean load lies in
  // the sectors round 0 degrees and in the depth bins within a sheet thickness of z = 0
  const auto &polar_sums = profiles.polar().magnitude_sum;
  const int   sector     = std::max_element(polar_sums.begin(), polar_sums.end()) - polar_sums.begin();
  EXPECT_LT(std::abs(profiles.polar_bins().centre(sector)), 45.0);
  const auto &depth_sums = profiles.depth().magnitude_sum;
  const int   bin        = std::max_element(depth_sums.begin(), depth_sums.end()) - depth_sums.begin();
  EXPECT_LT(std::abs(profiles.depth_bins().centre(bin)), 0.03);
}

TEST(LoadProfiles, APressureIsTheNormalForceOverTheArea)
{
  // One triangle in the plane z = 0 of area 1/2: a force (3, 4, -2) N gives a pressure of 4 Pa.
  const std::vector<dem::Vec3> vertices{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  LoadProfiles                 profiles(vertices, {{0, 1, 2}}, dem::Vec3(-1, 0, 0), 0.1, 10.0);
  profiles.add_step({dem::Vec3(3, 4, -2)}, {0});
  profiles.add_step({dem::Vec3(0, 0, 0)}, {});
  EXPECT_DOUBLE_EQ(profiles.pressure_max()[0], 4.0);
  EXPECT_DOUBLE_EQ(profiles.pressure_sum()[0], 4.0);
  EXPECT_EQ(profiles.n_steps(), 2u);
}
