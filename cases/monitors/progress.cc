#include "cases/monitors/progress.h"

#include "cases/ice_sheet.h"

#include <cstdio>
#include <string>

namespace floe::cases
{
  Progress::Progress(const Simulation &simulation, const double end_time, const double interval_seconds)
    : simulation_(simulation)
    , end_time_(end_time)
    , interval_seconds_(interval_seconds)
  {}

  void
  Progress::sample()
  {
    const Clock::time_point now = Clock::now();
    if (!started_)
      {
        // The first step of this process: a restart counts its speed from here.
        started_ = true, start_ = last_ = now;
        first_particle_steps_ = simulation_.system->n_particle_steps();
      }
    if (std::chrono::duration<double>(now - last_).count() <= interval_seconds_)
      return;
    last_ = now;
    print(now);
  }

  void
  Progress::print(const Clock::time_point now)
  {
    const dem::System &system  = *simulation_.system;
    const double       seconds = std::chrono::duration<double>(now - start_).count();
    const double       n       = static_cast<double>(system.particles().size());
    const double       rate    = static_cast<double>(system.n_particle_steps() - first_particle_steps_) / seconds;
    // The inflow's refused bonds only where there are any: a sheet whose back has broken up.
    std::string refused =
      system.n_bonds_refused() > 0 ? ", inflow bonds refused " + std::to_string(system.n_bonds_refused()) : "";
    if (system.n_particles_left_out() > 0)
      refused += ", fed particles left out (place taken) " + std::to_string(system.n_particles_left_out());
    if (system.n_particles_replaced() > 0)
      refused += ", loose particles replaced by fed ones " + std::to_string(system.n_particles_replaced());
    const DroppedParticles dropped = dropped_particles(system);
    std::printf("t = %.4f s (%.1f %%), step %llu, %.3g particle-steps/s, broken bonds %zu, cleared %zu, lost %zu%s, "
                "about %.0f s left\n",
                system.time(), 100 * system.time() / end_time_, static_cast<unsigned long long>(system.n_steps()),
                rate, system.broken_bonds().size(), dropped.cleared_downstream + dropped.cleared_below, dropped.lost,
                refused.c_str(),
                (end_time_ - system.time()) / system.time_step() * n / rate);
    if (const std::string lost = lost_particles_warning(system, lost_reported_); !lost.empty())
      std::printf("%s\n", lost.c_str());
    std::fflush(stdout);
  }
} // namespace floe::cases
