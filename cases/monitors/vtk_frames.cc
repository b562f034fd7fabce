#include "cases/monitors/vtk_frames.h"

#include <deal.II/base/data_out_base.h>

#include <fstream>

namespace floe::cases
{
  void
  archive_frames(dem::StateArchive &archive, std::vector<std::pair<double, std::string>> &frames)
  {
    std::vector<double> times;
    for (const auto &frame : frames)
      times.push_back(frame.first);
    archive(times);
    frames.resize(times.size());
    for (std::size_t k = 0; k < frames.size(); ++k)
      {
        frames[k].first = times[k];
        archive(frames[k].second);
      }
  }

  VtkFrames::VtkFrames(const Simulation &simulation, const std::filesystem::path &folder, const double interval)
    : simulation_(simulation)
    , folder_(folder)
    , times_(interval, interval, simulation.system->time_step())
    , particles_(folder, "particles")
    , surface_(folder, "surface")
  {
    if (simulation.flexible_structure())
      std::filesystem::create_directories(folder_ / "structure");
  }

  void
  VtkFrames::start()
  {
    if (const structure::Structure *s = simulation_.flexible_structure())
      s->write_modes((folder_ / "modes.vtu").string());
    write_frame();
  }

  void
  VtkFrames::sample()
  {
    if (times_.due(simulation_.system->time()))
      write_frame();
  }

  void
  VtkFrames::finish(nlohmann::ordered_json &summary)
  {
    if (run_done(summary) && !times_.at_last(simulation_.system->time()))
      write_frame();
  }

  void
  VtkFrames::write_frame()
  {
    const dem::System           &system = *simulation_.system;
    const dem::TriangleMeshWall &wall   = simulation_.wall();
    particles_.write_particles(system.time(), system.particles(), system.bonds());
    surface_.write_mesh(system.time(), wall.vertices(), wall.triangles(), wall.triangle_forces());
    write_structure_frame(system.time());
  }

  void
  VtkFrames::write_structure_frame(const double time)
  {
    const structure::Structure *s = simulation_.flexible_structure();
    if (!s)
      return;
    const std::string name = "structure/structure_" + std::to_string(structure_frames_.size()) + ".vtu";
    if (!s->write_vtu((folder_ / name).string()))
      return;
    structure_frames_.emplace_back(time, name);
    const std::filesystem::path pvd = folder_ / "structure.pvd", partial = folder_ / "structure.pvd.part";
    {
      std::ofstream out(partial);
      dealii::DataOutBase::write_pvd_record(out, structure_frames_);
    }
    std::filesystem::rename(partial, pvd);
  }

  void
  VtkFrames::archive_state(dem::StateArchive &archive)
  {
    times_.archive_state(archive);
    FrameList particles = particles_.frames(), surface = surface_.frames();
    archive_frames(archive, particles);
    archive_frames(archive, surface);
    archive_frames(archive, structure_frames_);
    if (!archive.reading())
      return;
    particles_.resume(particles);
    surface_.resume(surface);
  }
} // namespace floe::cases
