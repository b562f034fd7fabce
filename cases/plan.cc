#include "cases/plan.h"

#include "cases/monitors/load_analysis.h"

#include <cmath>
#include <cstdio>

namespace floe::cases
{
  namespace
  {
    /// The measured speed of the bonded sheet on one core (README), for the expected run time.
    constexpr double measured_particle_steps_per_second = 6.0e6;

    void
    print_structure(const Simulation &simulation)
    {
      const structure::Structure *s = simulation.structure.get();
      if (!s)
        return;
      std::printf("structure: %s, %zu FE cells", structure::to_string(s->mode()).c_str(), s->n_fe_cells());
      if (simulation.loop->flexible())
        {
          std::printf(", %zu degrees of freedom, exchange every %u DEM steps\nnatural frequencies [Hz]:",
                      s->cost().dofs, simulation.loop->steps_per_exchange());
          for (const double f : s->natural_frequencies())
            std::printf(" %.4g", f);
        }
      std::printf("\n");
    }

    /// When the load analysis's window opens, and a warning when the run ends before it does.
    void
    print_analysis(const Scene &scene)
    {
      double start = scene.analysis.start_time;
      if (start >= 0.0)
        std::printf("analysis window: from t = %.4g s", start);
      else
        {
          const double settling = settling_time(scene.analysis, scene.structure.model.cone, scene.ice.drift_speed);
          const double contact  = scene.ice.drift_speed > 0.0 ? scene.ice.initial_gap / scene.ice.drift_speed : 0.0;
          start                 = contact + settling;
          std::printf("analysis window: from the first contact (t = %.3g s or a little later: the initial gap over "
                      "the drift speed) plus %.3g s of settling",
                      contact, settling);
        }
      std::printf(" to the end, %.4g s\n", scene.run.end_time);
      if (start >= scene.run.end_time)
        std::printf("warning: the run ends before its analysis window opens; lengthen Run/end time or shorten "
                    "Analysis/settling time (or set Analysis/start time)\n");
    }
  } // namespace

  void
  print_plan(const Scene &scene, const Simulation &simulation)
  {
    const dem::System         &system = *simulation.system;
    const dem::TimeStepLimits &l      = system.time_step_limits();
    const double               steps  = std::ceil(scene.run.end_time / system.time_step());
    const double               n      = static_cast<double>(system.particles().size());
    std::printf("particles %zu, bonds %zu, structure triangles %zu\n", system.particles().size(),
                system.bonds().size(),
                simulation.wall().triangles().size());
    std::printf("time step %.4g s (limits: Rayleigh %.4g s, %s %.4g s, bond 2/omega %.4g s; bound %.4g s from the "
                "%s limit)\n",
                system.time_step(), l.rayleigh, l.contact_time_name.c_str(), l.contact, l.bond, l.bound,
                l.binding.c_str());
    print_structure(simulation);
    print_analysis(scene);
    std::printf("steps %.0f for %.4g s simulated, %.3g particle-steps; memory %.1f MB; about %.0f s at %.3g "
                "particle-steps/s per core\n",
                steps, scene.run.end_time, steps * n, system.memory_bytes() / 1e6,
                steps * n / measured_particle_steps_per_second, measured_particle_steps_per_second);
  }
} // namespace floe::cases
