#include "structure/cone_geometry.h"

#include "dem/input_error.h"

#include <algorithm>
#include <cmath>

namespace floe::structure
{
  using dem::Bound;
  using dem::require_in_range;
  using dem::require_non_negative;
  using dem::require_positive;

  namespace
  {
    constexpr double pi = 3.14159265358979323846;
  }

  void
  ConeGeometry::check() const
  {
    require_in_range("Structure/cone angle", cone_angle_degrees, "degrees", 0.0, Bound::open, 90.0,
                     Bound::open);
    require_positive("Structure/waterline diameter", waterline_diameter, "m");
    require_positive("Structure/neck depth", neck_depth, "m");
    require_non_negative("Structure/height above waterline", height_above_waterline, "m");
    const double max_neck = 0.5 * waterline_diameter * std::tan(cone_angle_degrees * pi / 180.0);
    require_in_range("Structure/neck depth", neck_depth, "m (the cone must not close before the neck)",
                     0.0, Bound::open, max_neck, Bound::open);
    require_in_range("Structure/shaft depth", shaft_depth, "m (below the neck)", neck_depth,
                     Bound::open, HUGE_VAL, Bound::open);
  }

  double
  ConeGeometry::neck_diameter() const
  {
    return waterline_diameter - 2.0 * neck_depth / std::tan(cone_angle_degrees * pi / 180.0);
  }

  double
  ConeGeometry::radius_at(const double z) const
  {
    const double cone_z = std::max(z, -neck_depth);
    return 0.5 * waterline_diameter + cone_z / std::tan(cone_angle_degrees * pi / 180.0);
  }
} // namespace floe::structure
