#pragma once
// One run of a scene, as the method reads: build the simulation; set up the output folder and
// the monitors (or take them back from a checkpoint); then step and sample until the end time
// or an interrupt; then finish every monitor and write summary.json, whose "status" says how the
// run ended (done, interrupted or unstable). The phases are timed with deal.II's TimerOutput
// (DEM, mapping, structure, output). An input error stops before anything is written; an
// unstable run stops with a message and keeps what it wrote; an interrupt (SIGINT, SIGTERM)
// writes a checkpoint from which `floe run --restart` continues to the same result.
#include "cases/monitor.h"
#include "cases/monitors/checkpoints.h"
#include "cases/run_clock.h"
#include "cases/scene.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace floe::cases
{
  /// Where a run writes and whether it continues an earlier one.
  struct RunOptions
  {
    std::string           scene_file; ///< as given, for summary.json
    std::filesystem::path folder;     ///< the output folder
    bool                  restart = false;
  };

  class Run
  {
  public:
    /// Builds the simulation of @p scene, whose parameters (every value) are in @p prm.
    Run(const Scene &scene, const dealii::ParameterHandler &prm, RunOptions options);
    /// The simulation, the clock and the monitors refer to each other: a Run stays where it is.
    Run(const Run &) = delete;
    Run &operator=(const Run &) = delete;

    /// What the run will be (`floe check`, and the start of `floe run`); @p converge_modes: also
    /// how many natural frequencies a mesh twice as fine confirms (`floe check`).
    void print_plan(bool converge_modes = false) const;

    /// Runs to the end time; returns the exit status: 0 done, 3 unstable, 128 + the signal
    /// when interrupted.
    int run();

  private:
    void set_up();
    void add_monitors();
    bool reached_end() const;
    bool done() const;
    void advance();
    void sample();
    int  interrupt();
    void finish(const std::string &status);

    const Scene                          &scene_;
    const dealii::ParameterHandler       &prm_;
    RunOptions                            options_;
    dealii::TimerOutput                   timer_; ///< before simulation_: its loop times into it
    Simulation                            simulation_;
    RunClock                              clock_;
    std::vector<std::unique_ptr<Monitor>> monitors_;
    Checkpoints                          *checkpoints_ = nullptr;
  };
} // namespace floe::cases
