#pragma once
// The wall time of a run, whole and by phase (deal.II's TimerOutput sections: DEM, mapping,
// structure, output), carried through checkpoints so that a restarted run reports the time of
// all its parts.
#include "dem/checkpoint.h"

#include <deal.II/base/timer.h>

#include <map>
#include <string>

namespace floe::cases
{
  class RunClock
  {
  public:
    /// The phases are @p timer's sections.
    explicit RunClock(const dealii::TimerOutput &timer) : timer_(timer) {}

    /// Starts the whole run's clock (just before the first step of this process).
    void start() { whole_.restart(); }

    double                        total_seconds() const; ///< the runs before a restart and this one [s]
    std::map<std::string, double> phase_seconds() const; ///< [s], by section

    /// Writes the times so far, or reads those of the runs before a restart.
    void archive_state(dem::StateArchive &archive);

  private:
    const dealii::TimerOutput    &timer_;
    dealii::Timer                 whole_;
    double                        before_total_ = 0.0;
    std::map<std::string, double> before_phases_;
  };
} // namespace floe::cases
