#include "dem/inflow.h"

#include "dem/input_error.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace floe::dem
{
  namespace
  {
    /// A batch is due when the drift is within this fraction of the period of its multiple: the
    /// drift v t accumulates rounding over millions of steps.
    constexpr double due_tolerance = 1.0e-9;

    /// Whether the last step of @p system broke a bond of a driven particle (the broken bonds carry
    /// their step's time): only then can a pusher particle have lost its last bond.
    bool
    driven_bond_broke_in_last_step(const System &system)
    {
      const std::vector<BrokenBond> &broken = system.broken_bonds();
      const ParticleStore           &p      = system.particles();
      const auto driven = [&](const std::uint32_t id) {
        const std::uint32_t slot = system.slot_of(id);
        return slot != invalid_slot && p.motion[slot] != Motion::free;
      };
      for (auto b = broken.rbegin(); b != broken.rend() && b->time > system.time() - 0.5 * system.time_step(); ++b)
        if (driven(b->particle_id_a) || driven(b->particle_id_b))
          return true;
      return false;
    }
  } // namespace

  void
  InflowParameters::check() const
  {
    if (batch.empty())
      throw InputError("inflow: the batch (one period of the sheet) has no particles");
    drift.check("inflow");
    require_positive("inflow drift speed", drift.speed, "m/s");
    require_positive("inflow period", period, "m");
    require_in_range("inflow held half width", held_half_width, "m", 0.0, Bound::open, HUGE_VAL, Bound::closed);
    if (back_ids.size() != batch.size() || next_to_back_ids.size() != batch.size())
      throw std::logic_error("inflow: the rows' back particles (" + std::to_string(back_ids.size()) + ", " +
                             std::to_string(next_to_back_ids.size()) + ") do not match the batch's " +
                             std::to_string(batch.size()) + " particles");
    for (const auto &[a, b] : batch_bonds)
      if (a >= 2 * batch.size() || b >= 2 * batch.size() || (a >= batch.size() && b >= batch.size()))
        throw std::logic_error("inflow: a batch bond (" + std::to_string(a) + ", " + std::to_string(b) +
                               ") does not join a particle of the batch");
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
    const double            drift = p.drift.drift_at(system.time());
    const std::size_t       due   = std::floor(drift / (p.period * (1.0 - due_tolerance)));
    std::size_t             k     = n_fed(system);
    if (due <= k)
      {
        if (driven_bond_broke_in_last_step(system))
          release_pusher(system);
        return;
      }
    for (; k < due; ++k)
      {
        ParticleStore batch = p.batch;
        for (Vec3 &x : batch.position)
          x.x() += drift - k * p.period;
        for (Vec3 &v : batch.velocity)
          v = Vec3(p.drift.speed_at(system.time()), 0.0, 0.0);
        for (std::size_t j = 0; j < batch.size(); ++j)
          batch.drive(j, batch.motion[j]); // a plate's face at the lattice's place: it moves with the drift
        continue_rows(system, k, batch);
        std::vector<BondedPair> pairs;
        pairs.reserve(p.batch_bonds.size());
        for (const auto &[a, b] : p.batch_bonds)
          pairs.push_back({id_of(system, k, a), id_of(system, k, b)});
        system.add_particles(batch, pairs);
      }
    release_pusher(system);
  }

  std::uint32_t
  Inflow::id_of(const System &system, const std::size_t k, const std::uint32_t j) const
  {
    // The copies' ids run on from the first fed particle's, copy by copy in the batch's order.
    const std::size_t   n         = parameters_.batch.size();
    const std::uint32_t first_fed = system.particles().next_id() - system.n_particles_added();
    if (j < n)
      return first_fed + k * n + j;
    return k == 0 ? parameters_.back_ids[j - n] : first_fed + (k - 1) * n + (j - n);
  }

  void
  Inflow::continue_rows(const System &system, const std::size_t k, ParticleStore &batch) const
  {
    const ParticleStore &particles = system.particles();
    const std::uint32_t  n         = batch.size();
    // The rows to continue (by their back particles' slots) and their last steps across the drift.
    std::vector<std::uint32_t> back_of(n, invalid_slot);
    Vec3                       mean_step = Vec3::Zero();
    std::size_t                n_rows    = 0;
    for (std::uint32_t j = 0; j < n; ++j)
      {
        if (batch.motion[j] != Motion::pushed && batch.motion[j] != Motion::plate)
          continue;
        const std::uint32_t back  = system.slot_of(id_of(system, k, n + j));
        const std::uint32_t ahead = system.slot_of(k == 0 ? parameters_.next_to_back_ids[j]
                                                          : id_of(system, k - 1, n + j));
        if (back == invalid_slot || ahead == invalid_slot)
          continue;
        const Vec3   last_step = particles.position[back] - particles.position[ahead];
        const double spacing   = last_step.norm();
        if (std::abs(spacing - parameters_.period) > named_bond_strain_limit * parameters_.period)
          continue; // the row's back has broken up: there is no row to continue
        back_of[j] = back;
        mean_step += last_step;
        ++n_rows;
      }
    if (n_rows == 0)
      return;
    // Every row steps on as the back does on average (a rigid motion of the back gives each row
    // the same step): one row's own step, once off, would be copied into every row fed after it.
    // Along the drift the step is the period, whatever the rows' spacing.
    mean_step /= n_rows;
    const Vec3 step(-parameters_.period, mean_step.y(), mean_step.z());
    for (std::uint32_t j = 0; j < n; ++j)
      {
        const std::uint32_t back = back_of[j];
        if (back == invalid_slot)
          continue;
        const Vec3 &x = particles.position[back], &w = particles.angular_velocity[back];
        batch.position[j] = x + step;
        const Vec3 rigid  = particles.velocity[back] + w.cross(step);
        batch.velocity[j] = Vec3(batch.velocity[j].x(), rigid.y(), rigid.z()); // vx: the drift's
        batch.angular_velocity[j] = w;
      }
  }

  void
  Inflow::release_pusher(System &system) const
  {
    ParticleStore &particles = system.particles();
    // A pusher particle with no intact bond left has broken off the sheet: it is rubble, not the
    // ice that drives the sheet, and goes free wherever it is (the side strips stay driven).
    std::vector<bool> bonded(particles.size(), !system.has_bonds());
    const BondStore  &bonds = system.bonds();
    for (std::size_t b = 0; b < bonds.size(); ++b)
      if (bonds.state[b] == BondState::intact)
        bonded[bonds.first[b]] = bonded[bonds.second[b]] = true;
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.motion[i] != Motion::free &&
          std::abs(particles.position[i].y()) <= parameters_.held_half_width &&
          (!bonded[i] || particles.position[i].x() > parameters_.release_x))
        particles.motion[i] = Motion::free;
  }
} // namespace floe::dem
