#pragma once
// Where, when and how the ice broke. Every bond that fails is a crack: the System keeps its record
// (dem::BrokenBond: the bond's centre at failure, the time, tension or shear, the permanent ids of
// its two particles) after the bond itself has left the bond store. This monitor writes them out:
// cracks.csv gets one row per crack (t_s, x_m, y_m, z_m, mode tension|shear, particle_a,
// particle_b), in the order they broke, appended every Run/force interval and at the end of the
// run; cracks.pvd gets a frame every Run/frame interval from t = 0 holding every crack so far as
// points with time_s and mode (1 tension, 2 shear), so that ParaView shows the crack pattern grow.
// summary.json gets the number of cracks in tension and in shear. The rows are the System's list
// in its order, so they do not depend on when they were appended: a restart cuts cracks.csv back
// to the rows the checkpoint counted and goes on to the same file. It records; it does not analyse
// (no crack paths, lengths or floe sizes).
#include "cases/monitor.h"
#include "cases/monitors/list_rows.h"
#include "cases/simulation.h"
#include "dem/output/vtk_writer.h"

#include <filesystem>

namespace floe::cases
{
  class CrackSeries : public Monitor
  {
  public:
    /// cracks.csv and cracks.pvd in @p folder; new rows every @p row_interval [s], a frame every
    /// @p frame_interval [s]. Only the simulation's DEM system is read.
    CrackSeries(const Simulation &simulation, const std::filesystem::path &folder, double row_interval,
                double frame_interval);

    /// The header of cracks.csv and the frame at t = 0.
    void start() override;
    void sample() override;
    void archive_state(dem::StateArchive &archive) override;
    void flush() override;
    /// The cracks not yet written, then summary["cracks"]: {"tension": n, "shear": n}.
    void finish(nlohmann::ordered_json &summary) override;

  private:
    const Simulation          &simulation_;
    SampleTimes                row_times_, frame_times_;
    ListRows<dem::BrokenBond>  rows_; ///< one row per crack
    dem::VtkSeriesWriter       frames_;
  };
} // namespace floe::cases
