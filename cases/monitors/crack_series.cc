#include "cases/monitors/crack_series.h"

#include "cases/monitors/vtk_frames.h"

namespace floe::cases
{
  namespace
  {
    const std::vector<std::string> columns{"t_s", "x_m", "y_m", "z_m", "mode", "particle_a", "particle_b"};

    const char *
    mode_name(const dem::BondState mode)
    {
      return mode == dem::BondState::broken_shear ? "shear" : "tension";
    }
  } // namespace

  CrackSeries::CrackSeries(const Simulation &simulation, const std::filesystem::path &folder,
                           const double row_interval, const double frame_interval)
    : simulation_(simulation)
    , path_((folder / "cracks.csv").string())
    , row_times_(row_interval, row_interval, simulation.system->time_step())
    , frame_times_(frame_interval, frame_interval, simulation.system->time_step())
    , frames_(folder, "cracks")
  {}

  void
  CrackSeries::start()
  {
    rows_.emplace(path_, columns);
    write_new_rows();
    const dem::System &system = *simulation_.system;
    frames_.write_cracks(system.time(), system.broken_bonds());
  }

  void
  CrackSeries::sample()
  {
    const dem::System &system = *simulation_.system;
    if (row_times_.due(system.time()))
      write_new_rows();
    if (frame_times_.due(system.time()))
      frames_.write_cracks(system.time(), system.broken_bonds());
  }

  void
  CrackSeries::write_new_rows()
  {
    const std::vector<dem::BrokenBond> &cracks = simulation_.system->broken_bonds();
    for (std::size_t k = rows_->n_rows(); k < cracks.size(); ++k)
      {
        const dem::BrokenBond &c = cracks[k];
        rows_->write_cells({c.time, c.position.x(), c.position.y(), c.position.z(), mode_name(c.mode),
                            static_cast<double>(c.particle_id_a), static_cast<double>(c.particle_id_b)});
      }
  }

  void
  CrackSeries::archive_state(dem::StateArchive &archive)
  {
    std::size_t rows = rows_ ? rows_->n_rows() : 0;
    archive(rows);
    row_times_.archive_state(archive);
    frame_times_.archive_state(archive);
    std::vector<std::pair<double, std::string>> frames = frames_.frames();
    archive_frames(archive, frames);
    if (!archive.reading())
      return;
    rows_.emplace(dem::TimeSeriesWriter::resume(path_, columns, rows));
    frames_.resume(frames);
  }

  void
  CrackSeries::flush()
  {
    if (rows_)
      rows_->flush();
  }

  void
  CrackSeries::finish(nlohmann::ordered_json &summary)
  {
    if (rows_)
      {
        write_new_rows();
        rows_->flush();
      }
    const dem::System &system = *simulation_.system;
    if (run_done(summary) && !frame_times_.at_last(system.time()))
      frames_.write_cracks(system.time(), system.broken_bonds());
    std::size_t n_shear = 0;
    for (const dem::BrokenBond &c : simulation_.system->broken_bonds())
      n_shear += c.mode == dem::BondState::broken_shear;
    const std::size_t n_tension = simulation_.system->broken_bonds().size() - n_shear;
    summary["cracks"]           = {{"tension", n_tension}, {"shear", n_shear}};
  }
} // namespace floe::cases
