// The bond-strength search (cases/bending/calibration.h) on synthetic monotone curves, without
// any DEM: it converges to the stated tolerance in few runs, and it reports, rather than hides, a
// curve it cannot bracket.
#include "cases/bending/calibration.h"
#include "dem/input_error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe::cases::bending;

namespace
{
  constexpr double target = 38.0e3; // the cone case's flexural strength [Pa]

  CalibrationTarget
  aim(const double tolerance = 0.02, const double first_guess = 33.0e3)
  {
    return {target, tolerance, first_guess};
  }

  /// Counts the runs of a curve.
  struct Counted
  {
    std::function<double(double)> curve;
    int                           runs = 0;
    double operator()(const double x) { return ++runs, curve(x); }
  };
} // namespace

TEST(Calibration, ConvergesOnAMonotoneCurveWithinTheTolerance)
{
  // A curve that is monotone but not proportional (the lattice's strength need not be): 0.8 x^1.05.
  Counted                 curve{[](const double x) { return 0.8 * std::pow(x, 1.05); }};
  const CalibrationResult r = calibrate_bond_strength(std::ref(curve), aim());
  ASSERT_TRUE(r.converged) << r.message;
  // The stopping rule itself: |sigma_f - target| <= tolerance * target, and the result is that run.
  EXPECT_LE(std::abs(r.flexural_strength - target), 0.02 * target);
  EXPECT_DOUBLE_EQ(r.flexural_strength, 0.8 * std::pow(r.bond_strength, 1.05));
  // Near-proportional: the proportional guess lands within a few tolerances, so a handful of runs.
  EXPECT_LE(curve.runs, 4);
  EXPECT_EQ(static_cast<int>(r.runs.size()), curve.runs);
}

TEST(Calibration, IllinoisConvergesSuperlinearlyToATightTolerance)
{
  // A strongly curved monotone curve and a tolerance of 1e-9: plain regula falsi would creep from
  // one side; Illinois halves the stuck end's weight and closes in a few more runs.
  Counted                 curve{[](const double x) { return 1.0e4 * std::sqrt(x / 1.0e3) + 0.2 * x; }};
  const CalibrationResult r = calibrate_bond_strength(std::ref(curve), aim(1.0e-9, 1.0e3));
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LE(std::abs(r.flexural_strength - target), 1.0e-9 * target);
  EXPECT_LE(curve.runs, 14);
}

TEST(Calibration, AFirstGuessWithinTheToleranceIsTheOnlyRun)
{
  Counted                 curve{[](const double x) { return 1.01 * target / 33.0e3 * x; }};
  const CalibrationResult r = calibrate_bond_strength(std::ref(curve), aim());
  ASSERT_TRUE(r.converged);
  EXPECT_EQ(curve.runs, 1);
  EXPECT_EQ(r.bond_strength, 33.0e3);
}

TEST(Calibration, ADecreasingCurveIsReportedAsNotBracketed)
{
  // Not monotone increasing: the proportional guess moves away from the target, and the search
  // says so after that one guess instead of wandering.
  Counted                 curve{[](const double x) { return 1.0e9 / x; }};
  const CalibrationResult r = calibrate_bond_strength(std::ref(curve), aim());
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(curve.runs, 2);
  EXPECT_NE(r.message.find("no bracket"), std::string::npos) << r.message;
  // The best run is reported: the first (the closer of the two).
  EXPECT_EQ(r.bond_strength, 33.0e3);
}

TEST(Calibration, AnUnreachableTargetEndsAfterTheBracketingRuns)
{
  // A strength that saturates below the target: no guess crosses it, and the search stops once
  // the guesses come no closer, within its six bracketing guesses after the first run.
  Counted                 curve{[](const double x) { return 30.0e3 * (1.0 - std::exp(-x / 1.0e4)); }};
  const CalibrationResult r = calibrate_bond_strength(std::ref(curve), aim());
  EXPECT_FALSE(r.converged);
  EXPECT_LE(curve.runs, 7);
  EXPECT_NE(r.message.find("no bracket"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("within its reach"), std::string::npos) << r.message;
}

TEST(Calibration, ARunWithoutStrengthStopsTheSearch)
{
  Counted                 curve{[](double) { return 0.0; }};
  const CalibrationResult r = calibrate_bond_strength(std::ref(curve), aim());
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(curve.runs, 1);
  EXPECT_NE(r.message.find("no positive finite peak"), std::string::npos) << r.message;
}

TEST(Calibration, RefusesAToleranceOutOfRangeByItsOptionName)
{
  try
    {
      calibrate_bond_strength([](const double x) { return x; }, aim(0.7));
      FAIL() << "a tolerance of 0.7 was accepted";
    }
  catch (const floe::dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("'--tolerance' = 0.7"), std::string::npos) << e.what();
    }
}
