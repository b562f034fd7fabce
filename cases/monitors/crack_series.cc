#include "cases/monitors/crack_series.h"

#include "cases/monitors/vtk_frames.h"

namespace floe::cases
{
  namespace
  {
    const std::vector<std::string> columns{"t_s", "x_m", "y_m", "z_m", "mode", "particle_a", "particle_b"};

    ListRows<dem::BrokenBond>::Cells
    cells(const dem::BrokenBond &c)
    {
      return {c.time, c.position.x(), c.position.y(), c.position.z(),
              c.mode == dem::BondState::broken_shear ? "shear" : "tension", static_cast<double>(c.particle_id_a),
              static_cast<double>(c.particle_id_b)};
    }
  } // namespace

  CrackSeries::CrackSeries(const Simulation &simulation, const std::filesystem::path &folder,
                           const double row_interval, const double frame_interval)
    : simulation_(simulation)
    , row_times_(row_interval, row_interval, simulation.system->time_step())
    , frame_times_(frame_interval, frame_interval, simulation.system->time_step())
    , rows_(folder / "cracks.csv", columns, cells)
    , frames_(folder, "cracks")
  {}

  void
  CrackSeries::start()
  {
    const dem::System &system = *simulation_.system;
    rows_.start();
    rows_.write_new(system.broken_bonds());
    frames_.write_cracks(system.time(), system.broken_bonds());
  }

  void
  CrackSeries::sample()
  {
    const dem::System &system = *simulation_.system;
    if (row_times_.due(system.time()))
      rows_.write_new(system.broken_bonds());
    if (frame_times_.due(system.time()))
      frames_.write_cracks(system.time(), system.broken_bonds());
  }

  void
  CrackSeries::archive_state(dem::StateArchive &archive)
  {
    rows_.archive_state(archive);
    row_times_.archive_state(archive);
    frame_times_.archive_state(archive);
    std::vector<std::pair<double, std::string>> frames = frames_.frames();
    archive_frames(archive, frames);
    if (archive.reading())
      frames_.resume(frames);
  }

  void
  CrackSeries::flush()
  {
    rows_.flush();
  }

  void
  CrackSeries::finish(nlohmann::ordered_json &summary)
  {
    const dem::System &system = *simulation_.system;
    rows_.write_new(system.broken_bonds());
    rows_.flush();
    if (run_done(summary) && !frame_times_.at_last(system.time()))
      frames_.write_cracks(system.time(), system.broken_bonds());
    std::size_t n_shear = 0;
    for (const dem::BrokenBond &c : simulation_.system->broken_bonds())
      n_shear += c.mode == dem::BondState::broken_shear;
    const std::size_t n_tension = simulation_.system->broken_bonds().size() - n_shear;
    summary["cracks"]           = {{"tension", n_tension}, {"shear", n_shear}};
  }
} // namespace floe::cases
