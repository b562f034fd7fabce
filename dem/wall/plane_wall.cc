#include "dem/wall/plane_wall.h"

#include "dem/input_error.h"

namespace floe::dem
{
  PlaneWall::PlaneWall(const PlaneWallParameters &parameters)
    : parameters_(parameters)
    , point_(parameters.point)
    , point_at_update_(parameters.point)
  {
    const std::string prefix = "plane wall '" + parameters.name + "': ";
    require_finite(prefix + "point", parameters.point, "m");
    require_finite(prefix + "normal", parameters.normal, "");
    require_positive(prefix + "normal length", parameters.normal.norm(), "");
    require_finite(prefix + "velocity", parameters.velocity, "m/s");
    parameters.material.check();
    parameters.interaction.check(parameters.name);
    normal_ = parameters.normal.normalized();
  }

  void
  PlaneWall::prepare(const MaterialTable &materials)
  {
    coefficients_ = wall_coefficients(materials, parameters_.material, parameters_.interaction);
  }

  WallContactGeometry
  PlaneWall::geometry(const Vec3 &centre) const
  {
    return {-normal_, (centre - point_).dot(normal_)};
  }

  void
  PlaneWall::update_candidates(const ParticleStore              &particles,
                               const double                      skin,
                               const std::vector<std::uint32_t> &old_to_new)
  {
    candidates_.rebuild(particles, skin, old_to_new,
                        [this](const Vec3 &centre) { return geometry(centre); });
    point_at_update_ = point_;
    updated_         = true;
  }

  bool
  PlaneWall::needs_update(const double skin) const
  {
    return !updated_ || (point_ - point_at_update_).norm() > 0.5 * skin;
  }

  void
  PlaneWall::add_forces(ParticleStore &particles, const double dt)
  {
    candidates_.add_forces(particles, coefficients_, parameters_.velocity, dt,
                           [this](const Vec3 &centre) { return geometry(centre); });
  }

  void
  PlaneWall::move(const double dt)
  {
    point_ += parameters_.velocity * dt;
  }

  void
  PlaneWall::archive_state(StateArchive &archive)
  {
    archive(point_);
    archive(point_at_update_);
    archive(updated_);
    candidates_.archive_state(archive);
  }

  Vec3
  PlaneWall::total_force() const
  {
    return candidates_.total_force_on_wall();
  }

  Vec3
  PlaneWall::total_moment() const
  {
    return candidates_.total_moment_on_wall();
  }
} // namespace floe::dem
