#pragma once
// The contact search: a cell grid, a spatial sort of the particles, and a Verlet neighbour list
// with a skin, holding the tangential history of every unbonded pair. The list is rebuilt only
// when some particle has moved more than half the skin since the last build (the System decides);
// every rebuild first sorts the particles by cell, which keeps neighbours close in memory and
// makes the slot order follow the grid's major axis.
//
// Calling order at a rebuild:
//   1. collect_histories()      the live contact histories, in the old slots
//   2. sort_order()             the new order of particles (dropping those outside the domain)
//   3. the caller reorders the particle store and bonds, and remaps the histories
//   4. build()                  the new list, taking the remapped histories
//
// The list is a half list: each pair once, owned by its lower slot, partners in the owner's cell
// or in the 13 "forward" neighbour cells. Because slots follow the cells, every partner of a
// particle in slab k lies in slab k or k + 1, where slabs are runs of whole major-axis columns of
// cells. Processing the even slabs in parallel and then the odd ones therefore never lets two
// threads write the same particle, and the sums do not depend on the number of threads.
#include "dem/bond/parallel_bond.h"
#include "dem/contact/pair_history.h"
#include "dem/particles.h"
#include "dem/vector.h"

#include <array>
#include <cstdint>
#include <vector>

namespace floe::dem
{
  class StateArchive;

  /// A run of consecutive particle slots, [begin, end).
  struct SlotRange
  {
    std::uint32_t begin, end;
  };

  class NeighbourList
  {
  public:
    /// The live (non-zero) contact histories of the current list, in the current slots.
    void collect_histories(std::vector<PairHistory> &histories) const;

    /// Lays a grid with cells at least 2 R_max + @p skin wide over the particles for which
    /// @p keep is true and returns new_to_old: the kept slots in cell order. Also fixes the
    /// slabs and the cell ranges that build() uses, in the new slots.
    std::vector<std::uint32_t> sort_order(const ParticleStore &particles, double skin,
                                          const std::vector<bool> &keep);

    /// Builds the half list after the store was put in the order of sort_order(): pairs closer
    /// than R_i + R_j + skin, except bonded pairs (bonds sorted by first slot, all intact).
    /// @p histories: carried contact histories in the new slots (any order; sorted here).
    void build(const ParticleStore &particles, double skin, const BondStore &bonds,
               std::vector<PairHistory> histories);

    std::size_t n_pairs() const { return partner.size(); }
    std::size_t memory_bytes() const;

    /// Writes the list, its histories, slabs and bond ranges to, or reads them from, a
    /// checkpoint (dem/checkpoint.h). The cell grid is not part of it: sort_order() lays a new
    /// one at the next rebuild, before build() uses it.
    void archive_state(StateArchive &archive);

    const std::vector<SlotRange> &slabs() const { return slabs_; }
    /// bond_begin()[i] .. bond_begin()[i + 1]: the bonds whose first slot is i.
    const std::vector<std::uint32_t> &bond_begin() const { return bond_begin_; }

    std::vector<std::uint32_t> pair_begin; ///< pairs of owner i: pair_begin[i] .. pair_begin[i+1]
    std::vector<std::uint32_t> partner;    ///< second slot of each pair
    std::vector<Vec3>          history;    ///< delta_t of each pair [m] (zero when not touching)

  private:
    /// Linear cell index along (major, middle, minor) axes.
    std::uint64_t cell_index(const std::array<std::int64_t, 3> &c) const;
    std::array<std::int64_t, 3> cell_coordinates(const Vec3 &x) const;

    std::array<int, 3>          axis_order_{{0, 1, 2}}; ///< major, middle, minor axis
    std::array<std::int64_t, 3> n_cells_{{1, 1, 1}};    ///< along major, middle, minor
    Vec3                        lower_corner_ = Vec3::Zero();
    double                      cell_size_    = 1.0;
    std::vector<std::uint32_t>  cell_begin_; ///< first new slot of each cell, n_cells + 1 entries
    std::vector<SlotRange>      slabs_;
    std::vector<std::uint32_t>  bond_begin_;
  };
} // namespace floe::dem
