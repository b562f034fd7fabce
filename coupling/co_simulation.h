#pragma once
// The co-simulation loop (architecture.md, coupling): the DEM and the structure exchange loads
// and motion through the structure's wetted surface, which is the DEM's triangle-mesh wall (the
// same vertices, in the same order). The loop owns the exchange window: the structure steps once
// per window of n DEM steps (n = 1: every step), and the loop fixes the structure's time step to
// the window. Serial staggering: at the end of a window the structure advances one window ahead
// under the window's mean load (SurfaceMap, conservative), and during the next window the DEM
// sees the surface at the linear interpolation of the structure's motion between the window's
// ends (SurfaceMap, consistent). The interface's energy is accounted on both sides
// (InterfaceAccount), which about every 256 DEM steps also checks that the run is stable.
// A rigid structure (or an STL surface, which has none) makes the loop the DEM alone: the mesh
// moves with its own prescribed velocity and nothing calls the structure.
//
// Call order: construct after dem::System::initialize() (the DEM's time step is then fixed), then
// step() for each DEM step; archive_state() with each checkpoint.
#include "coupling/coupling_parameters.h"
#include "coupling/coupling_stability.h"
#include "coupling/interface_energy.h"
#include "coupling/surface_map.h"
#include "dem/checkpoint.h"
#include "dem/system.h"
#include "structure/structure_model.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace dealii
{
  class TimerOutput;
}

namespace floe::coupling
{
  class CoSimulation
  {
  public:
    /// @p system holds the structure's surface as its wall @p wall_index (a TriangleMeshWall
    /// with the structure's surface vertices). @p structure: the structure behind that wall, or
    /// nullptr for a rigid surface without one; an elastic or modal structure gets its time step
    /// here (steps per exchange x the DEM's), so it must not have one yet, and its exchange is
    /// assessed against the stability bound (refused beyond it, unless @p parameters allow it:
    /// dem::InputError). The phases' wall time
    /// goes to @p timer's sections "dem", "mapping" and "structure"; @p timer must outlive the loop.
    CoSimulation(dem::System &system, std::size_t wall_index, structure::Structure *structure,
                 const CouplingParameters &parameters, dealii::TimerOutput &timer);

    /// One DEM step, and a structural step where a window ends.
    void step();

    /// Writes or reads (a restart) the loop's state and the structure's: the DEM system's own
    /// state goes through dem::System::save_state()/load_state().
    void archive_state(dem::StateArchive &archive);

    /// Whether a structure moves with the ice (elastic or modal); false: the DEM alone.
    bool flexible() const { return structure_ != nullptr; }
    unsigned int steps_per_exchange() const { return parameters_.steps_per_exchange; }
    /// The explicit exchange's stability, assessed at construction (a flexible structure only;
    /// beyond the bound the constructor threw dem::InputError unless the parameters allow it).
    const CouplingStability &stability() const { return stability_; }
    /// The interface's energy account; zero when not flexible().
    InterfaceEnergy              energy() const;
    const dem::TriangleMeshWall &wall() const;

  private:
    static constexpr unsigned int stability_check_steps = 256; ///< DEM steps between checks

    dem::TriangleMeshWall &mutable_wall();
    void                   step_flexible();
    void                   advance_structure(const std::vector<dem::Vec3> &load);

    dem::System               &system_;
    std::size_t                wall_index_;
    structure::Structure      *structure_; ///< the flexible structure, or nullptr
    CouplingParameters         parameters_;
    dealii::TimerOutput       &timer_;
    std::optional<SurfaceMap>  map_;
    InterfaceAccount           account_;
    CouplingStability          stability_;
    unsigned int               step_in_window_ = 0;
    unsigned long              n_exchanges_    = 0;
    std::vector<dem::Vec3>     positions_, velocities_, displacement_, velocity_;
  };
} // namespace floe::coupling
