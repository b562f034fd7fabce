#include "cases/monitors/penetration_check.h"

#include "dem/input_error.h"

#include <algorithm>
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
    , interval_(interval)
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
        const double inside = cone_.radius_at(x.z()) - from_axis; // the centre's depth [m]
        if (inside <= p.radius[i] + moved)
          continue;
        // How far a particle can have come since the last check: the fastest particle's speed now
        // (one slowed by the wall was faster) over the time since then (a step at least).
        double fastest = 0.0;
        for (std::size_t j = 0; j < p.size(); ++j)
          fastest = std::max(fastest, p.velocity[j].norm());
        const double travel = fastest * std::max(interval_, simulation_.system->time_step());
        // Through the wall since the last check, it can be at most that travel inside (beyond
        // its radius and the surface's motion); deeper, it most likely came round an open edge.
        const std::string advice =
          inside <= p.radius[i] + moved + travel
            ? "the contact could not stop it: lower 'Run/time step'"
            : "deeper than any particle moving as fast as the fastest now (" + std::to_string(fastest) +
                " m/s) can have come through the wall since the last check: it most likely came in round the "
                "surface's open edge (the shaft's bottom at z = " + std::to_string(-cone_.shaft_depth) +
                " m, or its top), as ice that has sunk or left the sheet can, and what let it get there (lost "
                "particles, a broken window) is the defect; if it came through the wall faster, lower 'Run/time "
                "step'";
        throw dem::InstabilityError("particle " + std::to_string(p.id[i]) + " is inside the structure's surface at t = " +
                                    std::to_string(simulation_.system->time()) + " s (its centre " +
                                    std::to_string(inside) + " m inside, at z = " + std::to_string(x.z()) + " m): " +
                                    advice);
      }
  }
} // namespace floe::cases
