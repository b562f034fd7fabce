#pragma once
// The surface map between the structure and the DEM over one exchange window (architecture.md,
// coupling; preCICE's consistent and conservative mappings). The structure's wetted surface and
// the DEM's triangle-mesh wall share their vertices, in the same order, so the map is vertex by
// vertex; what it does is carry each quantity across the window in the direction that keeps it
// right:
//   - consistent motion, structure -> DEM: during a window the DEM sees the surface at the
//     linear interpolation of the structure's motion between the ends of the structural step
//     the DEM step falls in;
//   - conservative loads, DEM -> structure: each structural step takes the mean vertex load of
//     its DEM steps, so that the impulse the ice gave over the window reaches it whole.
// A window is one structural step, or with the implicit exchange's substeps several (preCICE's
// waveform iteration: the motion and the loads are exchanged as series over the window, one
// value per substep). The FE side of the map (vertex loads to nodal loads and nodal motion to
// vertices, P^T and P) is the structure's own; the barycentric split of a contact onto its
// triangle's vertices is the DEM wall's. Call order per window: begin_window() with the
// structure's motion at the window's end (one structural step a window), then per DEM step
// motion_at() and add_loads(), then window_mean_loads(). The implicit exchange begins a window at
// the structure's motion at its start (begin_window_at()) and gives each iteration's guess of the
// motion at the substeps' ends (set_substep_end()).
#include "dem/checkpoint.h"
#include "dem/vector.h"

#include <vector>

namespace floe::coupling
{
  class SurfaceMap
  {
  public:
    /// @p rest: the surface vertices at rest [m]; @p substeps: structural steps per window.
    explicit SurfaceMap(std::vector<dem::Vec3> rest, unsigned int substeps = 1);

    /// A new window (of one structural step: substeps() == 1) starts where the last one ended;
    /// @p displacement [m] and @p velocity [m/s] are the structure's surface motion at its end.
    void begin_window(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity);

    /// A new window starting at the surface's motion @p displacement [m], @p velocity [m/s]; the
    /// motion at its substeps' ends is guessed the same until set_substep_end().
    void begin_window_at(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity);
    /// The motion at the end of substep @p substep (from 0) moved to @p displacement [m],
    /// @p velocity [m/s].
    void set_substep_end(unsigned int substep, const std::vector<dem::Vec3> &displacement,
                         const std::vector<dem::Vec3> &velocity);
    /// The surface's motion at the window's start.
    const std::vector<dem::Vec3> &start_displacement() const { return displacement_.front(); }
    const std::vector<dem::Vec3> &start_velocity() const { return velocity_.front(); }

    /// Consistent motion: the vertices' positions [m] and velocities [m/s] at the end of DEM step
    /// @p step (from 1) of the window's @p n_steps, in the substep it belongs to.
    void motion_at(unsigned int step, unsigned int n_steps, std::vector<dem::Vec3> &positions,
                   std::vector<dem::Vec3> &velocities) const;

    /// Conservative loads: adds the vertex loads [N] of DEM step @p step (from 1) of the window's
    /// @p n_steps to the sum of the substep it belongs to.
    void add_loads(const std::vector<dem::Vec3> &vertex_loads, unsigned int step, unsigned int n_steps);

    /// Each substep's mean vertex load over its @p n_steps DEM steps [N]; the sums start again.
    const std::vector<std::vector<dem::Vec3>> &window_mean_loads(unsigned int n_steps);
    /// The sums start again, the last window's mean loads kept (a pass given up).
    void clear_loads();
    /// The last substep's mean vertex load of the last window [N] (zero before the first).
    const std::vector<dem::Vec3> &last_mean_load() const { return mean_load_.back(); }
    unsigned int                  substeps() const { return static_cast<unsigned int>(load_sum_.size()); }

    /// Writes or reads the window's state: the load sums and the motion at the substeps' ends.
    void archive_state(dem::StateArchive &archive);

  private:
    /// The substep (from 0) DEM step @p step (from 1) of the window's @p n_steps belongs to.
    unsigned int substep_of(unsigned int step, unsigned int n_steps) const;

    std::vector<dem::Vec3>              rest_;
    std::vector<std::vector<dem::Vec3>> load_sum_, mean_load_; ///< per substep
    /// The surface motion at the window's start (0) and at each substep's end (1 to substeps):
    /// displacement and velocity.
    std::vector<std::vector<dem::Vec3>> displacement_, velocity_;
  };
} // namespace floe::coupling
