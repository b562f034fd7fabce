#include "cases/monitors/run_summary.h"

#include "cases/ice_sheet.h"

#include <deal.II/base/config.h>

#include <cstdio>

namespace floe::cases
{
  using nlohmann::ordered_json;

  RunSummary::RunSummary(const Simulation &simulation, const RunClock &clock, std::string scene_file)
    : simulation_(simulation)
    , clock_(clock)
    , scene_file_(std::move(scene_file))
  {}

  void
  RunSummary::finish(ordered_json &summary)
  {
    const dem::System &system = *simulation_.system;
    const double       wall   = clock_.total_seconds();
    summary["scene"]           = scene_file_;
    summary["parameters_file"] = "scene.prm";
    summary["version"]         = std::string("floe ") + FLOE_VERSION + ", deal.II " + DEAL_II_PACKAGE_VERSION;
    summary["sign_convention"] = "force on the structure, global frame: +x the drift direction, +z up (a "
                                 "downward-breaking cone is pushed up: Fz > 0)";
    summary["moment_reference"] = "forces.csv: Mx_waterline, My_waterline and Mz about the cone's axis at the "
                                  "waterline; Mx_foundation and My_foundation about the axis at the foundation (the "
                                  "shaft's bottom)";
    summary["particles"]                 = system.particles().size();
    summary["bonds_initial"]             = system.n_bonds_initial();
    summary["bonds_broken"]              = system.broken_bonds().size();
    summary["particles_fed"]             = system.n_particles_added();
    summary["bonds_fed"]                 = system.n_bonds_added();
    summary["bonds_refused"]             = system.n_bonds_refused();
    summary["fed_particles_left_out"]    = system.n_particles_left_out();
    summary["loose_particles_replaced"]  = system.n_particles_replaced();
    summary["steps"]                     = system.n_steps();
    summary["particle_steps"]            = system.n_particle_steps();
    summary["dt"]                        = system.time_step();
    summary["simulated_time"]            = system.time();
    summary["wall_seconds"]              = wall;
    summary["particle_steps_per_second"] = static_cast<double>(system.n_particle_steps()) / wall;
    const DroppedParticles dropped       = dropped_particles(system);
    summary["particles_cleared"]         = {{"downstream", dropped.cleared_downstream}, {"below", dropped.cleared_below}};
    summary["lost_particles"]            = dropped.lost;
    summary["lost_by_face"] = {{"upstream", dropped.lost_upstream}, {"sides", dropped.lost_sides}, {"above", dropped.lost_above}};
    summary["energy"]                    = energy();
    summary["structure"]                 = structure();
    ordered_json split{{"dem", 0.0}, {"mapping", 0.0}, {"structure", 0.0}, {"output", 0.0}};
    for (const auto &[phase, seconds] : clock_.phase_seconds())
      split[phase] = seconds;
    summary["time_split_s"] = split;
  }

  ordered_json
  RunSummary::energy() const
  {
    const dem::Energy ice = simulation_.system->energy();
    ordered_json      e{{"ice_kinetic_J", ice.translational + ice.rotational},
                   {"ice_bond_strain_J", ice.bond},
                   {"ice_contact_J", ice.contact}};
    if (!simulation_.loop->flexible())
      return e;
    const coupling::InterfaceEnergy i = simulation_.loop->energy();
    e["work_by_ice_on_structure_dem_side_J"]       = i.work_by_ice_dem_side;
    e["work_by_ice_on_structure_structure_side_J"] = i.work_by_ice_structure_side;
    e["interface_work_mismatch_J"]                 = i.mismatch();
    e["structure_kinetic_J"]                       = i.structure_kinetic;
    e["structure_strain_J"]                        = i.structure_strain;
    e["structure_dissipated_J"]                    = i.structure_dissipated;
    e["balance"] = "work on the structure = its kinetic + strain energy + what damping dissipated; the mismatch is "
                   "the interface's lag of one exchange";
    return e;
  }

  ordered_json
  RunSummary::structure() const
  {
    const structure::Structure *s = simulation_.structure.get();
    if (!s)
      return {{"mode", "rigid"}, {"surface", "stl"}};
    const structure::StructureCost cost = s->cost();
    ordered_json exchange{{"kind", coupling::to_string(simulation_.loop->exchange())},
                          {"steps_per_exchange", simulation_.loop->steps_per_exchange()},
                          {"structure_substeps", simulation_.loop->structure_substeps()}};
    if (simulation_.loop->implicit())
      {
        const coupling::ImplicitIterations &i = simulation_.loop->iterations();
        exchange["windows"]                   = i.windows;
        exchange["iterations"]                = i.iterations;
        exchange["iterations_per_window"]     = i.windows ? static_cast<double>(i.iterations) / i.windows : 0.0;
        exchange["most_iterations_in_a_window"] = i.most_in_a_window;
        exchange["windows_not_converged"]     = i.not_converged;
        exchange["largest_residual"]          = i.largest_residual;
        exchange["meaning"] = "each window's DEM passes before its last (the run's particle-steps count the last "
                              "only); the residual is the surface's motion at the window's end, the structure's "
                              "answer less the DEM's guess, relative to its motion over the window";
      }
    return {{"mode", structure::to_string(s->mode())},
            {"exchange", exchange},
            {"fe_cells", s->n_fe_cells()},
            {"dofs", cost.dofs},
            {"fe_dofs", cost.fe_dofs},
            {"damping_ratios", s->damping_ratios()},
            {"assembly_s", cost.assembly},
            {"factorization_s", cost.factorization},
            {"modes_s", cost.modes},
            {"natural_frequencies_hz", s->natural_frequencies()},
            {"natural_frequencies_in_air_hz", s->natural_frequencies_in_air()}};
  }

  // The load analysis's statistics over its window, each with its uncertainty.
  void
  RunSummary::print_loads(const ordered_json &summary)
  {
    const ordered_json &forces = summary.at("forces");
    const ordered_json &window = summary.at("analysis").at("window");
    if (forces.is_null())
      {
        std::printf("force on the structure: the run ended before the analysis window opened (Analysis/start "
                    "time)\n");
        return;
      }
    const auto estimate = [&](const char *component, const char *statistic) {
      const ordered_json &e = forces.at(component).at(statistic);
      char                text[64];
      std::snprintf(text, sizeof text, "%.4g +- %.2g", e.at("value").get<double>(), e.at("uncertainty").get<double>());
      return std::string(text);
    };
    std::printf("force on the structure [N] from t = %.3g s: Fx max %s mean %s std %s; Fz max %s mean %s\n",
                window.at("start_s").get<double>(), estimate("Fx", "max").c_str(), estimate("Fx", "mean").c_str(),
                estimate("Fx", "std").c_str(), estimate("Fz", "max").c_str(), estimate("Fz", "mean").c_str());
    const ordered_json &spectra = summary.at("analysis").at("spectra");
    if (spectra.contains("Fx"))
      std::printf("dominant frequency of Fx %.3g Hz (resolution %.3g Hz)\n",
                  spectra.at("Fx").at("dominant_frequency_Hz").get<double>(),
                  spectra.at("resolution_Hz").get<double>());
  }

  void
  RunSummary::print(const ordered_json &summary, const std::string &status, const std::string &folder)
  {
    const auto number = [&](const ordered_json &j, const char *key) { return j.value(key, 0.0); };
    const auto count  = [&](const char *key) { return summary.value(key, std::size_t(0)); };
    const ordered_json cleared = summary.value("particles_cleared", ordered_json::object());
    std::printf("%s: %llu steps, %.4g s simulated in %.1f s wall (%.3g particle-steps/s); %zu bonds broken, %zu "
                "particles cleared downstream and %zu below, %zu lost; output in %s\n",
                status.c_str(), static_cast<unsigned long long>(count("steps")), number(summary, "simulated_time"),
                number(summary, "wall_seconds"), number(summary, "particle_steps_per_second"), count("bonds_broken"),
                cleared.value("downstream", std::size_t(0)), cleared.value("below", std::size_t(0)),
                count("lost_particles"), folder.c_str());
    print_loads(summary);
    const ordered_json &t = summary.at("time_split_s");
    std::printf("time [s]: DEM %.2f, mapping %.2f, structure %.2f, output %.2f, total %.2f\n", number(t, "dem"),
                number(t, "mapping"), number(t, "structure"), number(t, "output"), number(summary, "wall_seconds"));
    const ordered_json &e = summary.at("energy");
    if (!e.contains("structure_kinetic_J"))
      return;
    const ordered_json &exchange = summary.at("structure").at("exchange");
    if (exchange.contains("windows"))
      std::printf("implicit exchange: %llu windows, %.3g iterations a window (at most %u), %llu not converged "
                  "(largest residual %.3g)\n",
                  exchange.at("windows").get<unsigned long long>(), number(exchange, "iterations_per_window"),
                  exchange.at("most_iterations_in_a_window").get<unsigned>(),
                  exchange.at("windows_not_converged").get<unsigned long long>(), number(exchange, "largest_residual"));
    std::printf("energy [J]: work by the ice on the structure %.4g (DEM side) / %.4g (structure side), structure "
                "kinetic %.4g + strain %.4g, dissipated %.4g\n",
                number(e, "work_by_ice_on_structure_dem_side_J"),
                number(e, "work_by_ice_on_structure_structure_side_J"), number(e, "structure_kinetic_J"),
                number(e, "structure_strain_J"), number(e, "structure_dissipated_J"));
  }
} // namespace floe::cases
