#include "cases/run_clock.h"

#include <vector>

namespace floe::cases
{
  double
  RunClock::total_seconds() const
  {
    return before_total_ + whole_.wall_time();
  }

  std::map<std::string, double>
  RunClock::phase_seconds() const
  {
    std::map<std::string, double> phases = before_phases_;
    for (const auto &[name, seconds] : timer_.get_summary_data(dealii::TimerOutput::total_wall_time))
      phases[name] += seconds;
    return phases;
  }

  void
  RunClock::archive_state(dem::StateArchive &archive)
  {
    double                        total  = total_seconds();
    std::map<std::string, double> phases = phase_seconds();
    std::uint64_t                 n = phases.size();
    archive(total);
    archive(n);
    auto phase = phases.begin();
    for (std::uint64_t k = 0; k < n; ++k)
      {
        std::string name    = archive.reading() ? std::string() : phase->first;
        double      elapsed = archive.reading() ? 0.0 : phase->second;
        archive(name);
        archive(elapsed);
        if (archive.reading())
          before_phases_[name] = elapsed;
        else
          ++phase;
      }
    if (!archive.reading())
      return;
    before_total_ = total;
    // This process's set-up (the structure's first window) is in the timer already, and the run
    // before the checkpoint counted it too.
    for (const auto &[name, seconds] : timer_.get_summary_data(dealii::TimerOutput::total_wall_time))
      before_phases_[name] -= seconds;
  }
} // namespace floe::cases
