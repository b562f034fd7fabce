// The linear spring–dashpot law `hooke` (dem/contact/hooke.h, LIGGGHTS's hooke/history) against
// the closed forms of the damped linear oscillator: a collision of effective mass m* on the spring
// k_n with the dashpot gamma_n lasts t_c = pi / sqrt(k_n/m* - gamma^2), gamma = gamma_n / (2 m*),
// and rebounds with e = exp(-gamma t_c) of its approach speed (oracles.md, Contact, with the
// normal force allowed to pull at the very end). The expected values are computed here from
// LIGGGHTS's formulas (k_n from the characteristic velocity, gamma_n from ln e), not from the
// header's. Also: the Coulomb cap, the time-step bound, a System's contacts (pairs, walls, the
// contact part of a bond) running through the law, its keyword, and the checkpoint's law check.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/contact_law.h"
#include "dem/system.h"
#include "dem/wall/plane_wall.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

using namespace floe::dem;
using floe::dem::test_helpers::clear_forces;

namespace
{
  constexpr double radius  = 0.01;  // R [m]
  constexpr double density = 900.0; // [kg/m^3]
  const Material   ice{"ice", 1.0e8, 0.3, density};
  const Material   steel{"steel", 2.0e11, 0.3, 7850.0};
  /// Steps per contact of the impact tests [-].
  constexpr double steps_per_contact = 1000.0;

  /// The bound on the rebound's relative error from resolving the contact's start and end to
  /// one step each: in each of those steps the dashpot's force gamma_n v acts for up to a step
  /// where it should not, or not where it should, a velocity change of up to
  /// gamma_n v dt / m* = 2 gamma dt = 2 |ln e| dt / t_c of v.
  double
  restitution_tolerance(const double e)
  {
    return 2.0 * 2.0 * std::abs(std::log(e)) / steps_per_contact;
  }

  double mass() { return density * 4.0 / 3.0 * pi * radius * radius * radius; } // [kg]

  /// 1/Y* = (1-nu_1^2)/Y_1 + (1-nu_2^2)/Y_2 [Pa] (physics.md section 2).
  double
  effective_modulus(const Material &a, const Material &b)
  {
    return 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                  (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  }

  /// A Hooke contact of effective mass m*, radius R* and modulus Y* at restitution e, by
  /// LIGGGHTS's normal_model_hooke.h.
  struct Oscillator
  {
    double stiffness;    // k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5) [N/m]
    double damping_rate; // gamma = gamma_n / (2 m*), gamma_n = sqrt(4 m* k_n / (1 + (pi/ln e)^2))
    double contact_time; // pi / sqrt(k_n/m* - gamma^2) [s]
  };

  Oscillator
  oscillator(const double m_star, const double r_star, const double y_star, const double v,
             const double e)
  {
    const double k = 16.0 / 15.0 * std::sqrt(r_star) * y_star *
                     std::pow(15.0 * m_star * v * v / (16.0 * std::sqrt(r_star) * y_star), 0.2);
    const double ratio   = pi / std::log(e);
    const double gamma_n = std::sqrt(4.0 * m_star * k / (1.0 + ratio * ratio));
    const double rate    = gamma_n / (2.0 * m_star);
    return {k, rate, pi / std::sqrt(k / m_star - rate * rate)};
  }

  Hooke
  hooke(const double characteristic_velocity = 1.0)
  {
    Hooke law;
    law.characteristic_velocity = characteristic_velocity;
    return law;
  }

  /// What an impact produced: its duration and the rebound over the approach speed.
  struct Impact
  {
    double contact_time = 0.0; // [s]
    double restitution  = 0.0; // [-]
  };

  /// Steps @p system until the gap @p overlap() (> 0 in contact) opened again after a contact;
  /// @p normal_speed() is the separation speed.
  template <class Overlap, class Speed>
  Impact
  run_impact(System &system, const double approach_speed, const Overlap &overlap,
             const Speed &normal_speed)
  {
    bool   touched     = false;
    double first_touch = 0.0;
    for (int n = 0; n < 100000; ++n)
      {
        system.step();
        if (overlap() > 0.0 && !touched)
          {
            touched     = true;
            first_touch = system.time();
          }
        if (touched && overlap() <= 0.0)
          return {system.time() - first_touch, normal_speed() / approach_speed};
      }
    ADD_FAILURE() << "the contact never ended";
    return {};
  }

  /// Two equal spheres meeting head-on at @p speed [m/s], no gravity, steps_per_contact steps.
  Impact
  pair_impact(const double speed, const double e, const Oscillator &expected)
  {
    ParticleStore particles;
    const double  gap = 1.0e-5;
    particles.add(Vec3(-radius - gap, 0, 0), radius, density, 0, Vec3(0.5 * speed, 0, 0));
    particles.add(Vec3(radius + gap, 0, 0), radius, density, 0, Vec3(-0.5 * speed, 0, 0));
    SystemParameters parameters;
    parameters.gravity   = Vec3::Zero();
    parameters.time_step = expected.contact_time / steps_per_contact;
    System system(std::move(particles), MaterialTable({ice}, {e, 0.3, 0.0}, hooke()), parameters);
    system.initialize();
    const ParticleStore &p = system.particles();
    return run_impact(
      system, speed, [&] { return 2.0 * radius - (p.position[1] - p.position[0]).norm(); },
      [&] { return (p.velocity[1] - p.velocity[0]).x(); });
  }

  /// A steel floor with the interaction @p interaction.
  PlaneWall
  steel_floor(const InteractionProperties &interaction)
  {
    PlaneWallParameters floor;
    floor.name        = "floor";
    floor.material    = steel;
    floor.interaction = interaction;
    return PlaneWall(floor);
  }
} // namespace

TEST(Hooke, FifthRootIsExactToTheLastPlaces)
{
  // The stiffness's x^(1/5) by Newton's iteration, against the root in long double (64-bit
  // mantissa, so its own error is below 1e-17 here): within 2 units in the last place over the
  // range of doubles a contact meets and far beyond. std::pow(x, 0.2) is further off at the ends
  // of the range: 0.2 is not 1/5 in binary, and the exponent's error 1.1e-17 times ln x reaches
  // 7.7e-15 at x = 1e-300.
  double worst = 0.0;
  for (double x = 1e-300; x < 1e300; x *= 1.37)
    {
      const long double root = std::pow(static_cast<long double>(x), 1.0L / 5.0L);
      worst = std::max(worst, static_cast<double>(std::abs(fifth_root(x) / root - 1.0L)));
    }
  EXPECT_LT(worst, 2.0 * std::numeric_limits<double>::epsilon());
  EXPECT_EQ(fifth_root(32.0), 2.0);
}

TEST(Hooke, PairImpactLastsTheOscillatorContactTimeAndReboundsWithTheInputRestitution)
{
  // Two equal spheres: m* = m/2, R* = R/2, Y* of ice on ice.
  for (const double e : {0.1, 0.5, 0.9})
    {
      const Oscillator expected =
        oscillator(0.5 * mass(), 0.5 * radius, effective_modulus(ice, ice), 1.0, e);
      const Impact impact = pair_impact(0.5, e, expected);
      // Oracle: the damped oscillator above. The contact's start and end are each resolved to
      // one step, so one step plus 0.1 % for velocity Verlet's phase error ((omega dt)^2 / 24,
      // under 1e-5) bounds the contact time.
      EXPECT_NEAR(impact.contact_time, expected.contact_time,
                  expected.contact_time / steps_per_contact + 1e-3 * expected.contact_time)
        << "e = " << e;
      // Oracle: e = exp(-gamma t_c), within restitution_tolerance() (0.9 % for e = 0.1).
      EXPECT_NEAR(impact.restitution, e, restitution_tolerance(e) * e) << "e = " << e;
      // Oracle: a linear oscillator's restitution does not depend on the approach speed; same
      // tolerance, for the same reason.
      EXPECT_NEAR(pair_impact(2.0, e, expected).restitution, e, restitution_tolerance(e) * e)
        << "e = " << e;
    }
}

TEST(Hooke, WallImpactLastsTheOscillatorContactTimeAndReboundsWithTheInputRestitution)
{
  // A sphere on a steel floor: m* = m, R* = R (dem/wall/wall_contact.h), Y* of ice on steel.
  for (const double e : {0.1, 0.5, 0.9})
    {
      const InteractionProperties interaction{e, 0.3, 0.0};
      const Oscillator            expected =
        oscillator(mass(), radius, effective_modulus(ice, steel), 1.0, e);
      const double  speed = 0.5; // [m/s]
      ParticleStore particles;
      particles.add(Vec3(0, 0, radius + 1.0e-5), radius, density, 0, Vec3(0, 0, -speed));
      SystemParameters parameters;
      parameters.gravity   = Vec3::Zero();
      parameters.time_step = expected.contact_time / steps_per_contact;
      System system(std::move(particles), MaterialTable({ice}, interaction, hooke()), parameters);
      system.add_wall(steel_floor(interaction));
      system.initialize();
      const ParticleStore &p      = system.particles();
      const Impact         impact = run_impact(
        system, speed, [&] { return radius - p.position[0].z(); },
        [&] { return p.velocity[0].z(); });
      // Oracle and tolerances as for the pair impact above.
      EXPECT_NEAR(impact.contact_time, expected.contact_time,
                  expected.contact_time / steps_per_contact + 1e-3 * expected.contact_time)
        << "e = " << e;
      EXPECT_NEAR(impact.restitution, e, restitution_tolerance(e) * e) << "e = " << e;
    }
}

TEST(Hooke, SlidingContactIsCappedAtCoulomb)
{
  // A sphere pressed delta into a steel floor, at rest normally and sliding along x at 0.1 m/s:
  // spring and dashpot together pass mu F_n within the first steps (the dashpot alone, gamma_t v,
  // is above it from the first), and the contact slides from then on.
  const InteractionProperties interaction{0.5, 0.3, 0.0};
  PlaneWall                   floor = steel_floor(interaction);
  floor.prepare(MaterialTable({ice}, interaction, hooke()));
  const double  overlap = 1.0e-5; // [m]
  ParticleStore particles;
  particles.add(Vec3(0, 0, radius - overlap), radius, density, 0, Vec3(0.1, 0, 0));
  floor.update_candidates(particles, 0.5 * radius, {});
  for (int n = 0; n < 10; ++n)
    {
      clear_forces(particles);
      floor.add_forces(particles, 1.0e-5);
    }
  const Vec3   force    = particles.force[0];
  const double expected = oscillator(mass(), radius, effective_modulus(ice, steel), 1.0,
                                     interaction.restitution).stiffness * overlap;
  // Oracle: with no normal velocity F_n = k_n delta, along +z. delta comes from a position of
  // 1e-2 m, so rounding is 1e-14 m of 1e-5 m; 1e-9 leaves room for the fifth root.
  EXPECT_NEAR(force.z(), expected, 1e-9 * expected);
  // Oracle: physics.md section 2, |F_t| <= mu |F_n|, reached while sliding, against the motion;
  // the cap is a scaling of the tangential force, exact to rounding (1e-12).
  EXPECT_NEAR(-force.x(), interaction.friction * force.z(), 1e-12 * force.z());
  EXPECT_NEAR(force.y(), 0.0, 1e-12 * force.z());
}

TEST(Hooke, TimeStepBoundFollowsTheHookeContactTime)
{
  // V = 100 m/s stiffens the spring so that the contact, not Rayleigh, binds: t_c of a sphere on
  // steel 0.25 ms, against 0.28 ms for a pair; 0.1 t_c = 25 us < 0.2 dt_R = 33 us.
  const InteractionProperties interaction{0.1, 0.3, 0.0};
  const double                v = 100.0;
  ParticleStore               particles;
  particles.add(Vec3(0, 0, 0.5), radius, density, 0);
  System system(std::move(particles), MaterialTable({ice}, interaction, hooke(v)),
                SystemParameters());
  system.add_wall(steel_floor(interaction));
  system.initialize();
  const TimeStepLimits &limits = system.time_step_limits();
  const double pair = oscillator(0.5 * mass(), 0.5 * radius, effective_modulus(ice, ice), v,
                                 interaction.restitution).contact_time;
  const double wall = oscillator(mass(), radius, effective_modulus(ice, steel), v,
                                 interaction.restitution).contact_time;
  // Oracle: the shortest oscillator contact time over the pair of a kind and the wall; the
  // same formula in double precision, hence 1e-12.
  EXPECT_LT(wall, pair);
  EXPECT_NEAR(limits.contact, wall, 1e-12 * wall);
  EXPECT_EQ(limits.contact_time_name, "Hooke t_c");
  // Oracle: dem/time_step.h, the bound is 0.1 of the contact time where it binds.
  EXPECT_EQ(limits.binding, "Hooke contact time (0.1 t_c)");
  EXPECT_DOUBLE_EQ(limits.bound, contact_time_fraction * limits.contact);
}

TEST(Hooke, SystemRestsASphereAtTheStaticSpringOverlap)
{
  // A sphere dropped from touching onto a steel floor under gravity, e = 0.1, until the damped
  // oscillation (0.6 ms a contact time, damping rate |ln e| / t_c ~ 3700/s) has died out: 0.02 s.
  const InteractionProperties interaction{0.1, 0.3, 0.0};
  ParticleStore               particles;
  particles.add(Vec3(0, 0, radius), radius, density, 0);
  System system(std::move(particles), MaterialTable({ice}, interaction, hooke()),
                SystemParameters());
  system.add_wall(steel_floor(interaction));
  system.initialize();
  while (system.time() < 0.02)
    system.step();
  const double k = oscillator(mass(), radius, effective_modulus(ice, steel), 1.0, 0.1).stiffness;
  const double expected = mass() * 9.81 / k;
  // Oracle: oracles.md Contact (a sphere resting on a plane), with the linear spring:
  // m g = k_n delta. After some 70 decay times nothing is left of the oscillation; 1e-6 relative
  // leaves room for the rounding of a 1e-2 m position (1e-18 m) against the 6e-8 m overlap.
  EXPECT_NEAR(radius - system.particles().position[0].z(), expected, 1e-6 * expected);
}

TEST(Hooke, BondedPairContactRunsThroughTheLaw)
{
  // Two particles bonded at a centre distance 2 R - delta: the bond carries no force at its
  // length of formation, so all the pair's force is its contact, computed in the bond kernel's
  // lanes with the Hooke coefficients.
  const double  overlap = 1.0e-5; // [m]
  ParticleStore particles;
  particles.add(Vec3(0, 0, 0), radius, density, 0);
  particles.add(Vec3(2.0 * radius - overlap, 0, 0), radius, density, 0);
  const ParallelBondModel model{ParallelBondParameters()};
  BondStore               bonds;
  bonds.add(0, 1, particles, model.parameters());
  const MaterialTable     materials({ice}, {0.1, 0.3, 0.0}, hooke());
  std::vector<BrokenBond> broken;
  model.apply(bonds, 0, 1, particles, std::get<LawTable<Hooke>>(materials.pairs()), 1.0e-6, 0.0,
              broken);
  const double expected =
    oscillator(0.5 * mass(), 0.5 * radius, effective_modulus(ice, ice), 1.0, 0.1).stiffness *
    overlap;
  // Oracle: F_n = k_n delta at rest (m* = m/2, R* = R/2), pushing the two apart, and Newton's
  // third law; rounding of the 2e-2 m positions is 1e-14 m of 1e-5 m, so 1e-9.
  EXPECT_NEAR(particles.force[1].x(), expected, 1e-9 * expected);
  EXPECT_NEAR(particles.force[0].x(), -expected, 1e-9 * expected);
  EXPECT_TRUE(broken.empty());
}

TEST(Hooke, KeywordSelectsTheLawAndABadOneIsNamed)
{
  // Oracle: contact_law.h, the keywords of the alternatives.
  EXPECT_TRUE(std::holds_alternative<Hooke>(parse_contact_law("hooke")));
  EXPECT_TRUE(std::holds_alternative<HertzMindlin>(parse_contact_law("hertz")));
  EXPECT_EQ(MaterialTable({ice}, {}, parse_contact_law("hooke")).contact_law(), "hooke");
  // Oracle: style.md, an input error names the parameter, the value and the valid values.
  try
    {
      parse_contact_law("linear");
      FAIL() << "an unknown law was accepted";
    }
  catch (const InputError &error)
    {
      const std::string message = error.what();
      EXPECT_NE(message.find("'contact law' = 'linear'"), std::string::npos) << message;
      EXPECT_NE(message.find("valid values: hertz | hooke"), std::string::npos) << message;
    }
  try
    {
      MaterialTable({ice}, {}, hooke(0.0));
      FAIL() << "a zero characteristic velocity was accepted";
    }
  catch (const InputError &error)
    {
      const std::string message = error.what();
      EXPECT_NE(message.find("contact law 'hooke': characteristic_velocity' = 0 m/s"),
                std::string::npos)
        << message;
    }
}

TEST(Hooke, CheckpointOfAnotherLawIsRefused)
{
  // The same scene of two spheres with each law, the same step: a Hertz checkpoint may not
  // continue as a Hooke run.
  const auto make = [](const ContactLaw &law) {
    ParticleStore particles;
    particles.add(Vec3(0, 0, 0), radius, density, 0);
    particles.add(Vec3(3.0 * radius, 0, 0), radius, density, 0);
    SystemParameters parameters;
    parameters.time_step = 1.0e-6;
    auto system = std::make_unique<System>(std::move(particles),
                                           MaterialTable({ice}, {0.1, 0.3, 0.0}, law), parameters);
    system->initialize();
    return system;
  };
  const auto        hertz_system = make(HertzMindlin());
  const auto        hooke_system = make(hooke());
  std::stringstream checkpoint;
  hertz_system->save_state(checkpoint);
  // Oracle: System::load_state(), a checkpoint of another scene is refused, saying what differs.
  try
    {
      hooke_system->load_state(checkpoint);
      FAIL() << "a Hertz checkpoint was loaded into a Hooke scene";
    }
  catch (const InputError &error)
    {
      const std::string message = error.what();
      EXPECT_NE(message.find("the contact law is hertz in the checkpoint, hooke in this scene"),
                std::string::npos)
        << message;
    }
}
