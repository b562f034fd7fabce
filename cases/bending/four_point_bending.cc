#include "cases/bending/four_point_bending.h"

#include "cases/monitor.h"
#include "dem/lattice.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace floe::cases::bending
{
  using dem::Vec3;

  namespace
  {
    /// The rollers reach this far past the beam's sides, in particle diameters [-], so that no
    /// particle touches an end rim.
    constexpr double roller_overhang_in_diameters = 1.0;

    /// Walls 0 and 1 are the supports, 2 and 3 the pins.
    constexpr std::size_t first_pin = 2;

    /// The beam's particles: the HCP lattice of @p beam, its first centre at the origin.
    dem::ParticleStore
    beam_particles(const BeamParameters &beam)
    {
      dem::HcpBeamParameters lattice;
      lattice.length            = beam.length;
      lattice.width             = beam.width;
      lattice.particle_diameter = beam.particle_diameter;
      lattice.n_layers          = beam.n_layers;
      lattice.density           = beam.material.density;
      dem::ParticleStore particles;
      dem::add_hcp_beam(particles, lattice);
      return particles;
    }

    /// The mean number of rows per layer times the row spacing d sqrt(3)/2: the width of an HCP
    /// sheet that the beam's rows stand for [m]. A row is told by its layer and its y.
    double
    strip_width(const dem::ParticleStore &particles, const BeamParameters &beam)
    {
      const double d           = beam.particle_diameter;
      const double row_spacing = 0.5 * std::sqrt(3.0) * d;
      std::set<std::pair<long, long>> rows;
      for (const Vec3 &x : particles.position)
        rows.insert({std::lround(x.z() / (std::sqrt(2.0 / 3.0) * d)), std::lround(3.0 * x.y() / row_spacing)});
      return static_cast<double>(rows.size()) / beam.n_layers * row_spacing;
    }

    /// The middle of the particle centres' extent along x and y [m].
    Vec3
    centre_of(const dem::ParticleStore &particles)
    {
      Vec3 lower = particles.position.front(), upper = lower;
      for (const Vec3 &x : particles.position)
        lower = lower.cwiseMin(x), upper = upper.cwiseMax(x);
      return 0.5 * (lower + upper);
    }

    /// The ids of the particles whose centre lies within d/2 of one of @p xs along x.
    std::vector<std::uint32_t>
    ids_near(const dem::ParticleStore &particles, const std::vector<double> &xs, const double d)
    {
      std::vector<std::uint32_t> ids;
      for (std::size_t i = 0; i < particles.size(); ++i)
        if (std::any_of(xs.begin(), xs.end(),
                        [&](const double x) { return std::abs(particles.position[i].x() - x) <= 0.5 * d; }))
          ids.push_back(particles.id[i]);
      return ids;
    }

    /// The height [m] of the axis of a roller of radius @p r across the beam at @p x that
    /// touches the beam's nearest particle from above (@p side = 1) or below (-1): the beam's
    /// surface is a row of spheres, so a roller over a hollow sits lower than over a crest.
    double
    touching_axis_height(const dem::ParticleStore &particles, const double x, const double r, const int side)
    {
      double height = side > 0 ? -HUGE_VAL : HUGE_VAL;
      for (std::size_t i = 0; i < particles.size(); ++i)
        {
          const double reach = r + particles.radius[i], dx = particles.position[i].x() - x;
          if (std::abs(dx) >= reach)
            continue;
          const double z = particles.position[i].z() + side * std::sqrt(reach * reach - dx * dx);
          height         = side > 0 ? std::max(height, z) : std::min(height, z);
        }
      return height;
    }

    /// A roller across the beam (axis along y) through @p axis_point, moving at @p velocity.
    dem::CylinderWall
    roller(const std::string &name, const Vec3 &axis_point, const Vec3 &velocity, const BendingParameters &p)
    {
      dem::CylinderWallParameters c;
      c.name        = name;
      c.axis_point  = axis_point;
      c.axis        = Vec3::UnitY();
      c.radius      = p.loading.roller_radius;
      c.half_length = 0.5 * p.beam.width + (0.5 + roller_overhang_in_diameters) * p.beam.particle_diameter;
      c.interaction = p.beam.interaction;
      c.velocity    = velocity;
      return dem::CylinderWall(c);
    }

    /// The DEM system of the beam @p particles: bonded, gravity off, the run's step and damping.
    std::unique_ptr<dem::System>
    beam_system(dem::ParticleStore particles, const BendingParameters &p)
    {
      dem::SystemParameters system;
      system.gravity       = Vec3::Zero();
      system.time_step     = p.run.time_step;
      system.local_damping = p.run.local_damping;
      auto s = std::make_unique<dem::System>(
        std::move(particles), dem::MaterialTable({p.beam.material}, p.beam.interaction, p.beam.contact_law), system);
      s->add_bonds(p.beam.bonds);
      return s;
    }
  } // namespace

  FourPointBending::FourPointBending(const BendingParameters &parameters)
    : parameters_(parameters)
  {
    parameters_.check();
    const BeamParameters    &beam      = parameters_.beam;
    const LoadingParameters &loading   = parameters_.loading;
    dem::ParticleStore       particles = beam_particles(beam);
    geometry_ = {loading.span, loading.pin_spacing, strip_width(particles, beam),
                 dem::hcp_sheet_thickness(beam.particle_diameter, beam.n_layers)};
    const double centre = centre_of(particles).x();
    midspan_ids_        = ids_near(particles, {centre}, beam.particle_diameter);
    support_ids_ = ids_near(particles, {centre - 0.5 * loading.span, centre + 0.5 * loading.span}, beam.particle_diameter);
    system_      = beam_system(std::move(particles), parameters_);
    add_rollers();
    system_->initialize();
    midspan_height_0_ = mean_height(midspan_ids_);
    support_height_0_ = mean_height(support_ids_);
  }

  // Each roller touches the beam's nearest particle at t = 0, the supports from below and the
  // pins from above, so that the pins' displacement counts from their first contact.
  void
  FourPointBending::add_rollers()
  {
    const LoadingParameters  &loading = parameters_.loading;
    const dem::ParticleStore &beam    = system_->particles();
    const Vec3                centre  = centre_of(beam);
    const Vec3                down(0.0, 0.0, -loading.pin_speed);
    const struct
    {
      const char *name;
      double      offset; ///< from mid-span along x [m]
      int         side;   ///< 1 above the beam, -1 below
      Vec3        velocity;
    } rollers[] = {{"support 1", -0.5 * loading.span, -1, Vec3::Zero()},
                   {"support 2", 0.5 * loading.span, -1, Vec3::Zero()},
                   {"pin 1", -0.5 * loading.pin_spacing, 1, down},
                   {"pin 2", 0.5 * loading.pin_spacing, 1, down}};
    for (const auto &r : rollers)
      {
        const double x = centre.x() + r.offset;
        const double z = touching_axis_height(beam, x, loading.roller_radius, r.side);
        system_->add_wall(roller(r.name, Vec3(x, centre.y(), z), r.velocity, parameters_));
      }
  }

  std::vector<BendingSample>
  FourPointBending::run(const std::function<void(const BendingSample &)> &on_sample)
  {
    std::vector<BendingSample> curve;
    SampleTimes                times(parameters_.run.interval(parameters_.loading), 0.0);
    double                     peak_stress = 0.0;
    for (;;)
      {
        if (times.due(system_->time()))
          {
            curve.push_back(sample());
            if (on_sample)
              on_sample(curve.back());
            peak_stress = std::max(peak_stress, curve.back().flexural_stress);
            if (failed(curve.back(), peak_stress) ||
                curve.back().pin_displacement >= parameters_.loading.max_pin_displacement)
              return curve;
          }
        system_->step();
      }
  }

  BendingSample
  FourPointBending::sample() const
  {
    const double t          = system_->time();
    const double deflection = (midspan_height_0_ - mean_height(midspan_ids_)) -
                              (support_height_0_ - mean_height(support_ids_));
    const double force      = total_pin_force();
    return {t, parameters_.loading.pin_speed * t, deflection, force, flexural_stress(geometry_, force),
            system_->broken_bonds().size()};
  }

  bool
  FourPointBending::failed(const BendingSample &now, const double peak_stress) const
  {
    return now.broken_bonds > 0 && now.flexural_stress < parameters_.run.stop_fraction * peak_stress;
  }

  double
  FourPointBending::mean_height(const std::vector<std::uint32_t> &ids) const
  {
    double sum = 0.0;
    for (const std::uint32_t id : ids)
      sum += system_->particles().position[system_->slot_of(id)].z();
    return sum / ids.size();
  }

  // The force of the beam on the pins, upwards (the pins push down).
  double
  FourPointBending::total_pin_force() const
  {
    double force = 0.0;
    for (std::size_t w = first_pin; w < system_->walls().size(); ++w)
      force += std::get<dem::CylinderWall>(system_->walls()[w]).total_force().z();
    return force;
  }
} // namespace floe::cases::bending
