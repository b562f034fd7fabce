#include "dem/wall/cylinder_wall.h"

#include "dem/input_error.h"

#include <cmath>

namespace floe::dem
{
  CylinderWall::CylinderWall(const CylinderWallParameters &parameters)
    : parameters_(parameters)
    , axis_point_(parameters.axis_point)
    , axis_point_at_update_(parameters.axis_point)
  {
    const std::string prefix = "cylinder wall '" + parameters.name + "': ";
    require_finite(prefix + "axis_point", parameters.axis_point, "m");
    require_finite(prefix + "axis", parameters.axis, "");
    require_positive(prefix + "axis length", parameters.axis.norm(), "");
    require_positive(prefix + "radius", parameters.radius, "m");
    require_positive(prefix + "half_length", parameters.half_length, "m");
    require_finite(prefix + "velocity", parameters.velocity, "m/s");
    parameters.material.check();
    parameters.interaction.check(parameters.name);
    axis_ = parameters.axis.normalized();
    perpendicular_ = axis_.unitOrthogonal();
  }

  void
  CylinderWall::prepare(const MaterialTable &materials)
  {
    coefficients_ = wall_coefficients(materials, parameters_.material, parameters_.interaction);
  }

  WallContactGeometry
  CylinderWall::geometry(const Vec3 &centre) const
  {
    const Vec3   relative      = centre - axis_point_;
    const double along         = relative.dot(axis_);
    const Vec3   radial        = relative - along * axis_;
    const double axis_distance = radial.norm();
    const Vec3   outward =
      axis_distance > 0.0 ? Vec3(radial / axis_distance) : perpendicular_;
    if (std::abs(along) <= parameters_.half_length)
      return {-outward, axis_distance - parameters_.radius};
    // Beyond an end: the nearest point of the lateral surface is on the rim circle there, and
    // the centre is off the end plane, so its distance to the rim is positive.
    const Vec3 rim = axis_point_ + std::copysign(parameters_.half_length, along) * axis_ +
                     parameters_.radius * outward;
    const Vec3   to_rim   = rim - centre;
    const double distance = to_rim.norm();
    return {to_rim / distance, distance};
  }

  void
  CylinderWall::update_candidates(const ParticleStore              &particles,
                                  const double                      skin,
                                  const std::vector<std::uint32_t> &old_to_new)
  {
    candidates_.rebuild(particles, skin, old_to_new,
                        [this](const Vec3 &centre) { return geometry(centre); });
    axis_point_at_update_ = axis_point_;
    updated_              = true;
  }

  bool
  CylinderWall::needs_update(const double skin) const
  {
    return !updated_ || (axis_point_ - axis_point_at_update_).norm() > 0.5 * skin;
  }

  void
  CylinderWall::add_forces(ParticleStore &particles, const double dt)
  {
    candidates_.add_forces(particles, coefficients_, parameters_.velocity, dt,
                           [this](const Vec3 &centre) { return geometry(centre); });
  }

  void
  CylinderWall::move(const double dt)
  {
    axis_point_ += parameters_.velocity * dt;
  }

  void
  CylinderWall::archive_state(StateArchive &archive)
  {
    archive(axis_point_);
    archive(axis_point_at_update_);
    archive(updated_);
    candidates_.archive_state(archive);
  }

  Vec3
  CylinderWall::total_force() const
  {
    return candidates_.total_force_on_wall();
  }

  Vec3
  CylinderWall::total_moment() const
  {
    return candidates_.total_moment_on_wall();
  }
} // namespace floe::dem
