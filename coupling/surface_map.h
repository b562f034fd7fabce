#pragma once
// The surface map between the structure and the DEM over one exchange window (architecture.md,
// coupling; preCICE's consistent and conservative mappings). The structure's wetted surface and
// the DEM's triangle-mesh wall share their vertices, in the same order, so the map is vertex by
// vertex; what it does is carry each quantity across the window in the direction that keeps it
// right:
//   - consistent motion, structure -> DEM: during a window the DEM sees the surface at the
//     linear interpolation of the structure's motion between the window's two ends;
//   - conservative loads, DEM -> structure: the structure takes the window's mean vertex load,
//     so that the impulse the ice gave over the window reaches it whole.
// The FE side of the map (vertex loads to nodal loads and nodal motion to vertices, P^T and P) is
// the structure's own; the barycentric split of a contact onto its triangle's vertices is the
// DEM wall's. Call order per window: begin_window() with the structure's motion at the window's
// end, then per DEM step motion_at() and add_loads(), then window_mean_load(). The implicit
// exchange begins a window at the structure's motion at its start (begin_window_at()) and gives
// each iteration's guess of its end (set_window_end()).
#include "dem/checkpoint.h"
#include "dem/vector.h"

#include <vector>

namespace floe::coupling
{
  class SurfaceMap
  {
  public:
    /// @p rest: the surface vertices at rest [m].
    explicit SurfaceMap(std::vector<dem::Vec3> rest);

    /// A new window starts where the last one ended; @p displacement [m] and @p velocity [m/s]
    /// are the structure's surface motion at its end.
    void begin_window(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity);

    /// A new window starting at the surface's motion @p displacement [m], @p velocity [m/s]; its
    /// end is guessed the same until set_window_end().
    void begin_window_at(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity);
    /// The window's end moved to @p displacement [m], @p velocity [m/s].
    void set_window_end(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity);
    /// The surface's motion at the window's start.
    const std::vector<dem::Vec3> &start_displacement() const { return displacement_0_; }
    const std::vector<dem::Vec3> &start_velocity() const { return velocity_0_; }

    /// Consistent motion: the vertices' positions [m] and velocities [m/s] at the fraction
    /// @p w in [0, 1] of the window.
    void motion_at(double w, std::vector<dem::Vec3> &positions, std::vector<dem::Vec3> &velocities) const;

    /// Conservative loads: adds one DEM step's vertex loads [N] to the window's sum.
    void add_loads(const std::vector<dem::Vec3> &vertex_loads);

    /// The mean vertex load over the @p n_steps DEM steps of the window [N]; the sum starts again.
    const std::vector<dem::Vec3> &window_mean_load(unsigned int n_steps);
    /// The last window's mean vertex load [N] (zero before the first).
    const std::vector<dem::Vec3> &last_mean_load() const { return mean_load_; }

    /// Writes or reads the window's state: the load sum and the motion at both ends.
    void archive_state(dem::StateArchive &archive);

  private:
    std::vector<dem::Vec3> rest_, load_sum_, mean_load_;
    /// The surface motion at the window's start (0) and end (1): displacement and velocity.
    std::vector<dem::Vec3> displacement_0_, velocity_0_, displacement_1_, velocity_1_;
  };
} // namespace floe::coupling
