#include "dem/inflow.h"

#include "dem/input_error.h"

#include <cmath>
#include <string>
#include <vector>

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
    if (back_ids.size() != batch.size() || next_to_back_ids.size() != batch.size())
      throw InputError("inflow: the rows' back particles (" + std::to_string(back_ids.size()) + ", " +
                       std::to_string(next_to_back_ids.size()) + ") do not match the batch's " +
                       std::to_string(batch.size()) + " particles");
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
        continue_rows(system, k, batch);
        system.add_particles(batch);
      }
    release_pusher(system);
  }

  void
  Inflow::continue_rows(const System &system, const std::size_t k, ParticleStore &batch) const
  {
    const ParticleStore &particles = system.particles();
    const std::size_t    n         = batch.size();
    std::vector<std::uint32_t> slot_of_id(particles.next_id(), invalid_slot);
    for (std::uint32_t i = 0; i < particles.size(); ++i)
      slot_of_id[particles.id[i]] = i;
    // The copies' ids run on from the first fed particle's, batch by batch in the batch's order.
    const std::uint32_t first_fed = particles.next_id() - system.n_particles_added();
    const auto id_in_row = [&](const std::size_t j, const std::size_t rows_back) -> std::uint32_t {
      if (k >= rows_back)
        return first_fed + (k - rows_back) * n + j;
      return rows_back - k == 1 ? parameters_.back_ids[j] : parameters_.next_to_back_ids[j];
    };
    for (std::size_t j = 0; j < n; ++j)
      {
        const std::uint32_t back = slot_of_id[id_in_row(j, 1)], ahead = slot_of_id[id_in_row(j, 2)];
        if (back == invalid_slot || ahead == invalid_slot)
          continue;
        batch.position[j]         = 2.0 * particles.position[back] - particles.position[ahead];
        batch.velocity[j]         = particles.velocity[back];
        batch.angular_velocity[j] = particles.angular_velocity[back];
      }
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
