#pragma once
// The breaking events of a saw-tooth load: each failure of the ice edge ends a rise of the load
// with a sudden drop, so the events are the peaks of the series that stand out from it by a
// given prominence (the height of a peak above the higher of the two lowest points between it
// and the nearest higher value on either side, or the series' end). Their mean period is a
// second estimate of the ice-load frequency, beside the spectrum's, that does not depend on the
// spectrum's resolution.
#include "cases/analysis/load_statistics.h"

#include <vector>

namespace floe::cases::analysis
{
  struct BreakingEvents
  {
    std::vector<std::size_t> indices; ///< of the peaks in the series
    std::vector<double> times; ///< [s]
    std::vector<double> loads; ///< the peak loads [N]
    /// The mean time between consecutive events [s], with the standard error of that mean; 0
    /// with fewer than two events.
    Estimate period;
  };

  /// The peaks of @p load [N] at @p times [s] (same length, ascending) whose prominence is at
  /// least @p min_prominence [N].
  BreakingEvents find_breaking_events(const std::vector<double> &times, const std::vector<double> &load,
                                      double min_prominence);
} // namespace floe::cases::analysis
