#include "dem/wall/plane_wall.h"

#include "dem/input_error.h"

namespace floe::dem
{
  Plane::Plane(const Parameters &parameters, const std::string &prefix)
    : point(parameters.point)
  {
    require_finite(prefix + "point", parameters.point, "m");
    require_finite(prefix + "normal", parameters.normal, "");
    require_positive(prefix + "normal length", parameters.normal.norm(), "");
    normal = parameters.normal.normalized();
  }

  template class AnalyticWall<Plane>;
} // namespace floe::dem
