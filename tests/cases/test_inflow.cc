// The inflow boundary of a windowed ice sheet (cases/ice_sheet.h, dem/inflow.h): a sheet fed for
// many rows is the sheet of the full length, particle for particle and bond for bond, and carries
// a load to its pusher as that sheet does; a window keeps its particle count within one row's
// worth over several window lengths of drift, intact and drifting as one; a restart goes on
// feeding as the uninterrupted run does (with a floating pusher); a row whose back has broken off
// is not continued from it nor bonded across the gap, but a crack run to the back a little open
// (up to dem::named_bond_gap_limit) is bonded across in the fed row; a fed row steps on from its
// back by the period along the drift and by the back's mean step across it, so that a row's
// spacing or kink, once off, is not copied feed after feed.
#include "cases/ice_sheet.h"
#include "dem/inflow.h"
#include "dem/input_error.h"
#include "dem/system.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace floe;
using dem::Vec3;

namespace
{
  /// Coarse spheres and a fast drift, so that a row is fed every 2000 steps or so.
  cases::IceParameters
  windowed_ice(const double window_length)
  {
    cases::IceParameters ice;
    ice.width             = 0.3;
    ice.particle_diameter = 0.05;
    ice.n_layers          = 2;
    ice.drift_speed       = 1.0;
    ice.drift_ramp_time   = 0.0; // these tests drive the system themselves, at full speed from t = 0
    ice.pusher_depth      = 0.11; // 0.01 m off every lattice column: no particle on the release line
    ice.window_length     = window_length;
    ice.bonds.youngs_modulus   = ice.material.youngs_modulus;
    ice.bonds.poisson_ratio    = ice.material.poisson_ratio;
    ice.bonds.tensile_strength = ice.bonds.shear_strength = 1.0e9; // intact throughout
    return ice;
  }

  cases::WaterParameters
  dry()
  {
    cases::WaterParameters water;
    water.enabled = false;
    return water;
  }

  const structure::ConeGeometry cone; // only places the sheet: nothing here reaches it

  /// The dry, weightless DEM of @p ice, dropping particles past @p downstream_x [m] when finite,
  /// with the time step @p dt [s] (0: the recommended one, which depends on the sheet's size).
  dem::System
  ice_system(const cases::IceParameters &ice, const double downstream_x = HUGE_VAL, const double dt = 0.0)
  {
    dem::SystemParameters parameters;
    parameters.gravity   = Vec3::Zero();
    parameters.time_step = dt;
    if (std::isfinite(downstream_x))
      parameters.domain = dem::DomainBox{Vec3(-100.0, -100.0, -100.0), Vec3(downstream_x, 100.0, 100.0)};
    dem::System system(cases::make_ice_sheet(ice, dry(), cone),
                       dem::MaterialTable({ice.material}, ice.interaction, ice.contact_law), parameters);
    system.add_bonds(ice.bonds);
    system.initialize();
    return system;
  }

  /// The same in the scene's own domain (cases::ice_system_parameters), weightless.
  dem::System
  scene_ice_system(const cases::IceParameters &ice)
  {
    dem::SystemParameters parameters = cases::ice_system_parameters(cases::RunParameters(), ice, cone);
    parameters.gravity               = Vec3::Zero();
    dem::System system(cases::make_ice_sheet(ice, dry(), cone),
                       dem::MaterialTable({ice.material}, ice.interaction, ice.contact_law), parameters);
    system.add_bonds(ice.bonds);
    system.initialize();
    return system;
  }

  dem::Inflow
  inflow_of(const cases::IceParameters &ice)
  {
    return dem::Inflow(cases::ice_inflow(ice, dry(), cone));
  }

  void
  run_to(dem::System &system, const dem::Inflow &inflow, const double time)
  {
    while (system.time() < time)
      {
        system.step();
        inflow.feed(system);
      }
  }

  /// A point rounded to a thousandth of a millimetre, for matching particles between sheets.
  std::array<long, 3>
  key(const Vec3 &x)
  {
    return {std::lround(x.x() * 1e6), std::lround(x.y() * 1e6), std::lround(x.z() * 1e6)};
  }

  /// Each bond as the keys of its two centres, shifted by @p shift [m], sorted.
  std::vector<std::array<long, 6>>
  bond_keys(const dem::System &system, const Vec3 &shift)
  {
    const dem::ParticleStore &p = system.particles();
    std::vector<std::array<long, 6>> keys;
    for (std::size_t b = 0; b < system.bonds().size(); ++b)
      {
        std::array<long, 3> a = key(p.position[system.bonds().first[b]] + shift);
        std::array<long, 3> c = key(p.position[system.bonds().second[b]] + shift);
        if (c < a)
          std::swap(a, c);
        keys.push_back({a[0], a[1], a[2], c[0], c[1], c[2]});
      }
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  /// Each particle's centre key (shifted by @p shift [m]) and whether it is prescribed, sorted.
  std::vector<std::pair<std::array<long, 3>, bool>>
  particle_keys(const dem::System &system, const Vec3 &shift)
  {
    const dem::ParticleStore &p = system.particles();
    std::vector<std::pair<std::array<long, 3>, bool>> keys;
    for (std::size_t i = 0; i < p.size(); ++i)
      keys.emplace_back(key(p.position[i] + shift), p.motion[i] == dem::Motion::prescribed);
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  /// The sum of the forces on the prescribed particles: what the pusher carries [N].
  Vec3
  pusher_load(const dem::System &system)
  {
    const dem::ParticleStore &p = system.particles();
    Vec3 sum = Vec3::Zero();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.motion[i] == dem::Motion::prescribed)
        sum += p.force[i];
    return sum;
  }

  /// Bond @p b's rest length over its particles' radii, less one: how far apart it was formed.
  double
  bond_gap(const dem::System &system, const std::size_t b)
  {
    const dem::ParticleStore &p     = system.particles();
    const dem::BondStore     &bonds = system.bonds();
    return 1.0 / (bonds.inverse_length[b] * (p.radius[bonds.first[b]] + p.radius[bonds.second[b]])) - 1.0;
  }

  /// A load of @p load [N] in all on the particles of the sheet's front column (of spheres of
  /// diameter @p d [m]).
  void
  push_front(dem::System &system, const Vec3 &load, const double d)
  {
    const dem::ParticleStore &p = system.particles();
    double front = -HUGE_VAL;
    for (const Vec3 &x : p.position)
      front = std::max(front, x.x());
    std::vector<std::uint32_t> ids;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.position[i].x() > front - 0.6 * d)
        ids.push_back(p.id[i]);
    for (const std::uint32_t id : ids)
      system.add_point_load(id, load / ids.size());
  }
} // namespace

class InflowOfEitherLattice : public testing::TestWithParam<cases::LatticeRows>
{};

// With the lattice's rows along the drift its period along x is d; across it, two rows, d sqrt(3).
TEST_P(InflowOfEitherLattice, AFedSheetIsTheSheetOfTheFullLengthAndCarriesItsLoad)
{
  const double window = 0.4, d = 0.05;
  const int    rows   = 10;
  cases::IceParameters ice = windowed_ice(window);
  ice.lattice_rows         = GetParam();
  const double period      = GetParam() == cases::LatticeRows::across_drift ? std::sqrt(3.0) * d : d;
  dem::System                fed = ice_system(ice);
  const dem::Inflow          inflow = inflow_of(ice);
  ASSERT_DOUBLE_EQ(inflow.parameters().period, period);
  const std::size_t          n0 = fed.particles().size();
  run_to(fed, inflow, rows * period / ice.drift_speed + 0.5 * fed.time_step());
  ASSERT_EQ(inflow.n_fed(fed), rows);
  EXPECT_EQ(fed.particles().size(), n0 + rows * inflow.parameters().batch.size());

  // The fresh sheet: the same front, rows periods longer, moved by the fed sheet's drift.
  cases::IceParameters full = ice;
  full.window_length        = window + rows * period;
  dem::System fresh         = ice_system(full, HUGE_VAL, fed.time_step());
  const Vec3  drift(ice.drift_speed * fed.time(), 0.0, 0.0);
  // The fresh sheet's pusher strip is its back pusher depth; the fed sheet's the pusher depth
  // from the boundary, released at the last feed: the same particles.
  EXPECT_EQ(particle_keys(fed, Vec3::Zero()), particle_keys(fresh, drift));
  EXPECT_EQ(bond_keys(fed, Vec3::Zero()), bond_keys(fresh, drift));
  EXPECT_EQ(fed.bonds().size(), fed.n_bonds_initial() + fed.n_bonds_added());

  // The same load on both fronts reaches both pushers the same (within rounding). Over several
  // wave transits (c = sqrt(E / rho) = 333 m/s over 0.9 m: 2.7 ms), before the next row is due,
  // the pusher carries the load on average: the free sheet's momentum stays bounded.
  const Vec3 load(-10.0, 0.0, 0.0);
  push_front(fed, load, d);
  push_front(fresh, load, d);
  const int steps = 0.9 * period / ice.drift_speed / fed.time_step();
  Vec3      fed_reaction = Vec3::Zero(), fresh_reaction = Vec3::Zero();
  for (int n = 0; n < steps; ++n)
    {
      fed.step();
      inflow.feed(fed);
      fresh.step();
      fed_reaction += pusher_load(fed) / steps;
      fresh_reaction += pusher_load(fresh) / steps;
    }
  ASSERT_EQ(inflow.n_fed(fed), rows);
  EXPECT_LT((fed_reaction - fresh_reaction).norm(), 1e-6 * fresh_reaction.norm());
  EXPECT_NEAR(fed_reaction.x(), load.x(), 0.05 * load.norm());
}

INSTANTIATE_TEST_SUITE_P(Rows, InflowOfEitherLattice,
                         testing::Values(cases::LatticeRows::along_drift, cases::LatticeRows::across_drift),
                         [](const testing::TestParamInfo<cases::LatticeRows> &info) {
                           return info.param == cases::LatticeRows::across_drift ? "AcrossTheDrift" : "AlongTheDrift";
                         });

TEST(Inflow, AFloatingPusherOrAPlatesRowsAreFedWhereTheyAreNow)
{
  // A floating pusher drives the drift only: a sheet swaying and heaving as one (no force acts)
  // keeps doing so, and every row fed continues it. It is the fresh sheet of the full length,
  // moved by the drift, the sway and the heave, particle for particle and bond for bond, and
  // everything moves as one. Fed at the lattice's place instead, a row would lag the sheet by
  // the heave and sway of a row's period (2.5 mm and 1 mm) and overlap it. A pusher plate's rows
  // are fed so too, each particle on its plate's face, which moves on with the drift.
  const double window = 0.4, d = 0.05;
  const int    rows   = 10;
  const Vec3   velocity(1.0, 0.02, 0.05); // the drift, a sway and a heave [m/s]
  for (const dem::Motion pusher : {dem::Motion::pushed, dem::Motion::plate})
    {
      SCOPED_TRACE(pusher == dem::Motion::plate ? "plate" : "floating");
      cases::IceParameters ice = windowed_ice(window);
      ice.pusher_motion        = pusher;
      dem::System       fed    = ice_system(ice);
      const dem::Inflow inflow = inflow_of(ice);
      for (Vec3 &v : fed.particles().velocity)
        v = velocity;
      fed.set_plate_speed(velocity.x());
      run_to(fed, inflow, rows * d / ice.drift_speed + 0.5 * fed.time_step());
      ASSERT_EQ(inflow.n_fed(fed), rows);

      cases::IceParameters full = ice;
      full.window_length        = window + rows * d;
      dem::System fresh         = ice_system(full, HUGE_VAL, fed.time_step());
      const Vec3  moved         = velocity * fed.time();
      EXPECT_EQ(particle_keys(fed, Vec3::Zero()), particle_keys(fresh, moved));
      EXPECT_EQ(bond_keys(fed, Vec3::Zero()), bond_keys(fresh, moved));
      const dem::ParticleStore &p = fed.particles();
      double worst = 0.0, off_plate = 0.0;
      std::size_t n_on_plates = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        {
          worst = std::max(worst, (p.velocity[i] - velocity).norm());
          if (p.motion[i] == dem::Motion::plate)
            {
              ++n_on_plates;
              off_plate = std::max(off_plate, std::abs(p.position[i].x() - p.plate_x[i]));
            }
        }
      EXPECT_LT(worst, 1e-9);
      // The particle's x and its plate's are advanced apart, x += v dt each, with their own
      // round-off: about 1e-16 m a step over some 10^5 steps (1.1e-12 m seen at 8.98 us).
      EXPECT_LT(off_plate, 1e-11);
      EXPECT_EQ(n_on_plates > 0, pusher == dem::Motion::plate);
    }
}

TEST(Inflow, EveryRowIsBondedToAStrainedSheet)
{
  // A running sheet is strained: stretched across the drift by 1e-4 (10 kPa here), its back
  // particles stand up to 15 um off the lattice's place, 300 times the gap within which bonds
  // form at set-up. Every copy still gets every bond of the lattice's period, and none breaks.
  const int            rows = 10;
  cases::IceParameters ice  = windowed_ice(0.4);
  ice.bonds.tensile_strength = ice.bonds.shear_strength = 1.0e6;
  dem::System       system = ice_system(ice);
  const dem::Inflow inflow = inflow_of(ice);
  for (Vec3 &x : system.particles().position)
    x.y() *= 1.0 + 1e-4;
  run_to(system, inflow, rows * 0.05 / ice.drift_speed + 0.5 * system.time_step());
  ASSERT_EQ(inflow.n_fed(system), rows);
  EXPECT_GT(inflow.parameters().batch_bonds.size(), 2 * inflow.parameters().batch.size());
  EXPECT_EQ(system.n_bonds_added(), rows * inflow.parameters().batch_bonds.size());
  EXPECT_TRUE(system.broken_bonds().empty());
}

/// A windowed sheet behind a floating pusher, dry and weightless, with its inflow.
class FloatingPusherInflow : public testing::Test
{
protected:
  static cases::IceParameters
  floating_ice()
  {
    cases::IceParameters ice = windowed_ice(0.4);
    ice.pusher_motion        = dem::Motion::pushed;
    return ice;
  }

  /// Runs the system to the last step before the first feed.
  void
  run_to_just_before_the_first_feed()
  {
    while (fed.drift.drift_at(system.time() + system.time_step()) < fed.period)
      {
        system.step();
        inflow.feed(system);
      }
    ASSERT_EQ(inflow.n_fed(system), 0u);
  }

  /// Moves every particle beyond y = 0 (a line between two rows, 5.7 mm from the nearest) by
  /// @p opening [m] across the drift, just before the first feed, and feeds: a crack along the
  /// drift run to the back, its sides that far apart. Every row's last step stays the lattice's;
  /// the pairs across the line in a layer open by cos 30 deg of it, those between layers by 0.58.
  void
  feed_across_a_crack_along_the_drift(const double opening)
  {
    run_to_just_before_the_first_feed();
    for (Vec3 &x : system.particles().position)
      if (x.y() > 0.0)
        x.y() += opening;
    system.step();
    inflow.feed(system);
    ASSERT_EQ(inflow.n_fed(system), 1u);
  }

  /// The largest bond_gap() of the bonds formed by the feeds.
  double
  largest_fed_bond_gap() const
  {
    const dem::ParticleStore &p     = system.particles();
    const dem::BondStore     &bonds = system.bonds();
    const std::uint32_t       first = p.next_id() - system.n_particles_added();
    double                    largest = -HUGE_VAL;
    for (std::size_t b = 0; b < bonds.size(); ++b)
      if (p.id[bonds.first[b]] >= first || p.id[bonds.second[b]] >= first)
        largest = std::max(largest, bond_gap(system, b));
    return largest;
  }

  const cases::IceParameters   ice    = floating_ice();
  dem::System                  system = ice_system(ice);
  const dem::Inflow            inflow = inflow_of(ice);
  const dem::InflowParameters &fed    = inflow.parameters();
};

TEST_F(FloatingPusherInflow, ARowsSpacingAlongTheDriftIsNotCarriedFromFeedToFeed)
{
  // The particle ahead of one floating pusher row's back stands 0.5 % of a period downstream (in
  // a running sheet, freed and moved by the sheet's strain; here moved by hand). Each row fed
  // continues from the row's back a period behind it along the drift: were the row's spacing
  // copied, its back would fall behind its neighbours' by 0.5 % of a period at every feed (x is
  // prescribed, so nothing closes the gap) and from the fourth feed the pairs to the rows beside
  // it would be too far apart to bond. Over ten rows every bond of every copy is formed, and every
  // fed particle still pushed is at the lattice's place along x, moved by the drift.
  const int    rows   = 10;
  const double offset = 0.005 * fed.period;
  system.particles().position[system.slot_of(fed.next_to_back_ids[0])].x() += offset;
  run_to(system, inflow, rows * fed.period / ice.drift_speed + 0.5 * system.time_step());
  ASSERT_EQ(inflow.n_fed(system), rows);
  EXPECT_EQ(system.n_bonds_refused(), 0u);
  EXPECT_EQ(system.n_bonds_added(), rows * fed.batch_bonds.size());

  const dem::ParticleStore &p     = system.particles();
  const std::uint32_t       first = p.next_id() - system.n_particles_added();
  double                    worst = 0.0;
  std::size_t               n_pushed = 0;
  for (int k = 0; k < rows; ++k)
    for (std::size_t j = 0; j < fed.batch.size(); ++j)
      {
        const std::uint32_t slot = system.slot_of(first + k * fed.batch.size() + j);
        ASSERT_NE(slot, dem::invalid_slot);
        if (p.motion[slot] != dem::Motion::pushed)
          continue; // released: the sheet's strain moves it
        ++n_pushed;
        const double lattice_x = fed.batch.position[j].x() + ice.drift_speed * system.time() - k * fed.period;
        worst                  = std::max(worst, std::abs(p.position[slot].x() - lattice_x));
      }
  EXPECT_GE(n_pushed, fed.batch.size());
  EXPECT_LT(worst, 1e-3 * offset);
}

TEST_F(FloatingPusherInflow, AKinkInOneRowsBackIsNotExtendedIntoTheFedRow)
{
  // Just before the first feed, the particle ahead of one floating pusher row's back is moved
  // 0.5 % of a period across the drift and up: that row's last step is off, the others' are
  // the lattice's. The fed rows step on as the back does on average, so each fed particle lies
  // a period behind its own back along x and within a fraction of the kink of it across x.
  // Continued by its own step, the kinked row's fed particle would be off by the whole kink
  // (bonded unstrained there, copied at every feed after).
  const double kink = 0.005 * fed.period;
  run_to_just_before_the_first_feed();
  system.particles().position[system.slot_of(fed.next_to_back_ids[0])] += Vec3(0.0, kink, kink);
  system.step();
  inflow.feed(system);
  ASSERT_EQ(inflow.n_fed(system), 1u);

  const dem::ParticleStore &p     = system.particles();
  const std::uint32_t       first = p.next_id() - system.n_particles_added();
  double                    worst = 0.0;
  for (std::size_t j = 0; j < fed.batch.size(); ++j)
    {
      const std::uint32_t slot = system.slot_of(first + j), back = system.slot_of(fed.back_ids[j]);
      ASSERT_NE(slot, dem::invalid_slot);
      const Vec3 off = p.position[slot] - p.position[back];
      EXPECT_NEAR(off.x(), -fed.period, 1e-9 * fed.period);
      worst = std::max({worst, std::abs(off.y()), std::abs(off.z())});
    }
  EXPECT_LT(worst, 0.25 * kink);
  EXPECT_EQ(system.n_bonds_refused(), 0u);
}

TEST_F(FloatingPusherInflow, ACrackRunToTheBackIsBondedAcrossInTheFedRow)
{
  // The sides of a crack that has reached the back stand 2 % of the spheres' diameter apart
  // (the walled 2 m window at 0.14 m/s held its centre-line crack 1.1 to 2.4 % open): the pairs
  // across it are 1.7 and 1.2 % apart. The fed row is intact ice: it is bonded across the crack,
  // each pair unstrained at its distance (whether those bonds hold is the loads' to decide).
  // With bonds only within 1 % of touching, the pairs across were refused at every feed, and the
  // crack was cut into every fed row.
  feed_across_a_crack_along_the_drift(0.02 * ice.particle_diameter);
  EXPECT_EQ(system.n_bonds_refused(), 0u);
  EXPECT_EQ(system.n_bonds_added(), fed.batch_bonds.size());
  EXPECT_GT(largest_fed_bond_gap(), 0.015); // the bonds across the crack: it was fed across
  EXPECT_LE(largest_fed_bond_gap(), dem::named_bond_gap_limit);
}

TEST_F(FloatingPusherInflow, ACrackOpenPastTheGapLimitRefusesThePairsAcrossIt)
{
  // 7 % apart: the pairs across the crack within a layer (6.1 %) are past named_bond_gap_limit
  // and refused, those between the layers (4.1 %) bonded; none bonded past it.
  feed_across_a_crack_along_the_drift(0.07 * ice.particle_diameter);
  ASSERT_GT(system.n_bonds_refused(), 0u);
  EXPECT_EQ(system.n_bonds_added() + system.n_bonds_refused(), fed.batch_bonds.size());
  for (const dem::RefusedBond &refused : system.refused_bonds())
    EXPECT_GT(refused.gap_strain, dem::named_bond_gap_limit);
  EXPECT_GT(largest_fed_bond_gap(), 0.03);
  EXPECT_LE(largest_fed_bond_gap(), dem::named_bond_gap_limit);
}

TEST(Inflow, ARowWhoseBackHasBrokenOffIsNeitherContinuedNorBondedAcrossTheGap)
{
  // A back particle of a floating pusher's row breaks off and sinks before the next feed. The
  // row is not continued from it (that would put the new particle under the sheet), no bond
  // is formed across the gap (a lever of its length, stiffer in rotation than the lattice), and
  // the bond-less pusher particle goes free: it is rubble, not the ice that drives the sheet.
  cases::IceParameters ice = windowed_ice(0.4);
  ice.pusher_motion        = dem::Motion::pushed;
  ice.bonds.tensile_strength = ice.bonds.shear_strength = 1.0e4; // broken at a strain of 1e-5 or so
  dem::System       system = ice_system(ice);
  const dem::Inflow inflow = inflow_of(ice);
  const dem::InflowParameters &rows = inflow.parameters();
  std::uint32_t lowest = rows.back_ids[0];
  for (const std::uint32_t id : rows.back_ids)
    if (system.particles().position[system.slot_of(id)].z() < system.particles().position[system.slot_of(lowest)].z())
      lowest = id;
  system.particles().velocity[system.slot_of(lowest)].z() = -1.0; // [m/s]: 5 cm by the next feed
  run_to(system, inflow, 0.05 / ice.drift_speed + 0.5 * system.time_step());
  ASSERT_EQ(inflow.n_fed(system), 1u);

  const dem::ParticleStore &p     = system.particles();
  const std::uint32_t       sunk  = system.slot_of(lowest);
  ASSERT_NE(sunk, dem::invalid_slot);
  // The sunk row's new particle: at the lattice's place, moved by the drift, driven and bonded.
  const std::size_t j   = std::find(rows.back_ids.begin(), rows.back_ids.end(), lowest) - rows.back_ids.begin();
  const std::uint32_t fed = system.slot_of(p.next_id() - rows.batch.size() + j);
  ASSERT_NE(fed, dem::invalid_slot);
  const Vec3 lattice_place = rows.batch.position[j] + Vec3(ice.drift_speed * system.time(), 0.0, 0.0);
  EXPECT_LT((p.position[fed] - lattice_place).norm(), 1e-6 * ice.particle_diameter) << p.position[fed].transpose();
  EXPECT_EQ(p.motion[fed], dem::Motion::pushed);
  EXPECT_LT(p.position[sunk].z(), system.particles().position[system.slot_of(rows.next_to_back_ids[0])].z() - 0.02);
  EXPECT_EQ(p.motion[sunk], dem::Motion::free);
  EXPECT_GT(system.n_bonds_refused(), 0u);
  EXPECT_EQ(system.n_bonds_added() + system.n_bonds_refused(), rows.batch_bonds.size());
  const dem::BondStore &bonds = system.bonds();
  for (std::size_t b = 0; b < bonds.size(); ++b)
    {
      const double gap = bond_gap(system, b);
      EXPECT_TRUE(gap >= -dem::named_bond_strain_limit && gap <= dem::named_bond_gap_limit) << gap
        << "bond " << b << " between particles " << p.id[bonds.first[b]] << " and " << p.id[bonds.second[b]];
    }
}

TEST(Inflow, APusherParticleGoesFreeAtTheStepItsLastBondBreaksNotAtTheNextFeed)
{
  // The back particle of the last test sinks: its bonds break over a few steps, long before
  // the first feed (a fifth of a period's drift away), and it goes free then. Driven on along the
  // drift with no bond it would plough through its neighbours until that feed.
  cases::IceParameters ice = windowed_ice(0.4);
  ice.pusher_motion        = dem::Motion::pushed;
  ice.bonds.tensile_strength = ice.bonds.shear_strength = 1.0e5; // broken over several steps
  dem::System       system = ice_system(ice);
  const dem::Inflow inflow = inflow_of(ice);
  const std::uint32_t sinking = inflow.parameters().back_ids[0];
  system.particles().velocity[system.slot_of(sinking)].z() = -1.0; // [m/s]
  std::size_t steps_bonded = 0;
  while (system.time() < 0.2 * inflow.parameters().period / ice.drift_speed)
    {
      const std::size_t broken = system.broken_bonds().size();
      system.step();
      inflow.feed(system);
      const dem::ParticleStore &p    = system.particles();
      const std::uint32_t       slot = system.slot_of(sinking);
      bool                      bonded = false;
      for (std::size_t b = 0; b < system.bonds().size(); ++b)
        bonded |= system.bonds().state[b] == dem::BondState::intact &&
                  (system.bonds().first[b] == slot || system.bonds().second[b] == slot);
      steps_bonded += bonded;
      // Driven while any bond holds it, free from the step that broke its last.
      EXPECT_EQ(p.motion[slot] == dem::Motion::free, !bonded) << "t = " << system.time();
      if (!bonded && system.broken_bonds().size() > broken)
        break;
    }
  EXPECT_EQ(inflow.n_fed(system), 0u);
  EXPECT_EQ(system.particles().motion[system.slot_of(sinking)], dem::Motion::free);
  std::printf("bonded for %zu steps\n", steps_bonded);
  EXPECT_GT(steps_bonded, 1u);
}

TEST(Inflow, AWindowKeepsItsLengthAndParticleCountOverManyRows)
{
  const double window = 0.4, d = 0.05;
  cases::IceParameters ice = windowed_ice(window);
  ice.side_boundary        = cases::SideBoundary::driven; // its strips stay driven as they pass the pusher
  ice.side_strip_width     = 0.06;
  dem::System                probe = ice_system(ice);
  double front = -HUGE_VAL;
  for (const Vec3 &x : probe.particles().position)
    front = std::max(front, x.x());
  // The rubble line just past the front: the sheet leaves through it as it is fed.
  dem::System       system = ice_system(ice, front + 0.01);
  const dem::Inflow inflow = inflow_of(ice);
  const std::size_t n0 = system.particles().size(), batch = inflow.parameters().batch.size();
  std::size_t   low = n0, high = n0;
  std::uint64_t particle_steps = 0; // the particles each step advances, as the feed changes them
  const double end = 3.0 * window / ice.drift_speed;
  while (system.time() < end)
    {
      particle_steps += system.particles().size();
      system.step();
      inflow.feed(system);
      low  = std::min(low, system.particles().size());
      high = std::max(high, system.particles().size());
    }
  EXPECT_GE(inflow.n_fed(system), 3 * window / d - 1);
  EXPECT_GE(low + 2 * batch, n0);
  EXPECT_LE(high, n0 + 2 * batch);
  // The first sheet has gone, cleared downstream past the cone, none through another face.
  EXPECT_GT(system.n_dropped_through(dem::BoxFace::upper_x), n0);
  EXPECT_EQ(system.n_dropped_particles(), system.n_dropped_through(dem::BoxFace::upper_x));
  EXPECT_EQ(system.n_particle_steps(), particle_steps);
  EXPECT_TRUE(system.broken_bonds().empty());
  double worst_speed = 0.0, back = HUGE_VAL;
  const dem::ParticleStore &p = system.particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    {
      worst_speed = std::max(worst_speed, (p.velocity[i] - Vec3(ice.drift_speed, 0, 0)).norm());
      back        = std::min(back, p.position[i].x());
      const bool strip  = std::abs(p.position[i].y()) > 0.5 * ice.width - ice.side_strip_width;
      const bool pusher = p.position[i].x() < inflow.parameters().release_x + d;
      if (strip || !pusher)
        {
          EXPECT_EQ(p.motion[i], strip ? dem::Motion::prescribed : dem::Motion::free) << p.position[i].transpose();
        }
    }
  EXPECT_LT(worst_speed, 1e-9);
  EXPECT_LT(std::abs(back - inflow.parameters().release_x + ice.pusher_depth), d + 1e-9);
}

// With a channel width, the fed sheet passing beside the cone's channel is cleared at the cone's
// back, and only the channel goes on towards the rubble clearance. After the sheet has drifted the
// cone's waterline diameter and 0.15 m more (its front about 0.125 m past the cone's back), the
// intact sheet holds past the back just the particles its twin without
// a channel holds there in the channel, and has dropped, downstream, those its twin holds beside
// it (less those still within a rebuild's travel of the line). A channel narrower than the cone's
// top is refused.
TEST(Inflow, TheSheetBesideTheChannelIsClearedAtTheConesBack)
{
  cases::IceParameters ice = windowed_ice(0.4);
  ice.width                = 1.0;
  const double cone_back   = cone.centre.x() + 0.5 * cone.waterline_diameter;
  const double skin        = 0.1 * ice.particle_diameter; // the most a centre moves past a line before a rebuild drops it
  const double end         = (cone.waterline_diameter + 0.15) / ice.drift_speed;
  // Past x, in the channel or beside it, of a sheet run to the end with the channel width given.
  const auto count_past = [&](const dem::System &system, const double x, const bool in_channel) {
    std::size_t n = 0;
    for (const Vec3 &c : system.particles().position)
      n += c.x() > x && (std::abs(c.y() - cone.centre.y()) <= 0.3) == in_channel;
    return n;
  };
  dem::System twin = scene_ice_system(ice);
  run_to(twin, inflow_of(ice), end);
  ice.channel_width  = 0.6;
  dem::System system = scene_ice_system(ice);
  run_to(system, inflow_of(ice), end);

  EXPECT_EQ(count_past(system, cone_back + skin, false), 0u);
  EXPECT_GT(count_past(twin, cone_back + skin, true), 20u);
  EXPECT_EQ(count_past(system, cone_back + skin, true), count_past(twin, cone_back + skin, true));
  EXPECT_GE(system.n_dropped_particles(), count_past(twin, cone_back + skin, false));
  EXPECT_LE(system.n_dropped_particles(), count_past(twin, cone_back, false));
  EXPECT_EQ(system.n_dropped_particles(), system.n_dropped_through(dem::BoxFace::upper_x));
  EXPECT_EQ(twin.n_dropped_particles(), 0u);

  for (const double refused : {0.5, 1.1}) // the cone's top is 0.52 m across, the sheet 1 m
    try
      {
        ice.channel_width = refused;
        cases::ice_system_parameters(cases::RunParameters(), ice, cone);
        ADD_FAILURE() << "a channel of " << refused << " m was accepted";
      }
    catch (const dem::InputError &e)
      {
        EXPECT_NE(std::string(e.what()).find("Ice/channel width"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("valid range [0.521"), std::string::npos) << e.what();
      }
}

TEST(Inflow, ARestartGoesOnFeedingAsTheUninterruptedRun)
{
  cases::IceParameters ice = windowed_ice(0.4);
  ice.pusher_motion        = dem::Motion::pushed; // a floating pusher, released as a clamped one
  dem::System                whole = ice_system(ice, 0.0);
  const dem::Inflow          inflow = inflow_of(ice);
  const double               middle = 0.123, end = 0.31;
  run_to(whole, inflow, middle);
  std::stringstream checkpoint;
  whole.save_state(checkpoint);
  run_to(whole, inflow, end);

  dem::System restarted = ice_system(ice, 0.0);
  restarted.load_state(checkpoint);
  run_to(restarted, inflow_of(ice), end);
  ASSERT_EQ(restarted.particles().size(), whole.particles().size());
  EXPECT_EQ(restarted.n_particles_added(), whole.n_particles_added());
  for (std::size_t face = 0; face < dem::n_box_faces; ++face)
    EXPECT_EQ(restarted.n_dropped_through(dem::BoxFace(face)), whole.n_dropped_through(dem::BoxFace(face)));
  std::size_t driven = 0;
  for (std::size_t i = 0; i < whole.particles().size(); ++i)
    {
      ASSERT_EQ(restarted.particles().id[i], whole.particles().id[i]);
      ASSERT_EQ(restarted.particles().position[i], whole.particles().position[i]);
      ASSERT_EQ(restarted.particles().motion[i], whole.particles().motion[i]);
      driven += whole.particles().motion[i] == dem::Motion::pushed;
    }
  EXPECT_GT(driven, 0u);
  EXPECT_LT(driven, whole.particles().size() / 2); // the pusher strip only: the rest released
}
