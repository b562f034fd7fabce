#pragma once
// What a scene says about the coupling of the DEM and the structure: how many DEM steps make one
// exchange window, whether each window is exchanged once (explicit) or iterated to agreement
// (implicit, in one structural step or several), and whether an explicit window beyond its
// stability bound (coupling/coupling_stability.h) is refused. Plain data with its range check;
// cases/ declares and parses it.
#include "dem/input_error.h"

#include <string>

namespace floe::coupling
{
  /// How the DEM and the structure exchange over a window.
  enum class Exchange
  {
    /// serial staggering: the structure a window ahead under the last window's mean load
    explicit_staggered,
    /// the window repeated from its start until the surface's motion at its end (at each
    /// substep's end) is the structure's answer to the window's own loads (Aitken's relaxation)
    implicit
  };

  /// "explicit" or "implicit".
  std::string to_string(Exchange exchange);
  /// The exchange named @p name; InputError naming Coupling/exchange otherwise.
  Exchange exchange_from_string(const std::string &name);

  struct CouplingParameters
  {
    static constexpr unsigned int max_steps_per_exchange = 100000; ///< [-]
    static constexpr unsigned int max_iterations_limit   = 1000;   ///< [-]

    /// DEM steps per exchange window [-]: the structure advances once per window of this many
    /// DEM steps, under the window's mean load (implicit: structure_substeps times, each under
    /// its own DEM steps' mean load).
    unsigned int steps_per_exchange = 1;

    /// false runs a window beyond the stability bound, which the run's energy checks then watch
    /// (to show what the bound prevents). The bound is the explicit exchange's.
    bool refuse_beyond_stability_bound = true;

    Exchange exchange = Exchange::explicit_staggered;
    /// Implicit: a window has converged when its residual (the surface's motion at the window's
    /// end, or at every substep's end, the structure's answer less what the DEM was given;
    /// velocities weighed by the structural step) is at most this share of the motion over the
    /// window [-].
    double implicit_tolerance = 1e-3;
    /// Implicit: iterations of a window at most; a window not converged by then is taken as it is
    /// and counted [-].
    unsigned int implicit_max_iterations = 50;
    /// Implicit: the relaxation of each window's first iteration (Aitken's initial factor), in
    /// (0, 1] [-].
    double implicit_initial_relaxation = 0.5;
    /// Implicit: structural steps per window [-], dividing steps_per_exchange: the structure
    /// advances this many times across the window, each step under the mean load of its own DEM
    /// steps, and the DEM sees the surface move between their ends (preCICE's waveform
    /// iteration), so that a long window keeps the structure's and the load's time resolution.
    unsigned int structure_substeps = 1;

    /// DEM steps per structural step [-].
    unsigned int steps_per_structure_step() const { return steps_per_exchange / structure_substeps; }

    /// Throws dem::InputError naming the parameter when it is out of range.
    void
    check() const
    {
      dem::require_in_range("Coupling/steps per exchange", steps_per_exchange, "", 1, dem::Bound::closed,
                            max_steps_per_exchange, dem::Bound::closed);
      dem::require_in_range("Coupling/implicit tolerance", implicit_tolerance, "", 0.0, dem::Bound::open, 1.0,
                            dem::Bound::open);
      dem::require_in_range("Coupling/implicit max iterations", implicit_max_iterations, "", 1, dem::Bound::closed,
                            max_iterations_limit, dem::Bound::closed);
      dem::require_in_range("Coupling/implicit initial relaxation", implicit_initial_relaxation, "", 0.0,
                            dem::Bound::open, 1.0, dem::Bound::closed);
      if (structure_substeps > 1 && exchange != Exchange::implicit)
        throw dem::InputError("parameter 'Coupling/structure substeps' = " + std::to_string(structure_substeps) +
                              " needs 'Coupling/exchange' = implicit (the explicit exchange has one structural step a "
                              "window; shorten the window instead)");
      dem::require_in_range("Coupling/structure substeps", structure_substeps, "", 1, dem::Bound::closed,
                            steps_per_exchange, dem::Bound::closed);
      if (steps_per_exchange % structure_substeps != 0)
        {
          std::string divisors;
          for (unsigned int k = 1; k <= steps_per_exchange; ++k)
            if (steps_per_exchange % k == 0)
              divisors += (divisors.empty() ? "" : ", ") + std::to_string(k);
          throw dem::InputError("parameter 'Coupling/structure substeps' = " + std::to_string(structure_substeps) +
                                " does not divide 'Coupling/steps per exchange' = " +
                                std::to_string(steps_per_exchange) +
                                " (each substep takes a whole number of DEM steps): one of " + divisors);
        }
    }
  };
} // namespace floe::coupling
