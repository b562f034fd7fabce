#include "dem/search/neighbour_list.h"

#include "dem/checkpoint.h"

#include <algorithm>
#include <cmath>

namespace floe::dem
{
  namespace
  {
    /// Slabs are at most this many: enough to balance the two colours over the threads, and a
    /// fixed number so that the order of summation does not depend on the thread count.
    constexpr std::int64_t max_slabs = 64;

    /// The grid never has more cells than this many per particle (a few far-flung particles
    /// must not make the grid huge); coarser cells stay correct, only slower.
    constexpr std::int64_t max_cells_per_particle = 8;

    bool
    history_before(const PairHistory &a, const PairHistory &b)
    {
      return a.first < b.first || (a.first == b.first && a.second < b.second);
    }
  } // namespace

  void
  NeighbourList::collect_histories(std::vector<PairHistory> &histories) const
  {
    for (std::uint32_t i = 0; i + 1 < pair_begin.size(); ++i)
      for (std::uint32_t k = pair_begin[i]; k < pair_begin[i + 1]; ++k)
        if (history[k].squaredNorm() > 0.0)
          histories.push_back({i, partner[k], history[k]});
  }

  std::uint64_t
  NeighbourList::cell_index(const std::array<std::int64_t, 3> &c) const
  {
    return (c[0] * n_cells_[1] + c[1]) * n_cells_[2] + c[2];
  }

  std::array<std::int64_t, 3>
  NeighbourList::cell_coordinates(const Vec3 &x) const
  {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
      {
        const int axis = axis_order_[a];
        c[a] = std::clamp<std::int64_t>(
          static_cast<std::int64_t>(std::floor((x[axis] - lower_corner_[axis]) / cell_size_)), 0,
          n_cells_[a] - 1);
      }
    return c;
  }

  std::vector<std::uint32_t>
  NeighbourList::sort_order(const ParticleStore &particles, const double skin,
                            const std::vector<bool> &keep)
  {
    Vec3   lower = Vec3::Constant(HUGE_VAL), upper = Vec3::Constant(-HUGE_VAL);
    double max_radius = 0.0;
    std::int64_t n_kept = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (keep[i])
        {
          lower      = lower.cwiseMin(particles.position[i]);
          upper      = upper.cwiseMax(particles.position[i]);
          max_radius = std::max(max_radius, particles.radius[i]);
          ++n_kept;
        }
    if (n_kept == 0)
      {
        lower = upper = Vec3::Zero();
      }
    lower_corner_ = lower;
    cell_size_    = 2.0 * max_radius + skin;
    if (cell_size_ <= 0.0)
      cell_size_ = 1.0;

    const Vec3 extent = upper - lower;
    std::array<std::int64_t, 3> n_along;
    const std::int64_t max_cells = std::max<std::int64_t>(1000, max_cells_per_particle * n_kept);
    for (;;)
      {
        for (int axis = 0; axis < 3; ++axis)
          n_along[axis] = static_cast<std::int64_t>(std::floor(extent[axis] / cell_size_)) + 1;
        if (n_along[0] * n_along[1] * n_along[2] <= max_cells)
          break;
        cell_size_ *= 1.25;
      }
    axis_order_ = {{0, 1, 2}};
    std::stable_sort(axis_order_.begin(), axis_order_.end(),
                     [&](const int a, const int b) { return n_along[a] > n_along[b]; });
    for (int a = 0; a < 3; ++a)
      n_cells_[a] = n_along[axis_order_[a]];

    // Counting sort of the kept particles by cell.
    const std::size_t n_cells = n_cells_[0] * n_cells_[1] * n_cells_[2];
    std::vector<std::uint32_t> cell_of(particles.size());
    cell_begin_.assign(n_cells + 1, 0);
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (keep[i])
        {
          cell_of[i] = cell_index(cell_coordinates(particles.position[i]));
          ++cell_begin_[cell_of[i] + 1];
        }
    for (std::size_t c = 0; c < n_cells; ++c)
      cell_begin_[c + 1] += cell_begin_[c];
    std::vector<std::uint32_t> next(cell_begin_.begin(), cell_begin_.end() - 1);
    std::vector<std::uint32_t> new_to_old(n_kept);
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (keep[i])
        new_to_old[next[cell_of[i]]++] = i;

    // Slabs: runs of whole major-axis columns.
    const std::int64_t n_slabs       = std::min(n_cells_[0], max_slabs);
    const std::int64_t cells_per_col = n_cells_[1] * n_cells_[2];
    slabs_.clear();
    for (std::int64_t k = 0; k < n_slabs; ++k)
      {
        const std::int64_t column_begin = k * n_cells_[0] / n_slabs;
        const std::int64_t column_end   = (k + 1) * n_cells_[0] / n_slabs;
        slabs_.push_back({cell_begin_[column_begin * cells_per_col],
                          cell_begin_[column_end * cells_per_col]});
      }
    return new_to_old;
  }

  void
  NeighbourList::build(const ParticleStore &particles, const double skin, const BondStore &bonds,
                       std::vector<PairHistory> histories)
  {
    const std::uint32_t n = particles.size();
    bond_begin_.assign(n + 1, 0);
    for (std::size_t b = 0; b < bonds.size(); ++b)
      ++bond_begin_[bonds.first[b] + 1];
    for (std::uint32_t i = 0; i < n; ++i)
      bond_begin_[i + 1] += bond_begin_[i];

    std::sort(histories.begin(), histories.end(), history_before);
    auto carried = histories.begin();

    const auto bonded = [&](const std::uint32_t i, const std::uint32_t j) {
      for (std::uint32_t b = bond_begin_[i]; b < bond_begin_[i + 1]; ++b)
        if (bonds.second[b] == j)
          return true;
      return false;
    };

    pair_begin.assign(n + 1, 0);
    partner.clear();
    history.clear();
    for (std::uint32_t i = 0; i < n; ++i)
      {
        const Vec3  &xi = particles.position[i];
        const double ri = particles.radius[i];
        const auto   consider = [&](const std::uint32_t j) {
          const double reach = ri + particles.radius[j] + skin;
          if ((particles.position[j] - xi).squaredNorm() < reach * reach && !bonded(i, j))
            partner.push_back(j);
        };

        const std::array<std::int64_t, 3> c = cell_coordinates(xi);
        const std::uint64_t own = cell_index(c);
        for (std::uint32_t j = i + 1; j < cell_begin_[own + 1]; ++j)
          consider(j);
        // The 13 forward neighbour cells: later in the linear cell order.
        for (std::int64_t da = 0; da <= 1; ++da)
          for (std::int64_t db = (da == 0 ? 0 : -1); db <= 1; ++db)
            for (std::int64_t dc = (da == 0 && db == 0 ? 1 : -1); dc <= 1; ++dc)
              {
                const std::array<std::int64_t, 3> d{{c[0] + da, c[1] + db, c[2] + dc}};
                if (d[0] >= n_cells_[0] || d[1] < 0 || d[1] >= n_cells_[1] || d[2] < 0 ||
                    d[2] >= n_cells_[2])
                  continue;
                const std::uint64_t cell = cell_index(d);
                for (std::uint32_t j = cell_begin_[cell]; j < cell_begin_[cell + 1]; ++j)
                  consider(j);
              }

        // Carry the histories of this owner's pairs.
        const std::size_t first_pair = pair_begin[i];
        history.resize(partner.size(), Vec3::Zero());
        while (carried != histories.end() && carried->first < i)
          ++carried;
        for (; carried != histories.end() && carried->first == i; ++carried)
          for (std::size_t k = first_pair; k < partner.size(); ++k)
            if (partner[k] == carried->second)
              history[k] = carried->tangential_displacement;
        pair_begin[i + 1] = partner.size();
      }
  }

  void
  NeighbourList::archive_state(StateArchive &archive)
  {
    archive(pair_begin);
    archive(partner);
    archive(history);
    archive(slabs_);
    archive(bond_begin_);
  }

  std::size_t
  NeighbourList::memory_bytes() const
  {
    return (pair_begin.capacity() + partner.capacity() + cell_begin_.capacity() +
            bond_begin_.capacity()) * sizeof(std::uint32_t) +
           history.capacity() * sizeof(Vec3) + slabs_.capacity() * sizeof(SlotRange);
  }
} // namespace floe::dem
