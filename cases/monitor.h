#pragma once
// What the run loop samples after every step: the force, response, crack and refused-bond series, the load
// analysis, the VTK frames, the checkpoints, the progress lines, the particle-through-the-cone
// check. Each is a small class behind this one interface, in this call order:
//   start()                    once, at t = 0 of a new run (not after a restart)
//   sample()                   after every DEM step; it acts when its own interval says so
//   archive_state(archive)     with every checkpoint: writes, or reads on a restart (after
//                              construction, before the first sample)
//   flush()                    before a checkpoint is written, so that what it counts is on disk
//   finish(summary)            once, at the end (summary["status"]: done, interrupted or
//                              unstable): flushes and adds what it measured to summary.json; the
//                              series and frames of a run done write its final state, unless
//                              their last sample was at the final step
// A monitor sees the run through the references it was built with; sample() may throw
// dem::InstabilityError to stop the run.
#include "dem/checkpoint.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace floe::cases
{
  class Monitor
  {
  public:
    virtual ~Monitor() = default;
    virtual void start() {}
    virtual void sample() {}
    virtual void archive_state(dem::StateArchive &) {}
    virtual void flush() {}
    virtual void finish(nlohmann::ordered_json &) {}
  };

  /// Whether the @p summary that finish() is given is that of a run done (not interrupted, not
  /// unstable, nor a summary without a status).
  inline bool
  run_done(const nlohmann::ordered_json &summary)
  {
    return summary.is_object() && summary.value("status", "") == "done";
  }

  /// The simulated times at which a monitor acts: every period [s], the first at @p first [s],
  /// each at the step nearest to it (within half of @p step [s], the DEM's time step; to a
  /// picosecond of rounding where no step is given). Its next time goes through the checkpoint
  /// with its monitor.
  class SampleTimes
  {
  public:
    SampleTimes(double period, double first, double step = 0.0)
      : period_(period), next_(first), tolerance_(std::max(1e-12, 0.5 * step))
    {}

    /// Whether @p time [s] has reached the next sample time; if so, the next one is a period later.
    bool
    due(const double time)
    {
      if (period_ <= 0.0 || time < next_ - tolerance_)
        return false;
      next_ += period_;
      return true;
    }

    /// Whether @p time [s] is the step of the last sample time (or of t = 0 before the first):
    /// a run ending there has its final state written already.
    bool at_last(const double time) const { return std::abs(time - std::max(0.0, next_ - period_)) <= tolerance_; }

    void archive_state(dem::StateArchive &archive) { archive(next_); }

  private:
    double period_, next_, tolerance_;
  };
} // namespace floe::cases
