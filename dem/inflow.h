#pragma once
// An inflow boundary: a periodic sheet fed in at its back as it drifts, so that a long run keeps
// a fixed length of ice in the domain at a fixed cost. The sheet is a lattice with a period p
// along the drift; the batch is the sheet's period behind its back at t = 0 (one particle more
// for every row). When the sheet has drifted (k + 1) p, its k-th copy is added where each row
// continues now: past the row's back particle by the row's last spacing (the back particle less
// the one ahead of it), moving as the back particle moves, and bonded to it by
// System::add_particles() as the sheet's own bonds were formed. For a clamped pusher that is
// the lattice's own place, the drift so far less k p; a floating pusher heaves, sways and
// pitches with the sheet, and the new row follows it instead of overlapping it. The batch's
// particles are driven (the pusher strip, prescribed or pushed); at each feed the driven
// particles that have crossed the release line become free, so that the pusher strip stays at
// the boundary instead of drifting with the sheet. Particles outside the held band across the
// drift (driven side strips) stay driven. The number fed follows from the system's count of
// added particles, and the rows' back particles from their permanent ids, so a restarted run
// goes on feeding where the checkpoint left it, with no state of its own.
#include "dem/particles.h"
#include "dem/system.h"

namespace floe::dem
{
  struct InflowParameters
  {
    ParticleStore batch;              ///< one period behind the sheet's back, at t = 0; driven (not free)
    /// For each particle of the batch, the permanent ids of its row's back particle at t = 0 and
    /// of the one ahead of it (one period on): the row the batch's first copy continues.
    std::vector<std::uint32_t> back_ids, next_to_back_ids;
    double drift_speed      = 0.0;    ///< v [m/s], along +x
    double period           = 0.0;    ///< p, the lattice's period along x [m]
    double release_x        = 0.0;    ///< driven particles past this x [m] become free
    double held_half_width  = HUGE_VAL; ///< ... unless |y| exceeds this [m] (driven side strips)

    /// Throws InputError naming the parameter on an empty batch, a non-positive speed or period.
    void check() const;
  };

  class Inflow
  {
  public:
    explicit Inflow(InflowParameters parameters);

    /// Adds every batch the drift of @p system's time calls for (one, every p / v), and frees
    /// the pusher particles past the release line. Call after every step.
    void feed(System &system) const;

    /// The number of batches @p system holds (fed so far).
    std::size_t n_fed(const System &system) const;

    const InflowParameters &parameters() const { return parameters_; }

  private:
    /// Places the k-th copy @p batch (at the lattice's place) where its rows continue in
    /// @p system, with the velocities of the rows' back particles; a row whose back particles
    /// have left the system keeps the lattice's place.
    void continue_rows(const System &system, std::size_t k, ParticleStore &batch) const;
    void release_pusher(System &system) const;

    InflowParameters parameters_;
  };
} // namespace floe::dem
