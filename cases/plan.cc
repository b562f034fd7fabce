#include "cases/plan.h"

#include "cases/ice_sheet.h"
#include "cases/monitors/load_analysis.h"
#include "structure/structure_model.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace floe::cases
{
  namespace
  {
    /// The speed of the DEM on this machine with the run's threads is measured on a copy of the
    /// system, stepped for at least this long and this many steps.
    constexpr double       speed_probe_seconds = 0.3;
    constexpr std::size_t  speed_probe_steps   = 20;

    /// The particle-steps per second of @p system's DEM here and now (the structure not counted).
    double
    measured_speed(const dem::System &system)
    {
      using clock = std::chrono::steady_clock;
      dem::System       probe = system;
      const auto        start = clock::now();
      std::size_t       steps = 0;
      double            seconds = 0.0;
      while (steps < speed_probe_steps || seconds < speed_probe_seconds)
        {
          probe.step();
          ++steps;
          seconds = std::chrono::duration<double>(clock::now() - start).count();
        }
      return static_cast<double>(probe.particles().size()) * steps / seconds;
    }

    /// The wall time [s] of one step of @p simulation's flexible structure here and now, timed
    /// over a few steps under no load from its state, which is put back after (the plan is
    /// printed before a run starts, and the run goes on from that state); 0 for a rigid one.
    /// Only the structure's cost counters keep the probe's steps.
    double
    measured_structure_step(const Simulation &simulation)
    {
      using clock                = std::chrono::steady_clock;
      structure::Structure *s    = simulation.structure.get();
      if (!s || !simulation.loop->flexible())
        return 0.0;
      const std::vector<double>          state = s->state();
      const std::vector<Eigen::Vector3d> no_load(s->surface_vertices().size(), Eigen::Vector3d::Zero());
      const auto                         start = clock::now();
      std::size_t                        steps = 0;
      double                             seconds = 0.0;
      while (steps < 3 || (seconds < speed_probe_seconds && steps < speed_probe_steps))
        {
          s->advance(no_load);
          ++steps;
          seconds = std::chrono::duration<double>(clock::now() - start).count();
        }
      s->restore(state);
      return seconds / steps;
    }

    void
    print_structure(const Simulation &simulation, const structure::StructureParameters &p)
    {
      const structure::Structure *s = simulation.structure.get();
      if (!s)
        return;
      std::printf("structure: %s, %zu FE cells", structure::to_string(s->mode()).c_str(), s->n_fe_cells());
      if (simulation.loop->flexible())
        {
          const std::vector<double> in_water = s->natural_frequencies(), in_air = s->natural_frequencies_in_air();
          const structure::StructureCost cost = s->cost();
          if (s->mode() == structure::StructureMode::modal)
            std::printf(", %zu degrees of freedom, %zu modes kept", cost.fe_dofs, cost.dofs);
          else
            std::printf(", %zu degrees of freedom", cost.fe_dofs);
          std::printf(", exchange every %u DEM steps", simulation.loop->steps_per_exchange());
          if (simulation.loop->structure_substeps() > 1)
            std::printf(" in %u structural steps", simulation.loop->structure_substeps());
          std::printf("\nnatural frequencies [Hz]%s:", in_air == in_water ? "" : " in water");
          for (const double f : in_water)
            std::printf(" %.4g", f);
          if (in_air != in_water)
            {
              std::printf("; in air:");
              for (const double f : in_air)
                std::printf(" %.4g", f);
            }
          std::printf("\ndamping ratios of these modes [-] (%s):",
                      p.modal_damping_ratios.empty() ? "Rayleigh's, a M + b K" : "Structure/modal damping ratios");
          for (const double zeta : s->damping_ratios())
            std::printf(" %.3g", zeta);
          std::printf("\n%s", simulation.loop->describe().c_str());
        }
      std::printf("\n");
    }

    /// How many of the structure's natural frequencies are converged: each against the same mode
    /// of the structure meshed twice as finely (twice the cells around, half the cell length),
    /// in order, up to the first that differs by more than this [-].
    constexpr double mode_convergence_tolerance = 0.02;

    void
    print_mode_convergence(const structure::StructureParameters &p, const std::vector<double> &frequencies)
    {
      structure::StructureParameters finer = p;
      finer.cells_around *= 2;
      finer.cell_length /= 2.0;
      const std::vector<double> fine = structure::Structure::make(finer)->natural_frequencies();
      std::size_t converged = 0;
      while (converged < std::min(frequencies.size(), fine.size()) &&
             std::abs(frequencies[converged] / fine[converged] - 1.0) <= mode_convergence_tolerance)
        ++converged;
      std::printf("modes converged to %.0f %%: the first %zu of %zu agree, in order, with the mesh twice as fine round "
                  "the axis and along it (%u cells around, %.3g m long: ",
                  100.0 * mode_convergence_tolerance, converged, frequencies.size(), finer.cells_around,
                  finer.cell_length);
      for (std::size_t k = 0; k < fine.size(); ++k)
        std::printf("%s%.4g", k ? " " : "", fine[k]);
      std::printf(" Hz)\n");
    }

    /// How the sheet is held: its back (pusher strip or inflow boundary) and its sides.
    void
    print_ice_boundaries(const Scene &scene, const Simulation &simulation)
    {
      const IceParameters &ice = scene.ice;
      static const char *const sides[] = {"free", "the basin's walls", "driven strips"};
      std::printf("ice: %.4g m wide, %.4g m long; sides: %s", ice.width, ice.sheet_length(),
                  sides[static_cast<int>(ice.side_boundary)]);
      if (ice.side_boundary == SideBoundary::driven)
        std::printf(" of %.4g m", ice.side_strip_width);
      if (simulation.inflow)
        {
          const dem::InflowParameters &inflow = simulation.inflow->parameters();
          const dem::DomainBox domain = *ice_system_parameters(scene.run, ice, scene.structure.model.cone).domain;
          std::printf("; back: an inflow boundary feeding a row of %zu particles every %.4g s at the drift speed (the window stays "
                      "%.4g m long; particles past x = %.4g m, the rubble clearance downstream of the cone's back, are cleared",
                      inflow.batch.size(), inflow.period / inflow.drift.speed, ice.window_length, domain.upper.x());
          if (std::isfinite(domain.beside_upper_x))
            std::printf(", and beside the %.4g m channel, past x = %.4g m, the cone's back", ice.channel_width,
                        domain.beside_upper_x);
          std::printf(")");
        }
      else
        std::printf("; back: the pusher strip, %.4g m, drifting with the sheet", ice.pusher_depth);
      std::printf("\n");
    }

    /// The particle-steps a run will take, and the particles at its end.
    struct ParticleSteps
    {
      double total = 0.0; ///< over the run [-]
      double at_end = 0.0; ///< the particles at the end time [-]
      double fill_drift = 0.0; ///< D [m]; 0 without a fed window
    };

    /// The particles of t = 0 for every step, unless a window is fed at its back. Then the ice it
    /// feeds drifts on past the cone (beside it, and broken under it) until its front reaches the
    /// clearance line, so the count grows as the ice's length, n (L + min(d, D)) / L with L the
    /// window's length, d the drift and D the front's distance to the clearance line, summed over
    /// the steps of the drift schedule. Where the ice beside the channel is cleared at the cone's
    /// back, D_b from the front, only the channel's share c of the width grows past it:
    /// n (L + min(d, D_b) + c (min(d, D) - D_b)^+) / L. (Rubble and the channel the cone cuts
    /// change the count by a few percent, which this leaves out.)
    ParticleSteps
    expected_particle_steps(const Scene &scene, const Simulation &simulation, const double steps)
    {
      const dem::System &system = *simulation.system;
      const double       n      = static_cast<double>(system.particles().size());
      if (!simulation.inflow || n == 0.0 || scene.ice.window_length <= 0.0)
        return {steps * n, n, 0.0};
      double front = -HUGE_VAL;
      for (const dem::Vec3 &x : system.particles().position)
        front = std::max(front, x.x());
      const dem::DomainBox domain =
        *ice_system_parameters(scene.run, scene.ice, scene.structure.model.cone).domain;
      const double fill        = std::max(0.0, domain.upper.x() - front);
      const double beside_fill = std::clamp(domain.beside_upper_x - front, 0.0, fill);
      const double channel     = std::min(1.0, 2.0 * domain.channel_half_width / scene.ice.width);
      const dem::DriftSchedule drift = scene.ice.drift();
      const auto               count = [&](const double t) {
        const double d = std::min(drift.drift_at(t), fill);
        return n * (1.0 + (std::min(d, beside_fill) + channel * std::max(0.0, d - beside_fill)) / scene.ice.window_length);
      };
      constexpr int samples = 1000; // the midpoint rule over the run's time
      double        sum     = 0.0;
      for (int k = 0; k < samples; ++k)
        sum += count((k + 0.5) / samples * scene.run.end_time);
      return {steps * sum / samples, count(scene.run.end_time), fill};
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
          const dem::DriftSchedule drift = scene.ice.drift();
          // The gap is square to the cone's face: the ice on its axis closes it drifting gap / sin(angle).
          const structure::ConeGeometry &cone = scene.structure.model.cone;
          const double contact =
            drift.speed > 0.0
              ? drift.time_to_drift(scene.ice.initial_gap / std::sin(cone.cone_angle_degrees * M_PI / 180.0))
              : 0.0;
          const double settling = settling_time(scene.analysis, cone, drift, contact);
          start                 = contact + settling;
          std::printf("analysis window: from the first contact (t = %.3g s, when the ice has closed the initial "
                      "gap, at %.3g m/s) plus %.3g s of settling",
                      contact, drift.speed_at(contact), settling);
        }
      std::printf(" to the end, %.4g s\n", scene.run.end_time);
      if (start >= scene.run.end_time)
        std::printf("warning: the run ends before its analysis window opens; lengthen Run/end time or shorten "
                    "Analysis/settling time (or set Analysis/start time)\n");
    }
  } // namespace

  void
  print_plan(const Scene &scene, const Simulation &simulation, const bool converge_modes)
  {
    const dem::System         &system = *simulation.system;
    const dem::TimeStepLimits &l      = system.time_step_limits();
    const double               steps  = std::ceil(scene.run.end_time / system.time_step());
    const double               n      = static_cast<double>(system.particles().size());
    std::printf("particles %zu, bonds %zu, structure triangles %zu\n", system.particles().size(),
                system.bonds().size(),
                simulation.wall().triangles().size());
    std::printf("%s\n", l.describe(system.time_step()).c_str());
    print_ice_boundaries(scene, simulation);
    print_structure(simulation, scene.structure.model);
    if (converge_modes && simulation.loop->flexible())
      print_mode_convergence(scene.structure.model, simulation.structure->natural_frequencies());
    else if (converge_modes)
      std::printf("modes: none, the structure is rigid (Structure/mode)\n");
    print_analysis(scene);
    const double        speed = measured_speed(system);
    const ParticleSteps work  = expected_particle_steps(scene, simulation, steps);
    std::printf("steps %.0f for %.4g s simulated, %.3g particle-steps", steps, scene.run.end_time, work.total);
    if (work.fill_drift > 0.0)
      std::printf(" (the fed ice drifts %.3g m past the sheet's front to the clearance line: about %.0f particles "
                  "at the end)", work.fill_drift, work.at_end);
    std::printf("; memory %.1f MB; about %.0f s for the ice at %.3g particle-steps/s (measured here on %d threads "
                "with the particles of t = 0: %.0f s per simulated second)\n",
                system.memory_bytes() / 1e6, work.total / speed, speed,
                n >= dem::System::min_particles_for_threads ? omp_get_max_threads() : 1,
                n / system.time_step() / speed);
    if (const double step = measured_structure_step(simulation); step > 0.0)
      {
        const double structure_steps =
          std::ceil(steps / simulation.loop->steps_per_exchange()) * simulation.loop->structure_substeps();
        std::printf("and about %.0f s for the structure: %.0f steps of %.3g ms measured here (the mapping of loads "
                    "and motion not counted); about %.0f s in all\n",
                    structure_steps * step, structure_steps, 1e3 * step, work.total / speed + structure_steps * step);
        if (simulation.loop->implicit())
          std::printf("the implicit exchange runs each window twice or more (its iterations, then the last pass) "
                      "and the structure as often (the first guess, then each iteration): at least %.0f s in all, "
                      "about %.0f s at two iterations a window\n",
                      2.0 * (work.total / speed + structure_steps * step),
                      3.0 * (work.total / speed + structure_steps * step));
      }
  }
} // namespace floe::cases
