#include "cases/ice_sheet.h"

#include "dem/input_error.h"
#include "dem/lattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <tuple>
#include <map>
#include <stdexcept>
#include <utility>

namespace floe::cases
{
  using dem::Vec3;

  namespace
  {
    /// The Hertz time-step limit is judged at the fastest impact expected: a broken piece the
    /// cone throws off at up to twice the drift speed, and never below this [m/s].
    constexpr double min_impact_speed = 1.0;
    constexpr double impact_speed_per_drift_speed = 2.0;
    /// The domain's margin round the scene [m]: a piece this far from the ice and the cone has
    /// left the scene (it rode far over the cone or sank far below its foundation).
    constexpr double domain_margin = 0.5;

    /// The x of the sheet's back row of centres before it is moved to its clearance [m]: the
    /// front's centres stand initial_gap and one radius off the cone's waterline. The spheres
    /// nearest the cone then are a few millimetres further from its inclined face.
    double
    nominal_back(const IceParameters &ice, const structure::ConeGeometry &cone)
    {
      const double front =
        cone.centre.x() - 0.5 * cone.waterline_diameter - ice.initial_gap - 0.5 * ice.particle_diameter;
      return front - ice.sheet_length();
    }

    /// The distance square to the cone's surface per metre of horizontal distance at height @p z
    /// [-]: the sine of the face's angle down to the neck, 1 on the vertical shaft below.
    double
    face_rate(const structure::ConeGeometry &cone, const double z)
    {
      return z < -cone.neck_depth ? 1.0 : std::sin(cone.cone_angle_degrees * M_PI / 180.0);
    }

    /// The clearance [m] between a sphere (centre @p x, radius @p r) and the cone's surface: the
    /// distance from the centre to the face through the centre's height, less the radius.
    double
    surface_clearance(const structure::ConeGeometry &cone, const Vec3 &x, const double r)
    {
      const double horizontal = std::hypot(x.x() - cone.centre.x(), x.y() - cone.centre.y()) - cone.radius_at(x.z());
      return horizontal * face_rate(cone, x.z()) - r;
    }

    /// The clearance [m] of the sphere nearest the cone's surface, and the rate [-] at which it
    /// falls as the sheet moves along +x, were that sphere on the cone's axis: the sine of the
    /// face's angle, 1 on the shaft.
    std::pair<double, double>
    nearest_clearance(const dem::ParticleStore &particles, const structure::ConeGeometry &cone)
    {
      double nearest = HUGE_VAL, z = 0.0;
      for (std::size_t i = 0; i < particles.size(); ++i)
        if (const double c = surface_clearance(cone, particles.position[i], particles.radius[i]); c < nearest)
          nearest = c, z = particles.position[i].z();
      return {nearest, face_rate(cone, z)};
    }

    /// Moves @p particles along x until their nearest sphere stands @p gap off the cone's surface.
    /// The spheres nearest the cone lie on its axis, where the clearance falls at the face's rate
    /// per metre moved; a few passes settle the rest.
    void
    move_to_clearance(dem::ParticleStore &particles, const structure::ConeGeometry &cone, const double gap)
    {
      for (int pass = 0; pass < 20; ++pass)
        {
          const auto [clearance, rate] = nearest_clearance(particles, cone);
          const double step             = (clearance - gap) / rate;
          if (std::abs(step) < 1.0e-12)
            return;
          for (Vec3 &x : particles.position)
            x.x() += step;
        }
      throw std::logic_error("make_ice_sheet: the sheet's clearance to the cone did not settle at the initial gap");
    }

    /// The smallest x of @p particles' centres: the sheet's back [m].
    double
    back_of(const dem::ParticleStore &particles)
    {
      double back = HUGE_VAL;
      for (const Vec3 &x : particles.position)
        back = std::min(back, x.x());
      return back;
    }

    /// The half width of the band across the drift between the driven side strips [m]; infinite
    /// without them.
    double
    held_half_width(const IceParameters &ice)
    {
      return ice.side_boundary == SideBoundary::driven ? 0.5 * ice.width - ice.side_strip_width : HUGE_VAL;
    }

    /// A sheet's row: its layer (the height of its centres) and its place across the drift.
    std::pair<long, long>
    row_of(const Vec3 &x, const double diameter)
    {
      return {std::lround(x.z() / (0.1 * diameter)), std::lround(x.y() / (0.1 * diameter))};
    }
    /// The bonds the lattice gives @p batch at t = 0: the pairs that touch as @p bond forms
    /// bonds, among the batch's particles (indices j < n) and to the back particles of its
    /// rows, the sheet's slots @p back (indices n + j).
    std::vector<dem::BondedPair>
    lattice_bonds(const dem::ParticleStore &batch, const dem::ParticleStore &sheet,
                  const std::vector<std::size_t> &back, const dem::ParallelBondParameters &bond)
    {
      const std::uint32_t n = batch.size();
      const auto place = [&](const std::uint32_t j) -> std::pair<Vec3, double> {
        if (j < n)
          return {batch.position[j], batch.radius[j]};
        return {sheet.position[back[j - n]], sheet.radius[back[j - n]]};
      };
      std::vector<dem::BondedPair> bonds;
      for (std::uint32_t a = 0; a < n; ++a)
        for (std::uint32_t b = a + 1; b < 2 * n; ++b)
          {
            const auto [xa, ra] = place(a);
            const auto [xb, rb] = place(b);
            if (bond.touches((xb - xa).norm(), ra + rb))
              bonds.push_back({a, b});
          }
      return bonds;
    }
  } // namespace

  dem::ParticleStore
  make_ice_sheet(const IceParameters &ice, const WaterParameters &water, const structure::ConeGeometry &cone)
  {
    // The lattice's rows run along its x. Along the drift, its x is the drift's: its "width"
    // (x) is the ice's length along the drift, its "length" (y) the ice's width across it.
    // Across the drift, the lattice is laid the other way and its x and y exchanged.
    const bool              across = ice.lattice_rows == LatticeRows::across_drift;
    const Vec3              back_corner(nominal_back(ice, cone), -0.5 * ice.width, 0.0);
    dem::HcpSheetParameters sheet;
    sheet.width             = across ? ice.width : ice.sheet_length();
    sheet.length            = across ? ice.sheet_length() : ice.width;
    sheet.particle_diameter = ice.particle_diameter;
    sheet.n_layers          = ice.n_layers;
    sheet.density           = ice.material.density;
    sheet.origin            = across ? Vec3(back_corner.y(), back_corner.x(), 0.0) : back_corner;
    sheet.check();

    dem::ParticleStore particles;
    dem::add_hcp_sheet(particles, sheet);
    const double shift = water.enabled ? dem::floating_shift(particles, water.model) : 0.0;
    for (Vec3 &x : particles.position)
      {
        x.z() += shift;
        if (across)
          std::swap(x.x(), x.y());
      }
    move_to_clearance(particles, cone, ice.initial_gap);
    const double back = back_of(particles);
    const Vec3   start_velocity(ice.drift().speed_at(0.0), 0.0, 0.0);
    for (std::size_t i = 0; i < particles.size(); ++i)
      {
        particles.velocity[i] = start_velocity;
        if (particles.position[i].x() < back + ice.pusher_depth ||
            std::abs(particles.position[i].y()) > held_half_width(ice))
          particles.drive(i, ice.pusher_motion);
      }
    return particles;
  }

  // The batch: for each row (a layer's line of centres along x) its back particle, moved one
  // period upstream; copied from the sheet, so it floats at the sheet's draft.
  dem::InflowParameters
  ice_inflow(const IceParameters &ice, const WaterParameters &water, const structure::ConeGeometry &cone)
  {
    const dem::ParticleStore sheet = make_ice_sheet(ice, water, cone);
    const double             d     = ice.particle_diameter;
    // Each row's two back particles, the back one first.
    std::map<std::pair<long, long>, std::array<std::size_t, 2>> back_of_row;
    for (std::size_t i = 0; i < sheet.size(); ++i)
      {
        const auto [row, inserted] = back_of_row.try_emplace(row_of(sheet.position[i], d), std::array{i, i});
        auto &[back, next] = row->second;
        if (inserted)
          continue;
        if (sheet.position[i].x() < sheet.position[back].x())
          next = std::exchange(back, i);
        else if (next == back || sheet.position[i].x() < sheet.position[next].x())
          next = i;
      }
    dem::InflowParameters inflow;
    std::vector<std::size_t> back_slots;
    for (const auto &[row, ends] : back_of_row)
      {
        const auto [back, next] = ends;
        if (next == back)
          throw std::logic_error("ice_inflow: a row of the sheet holds one particle; the inflow needs two");
        const std::size_t k = inflow.batch.add(sheet.position[back] - Vec3(ice.lattice_period(), 0.0, 0.0), sheet.radius[back],
                                               ice.material.density, sheet.material[back], sheet.velocity[back]);
        inflow.batch.motion[k] = ice.pusher_motion;
        back_slots.push_back(back);
        inflow.back_ids.push_back(sheet.id[back]);
        inflow.next_to_back_ids.push_back(sheet.id[next]);
      }
    inflow.batch_bonds = lattice_bonds(inflow.batch, sheet, back_slots, ice.bonds);
    inflow.drift           = ice.drift();
    inflow.period          = ice.lattice_period();
    inflow.release_x       = back_of(sheet) + ice.pusher_depth;
    inflow.held_half_width = held_half_width(ice);
    return inflow;
  }

  std::vector<dem::PlaneWall::Parameters>
  ice_side_walls(const IceParameters &ice, const dem::ParticleStore &sheet)
  {
    double outer_y[2] = {HUGE_VAL, -HUGE_VAL}; // the outermost spheres' surfaces
    for (std::size_t i = 0; i < sheet.size(); ++i)
      {
        outer_y[0] = std::min(outer_y[0], sheet.position[i].y() - sheet.radius[i]);
        outer_y[1] = std::max(outer_y[1], sheet.position[i].y() + sheet.radius[i]);
      }
    std::vector<dem::PlaneWall::Parameters> walls;
    for (const double side : {-1.0, 1.0})
      {
        dem::PlaneWall::Parameters wall;
        wall.name        = side < 0.0 ? "side wall y-" : "side wall y+";
        wall.point       = Vec3(0.0, outer_y[side > 0.0], 0.0);
        wall.normal      = Vec3(0.0, -side, 0.0);
        wall.interaction = ice.interaction;
        walls.push_back(wall);
      }
    return walls;
  }

  dem::SystemParameters
  ice_system_parameters(const RunParameters &run, const IceParameters &ice, const structure::ConeGeometry &cone)
  {
    dem::SystemParameters parameters;
    parameters.time_step          = run.time_step;
    parameters.time_step_fraction = run.time_step_fraction;
    parameters.time_step_name     = "Run/time step";
    parameters.time_step_fraction_name = "Run/time step fraction";
    parameters.max_impact_speed = std::max(min_impact_speed, impact_speed_per_drift_speed * ice.drift_speed);
    const double back = nominal_back(ice, cone);
    const double downstream = ice.window_length > 0.0 ? ice.rubble_clearance : ice.length + domain_margin;
    const double cone_back  = cone.centre.x() + 0.5 * cone.waterline_diameter;
    parameters.domain = dem::DomainBox{
      Vec3(back - domain_margin, -0.5 * ice.width - domain_margin, -cone.shaft_depth - domain_margin),
      Vec3(cone_back + downstream,
           0.5 * ice.width + domain_margin, cone.height_above_waterline + domain_margin)};
    if (ice.window_length > 0.0 && ice.channel_width > 0.0)
      {
        // Wide enough that nothing cleared beside the channel could have touched the cone.
        dem::require_in_range("Ice/channel width (0 for none; from the cone's top diameter to Ice/width)",
                              ice.channel_width, "m",
                              2.0 * cone.radius_at(cone.height_above_waterline), dem::Bound::closed, ice.width,
                              dem::Bound::closed);
        parameters.domain->beside_upper_x     = cone_back;
        parameters.domain->channel_centre_y   = cone.centre.y();
        parameters.domain->channel_half_width = 0.5 * ice.channel_width;
      }
    return parameters;
  }

  DroppedParticles
  dropped_particles(const dem::System &system)
  {
    DroppedParticles dropped;
    dropped.cleared_downstream = system.n_dropped_through(dem::BoxFace::upper_x);
    dropped.cleared_below      = system.n_dropped_through(dem::BoxFace::lower_z);
    dropped.lost_upstream      = system.n_dropped_through(dem::BoxFace::lower_x);
    dropped.lost_sides         = system.n_dropped_through(dem::BoxFace::lower_y) +
                         system.n_dropped_through(dem::BoxFace::upper_y);
    dropped.lost_above = system.n_dropped_through(dem::BoxFace::upper_z);
    dropped.lost       = dropped.lost_upstream + dropped.lost_sides + dropped.lost_above;
    return dropped;
  }

  std::string
  lost_particles_warning(const dem::System &system, DroppedParticles &reported)
  {
    const DroppedParticles now = dropped_particles(system);
    if (now.lost == reported.lost)
      return "";
    char line[256];
    std::snprintf(line, sizeof line,
                  "warning: %zu particles lost at t = %.4g s (upstream %zu, through the sides %zu, above %zu): a sound "
                  "run loses none",
                  now.lost, system.time(), now.lost_upstream, now.lost_sides, now.lost_above);
    std::string warning = line;
    using dem::BoxFace;
    const std::array<std::tuple<const char *, std::size_t, std::size_t, std::vector<BoxFace>>, 3> faces{{
      {"the upstream face", now.lost_upstream, reported.lost_upstream, {BoxFace::lower_x}},
      {"a side", now.lost_sides, reported.lost_sides, {BoxFace::lower_y, BoxFace::upper_y}},
      {"the top", now.lost_above, reported.lost_above, {BoxFace::upper_z}}}};
    for (const auto &[name, count, before, box_faces] : faces)
      {
        if (count == before)
          continue;
        std::optional<dem::DroppedParticle> last;
        for (const BoxFace face : box_faces)
          if (const auto &p = system.last_dropped_through(face); p && (!last || p->time > last->time))
            last = p;
        if (!last)
          continue; // dropped before this process started (a restart): no record
        std::snprintf(line, sizeof line,
                      "; the last through %s: particle %u at t = %.4g s, at (%.3f, %.3f, %.3f) m, moving (%.3g, %.3g, "
                      "%.3g) m/s",
                      name, last->id, last->time, last->position.x(), last->position.y(), last->position.z(),
                      last->velocity.x(), last->velocity.y(), last->velocity.z());
        warning += line;
      }
    reported = now;
    return warning;
  }
} // namespace floe::cases
