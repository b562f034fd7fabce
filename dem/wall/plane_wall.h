#pragma once
// An infinite plane wall (physics.md section 5, with the contact law of section 2): the solid
// half-space behind a plane through `point` with the unit normal pointing to the particles. It
// serves as the floor or side of a box, a pusher plate, or a flat test surface. A particle
// touches it once, at the foot of its centre on the plane, with overlap R - (x - p).n; a centre
// that got behind the plane is pushed out, never through. The plane may translate with a constant
// velocity; it does not rotate. It is not a finite plate: use a TriangleMeshWall for that.
// Plane is the shape; AnalyticWall (analytic_wall.h) makes it a wall.
#include "dem/vector.h"
#include "dem/wall/analytic_wall.h"
#include "dem/wall/wall_contact.h"

#include <string>

namespace floe::dem
{
  /// The geometry of a plane wall where it is now.
  struct Plane
  {
    /// The plane's parameters, in SI units.
    struct Parameters
    {
      Vec3 point  = Vec3::Zero();  ///< a point of the plane at time 0 [m]
      Vec3 normal = Vec3::UnitZ(); ///< towards the particles, any length > 0 [-]
    };

    static constexpr const char *name = "plane";

    /// Throws InputError, its parameter named after @p prefix, for a non-finite point or
    /// normal, or a zero normal.
    Plane(const Parameters &parameters, const std::string &prefix);

    /// Signed distance [m] of @p centre [m] from the plane, and the unit normal towards it.
    WallContactGeometry
    geometry(const Vec3 &centre) const
    {
      return {-normal, (centre - point).dot(normal)};
    }

    Vec3 point;  ///< a point of the plane now [m]
    Vec3 normal; ///< unit, towards the particles

    static constexpr Vec3 Plane::*reference_point = &Plane::point;
  };

  using PlaneWallParameters = AnalyticWallParameters<Plane>;
  using PlaneWall           = AnalyticWall<Plane>;
  // Compiled once, in plane_wall.cc, as the walls were before they shared a template: the System's
  // translation unit then stays as small as its inlining of the pair loop needs.
  extern template class AnalyticWall<Plane>;
} // namespace floe::dem
