#pragma once
// The co-simulation loop (architecture.md, coupling): the DEM and the structure exchange loads
// and motion through the structure's wetted surface, which is the DEM's triangle-mesh wall (the
// same vertices, in the same order). The structure steps once per window of n DEM steps (n = 1:
// every step). Serial staggering: at the end of a window the structure advances one window ahead
// under the window's impulse-conserving average load (the mean of the DEM's vertex loads over
// its steps), and during the next window the DEM sees the surface at the linear interpolation of
// the structure's motion between the window's ends. The work of the ice on the structure is
// measured on both sides: on the DEM side as the sum of vertex load . vertex velocity dt, on the
// structure side by its integrator; their difference (the lag of one window) is reported. In
// rigid mode the loop is the DEM alone: the mesh moves with its own prescribed velocity. About
// every 256 DEM steps the loop checks that it is stable: finite motion, no more energy in the structure
// than the ice gave it, and the two sides' work agreeing to the lag; otherwise it stops with
// dem::InstabilityError saying which bound was crossed and what to change.
#include "dem/checkpoint.h"
#include "dem/system.h"
#include "structure/structure_model.h"

#include <cstddef>
#include <vector>

namespace floe::coupling
{
  /// Where the time went [s].
  struct CouplingTimes
  {
    double dem = 0.0, mapping = 0.0, structure = 0.0;
  };

  /// The energy accounts of the interface and the structure [J].
  struct InterfaceEnergy
  {
    double work_by_ice_dem_side       = 0.0; ///< sum F_v . v_v dt over the DEM steps
    double work_by_ice_structure_side = 0.0; ///< the structure integrator's work of the loads
    double structure_kinetic          = 0.0;
    double structure_strain           = 0.0;
    /// work on the structure - its energy now: Rayleigh damping and numerical dissipation.
    double structure_dissipated = 0.0;
    double mismatch() const { return work_by_ice_dem_side - work_by_ice_structure_side; }
  };

  class CoSimulation
  {
  public:
    /// @p system holds the structure's surface as its wall @p wall_index (a TriangleMeshWall
    /// with the structure's surface vertices). The structure's time step must be
    /// @p steps_per_exchange DEM steps.
    CoSimulation(dem::System &system, std::size_t wall_index, structure::Structure &structure,
                 unsigned int steps_per_exchange);

    /// One DEM step, and a structural step where a window ends.
    void step();

    /// Writes or reads (a restart) the loop's state and the structure's: the DEM system's own
    /// state goes through dem::System::save_state()/load_state().
    void archive_state(dem::StateArchive &archive);

    unsigned int          steps_per_exchange() const { return steps_per_exchange_; }
    const CouplingTimes  &times() const { return times_; }
    InterfaceEnergy       energy() const;
    const dem::TriangleMeshWall &wall() const;

  private:
    static constexpr unsigned int stability_check_steps = 256; ///< DEM steps between checks
    static constexpr double       energy_floor             = 1e-2; ///< [J], below which nothing is judged

    dem::TriangleMeshWall &mutable_wall();
    void                   advance_structure();
    void                   check_stability() const;

    dem::System          &system_;
    std::size_t           wall_index_;
    structure::Structure &structure_;
    unsigned int          steps_per_exchange_, step_in_window_ = 0;
    unsigned long         n_exchanges_ = 0;
    std::vector<dem::Vec3> rest_, positions_, velocities_, load_sum_, average_load_;
    /// The surface motion at the window's start (0) and end (1): displacement and velocity.
    std::vector<dem::Vec3> displacement_0_, velocity_0_, displacement_1_, velocity_1_;
    double                 work_dem_side_ = 0.0;
    CouplingTimes          times_;
  };
} // namespace floe::coupling
