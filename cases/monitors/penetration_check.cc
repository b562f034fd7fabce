#include "cases/monitors/penetration_check.h"

#include "dem/input_error.h"

#include <cmath>
#include <string>

namespace floe::cases
{
  PenetrationCheck::PenetrationCheck(const Simulation &simulation, const structure::ConeGeometry &cone,
                                     const double interval)
    : simulation_(simulation)
    , cone_(cone)
    , rest_(simulation.wall().vertices())
    , times_(interval, interval)
  {}

  void
  PenetrationCheck::sample()
  {
    if (times_.due(simulation_.system->time()))
      check();
  }

  double
  PenetrationCheck::surface_displacement() const
  {
    const std::vector<dem::Vec3> &now = simulation_.wall().vertices();
    double moved = 0.0;
    for (std::size_t v = 0; v < rest_.size(); ++v)
      moved = std::max(moved, (now[v] - rest_[v]).norm());
    return moved;
  }

  void
  PenetrationCheck::check() const
  {
    const double              moved = surface_displacement();
    const dem::ParticleStore &p     = simulation_.system->particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      {
        const dem::Vec3 &x = p.position[i];
        if (x.z() < -cone_.shaft_depth || x.z() > cone_.height_above_waterline)
          continue;
        const double from_axis = std::hypot(x.x() - cone_.centre.x(), x.y() - cone_.centre.y());
        if (from_axis < cone_.radius_at(x.z()) - p.radius[i] - moved)
          throw dem::InstabilityError("particle " + std::to_string(p.id[i]) +
                                      " went through the structure's surface at t = " +
                                      std::to_string(simulation_.system->time()) + " s (its centre is " +
                                      std::to_string(cone_.radius_at(x.z()) - from_axis) +
                                      " m inside); lower 'Run/time step'");
      }
  }
} // namespace floe::cases
