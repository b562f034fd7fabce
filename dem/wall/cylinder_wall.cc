#include "dem/wall/cylinder_wall.h"

#include "dem/input_error.h"

namespace floe::dem
{
  Cylinder::Cylinder(const Parameters &parameters, const std::string &prefix)
    : axis_point(parameters.axis_point)
    , radius(parameters.radius)
    , half_length(parameters.half_length)
  {
    require_finite(prefix + "axis_point", parameters.axis_point, "m");
    require_finite(prefix + "axis", parameters.axis, "");
    require_positive(prefix + "axis length", parameters.axis.norm(), "");
    require_positive(prefix + "radius", parameters.radius, "m");
    require_positive(prefix + "half_length", parameters.half_length, "m");
    axis          = parameters.axis.normalized();
    perpendicular = axis.unitOrthogonal();
  }

  template class AnalyticWall<Cylinder>;
} // namespace floe::dem
