#pragma once
// checkpoint.bin: the whole state of a run, every Run/checkpoint interval of simulated time and
// whenever the run is interrupted, written through a temporary file and a rename, so that a
// checkpoint is whole or absent. It holds the DEM system's state, then a "run" section (its
// layout's version, the run's clock, the next checkpoint time, and every other monitor's state
// in the order the run lists them), then the coupling's and the structure's. read() takes it
// back into a run built from the same scene.
#include "cases/monitor.h"
#include "cases/run_clock.h"
#include "cases/simulation.h"

#include <filesystem>
#include <vector>

namespace floe::cases
{
  class Checkpoints : public Monitor
  {
  public:
    /// @p monitors: every other monitor of the run, archived in this order.
    Checkpoints(Simulation &simulation, const std::filesystem::path &folder, double interval,
                std::vector<Monitor *> monitors, RunClock &clock);

    void sample() override;
    void archive_state(dem::StateArchive &archive) override { times_.archive_state(archive); }

    /// Writes the checkpoint now (monitors flushed first).
    void write();
    /// Reads the checkpoint of the folder into the run (a restart); dem::InputError when there
    /// is none, or when it is of another scene.
    void read();

  private:
    void archive_run(dem::StateArchive &archive);

    Simulation            &simulation_;
    std::filesystem::path  path_;
    SampleTimes            times_;
    std::vector<Monitor *> monitors_;
    RunClock              &clock_;
  };
} // namespace floe::cases
