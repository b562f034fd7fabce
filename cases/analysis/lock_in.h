#pragma once
// Frequency lock-in of a flexible structure to the ice (cases.md section 3; ISO 19906's
// "frequency lock-in" of ice-induced vibration). On a rigid cone the ice breaks at a frequency
// that grows with the drift speed; on a compliant one the breaking can be captured by the
// structure's first natural frequency over a band of speeds: the load then comes at that
// frequency, the structure vibrates nearly harmonically at it, and its peak velocity at the
// waterline is of the order of the ice's (about 1 to 1.5 times). The indicator reads one run's
// load and waterline velocity over the analysis window against the first natural frequency in
// water: the load is *captured* when its dominant frequency lies within the band that one
// cannot tell from f1 (a tenth of f1, or the spectra's resolution where that is coarser), and
// *locked* when, besides, at least half the response's variance lies in that band (the response
// is nearly harmonic at f1). Whether the capture holds over a band of speeds is the sweep's to
// say (the report across runs).
#include "cases/analysis/spectrum.h"

#include <cstddef>
#include <vector>

namespace floe::cases::analysis
{
  /// One run's indicator (see above). It is *resolved* where the spectra's resolution is no
  /// coarser than a tenth of f1; where it is coarser the band widens to the resolution, and a
  /// capture says little (a window too short for the structure's frequency).
  struct LockInIndicator
  {
    double natural_frequency        = 0.0; ///< f1, of the structure in water [Hz]
    double band_half_width          = 0.0; ///< the band f1 +- this counts as at f1 [Hz]
    double resolution               = 0.0; ///< of the spectra [Hz]
    double load_frequency           = 0.0; ///< the load's dominant frequency [Hz]
    double response_frequency       = 0.0; ///< the response velocity's dominant frequency [Hz]
    double load_share               = 0.0; ///< of the load's variance in the band [-]
    double response_share           = 0.0; ///< of the response velocity's variance in the band [-]
    double peak_velocity            = 0.0; ///< max |v| [m/s]
    double peak_velocity_over_drift = 0.0; ///< [-]; 0 without a drift speed
    bool   resolved                 = false;
    bool   captured                 = false;
    bool   locked                   = false;
  };

  /// The share [-] of @p spectrum's variance (the bins above 0, which holds the mean) that lies
  /// within @p half_width [Hz] of @p centre [Hz]; 0 for a spectrum without variance.
  double band_share(const PowerSpectrum &spectrum, double centre, double half_width);

  /// The indicator of a @p load [N] and a waterline @p velocity [m/s] sampled together at
  /// @p sample_rate [Hz] (the shorter sets the length), with Welch segments of
  /// @p segment_length samples, for a structure of first natural frequency
  /// @p natural_frequency [Hz] in ice drifting at @p drift_speed [m/s]. All zero (neither
  /// resolved, captured nor locked) when the series are too short for a spectrum.
  LockInIndicator lock_in_indicator(std::vector<double> load, std::vector<double> velocity, double sample_rate,
                                    std::size_t segment_length, double natural_frequency, double drift_speed);
} // namespace floe::cases::analysis
