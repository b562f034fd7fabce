#include "cases/bending/bending_command.h"

#include "cases/bending/bending_summary.h"
#include "cases/bending/calibration.h"
#include "cases/bending/plot.h"
#include "cases/json_file.h"
#include "cases/parameters/entries.h"
#include "dem/input_error.h"
#include "dem/output/time_series_writer.h"

#include <deal.II/base/parameter_handler.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace floe::cases::bending
{
  using nlohmann::ordered_json;

  namespace
  {
    /// The exit status of a calibration that did not converge.
    constexpr int not_converged = 4;

    const std::vector<std::string> csv_columns = {"t_s", "pin_displacement_m", "midspan_deflection_m", "pin_force_N",
                                                  "flexural_stress_Pa", "broken_bonds"};

    void
    print_plan(const FourPointBending &test, const BendingParameters &p)
    {
      const dem::System         &system = test.system();
      const dem::TimeStepLimits &l      = system.time_step_limits();
      const FourPointGeometry   &g      = test.geometry();
      const double max_steps = std::ceil(p.loading.max_pin_displacement / p.loading.pin_speed / system.time_step());
      std::printf("four-point bending: particles %zu, bonds %zu; span %.4g m, pins %.4g m apart, b %.4g m, h %.4g m\n",
                  system.particles().size(), system.bonds().size(), g.span, g.pin_spacing, g.width, g.height);
      std::printf("%s\n", l.describe(system.time_step()).c_str());
      std::printf("pins at %.4g m/s to %.4g m at most: up to %.0f steps; bond strength %.6g Pa, criterion %s\n",
                  p.loading.pin_speed, p.loading.max_pin_displacement, max_steps, p.beam.bonds.tensile_strength,
                  p.beam.bonds.absolute_normal_force ? "absolute" : "signed");
    }

    /// One test of the scene in @p file with @p overrides into @p folder; returns its summary.
    ordered_json
    run_into(const std::string &file, const std::vector<std::string> &overrides, const std::filesystem::path &folder)
    {
      dealii::ParameterHandler prm;
      const BendingParameters  p = BendingParameters::read(file, overrides, prm);
      const auto               start = std::chrono::steady_clock::now();
      FourPointBending         test(p);
      std::filesystem::create_directories(folder);
      prm.print_parameters((folder / "scene.prm").string(), dealii::ParameterHandler::PRM);
      dem::TimeSeriesWriter            csv((folder / "bending.csv").string(), csv_columns);
      const std::vector<BendingSample> curve = test.run([&csv](const BendingSample &s) {
        csv.write_row({s.time, s.pin_displacement, s.midspan_deflection, s.pin_force, s.flexural_stress,
                       static_cast<double>(s.broken_bonds)});
      });
      csv.flush();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const ordered_json summary = bending_summary(file, p, test, curve, wall);
      write_json(folder / "summary.json", summary);
      plot_bending(folder);
      return summary;
    }

    int
    check(const CommandLine &c)
    {
      dealii::ParameterHandler prm;
      const BendingParameters  p = BendingParameters::read(c.scene_file, c.overrides, prm);
      print_plan(FourPointBending(p), p);
      return 0;
    }

    int
    run(const CommandLine &c)
    {
      const ordered_json s = run_into(c.scene_file, c.overrides, c.output);
      const ordered_json &m = s.at("modulus");
      std::printf("done: %llu steps in %.1f s wall; peak flexural strength %.6g Pa at %.4g s (mid-span deflection "
                  "%.4g m), %zu bonds broken\napparent modulus %.4g Pa (input E %.4g Pa, ratio %.4f); output in %s\n",
                  s.at("steps").get<unsigned long long>(), s.at("wall_seconds").get<double>(),
                  s.at("peak_flexural_strength_Pa").get<double>(), s.at("peak_time_s").get<double>(),
                  s.at("peak_midspan_deflection_m").get<double>(), s.at("bonds_broken").get<std::size_t>(),
                  m.at("apparent_modulus_Pa").get<double>(), m.at("input_youngs_modulus_Pa").get<double>(),
                  m.at("ratio").get<double>(), c.output.c_str());
      return 0;
    }

    /// calibration.json: the target, every run (with its folder and wall time) and the result.
    ordered_json
    calibration_json(const CommandLine &c, const CalibrationTarget &target, const CalibrationResult &result,
                     const std::vector<ordered_json> &summaries)
    {
      ordered_json runs = ordered_json::array();
      for (std::size_t k = 0; k < result.runs.size(); ++k)
        runs.push_back({{"run", k + 1},
                        {"folder", summaries[k].value("folder", "")},
                        {"bond_strength_Pa", result.runs[k].bond_strength},
                        {"peak_flexural_strength_Pa", result.runs[k].flexural_strength},
                        {"relative_error", result.runs[k].relative_error},
                        {"wall_seconds", summaries[k].value("wall_seconds", 0.0)}});
      return {{"scene", c.scene_file},
              {"overrides", c.overrides},
              {"searched", "sigma_max = tau_max (Beam/Bonds/tensile strength = shear strength)"},
              {"method", "proportional guesses to bracket, then Illinois (modified regula falsi)"},
              {"target_flexural_strength_Pa", target.flexural_strength},
              {"tolerance", target.tolerance},
              {"runs", runs},
              {"result",
               {{"converged", result.converged},
                {"bond_strength_Pa", result.bond_strength},
                {"flexural_strength_Pa", result.flexural_strength},
                {"message", result.message}}}};
    }

    int
    calibrate(const CommandLine &c)
    {
      dealii::ParameterHandler prm;
      const BendingParameters  p = BendingParameters::read(c.scene_file, c.overrides, prm);
      const CalibrationTarget  target{c.target_flexural_strength, c.tolerance, p.beam.bonds.tensile_strength};
      target.check();
      std::vector<ordered_json> summaries;
      const auto                peak_strength = [&](const double bond_strength) {
        char name[16];
        std::snprintf(name, sizeof name, "run_%02zu", summaries.size() + 1);
        std::vector<std::string> overrides = c.overrides;
        overrides.push_back("Beam/Bonds/tensile strength=" + default_text(bond_strength));
        overrides.push_back("Beam/Bonds/shear strength=" + default_text(bond_strength));
        summaries.push_back(run_into(c.scene_file, overrides, std::filesystem::path(c.output) / name));
        summaries.back()["folder"] = name;
        const double sigma = summaries.back().at("peak_flexural_strength_Pa").get<double>();
        std::printf("%s: bond strength %.6g Pa -> peak flexural strength %.6g Pa, error %+.2f %%, %.1f s\n", name,
                    bond_strength, sigma, 100.0 * (sigma - target.flexural_strength) / target.flexural_strength,
                    summaries.back().at("wall_seconds").get<double>());
        std::fflush(stdout);
        return sigma;
      };
      const CalibrationResult result = calibrate_bond_strength(peak_strength, target);
      write_json(std::filesystem::path(c.output) / "calibration.json", calibration_json(c, target, result, summaries));
      std::printf("%s: bond strength %.6g Pa gives %.6g Pa (target %.6g Pa +- %.3g %%) after %zu runs; %s; output in "
                  "%s\n",
                  result.converged ? "calibrated" : "NOT calibrated", result.bond_strength, result.flexural_strength,
                  target.flexural_strength, 100.0 * target.tolerance, result.runs.size(), result.message.c_str(),
                  c.output.c_str());
      return result.converged ? 0 : not_converged;
    }
  } // namespace

  int
  run_bending_command(const CommandLine &c)
  {
    if (c.restart)
      throw dem::InputError("a four-point bending run has no checkpoint to restart from: run it again");
    if (c.command == "check")
      return check(c);
    return c.command == "calibrate" ? calibrate(c) : run(c);
  }
} // namespace floe::cases::bending
