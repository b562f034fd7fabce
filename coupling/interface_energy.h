#pragma once
// The energy account of the interface between the ice and the structure, and the stability
// checks of a coupled run built on it (architecture.md, coupling: energy accounting). The ice's work on the structure is
// measured on both sides: on the DEM side as the sum over DEM steps of vertex load . vertex
// velocity dt, on the structure side by its integrator. Serial staggering lags the load by one
// window, so the two differ by that lag, not by their own size; and the structure can never hold
// more energy than the ice gave it. Both bounds are relative, so they act on a small scene's
// microjoules as on a large one's joules: the first to the energy that has crossed the interface
// (each window's work, whatever its sign, summed), the second to the ice's net work or a quarter
// of what crossed, whichever is more (the light demo cone every 50 steps, whose two sides' net
// work came out 3.6 times apart within a larger crossing, is caught; a stiff cone that barely
// moves, whose net work is a sixteenth of what crossed, is not). A run that breaks either bound,
// or whose motion is no longer finite, is unstable: check() stops it with dem::InstabilityError saying which bound and
// what to change.
#include "dem/checkpoint.h"
#include "dem/vector.h"
#include "structure/structure_model.h"

#include <string>
#include <vector>

namespace floe::coupling
{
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

  class InterfaceAccount
  {
  public:
    /// Adds one DEM step's work of the @p vertex_loads [N] moving with @p vertex_velocities
    /// [m/s] over @p dt [s].
    void add_step(const std::vector<dem::Vec3> &vertex_loads, const std::vector<dem::Vec3> &vertex_velocities,
                  double dt);
    /// Closes an exchange window once @p structure has advanced under its load: the window's
    /// work, seen from either side, joins the energy that has crossed the interface.
    void end_window(const structure::Structure &structure);

    /// Both sides' work and the structure's energies now.
    InterfaceEnergy energy(const structure::Structure &structure) const;

    /// Throws dem::InstabilityError when @p motion is not finite, when @p structure holds more
    /// energy than it was given, or when the two sides' work disagree beyond the lag; the
    /// message names the time @p time [s] and what to change (@p shorter_step: the coupling's
    /// parameters for a shorter structural step, as they are now).
    void check(const structure::Structure &structure, const std::vector<dem::Vec3> &displacement,
               const std::vector<dem::Vec3> &velocity, double time, const std::string &shorter_step) const;

    void archive_state(dem::StateArchive &archive)
    {
      archive(work_dem_side_);
      archive(work_in_window_);
      archive(structure_work_);
      archive(crossed_dem_side_);
      archive(crossed_structure_side_);
      archive(loaded_windows_);
    }

    /// The share of the ice's net work on the structure (or of crossed_share_judged of the energy
    /// that crossed the interface, where that is more) by which its two sides' accounts may
    /// differ: a coupling that makes or loses more than this at the interface does not give the
    /// structure's response.
    static constexpr double work_tolerance = 0.25;
    /// The share of the energy that crossed (window by window, whatever its sign) below which the
    /// ice's net work is not the measure: a structure ringing against the ice exchanges more than
    /// the ice gives it.
    static constexpr double crossed_share_judged = 0.25;
    /// Windows with a load before the two sides are compared: the first contact's lag of one
    /// window is then a smaller share of what crossed.
    static constexpr unsigned long windows_before_judging = 4;

  private:
    double        work_dem_side_          = 0.0; ///< [J]
    double        work_in_window_         = 0.0; ///< [J], DEM side, over the window now
    double        structure_work_         = 0.0; ///< [J], structure side, at the last window's end
    double        crossed_dem_side_       = 0.0; ///< [J], sum over the windows of |their work|
    double        crossed_structure_side_ = 0.0; ///< [J], the same seen from the structure
    unsigned long loaded_windows_         = 0;   ///< windows in which either side did work
  };
} // namespace floe::coupling
