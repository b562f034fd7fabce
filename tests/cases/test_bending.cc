// The four-point bending test (cases/bending/): its formulas on known loads (oracles.md "Bending
// of a beam"), the scene's kind and parameters refused by name, and the DEM beam against the
// continuum: the elastic slope gives the input modulus within the packing's factor, and the
// calibration on a small beam reaches its target.
#include "cases/bending/bending_curve.h"
#include "cases/bending/bending_parameters.h"
#include "cases/bending/calibration.h"
#include "cases/bending/four_point_bending.h"
#include "cases/parameters/scene_kind.h"
#include "cases/scene.h"
#include "dem/input_error.h"

#include <deal.II/base/parameter_handler.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace floe;
using namespace floe::cases::bending;

namespace
{
  /// The study's Baltic beam as the formulas see it (cases.md section 1).
  const FourPointGeometry baltic{4.0, 1.0, 0.5, 0.4};

  /// A scene file with @p text, removed with the object.
  struct SceneFile
  {
    explicit SceneFile(const std::string &text)
    {
      std::ofstream(path) << text;
    }
    ~SceneFile() { std::remove(path.c_str()); }
    std::string path = ::testing::TempDir() + "bending_scene.prm";
  };

  /// The message of the InputError that reading a bending scene with @p override throws, or "".
  std::string
  refusal(const std::string &override)
  {
    try
      {
        dealii::ParameterHandler prm;
        BendingParameters::read("", {"scene=four-point bending", override}, prm);
      }
    catch (const dem::InputError &e)
      {
        return e.what();
      }
    return "";
  }
} // namespace

TEST(FlexuralStress, OfAKnownLoadIsTheFourPointFormula)
{
  // oracles.md: sigma = 3 P a / (b h^2), a = (L - L_i)/2 = 1.5 m: 10 kN on the Baltic beam gives
  // 3 * 1e4 * 1.5 / (0.5 * 0.16) = 562.5 kPa (exact in binary up to rounding).
  EXPECT_NEAR(flexural_stress(baltic, 1.0e4), 562.5e3, 1e-9 * 562.5e3);
  // Linear in the load.
  EXPECT_NEAR(flexural_stress(baltic, 2.0e4), 2.0 * flexural_stress(baltic, 1.0e4), 1e-9 * 562.5e3);
}

TEST(ApparentModulus, OfAnEulerBernoulliCurveIsItsModulus)
{
  // The two-point formula of cases.md section 1 inverts oracles.md's mid-span deflection: a curve
  // made of that deflection gives back its E to rounding, and the points at 20 % and 50 % of the
  // peak interpolate between samples exactly (the curve is linear).
  const double               e = 4.15e9;
  std::vector<BendingSample> curve;
  for (int k = 0; k <= 100; ++k)
    {
      const double force = 123.0 * k;
      curve.push_back({0.01 * k, 0.0, elastic_midspan_deflection(baltic, e, force), force,
                       flexural_stress(baltic, force), 0});
    }
  const ModulusFit fit = two_point_modulus(curve, baltic, modulus_fraction_a, modulus_fraction_b);
  EXPECT_NEAR(fit.modulus, e, 1e-9 * e);
  EXPECT_NEAR(fit.stress_a, 0.2 * flexural_stress(baltic, 12300.0), 1e-9 * fit.stress_b);
  EXPECT_EQ(find_peak(curve).index, 100u);
}

TEST(BendingPeak, AStressReachedInAJoltIsNotTheBeamsStrength)
{
  // A beam loaded at 1 kPa per um of pin travel breaks its first bond at 50 kPa, reloads, rebounds
  // 7 kPa past its peak in one um, carries on to 58 kPa and, in the sample of its collapse,
  // jolts to 100 kPa as its pieces jam against the pins (a three-layer beam's did to 1.7 times
  // its quasi-static peak). The peak is the 58 kPa of the quasi-static curve: the rebound and
  // the jolt rise faster than twice the elastic rate; each sample after the rebound rises 1 kPa.
  std::vector<BendingSample> curve;
  const auto add = [&curve](double stress_kpa, std::size_t broken) {
    const double pin = 1e-6 * curve.size();
    curve.push_back({0.01 * curve.size(), pin, pin, 0.0, 1e3 * stress_kpa, broken});
  };
  for (int k = 0; k <= 50; ++k)
    add(k, 0);
  for (double stress : {40.0, 43.0, 46.0, 49.0, 56.0})
    add(stress, 1);
  for (int k = 51; k <= 58; ++k)
    add(k, 2);
  add(100.0, 40);
  add(0.0, 90);
  const BendingPeak peak = find_peak(curve);
  EXPECT_EQ(peak.index, curve.size() - 3);
  EXPECT_DOUBLE_EQ(peak.stress, 58e3);
  // Without the two jolts the peak is the curve's highest stress, wherever it is.
  curve[55].flexural_stress = 50.5e3;
  curve[64].flexural_stress = 58.5e3;
  EXPECT_DOUBLE_EQ(find_peak(curve).stress, 58.5e3);
  EXPECT_EQ(find_peak(curve).index, 64u);
}

TEST(BendingScene, TheKindIsReadFirstAndConeIsTheDefault)
{
  EXPECT_EQ(cases::read_scene_kind("", {}), cases::SceneKind::cone);
  const SceneFile bending("set scene = four-point bending\nsubsection Beam\n  set length = 3\nend\n");
  EXPECT_EQ(cases::read_scene_kind(bending.path, {}), cases::SceneKind::four_point_bending);
  EXPECT_EQ(cases::read_scene_kind(bending.path, {"scene=cone"}), cases::SceneKind::cone);
  // The cone scene's reader refuses a bending scene by its kind.
  dealii::ParameterHandler prm;
  EXPECT_THROW(cases::Scene::read(bending.path, {}, prm), dem::InputError);
}

TEST(BendingScene, BadValuesAreRefusedByName)
{
  EXPECT_NE(refusal("Loading/pin spacing=5").find("'Loading/pin spacing"), std::string::npos);
  EXPECT_NE(refusal("Loading/span=5").find("'Loading/span"), std::string::npos);
  EXPECT_NE(refusal("Loading/pin speed=0").find("'Loading/pin speed' = 0"), std::string::npos);
  EXPECT_NE(refusal("Beam/particle diameter=0").find("'Beam/particle diameter' = 0"), std::string::npos);
  EXPECT_NE(refusal("Run/local damping=1").find("local damping"), std::string::npos);
  // An entry the scene does not declare is an error, not skipped.
  EXPECT_NE(refusal("Beam/colour=white").find("colour"), std::string::npos);
  EXPECT_NE(refusal("Beam/Bonds/failure criterion=maybe").find("failure criterion"), std::string::npos);
}

TEST(BendingScene, DefaultsAreTheBalticBeam)
{
  dealii::ParameterHandler prm;
  const BendingParameters  p = BendingParameters::read("", {"scene=four-point bending"}, prm);
  // cases.md section 1: 4 m x 0.5 m of 3 layers of 0.152 m, E = 4.15 GPa, 0.375 MPa, span 4 m, pins 1 m.
  EXPECT_EQ(p.beam.length, 4.0);
  EXPECT_EQ(p.beam.particle_diameter, 0.152);
  EXPECT_EQ(p.beam.n_layers, 3u);
  EXPECT_EQ(p.beam.material.youngs_modulus, 4.15e9);
  EXPECT_EQ(p.beam.bonds.youngs_modulus, 4.15e9);
  EXPECT_EQ(p.beam.bonds.tensile_strength, 0.375e6);
  EXPECT_EQ(p.beam.bonds.shear_strength, 0.375e6);
  EXPECT_FALSE(p.beam.bonds.absolute_normal_force);
  EXPECT_EQ(p.loading.span, 4.0);
  EXPECT_EQ(p.loading.pin_spacing, 1.0);
}

namespace
{
  /// The scene @p name of cases/ (FLOE_CASES_DIR, from tests/cases/CMakeLists.txt), with @p overrides.
  BendingParameters
  scene(const std::string &name, const std::vector<std::string> &overrides = {})
  {
    dealii::ParameterHandler prm;
    return BendingParameters::read(std::string(FLOE_CASES_DIR) + "/" + name, overrides, prm);
  }

  /// The peak flexural strength [Pa] at bond strength @p x [Pa] of a short beam of the cone
  /// scenes' ice: half the span of bending_cone_ice.prm (L/h = 5, 60 particles), its pins at
  /// 0.4 mm/s, which is quasi-static for it (its peak at 0.2 mm/s is 0.24 % higher).
  double
  short_cone_ice_peak(const double x)
  {
    BendingParameters p = scene("bending_cone_ice.prm", {"Beam/length=0.112", "Loading/span=0.112",
                                                         "Loading/pin spacing=0.028", "Loading/pin speed=4e-4",
                                                         "Loading/max pin displacement=5e-4"});
    p.beam.bonds.tensile_strength = p.beam.bonds.shear_strength = x;
    FourPointBending test(p);
    return find_peak(test.run()).stress;
  }
} // namespace

TEST(FourPointBending, ElasticSlopeGivesTheInputModulusWithinThePackingsFactor)
{
  // The cone scenes' ice beam with unbreakable bonds, bent to 0.12 mm at the pins (most of the
  // way to its first broken bond at 33 kPa): elastic throughout.
  BendingParameters p = scene("bending_cone_ice.prm", {"Beam/Bonds/tensile strength=1e9",
                                                       "Beam/Bonds/shear strength=1e9",
                                                       "Loading/max pin displacement=1.2e-4"});
  FourPointBending                 test(p);
  const std::vector<BendingSample> curve = test.run();
  const ModulusFit fit   = two_point_modulus(curve, test.geometry(), modulus_fraction_a, modulus_fraction_b);
  const ModulusFit lower = two_point_modulus(curve, test.geometry(), 0.1, 0.3);
  const double     e     = p.beam.material.youngs_modulus;
  std::printf("apparent modulus %.4g Pa = %.4f E (from 10 %% and 30 %%: %.4f E)\n", fit.modulus, fit.modulus / e,
              lower.modulus / e);
  // Linear elastic: the slope of the lower part of the curve is the slope of the upper part
  // (the rollers' Hertz seating is outside both, the deflection taken relative to the supports);
  // 2 %, the calibration's tolerance.
  EXPECT_NEAR(lower.modulus / fit.modulus, 1.0, 0.02);
  // cases.md 1 / oracles.md: the lattice's apparent modulus is not its bonds' E. For central
  // springs alone, a close-packed lattice has Young's modulus 2k/a = 1.11 E in its close-packed
  // planes (k = E pi R^2 / d, a = sqrt(2) d), which the bonds' shear and bending stiffness raise,
  // and Timoshenko shear at L/h = 10 lowers by 2.5 %: the band 1.11 +- 0.15 holds what the
  // unquantified share of the shear springs and the two-layer beam's surfaces may do. Measured:
  // 1.18 (the study's three-layer beam: 1.05).
  EXPECT_GT(fit.modulus / e, 1.11 - 0.15);
  EXPECT_LT(fit.modulus / e, 1.11 + 0.15);
}

TEST(FourPointBending, CalibrationOnASmallBeamReachesItsTarget)
{
  // A short beam of the cone scenes' ice calibrated to the study's 38 kPa (cases.md section 1).
  const CalibrationTarget target{38.0e3, 0.02, 33.0e3};
  const CalibrationResult r = calibrate_bond_strength(short_cone_ice_peak, target);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LE(std::abs(r.flexural_strength - 38.0e3), 0.02 * 38.0e3);
  // The result is a run of the test: the same bond strength gives the same peak (deterministic).
  EXPECT_EQ(short_cone_ice_peak(r.bond_strength), r.flexural_strength);
  // Nearly proportional (the search's premise): bracketed by the first proportional guess.
  EXPECT_LE(r.runs.size(), 4u);
  std::printf("calibrated bond strength %.6g Pa in %zu runs\n", r.bond_strength, r.runs.size());
}
