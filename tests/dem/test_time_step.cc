// The time-step limits of a scene (dem/time_step.h, physics.md section 6): the Hertz contact time
// of the particle–wall pairs, and the step the default scene's ice gets from the bond limit.
#include "dem/bond/bond_frequency.h"
#include "dem/input_error.h"
#include "dem/lattice.h"
#include "dem/system.h"
#include "dem/time_step.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace floe::dem;

namespace
{
  const Material              ice{"ice", 1.0e8, 0.3, 900.0};
  const InteractionProperties ice_on_ice{0.1, 0.3, 0.0};

  /// Y* = 1 / ((1 - nu_a^2) / E_a + (1 - nu_b^2) / E_b) [Pa] (physics.md section 2).
  double
  effective_modulus(const Material &a, const Material &b)
  {
    return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                  (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  }

  /// A row of the study's 12.3 mm ice spheres.
  ParticleStore
  row_of_spheres()
  {
    ParticleStore p;
    for (int k = 0; k < 4; ++k)
      p.add(Vec3(0.0123 * k, 0.0, 0.0), 0.00615, ice.density, 0);
    return p;
  }
} // namespace

TEST(TimeStep, SteelWallShortensTheHertzLimitByTheClosedFormRatio)
{
  // t_H = 2.87 (m*^2 / (R* Y*^2 v))^0.2: two equal spheres have m* = m/2, R* = R/2 and
  // Y*_pp = E / (2 (1 - nu^2)); a sphere on a wall m* = m, R* = R and Y*_pw of ice on steel.
  // So t_pw / t_pp = (2 Y*_pp^2 / Y*_pw^2)^0.2 = 0.871 for steel; every quantity is computed
  // in double precision, hence 1e-12.
  const ParticleStore particles = row_of_spheres();
  const MaterialTable materials({ice}, ice_on_ice);
  PlaneWall           steel_floor{PlaneWallParameters()};
  steel_floor.prepare(materials);
  const TimeStepLimits without = compute_time_step_limits(particles, materials, nullptr, {}, 1.0);
  const TimeStepLimits with =
    compute_time_step_limits(particles, materials, nullptr, {steel_floor}, 1.0);

  const Material steel = PlaneWallParameters().material;
  const double   moduli = effective_modulus(ice, ice) / effective_modulus(ice, steel);
  const double   ratio  = std::pow(2.0 * moduli * moduli, 0.2);
  EXPECT_NEAR(with.contact / without.contact, ratio, 1e-12);
  EXPECT_LT(with.contact, without.contact);

  // A wall of ice is softer than the pair (Y*_pw = 2 Y*_pp, ratio 2^0.2 > 1): the pair binds.
  PlaneWallParameters ice_floor;
  ice_floor.material = ice;
  PlaneWall soft_floor(ice_floor);
  soft_floor.prepare(materials);
  EXPECT_EQ(compute_time_step_limits(particles, materials, nullptr, {soft_floor}, 1.0).contact,
            without.contact);
}

TEST(TimeStep, DefaultSceneIceGetsItsStepFromTheSharpBondEstimate)
{
  // The ice of cases/demo_cone.prm: a 0.5 m x 0.5 m HCP sheet of 2 layers of 12.3 mm spheres,
  // E = 0.1 GPa, nu = 0.3, rho = 900, the default bonds, v_max = 1 m/s. The bond limit binds;
  // omega_max is 1.05 x the Lanczos estimate (the bond-by-bond bound, which would cap it, is
  // higher), and the default step is 0.8 x 0.75 x 2 / omega_max = 8.98 us (0.8 x 0.5 x: 5.99 us
  // before the time-step ladders; 4.51 us with the former per-particle Gershgorin bound); 1 %
  // leaves room for where the estimate stops.
  HcpSheetParameters sheet;
  sheet.width = sheet.length = 0.5;
  sheet.particle_diameter    = 0.0123;
  sheet.n_layers             = 2;
  ParticleStore particles;
  add_hcp_sheet(particles, sheet);
  SystemParameters parameters;
  System system(std::move(particles), MaterialTable({ice}, ice_on_ice), parameters);
  system.add_bonds(ParallelBondParameters());
  system.initialize();

  const TimeStepLimits &limits   = system.time_step_limits();
  const double          estimate = estimate_bond_frequency(system.particles(), system.bonds());
  EXPECT_EQ(limits.binding, "bond stiffness (0.75 * the edge 2/omega_max)");
  EXPECT_LT(bond_frequency_safety * estimate,
            bond_frequency_bound(system.particles(), system.bonds()));
  EXPECT_DOUBLE_EQ(limits.bond, 2.0 / (bond_frequency_safety * estimate));
  EXPECT_DOUBLE_EQ(system.time_step(), default_step_fraction * bond_fraction * limits.bond);
  EXPECT_NEAR(system.time_step(), 8.98e-6, 0.01 * 8.98e-6);
  RecordProperty("default_time_step", std::to_string(system.time_step()));

  // A step in seconds may go past the bound up to the undamped lattice's edge 2 / omega_max (for
  // a time-step ladder), and no further; the refusal names the largest step.
  EXPECT_DOUBLE_EQ(limits.largest, limits.bond);
  EXPECT_NO_THROW(limits.check(0.99 * limits.bond));
  EXPECT_EQ(limits.describe(limits.bound).find("warning"), std::string::npos);
  EXPECT_NE(limits.describe(1.01 * limits.bound).find("warning: the time step is past the bound"), std::string::npos);
  try
    {
      limits.check(1.01 * limits.bond, "Run/time step");
      ADD_FAILURE() << "a step above 2 / omega_max was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("parameter 'Run/time step' = "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("exceeds the largest step"), std::string::npos) << e.what();
    }
  // A bound that is no number (a material beyond the arithmetic) blames the materials, not the step.
  TimeStepLimits broken = limits;
  broken.bound = 0.0;
  try
    {
      broken.check(0.0, "Run/time step");
      ADD_FAILURE() << "a bound of 0 s was accepted";
    }
  catch (const InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("a material's stiffness or density"), std::string::npos) << e.what();
    }
}
