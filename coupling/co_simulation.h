#pragma once
// The co-simulation loop (architecture.md, coupling): the DEM and the structure exchange loads
// and motion through the structure's wetted surface, which is the DEM's triangle-mesh wall (the
// same vertices, in the same order). The loop owns the exchange window: the structure steps once
// per window of n DEM steps (n = 1: every step), or with the implicit exchange's substeps k times,
// and the loop fixes the structure's time step to the window (over k). Serial staggering: at the
// end of a window the structure advances one window ahead under the window's mean load
// (SurfaceMap, conservative), and during the next window the DEM sees the surface at the linear
// interpolation of the structure's motion between the window's ends (SurfaceMap, consistent). That is the explicit exchange, within the stability bound it is
// assessed against (coupling_stability.h). The implicit exchange (preCICE's implicit coupling)
// starts each window with the structure at the window's start: it saves the DEM's state, runs
// the window against a guess of the surface's motion at its end (first the explicit exchange's),
// advances the structure under the window's mean load, and repeats the window from the saved
// state with a relaxed guess (AitkenRelaxation) until the structure's answer agrees with the
// guess; the DEM then runs the window a last time, step by step as the run's monitors see it,
// against the guess that converged, and the structure takes its answer to it. Each window costs
// two DEM passes or more (the iterations, then that last one), and a structural step more than
// its iterations (the first guess). With structure substeps (preCICE's waveform iteration) the
// implicit window holds several structural steps: the guess and the answer are the surface's
// motion at each one's end, each takes the mean load of its own DEM steps, and the DEM sees the
// surface between the ends of the one it is in; the window sets how often the DEM's state is
// saved and iterated, the substep the time resolution. The interface's energy is
// accounted on both sides (InterfaceAccount), which about every 256 DEM steps also checks that
// the run is stable.
// A rigid structure (or an STL surface, which has none) makes the loop the DEM alone: the mesh
// moves with its own prescribed velocity and nothing calls the structure.
//
// Call order: construct after dem::System::initialize() (the DEM's time step is then fixed), then
// step() for each DEM step; archive_state() with each checkpoint. What a scene does around each
// DEM step (its drift ramp and inflow) goes in step()'s DemStep, so that an implicit window
// repeats it too: everything that evolves in it must be in the DEM system's state.
#include "coupling/aitken_relaxation.h"
#include "coupling/coupling_parameters.h"
#include "coupling/coupling_stability.h"
#include "coupling/interface_energy.h"
#include "coupling/surface_map.h"
#include "dem/checkpoint.h"
#include "dem/system.h"
#include "structure/structure_model.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <sstream>
#include <vector>

namespace dealii
{
  class TimerOutput;
}

namespace floe::coupling
{
  /// The implicit exchange's iterations so far.
  struct ImplicitIterations
  {
    unsigned long windows          = 0;   ///< windows iterated
    unsigned long iterations       = 0;   ///< DEM passes over them before each window's last
    unsigned long not_converged    = 0;   ///< windows taken at the iteration limit
    unsigned int  most_in_a_window = 0;   ///< iterations
    double        largest_residual = 0.0; ///< of the windows taken, relative to their motion [-]
  };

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

    /// One DEM step of the scene: what it does around dem::System::step().
    using DemStep = std::function<void()>;

    /// One DEM step, @p dem_step, and a structural step where a window ends; an implicit
    /// window's first step runs its iterations first.
    void step(const DemStep &dem_step);
    /// The same with dem::System::step() as the DEM step.
    void step();

    /// Writes or reads (a restart) the loop's state and the structure's: the DEM system's own
    /// state goes through dem::System::save_state()/load_state().
    void archive_state(dem::StateArchive &archive);

    /// Whether a structure moves with the ice (elastic or modal); false: the DEM alone.
    bool flexible() const { return structure_ != nullptr; }
    unsigned int steps_per_exchange() const { return parameters_.steps_per_exchange; }
    /// The structure's steps a window (more than one: the implicit exchange's substeps).
    unsigned int structure_substeps() const { return parameters_.structure_substeps; }
    /// The explicit exchange's stability, assessed at construction (a flexible structure only;
    /// beyond the bound the constructor threw dem::InputError unless the parameters allow it).
    const CouplingStability &stability() const { return stability_; }
    /// One line for the plan: the exchange, and the explicit exchange's bound.
    std::string describe() const;
    Exchange exchange() const { return parameters_.exchange; }
    bool     implicit() const { return parameters_.exchange == Exchange::implicit; }
    const ImplicitIterations &iterations() const { return iterations_; }
    /// The interface's energy account; zero when not flexible().
    InterfaceEnergy              energy() const;
    const dem::TriangleMeshWall &wall() const;

  private:
    static constexpr unsigned int stability_check_steps = 256; ///< DEM steps between checks

    dem::TriangleMeshWall &mutable_wall();
    /// One DEM step with the surface at the window's interpolated motion; its vertex loads go to
    /// its substep's sum and the DEM side of the energy account.
    void step_in_window(const DemStep &dem_step);
    /// Explicit: the structure a window ahead under @p load, the window after next begun.
    void advance_structure(const std::vector<dem::Vec3> &load);
    /// Implicit: the window's iterations from its start; returns with the DEM and the structure
    /// back at the start and the map's substep ends at the guess that converged.
    void iterate_window(const DemStep &dem_step);
    /// Implicit: the structure at its answer to the window's loads, the next window begun at its motion.
    void end_implicit_window();
    /// Implicit: the structure's answer to the window's @p loads, each substep's mean, from its
    /// state @p start, which it is put back to, as the surface's motion at each substep's end
    /// packed [m; m/s x substep].
    Eigen::VectorXd answer_to(const std::vector<std::vector<dem::Vec3>> &loads, const std::vector<double> &start);
    /// Implicit: the surface's motion at the substeps' ends the DEM runs against, packed as an answer.
    void            set_guess(const Eigen::VectorXd &guess);
    /// Stops the run (dem::InstabilityError) where the structure's motion is not finite, or the
    /// interface's energy account is out of its bounds.
    void            check_stability();
    /// What to change for a shorter structural step (the advice of a run stopped unstable).
    std::string     shorter_step() const;
    /// The length of the surface's motion at one instant, packed [-].
    std::size_t     packed_size() const;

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
    AitkenRelaxation           relaxation_;
    ImplicitIterations         iterations_;
    std::stringstream          window_start_; ///< implicit: the DEM's state at the window's start
    /// implicit: the structure's state after the last answer, and after the answer to the guess
    /// the window's last pass runs against (its state at the window's end)
    std::vector<double>        answered_state_, window_end_state_;
  };
} // namespace floe::coupling
