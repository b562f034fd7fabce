#include "dem/inflow.h"

#include "dem/input_error.h"

#include <cmath>

namespace floe::dem
{
  namespace
  {
    /// A batch is due when the drift is within this fraction of the period of its multiple: the
    /// drift v t accumulates rounding over millions of steps.
    constexpr double due_tolerance = 1.0e-9;
  } // namespace

  void
  InflowParameters::check() const
  {
    if (batch.empty())
      throw InputError("inflow: the batch (one period of the sheet) has no particles");
    require_positive("inflow drift speed", drift_speed, "m/s");
    require_positive("inflow period", period, "m");
    require_in_range("inflow held half width", held_half_width, "m", 0.0, Bound::open, HUGE_VAL, Bound::closed);
  }

  Inflow::Inflow(InflowParameters parameters)
    : parameters_(std::move(parameters))
  {
    parameters_.check();
    for (const Motion m : parameters_.batch.motion)
      if (m == Motion::free)
        throw std::logic_error("Inflow: the batch's particles must be driven (the pusher strip)");
  }

  std::size_t
  Inflow::n_fed(const System &system) const
  {
    return system.n_particles_added() / parameters_.batch.size();
  }

  void
  Inflow::feed(System &system) const
  {
    const InflowParameters &p     = parameters_;
    const double            drift = p.drift_speed * system.time();
    const std::size_t       due   = std::floor(drift / (p.period * (1.0 - due_tolerance)));
    std::size_t             k     = n_fed(system);
    if (due <= k)
      return;
    for (; k < due; ++k)
      {
        ParticleStore batch = p.batch;
        for (Vec3 &x : batch.position)
          x.x() += drift - k * p.period;
        system.add_particles(batch);
      }
    release_pusher(system);
  }

  void
  Inflow::release_pusher(System &system) const
  {
    ParticleStore &particles = system.particles();
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.motion[i] != Motion::free && particles.position[i].x() > parameters_.release_x &&
          std::abs(particles.position[i].y()) <= parameters_.held_half_width)
        particles.motion[i] = Motion::free;
  }
} // namespace floe::dem
