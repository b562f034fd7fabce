#pragma once
// The VTK series for ParaView, a frame every Run/frame interval from t = 0 and one at the end of
// a run done: particles.pvd (the
// ice with its bonds), surface.pvd (the structure's wetted surface as the DEM sees it, with force
// and pressure per triangle) and, for an elastic or modal structure, structure.pvd (the FE model
// with displacement, velocity and von Mises stress) and modes.vtu (the natural mode shapes,
// written once). Each .pvd is rewritten after each frame, so it is whole whenever it is opened.
#include "cases/monitor.h"
#include "cases/simulation.h"
#include "dem/output/vtk_writer.h"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace floe::cases
{
  /// A VTK series' frame list, (time [s], file) per frame, through a checkpoint's archive.
  void archive_frames(dem::StateArchive &archive, std::vector<std::pair<double, std::string>> &frames);

  class VtkFrames : public Monitor
  {
  public:
    VtkFrames(const Simulation &simulation, const std::filesystem::path &folder, double interval);

    /// modes.vtu (a restart keeps the first run's) and the frame at t = 0.
    void start() override;
    void sample() override;
    void archive_state(dem::StateArchive &archive) override;
    /// The final frame of a run done.
    void finish(nlohmann::ordered_json &summary) override;

  private:
    using FrameList = std::vector<std::pair<double, std::string>>; ///< (time [s], file)

    void write_frame();
    void write_structure_frame(double time);

    const Simulation     &simulation_;
    std::filesystem::path folder_;
    SampleTimes           times_;
    dem::VtkSeriesWriter  particles_, surface_;
    FrameList             structure_frames_; ///< deal.II's .vtu files of the FE model
  };
} // namespace floe::cases
