#include "cases/analysis/breaking_events.h"

#include <algorithm>

namespace floe::cases::analysis
{
  namespace
  {
    /// The lowest value between peak @p i and the nearest value above it in direction @p step
    /// (+1 or -1), or the end of the series.
    double
    base(const std::vector<double> &x, const std::size_t i, const long step)
    {
      double lowest = x[i];
      for (long j = static_cast<long>(i) + step; j >= 0 && j < static_cast<long>(x.size()); j += step)
        {
          if (x[j] > x[i])
            break;
          lowest = std::min(lowest, x[j]);
        }
      return lowest;
    }
  } // namespace

  BreakingEvents
  find_breaking_events(const std::vector<double> &times, const std::vector<double> &load, const double min_prominence)
  {
    BreakingEvents events;
    for (std::size_t i = 1; i + 1 < load.size(); ++i)
      {
        // a plateau counts once, at its first sample
        if (!(load[i] > load[i - 1] && load[i] >= load[i + 1]))
          continue;
        const double prominence = load[i] - std::max(base(load, i, -1), base(load, i, +1));
        if (prominence >= min_prominence)
          events.indices.push_back(i), events.times.push_back(times[i]), events.loads.push_back(load[i]);
      }
    std::vector<double> intervals;
    for (std::size_t k = 1; k < events.times.size(); ++k)
      intervals.push_back(events.times[k] - events.times[k - 1]);
    events.period = mean_and_error(intervals);
    return events;
  }
} // namespace floe::cases::analysis
