#include "cases/monitors/checkpoints.h"

#include "dem/input_error.h"

#include <fstream>

namespace floe::cases
{
  namespace
  {
    /// Bumped whenever what the run section holds changes (1: the monitors' states, floe 0.3;
    /// 2: the load analysis's; 3: the crack series; 4: the response analysis; 5: the coupling's
    /// exchange and implicit iterations, in the coupling section that follows; 6: the refused-bond
    /// series, with an inflow).
    constexpr std::uint32_t run_section_layout = 6;
  } // namespace

  Checkpoints::Checkpoints(Simulation &simulation, const std::filesystem::path &folder, const double interval,
                           std::vector<Monitor *> monitors, RunClock &clock)
    : simulation_(simulation)
    , path_(folder / "checkpoint.bin")
    , times_(interval, interval, simulation.system->time_step())
    , monitors_(std::move(monitors))
    , clock_(clock)
  {}

  void
  Checkpoints::sample()
  {
    if (times_.due(simulation_.system->time()))
      write();
  }

  void
  Checkpoints::archive_run(dem::StateArchive &archive)
  {
    archive.section("run", [&] {
      archive.same(run_section_layout, "the layout of the run section (the version of floe that wrote it)");
      clock_.archive_state(archive);
      archive_state(archive);
      for (Monitor *m : monitors_)
        m->archive_state(archive);
    });
    simulation_.loop->archive_state(archive);
  }

  void
  Checkpoints::write()
  {
    for (Monitor *m : monitors_)
      m->flush();
    const std::filesystem::path partial = path_.string() + ".part";
    {
      std::ofstream out(partial, std::ios::binary | std::ios::trunc);
      simulation_.system->save_state(out);
      dem::StateArchive archive = dem::StateArchive::writer(out);
      archive_run(archive);
      if (!out.flush())
        throw std::runtime_error("cannot write the checkpoint '" + partial.string() + "'");
    }
    std::filesystem::rename(partial, path_);
  }

  void
  Checkpoints::read()
  {
    std::ifstream in(path_, std::ios::binary);
    if (!in)
      throw dem::InputError("no checkpoint to restart from in '" + path_.parent_path().string() + "'");
    simulation_.system->load_state(in);
    dem::StateArchive archive = dem::StateArchive::reader(in);
    archive_run(archive);
  }
} // namespace floe::cases
