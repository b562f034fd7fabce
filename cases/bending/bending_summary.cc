#include "cases/bending/bending_summary.h"

#include <deal.II/base/config.h>

namespace floe::cases::bending
{
  using nlohmann::ordered_json;

  namespace
  {
    ordered_json
    geometry(const FourPointGeometry &g, const BendingParameters &p)
    {
      return {{"span_m", g.span},
              {"pin_spacing_m", g.pin_spacing},
              {"width_m", g.width},
              {"width_note", "b = rows x d sqrt(3)/2, the width of sheet the beam's HCP rows stand for"},
              {"height_m", g.height},
              {"particle_diameter_m", p.beam.particle_diameter},
              {"layers", p.beam.n_layers},
              {"roller_radius_m", p.loading.roller_radius}};
    }

    ordered_json
    inputs(const BendingParameters &p, const dem::System &system)
    {
      return {{"youngs_modulus_Pa", p.beam.material.youngs_modulus},
              {"poisson_ratio", p.beam.material.poisson_ratio},
              {"bond_tensile_strength_Pa", p.beam.bonds.tensile_strength},
              {"bond_shear_strength_Pa", p.beam.bonds.shear_strength},
              {"failure_criterion", p.beam.bonds.absolute_normal_force ? "absolute" : "signed"},
              {"pin_speed_m_per_s", p.loading.pin_speed},
              {"local_damping", p.run.local_damping},
              {"gravity", "off: the in-situ beam floats, its weight carried by the water"},
              {"dt_s", system.time_step()}};
    }

    ordered_json
    modulus(const ModulusFit &fit, const double input_modulus)
    {
      return {{"apparent_modulus_Pa", fit.modulus},
              {"input_youngs_modulus_Pa", input_modulus},
              {"ratio", fit.modulus / input_modulus},
              {"points", "where the rising curve first reaches these fractions of the peak flexural stress"},
              {"fraction_a", fit.fraction_a},
              {"fraction_b", fit.fraction_b},
              {"stress_a_Pa", fit.stress_a},
              {"stress_b_Pa", fit.stress_b},
              {"deflection_a_m", fit.deflection_a},
              {"deflection_b_m", fit.deflection_b}};
    }
  } // namespace

  ordered_json
  bending_summary(const std::string &scene_file, const BendingParameters &p, const FourPointBending &test,
                  const std::vector<BendingSample> &curve, const double wall_seconds)
  {
    const dem::System &system = test.system();
    const BendingPeak  peak   = find_peak(curve);
    const ModulusFit   fit    = two_point_modulus(curve, test.geometry(), modulus_fraction_a, modulus_fraction_b);
    ordered_json       s;
    s["scene"]           = scene_file;
    s["parameters_file"] = "scene.prm";
    s["version"]         = std::string("floe ") + FLOE_VERSION + ", deal.II " + DEAL_II_PACKAGE_VERSION;
    s["test"]            = "four-point bending (cases.md section 1)";
    s["formulas"] = "sigma_f = 3 F (L - L_i) / (2 b h^2); E = (3 L^2 - 4 c^2) / (12 h) (sigma_B - sigma_A) / "
                    "(delta_B - delta_A), c = (L - L_i) / 2";
    s["geometry"]                    = geometry(test.geometry(), p);
    s["inputs"]                      = inputs(p, system);
    s["peak_flexural_strength_Pa"]   = peak.stress;
    s["peak_time_s"]                 = peak.time;
    s["peak_midspan_deflection_m"]   = peak.deflection;
    s["peak_pin_force_N"]            = curve.empty() ? 0.0 : curve[peak.index].pin_force;
    s["first_break_flexural_stress_Pa"] = find_first_break(curve).stress;
    s["modulus"]                     = modulus(fit, p.beam.material.youngs_modulus);
    s["bond_strength_Pa"]            = p.beam.bonds.tensile_strength;
    s["particles"]                   = system.particles().size();
    s["bonds_initial"]               = system.n_bonds_initial();
    s["bonds_broken"]                = system.broken_bonds().size();
    s["steps"]                       = system.n_steps();
    s["simulated_time_s"]            = system.time();
    s["final_pin_displacement_m"]    = curve.empty() ? 0.0 : curve.back().pin_displacement;
    s["wall_seconds"]                = wall_seconds;
    return s;
  }
} // namespace floe::cases::bending
