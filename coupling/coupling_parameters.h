#pragma once
// What a scene says about the coupling of the DEM and the structure: how many DEM steps make one
// exchange window, and whether a window beyond the exchange's stability bound
// (coupling/coupling_stability.h) is refused. Plain data with its range check; cases/ declares
// and parses it.
#include "dem/input_error.h"

namespace floe::coupling
{
  struct CouplingParameters
  {
    static constexpr unsigned int max_steps_per_exchange = 100000; ///< [-]

    /// DEM steps per structural step [-]: the structure advances once per window of this many
    /// DEM steps, under the window's mean load.
    unsigned int steps_per_exchange = 1;

    /// false runs a window beyond the stability bound, which the run's energy checks then watch
    /// (to show what the bound prevents).
    bool refuse_beyond_stability_bound = true;

    /// Throws dem::InputError naming the parameter when it is out of range.
    void
    check() const
    {
      dem::require_in_range("Coupling/steps per exchange", steps_per_exchange, "", 1, dem::Bound::closed,
                            max_steps_per_exchange, dem::Bound::closed);
    }
  };
} // namespace floe::coupling
