#pragma once
// A finite solid cylinder whose lateral surface particles touch from outside: the pins and
// supports of a bending test (cases.md section 1). The surface is closed-form: radius Rc about
// the axis segment of half-length h round `axis_point`. A particle beside the segment touches the
// lateral surface at the foot of its centre, with overlap R - (rho - Rc) (rho: distance from the
// axis); a particle beyond an end touches the rim circle there. The end caps are not part of the
// wall, so make the cylinder longer than what it supports. Following LIGGGHTS, the contact treats
// the wall as flat (R* = R_i, see wall_contact.h), not as a convex surface of radius Rc. The
// cylinder may translate with a constant velocity; it does not spin. Cylinder is the shape;
// AnalyticWall (analytic_wall.h) makes it a wall.
#include "dem/vector.h"
#include "dem/wall/analytic_wall.h"
#include "dem/wall/wall_contact.h"

#include <cmath>
#include <string>

namespace floe::dem
{
  /// The geometry of a cylinder wall where it is now.
  struct Cylinder
  {
    /// The cylinder's parameters, in SI units.
    struct Parameters
    {
      Vec3   axis_point  = Vec3::Zero();  ///< centre of the axis segment at time 0 [m]
      Vec3   axis        = Vec3::UnitY(); ///< axis direction, any non-zero length [-]
      double radius      = 0.05;          ///< Rc [m], > 0
      double half_length = 0.5;           ///< h [m], > 0
    };

    static constexpr const char *name = "cylinder";

    /// Throws InputError, its parameter named after @p prefix, for a zero axis, a non-positive
    /// radius or half-length, or a non-finite point.
    Cylinder(const Parameters &parameters, const std::string &prefix);

    /// Signed distance [m] of @p centre [m] from the lateral surface (or its rim beyond an end),
    /// and the unit normal towards the nearest point. A centre on the axis is pushed out along a
    /// fixed direction normal to the axis.
    WallContactGeometry
    geometry(const Vec3 &centre) const
    {
      const Vec3   relative      = centre - axis_point;
      const double along         = relative.dot(axis);
      const Vec3   radial        = relative - along * axis;
      const double axis_distance = radial.norm();
      const Vec3   outward = axis_distance > 0.0 ? Vec3(radial / axis_distance) : perpendicular;
      if (std::abs(along) <= half_length)
        return {-outward, axis_distance - radius};
      // Beyond an end: the nearest point of the lateral surface is on the rim circle there, and
      // the centre is off the end plane, so its distance to the rim is positive.
      const Vec3 rim =
        axis_point + std::copysign(half_length, along) * axis + radius * outward;
      const Vec3   to_rim   = rim - centre;
      const double distance = to_rim.norm();
      return {to_rim / distance, distance};
    }

    Vec3   axis_point;    ///< centre of the axis segment now [m]
    Vec3   axis;          ///< unit
    Vec3   perpendicular; ///< a unit vector normal to the axis
    double radius;        ///< Rc [m]
    double half_length;   ///< h [m]

    static constexpr Vec3 Cylinder::*reference_point = &Cylinder::axis_point;
  };

  using CylinderWallParameters = AnalyticWallParameters<Cylinder>;
  using CylinderWall           = AnalyticWall<Cylinder>;
  // Compiled once, in cylinder_wall.cc, as the walls were before they shared a template: the System's
  // translation unit then stays as small as its inlining of the pair loop needs.
  extern template class AnalyticWall<Cylinder>;
} // namespace floe::dem
