#include "structure/cone_geometry.h"

#include "structure/parameter_error.h"

#include <algorithm>
#include <cmath>

namespace floe::structure
{
  namespace
  {
    constexpr double pi = 3.14159265358979323846;
  }

  void
  ConeGeometry::check() const
  {
    check_parameter("Structure/cone angle", cone_angle_degrees, "degrees", ValidRange::open(0.0, 90.0));
    check_parameter("Structure/waterline diameter", waterline_diameter, "m", ValidRange::positive());
    check_parameter("Structure/neck depth", neck_depth, "m", ValidRange::positive());
    check_parameter("Structure/height above waterline", height_above_waterline, "m",
                    ValidRange::non_negative());
    const double max_neck = 0.5 * waterline_diameter * std::tan(cone_angle_degrees * pi / 180.0);
    check_parameter("Structure/neck depth", neck_depth, "m (the cone must not close before the neck)",
                    ValidRange::open(0.0, max_neck));
    check_parameter("Structure/shaft depth", shaft_depth, "m (below the neck)",
                    ValidRange::open(neck_depth, HUGE_VAL));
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
