#pragma once
// Where the inflow could not join the ice it feeds. Each fed row comes with the pairs it is to be
// bonded by; the System refuses a pair whose spheres overlap by more than named_bond_strain_limit
// or are apart by more than named_bond_gap_limit of the sum of their radii, or one of whose
// particles is not in the system (left out, its place taken, or gone),
// and keeps a record of it (dem::RefusedBond). This monitor writes that record to
// refused_bonds.csv, one row per pair in the order they were refused (t_s, x_m, y_m, z_m: the
// pair's midpoint, or the particle there is; particle_a, particle_b: permanent ids; gap_strain:
// distance / (R_a + R_b) - 1, nan for a missing particle; reason: apart, overlapping or missing),
// appended every Run/force interval and at the end; a restart goes on in the same file. Only a
// scene with an inflow has it. A window whose back is sound refuses none; rows of refused pairs
// along the feed line are a back coming apart, and say which pairs (within a fed row, or to the
// row ahead), how far from touching and from when.
#include "cases/monitor.h"
#include "cases/monitors/list_rows.h"
#include "cases/simulation.h"

#include <filesystem>

namespace floe::cases
{
  class RefusedBondSeries : public Monitor
  {
  public:
    /// refused_bonds.csv in @p folder, new rows every @p row_interval [s].
    RefusedBondSeries(const Simulation &simulation, const std::filesystem::path &folder, double row_interval);

    void start() override;
    void sample() override;
    void archive_state(dem::StateArchive &archive) override;
    void flush() override;
    /// The pairs not yet written.
    void finish(nlohmann::ordered_json &summary) override;

  private:
    const Simulation          &simulation_;
    SampleTimes                row_times_;
    ListRows<dem::RefusedBond> rows_;
  };
} // namespace floe::cases
