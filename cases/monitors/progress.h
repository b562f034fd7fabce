#pragma once
// The progress line of a long run, every Run/progress interval of wall time: simulated time and
// its share of the end time, the step, particle-steps per second since its first sample in this
// process (a restart's speed is its own),
// broken bonds, lost particles and the wall time left at that speed; and a warning whenever
// particles have been lost since the last line, saying where the last one left.
#include "cases/monitor.h"
#include "cases/ice_sheet.h"
#include "cases/simulation.h"

#include <chrono>
#include <cstdint>

namespace floe::cases
{
  class Progress : public Monitor
  {
  public:
    Progress(const Simulation &simulation, double end_time, double interval_seconds);

    void sample() override;

  private:
    using Clock = std::chrono::steady_clock;

    void print(Clock::time_point now);

    const Simulation &simulation_;
    double            end_time_, interval_seconds_;
    bool              started_ = false;
    Clock::time_point start_, last_;
    std::uint64_t     first_particle_steps_ = 0;
    DroppedParticles  lost_reported_;  ///< the lost particles last warned of
  };
} // namespace floe::cases
