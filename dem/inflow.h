#pragma once
// An inflow boundary: a periodic sheet fed in at its back as it drifts, so that a long run keeps a
// fixed length of ice in the domain at a fixed cost. The sheet is a lattice with a period p along
// the drift; the batch is the sheet's period behind its back at t = 0 (one particle more for every
// row), with the bonds it has in the lattice: among its own particles and to the period ahead. When
// the sheet has drifted (k + 1) p, its k-th copy is added, bonded by those pairs to the (k - 1)-th
// copy (the first to the sheet's back particles) whatever the sheet's strain, as the sheet's own
// bonds were formed. A clamped (prescribed) row's copy goes to the lattice's place, the drift so
// far less k p; a pushed row (a floating pusher heaves, sways and pitches with the sheet) or a row
// behind a plate continues where the row is now, moving with its back particle instead of
// overlapping it: a period behind it along the drift, and across the drift by the back's mean last
// step over the rows (so that it follows the back's rigid motion). Not by each row's own last step:
// bonds form unstrained where their particles are placed, so a step once off would become the row's
// rest spacing and be copied at every feed, adding up until the pairs to the rows beside it were
// too far apart to bond (along the drift, before c575d03: 23 um a second at 0.14 m/s with 12.3 mm
// spheres, past named_bond_strain_limit from about 5 s). A plate's face lies at the lattice's place
// (the plates move with the drift), the particle on it or ahead of it. The batch's particles are
// driven (the pusher strip, prescribed, pushed or behind a plate); at each feed the driven
// particles that have crossed the release line become free, so that the pusher strip stays at the
// boundary instead of drifting with the sheet; and those that have lost every bond (broken off,
// rubble) become free at the step their last bond broke: a bond-less particle still driven along
// the drift is a plough of unbounded mass, which squeezes its neighbours out of the sheet (between
// two feeds, 0.06 s, a loose pusher particle at the tip of the flexible cone's centre-line crack
// spun at 68 rad/s and dived at 0.26 m/s, and the window's back broke up round it). A pushed or
// plate row whose back particles are no longer a period apart (the back broken up) gets the
// lattice's place, and the system bonds only the pairs near touching (within named_bond_strain_limit
// overlapping, named_bond_gap_limit apart: System::add_particles()). Particles outside the held
// band across the drift (driven side strips)
// stay driven. The number fed follows from the system's count of added particles, and the rows'
// particles from their permanent ids, so a restarted run goes on feeding where the checkpoint left
// it, with no state of its own.
#include "dem/drift.h"
#include "dem/particles.h"
#include "dem/system.h"

#include <cstdint>
#include <vector>

namespace floe::dem
{
  struct InflowParameters
  {
    ParticleStore batch;              ///< one period behind the sheet's back, at t = 0; driven (not free)
    /// For each particle of the batch, the permanent ids of its row's back particle at t = 0 and
    /// of the one ahead of it (one period on): the row the batch's first copy continues.
    std::vector<std::uint32_t> back_ids, next_to_back_ids;
    /// The bonds of a copy, as pairs of indices: j < n the copy's particle j, n + j the
    /// particle j of the period ahead (the previous copy; for the first, back_ids[j]).
    std::vector<BondedPair> batch_bonds;
    DriftSchedule drift;              ///< the sheet's drift along +x against time
    double period           = 0.0;    ///< p, the lattice's period along x [m]
    double release_x        = 0.0;    ///< driven particles past this x [m] become free
    double held_half_width  = HUGE_VAL; ///< ... unless |y| exceeds this [m] (driven side strips)

    /// Throws InputError naming the parameter on an empty batch, a non-positive speed or period;
    /// std::logic_error where the rows' ids or the bonds' indices do not fit the batch.
    void check() const;
  };

  class Inflow
  {
  public:
    explicit Inflow(InflowParameters parameters);

    /// Adds every batch the drift of @p system's time calls for (one, every p / v), and frees
    /// the pusher particles past the release line and those with no bond left (also after a
    /// step that broke a pusher particle's bond). Call after every step.
    void feed(System &system) const;

    /// The number of batches @p system holds (fed so far).
    std::size_t n_fed(const System &system) const;

    const InflowParameters &parameters() const { return parameters_; }

  private:
    /// The permanent id of particle @p j (an index of batch_bonds) of the k-th copy's bonds in
    /// @p system.
    std::uint32_t id_of(const System &system, std::size_t k, std::uint32_t j) const;
    /// Places the pushed and plate particles of the k-th copy @p batch (at the lattice's place)
    /// where their rows continue in @p system: a period behind each row's back particle along x,
    /// across it by the back's mean step, moving with the back particle as a rigid body; a row
    /// whose back particles have left the system or are no longer a period apart (within
    /// named_bond_strain_limit: the back broken up) keeps the lattice's place.
    void continue_rows(const System &system, std::size_t k, ParticleStore &batch) const;
    /// Frees the driven particles of the held band past the release line or with no intact bond.
    void release_pusher(System &system) const;

    InflowParameters parameters_;
  };
} // namespace floe::dem
