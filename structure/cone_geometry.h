#pragma once
// The downward-breaking cone on its shaft (cases.md section 2) as a parametric surface: its
// profile, checked for impossible geometry. Geometry only, no finite elements and no particles;
// shell_mesh.h meshes it. Coordinates: z up, the waterline at z = 0, the cone's axis through
// (x, y) = centre.
#include <Eigen/Core>

namespace floe::structure
{
  /// The cone and shaft, in SI units and degrees.
  struct ConeGeometry
  {
    double cone_angle_degrees     = 55.0;  ///< from horizontal, in (0, 90)
    double waterline_diameter     = 0.381; ///< [m], > 0
    double neck_depth             = 0.135; ///< below the waterline, where the cone meets the shaft [m]
    double height_above_waterline = 0.10;  ///< the cone goes on widening up to here [m], >= 0
    double shaft_depth            = 0.50;  ///< the shaft's bottom below the waterline [m], > neck_depth
    Eigen::Vector2d centre        = Eigen::Vector2d::Zero(); ///< axis position (x, y) [m]

    /// Throws ParameterError (parameter_error.h) naming the parameter for impossible geometry.
    void check() const;

    double neck_diameter() const; ///< waterline diameter - 2 neck_depth / tan(angle) [m]
    double radius_at(double z) const; ///< surface radius at height z [m]
  };
} // namespace floe::structure
