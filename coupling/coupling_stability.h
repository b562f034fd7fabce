#pragma once
// The stability of the explicit exchange (coupling/co_simulation.h), assessed before a run as
// the DEM's time step is. The loop is a serial staggered scheme: the structure advances a window
// ahead under the previous window's mean load, so the surface answers the ice one window late,
// and the lag can feed energy into the contact instead of taking it out. How much depends on
// three numbers, which the assessment measures on the scene:
// - mu, the structure's apparent mass at the contact over one window against the ice's in
//   contact (the added-mass instability of partitioned schemes): the first layer of ice spheres
//   (areal mass sigma = m / (2 sqrt(3) R^2)) pressed on the surface the sheet's edge meets, in
//   sphere-sized footprints (no ice presses a finer pattern), and the structure's velocity answer
//   over one window from rest; the largest ice-to-structure ratio 1/mu of all load patterns, by
//   power iteration;
// - the window against the contact time t_c of the ice on the surface, and the DEM step in it;
// - the contact's damping ratio zeta, from the restitution of the ice on the structure.
// With them a linear model of one sphere in damped contact with a structural mass mu m, staggered
// exactly as the loop is (velocity Verlet for the sphere against the surface interpolated over
// the window, the structure a window ahead under the window's mean load), gives the growth of
// the contact's motion per contact time: the bound is a doubling (the run's energy checks would
// stop it within a few contacts). Both structural models hold the window's load over the next.
// Undamped contacts grow slowly at any window (a few percent per contact time, the energy the
// lag adds), which the run's checks watch; the ice's damped contacts (restitution 0.1) do not
// grow at all while mu >= 1 (from one DEM step to twice the contact time, the tests), grow at
// windows near the contact time below it, and at every window, one DEM step too, below about
// 0.01. (The power iteration takes HHT's first step as Newmark's: with alpha > 0 its mu is up to
// 11 % low, on the safe side.)
// Apart from the model, the window must follow the load and the structure's fastest motion:
// - at most a quarter of the ice's contact time: the structure answers each contact a window
//   late, and over longer windows the interface's work goes wrong before anything grows (the
//   demo cone, steel and elastic, exchanging every 1.04 t_c is stopped by the run's energy
//   checks; every 0.62 t_c it runs with 28 % between the DEM's and the structure's work);
// - (modal) its highest mode kept must not turn through more than 2 rad in one window: the
//   interpolation of the surface's motion across the window cannot follow it and the lagged
//   load drives it. The elastic model's own high modes are in mu's answer.
// Within the bound the lag still costs accuracy, about a quarter of the angle the structure's
// fastest excited motion turns in a window (the highest mode kept; for the elastic model the
// contacts' own frequency, 1 / (2 t_c)): the demo cone, steel and elastic, every step (0.065
// rad) 1.2 %, every 12 steps (0.78 rad) 20 %. The line says so past 0.25 rad.
// The implicit exchange (co_simulation.h) iterates each window until the structure's answer is the
// DEM's guess, so no lag grows: its bound keeps the window's and the mode's parts (the structure
// still takes each structural step's mean load and the DEM a straight path of the surface across
// it) and drops the added mass's (the light demo cone every 50 steps, 1.04 t_c, in one structural
// step converged in 2.8 iterations a window and its two sides' work came out 3.2 times apart).
// With substeps those parts are on the structural step, not the window: the same cone every 50
// steps in 50 substeps is the every-step implicit run (validation/implicit_exchange).
#include "dem/system.h"
#include "structure/structure_model.h"

#include <string>

namespace floe::coupling
{
  struct CouplingStability
  {
    static constexpr double max_growth_per_contact   = 1.0; ///< a doubling [-]
    static constexpr double max_mode_turn_per_window = 2.0; ///< omega_max x window [rad]
    static constexpr double max_window_per_contact   = 0.25; ///< window / t_c [-]
    /// Past this turn of the fastest excited motion per window [rad] the line warns of the
    /// interface's error.
    static constexpr double accurate_turn_per_window = 0.25;
    /// Windows are tried up to this many DEM steps for the longest within the bound.
    static constexpr unsigned int max_steps_tried = 1000;

    double      window            = 0.0;      ///< the exchange window, or its substep [s]
    double      time_step         = 0.0;      ///< the DEM's [s]
    /// the scene's shortest contact time, the DEM's t_c (ice on ice or on a wall; the ice on the
    /// structure's is a little longer: on the safe side) [s]
    double      contact_time      = 0.0;
    double      damping_ratio     = 0.0;      ///< zeta of the ice's contact on the surface [-]
    double      highest_frequency = 0.0;      ///< of the modes kept [Hz]; 0: not a modal model
    std::size_t modes_kept        = 0;        ///< by the modal model
    double      ice_areal_mass    = 0.0;      ///< sigma of the ice in contact [kg/m^2]
    double      mass_ratio        = HUGE_VAL; ///< mu: the structure's apparent mass to the ice's [-]
    std::size_t contact_vertices  = 0;        ///< surface vertices the sheet's edge meets
    std::size_t footprints        = 0;        ///< sphere-sized patches they are gathered into
    double      growth_per_contact = 0.0;     ///< the linear model's, at the scene's window [-]
    /// the most DEM steps per exchange within the bound (0: none, max_steps_tried: all tried)
    unsigned int longest_window_steps = max_steps_tried;

    /// [Hz]: the highest mode kept (modal), or the contacts' 1 / (2 t_c) (elastic)
    double fastest_frequency() const;
    /// @p implicit: the implicit exchange's bound, which leaves out the growth (the added mass).
    bool   within_bound(bool implicit = false) const;
    /// One line for the plan: the window against the contact time and the highest mode, mu, the
    /// model's growth and the longest window within the bound. With the implicit exchange's
    /// @p substeps, what is assessed (window, the structure's time step) is one substep.
    std::string describe(unsigned int steps_per_exchange, bool implicit = false, unsigned int substeps = 1) const;
    /// Throws dem::InputError naming Coupling/steps per exchange (and Coupling/structure
    /// substeps) and the bound crossed; for the @p implicit exchange the window's and the mode's
    /// parts only.
    void check(unsigned int steps_per_exchange, bool implicit = false, unsigned int substeps = 1) const;
  };

  /// The linear model's growth of a sphere's contact motion per contact time [-] (0: decays or
  /// keeps), exchanging every @p steps_per_exchange DEM steps of @p time_step, for a contact time
  /// @p contact_time [s], damping ratio @p damping_ratio and mass ratio @p mass_ratio (of the
  /// structure's mass to the sphere's); the structure holds each window's mean load over the next.
  double staggered_contact_growth(double mass_ratio, double damping_ratio, double contact_time, double time_step,
                                  unsigned int steps_per_exchange);

  /// Assesses @p structure (its time step set, at rest, unloaded: the loop's state before its
  /// first DEM step, which is put back after) against the ice of @p system meeting @p wall, the
  /// structure's surface. The probe's structural steps go to the structure's cost counters.
  CouplingStability assess_coupling_stability(const dem::System &system, const dem::TriangleMeshWall &wall,
                                              structure::Structure &structure);
} // namespace floe::coupling
