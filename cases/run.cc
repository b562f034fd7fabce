#include "cases/run.h"

#include "cases/json_file.h"
#include "cases/monitors/crack_series.h"
#include "cases/monitors/force_series.h"
#include "cases/monitors/load_analysis.h"
#include "cases/monitors/penetration_check.h"
#include "cases/monitors/progress.h"
#include "cases/monitors/refused_bond_series.h"
#include "cases/monitors/response_analysis.h"
#include "cases/monitors/response_series.h"
#include "cases/monitors/run_summary.h"
#include "cases/monitors/vtk_frames.h"
#include "cases/plan.h"
#include "dem/input_error.h"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace floe::cases
{
  namespace
  {
    /// The signal that asked the run to stop (SIGINT, SIGTERM), or 0.
    volatile std::sig_atomic_t stop_signal = 0;
    extern "C" void
    on_stop_signal(int signal)
    {
      stop_signal = signal;
    }
  } // namespace

  Run::Run(const Scene &scene, const dealii::ParameterHandler &prm, RunOptions options)
    : scene_(scene)
    , prm_(prm)
    , options_(std::move(options))
    , timer_(std::cout, dealii::TimerOutput::never, dealii::TimerOutput::wall_times)
    , simulation_(scene.build(timer_))
    , clock_(timer_)
  {
    // a run shorter than its step would take none, and say it was done
    const double step = simulation_.system->time_step();
    if (scene.run.end_time < 0.5 * step)
      {
        std::ostringstream message;
        message << "parameter 'Run/end time' = " << scene.run.end_time << " s is shorter than half the time step ("
                << step << " s): the run would take no step; give an end time of at least the step, or see what "
                << "sets so long a step (floe check prints its limits)";
        throw dem::InputError(message.str());
      }
  }

  void
  Run::print_plan(const bool converge_modes) const
  {
    cases::print_plan(scene_, simulation_, converge_modes);
  }

  int
  Run::run()
  {
    stop_signal = 0;
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    int         status  = 0;
    std::string outcome = "done";
    try
      {
        clock_.start();
        set_up();
        while (!done())
          {
            advance();
            sample();
          }
        if (!reached_end())
          status = interrupt(), outcome = "interrupted";
      }
    catch (const dem::InstabilityError &e)
      {
        std::cerr << "floe: the run stopped: " << e.what() << "\nwhat was written so far is kept in "
                  << options_.folder << '\n';
        status = 3, outcome = "unstable";
      }
    finish(outcome);
    return status;
  }

  // Everything is checked by now: from here on the run writes. A new run starts every monitor
  // at t = 0; a restart takes the state of the simulation and of every monitor from the
  // checkpoint. Either way scene.prm holds every parameter the run goes on with.
  void
  Run::set_up()
  {
    std::filesystem::create_directories(options_.folder);
    add_monitors();
    if (options_.restart)
      {
        checkpoints_->read();
        std::printf("restarting at t = %.6g s, step %llu\n", simulation_.system->time(),
                    static_cast<unsigned long long>(simulation_.system->n_steps()));
      }
    prm_.print_parameters((options_.folder / "scene.prm").string(), dealii::ParameterHandler::PRM);
    if (options_.restart)
      return;
    dealii::TimerOutput::Scope scope(timer_, "output");
    for (const auto &m : monitors_)
      m->start();
  }

  // The monitors, in the order they sample: what a step's row records is checked before the
  // response, frames and checkpoint of the same step are written.
  void
  Run::add_monitors()
  {
    const RunParameters          &run    = scene_.run;
    const std::filesystem::path  &folder = options_.folder;
    const structure::ConeGeometry &cone  = scene_.structure.model.cone;
    monitors_.push_back(std::make_unique<RunSummary>(simulation_, clock_, options_.scene_file));
    monitors_.push_back(std::make_unique<ForceSeries>(simulation_, cone, folder, run.force_interval));
    auto load = std::make_unique<LoadAnalysis>(simulation_, scene_.analysis, cone, scene_.ice.drift(),
                                               scene_.structure.interaction.friction, folder);
    const LoadAnalysis &load_analysis = *load;
    monitors_.push_back(std::move(load));
    monitors_.push_back(std::make_unique<CrackSeries>(simulation_, folder, run.force_interval, run.frame_interval));
    if (simulation_.inflow)
      monitors_.push_back(std::make_unique<RefusedBondSeries>(simulation_, folder, run.force_interval));
    if (simulation_.structure)
      monitors_.push_back(std::make_unique<PenetrationCheck>(simulation_, cone, run.force_interval));
    if (simulation_.flexible_structure())
      {
        monitors_.push_back(std::make_unique<ResponseSeries>(simulation_, cone, folder, run.force_interval));
        monitors_.push_back(
          std::make_unique<ResponseAnalysis>(simulation_, load_analysis, cone, scene_.ice.drift().speed, folder));
      }
    monitors_.push_back(std::make_unique<VtkFrames>(simulation_, folder, run.frame_interval));
    std::vector<Monitor *> archived;
    for (const auto &m : monitors_)
      archived.push_back(m.get());
    auto checkpoints = std::make_unique<Checkpoints>(simulation_, folder, run.checkpoint_interval, archived, clock_);
    checkpoints_     = checkpoints.get();
    monitors_.push_back(std::move(checkpoints));
    monitors_.push_back(std::make_unique<Progress>(simulation_, run.end_time, run.progress_interval));
  }

  bool
  Run::reached_end() const
  {
    const dem::System &system = *simulation_.system;
    return system.time() >= scene_.run.end_time - 0.5 * system.time_step();
  }

  bool
  Run::done() const
  {
    return stop_signal || reached_end();
  }

  void
  Run::advance()
  {
    simulation_.step();
  }

  void
  Run::sample()
  {
    dealii::TimerOutput::Scope scope(timer_, "output");
    for (const auto &m : monitors_)
      m->sample();
  }

  // A checkpoint now, and the command that continues the run.
  int
  Run::interrupt()
  {
    {
      dealii::TimerOutput::Scope scope(timer_, "output");
      checkpoints_->write();
    }
    std::fprintf(stderr, "floe: interrupted at t = %.6g s (step %llu); checkpoint written: continue with floe run "
                         "--restart %s\n",
                 simulation_.system->time(), static_cast<unsigned long long>(simulation_.system->n_steps()),
                 options_.folder.c_str());
    return 128 + stop_signal;
  }

  void
  Run::finish(const std::string &status)
  {
    nlohmann::ordered_json summary{{"status", status}};
    for (const auto &m : monitors_)
      m->finish(summary);
    write_json(options_.folder / "summary.json", summary);
    RunSummary::print(summary, status, options_.folder.string());
  }
} // namespace floe::cases
