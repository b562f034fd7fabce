#include "cases/bending/bending_parameters.h"

#include "cases/parameters/entries.h"
#include "cases/parameters/scene_file.h"
#include "cases/parameters/scene_kind.h"
#include "dem/input_error.h"
#include "dem/lattice.h"

#include <deal.II/base/parameter_handler.h>

namespace floe::cases::bending
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  namespace
  {
    /// Rows of bending.csv over the loading time when the scene gives no sample interval [-].
    constexpr double default_samples = 2000.0;

    void
    declare_beam(dealii::ParameterHandler &prm, const BeamParameters &d)
    {
      prm.enter_subsection("Beam");
      prm.declare_entry("length", default_text(d.length), Double(0), "extent of the particle centres along x [m]");
      prm.declare_entry("width", default_text(d.width), Double(0),
                        "extent of the particle centres along y [m]; the formulas' b is the width of sheet its "
                        "rows stand for, rows x d sqrt(3)/2");
      prm.declare_entry("particle diameter", default_text(d.particle_diameter), Double(0), "d [m]");
      prm.declare_entry("layers", std::to_string(d.n_layers), Integer(1, 100),
                        "HCP layers: h = d (1 + (layers - 1) sqrt(2/3)), the formulas' h");
      declare_material(prm, d.material);
      declare_interaction(prm, d.interaction);
      declare_contact_law(prm, d.contact_law);
      declare_bonds(prm, d.bonds);
      prm.leave_subsection();
    }

    void
    parse_beam(dealii::ParameterHandler &prm, BeamParameters &beam)
    {
      prm.enter_subsection("Beam");
      beam.length            = prm.get_double("length");
      beam.width             = prm.get_double("width");
      beam.particle_diameter = prm.get_double("particle diameter");
      beam.n_layers          = prm.get_integer("layers");
      parse_material(prm, "Beam", beam.material);
      parse_interaction(prm, beam.interaction);
      beam.contact_law = parse_contact_law(prm);
      parse_bonds(prm, "Beam", beam.material, beam.bonds);
      prm.leave_subsection();
    }

    void
    declare_loading(dealii::ParameterHandler &prm, const LoadingParameters &d)
    {
      prm.enter_subsection("Loading");
      prm.declare_entry("span", default_text(d.span), Double(0), "L, support axis to support axis [m]");
      prm.declare_entry("pin spacing", default_text(d.pin_spacing), Double(0),
                        "L_i, pin axis to pin axis, centred on the span [m]");
      prm.declare_entry("roller radius", default_text(d.roller_radius), Double(0),
                        "of the supports and the pins, steel cylinders across the beam [m]");
      prm.declare_entry("pin speed", default_text(d.pin_speed), Double(0), "of the pins, downwards [m/s]");
      prm.declare_entry("max pin displacement", default_text(d.max_pin_displacement), Double(0),
                        "the run ends when the pins have moved this far down [m]");
      prm.leave_subsection();
    }

    void
    parse_loading(dealii::ParameterHandler &prm, LoadingParameters &loading)
    {
      prm.enter_subsection("Loading");
      loading.span                 = prm.get_double("span");
      loading.pin_spacing          = prm.get_double("pin spacing");
      loading.roller_radius        = prm.get_double("roller radius");
      loading.pin_speed            = prm.get_double("pin speed");
      loading.max_pin_displacement = prm.get_double("max pin displacement");
      prm.leave_subsection();
    }

    void
    declare_run(dealii::ParameterHandler &prm, const TestRunParameters &d)
    {
      prm.enter_subsection("Run");
      prm.declare_entry("time step", default_text(d.time_step), Double(0), "[s]; 0 picks the recommended step");
      prm.declare_entry("local damping", default_text(d.local_damping), Double(0, 1),
                        "Cundall's local damping alpha [-], in [0, 1); 0: none, as in the cone runs (0.7 raises the "
                        "peak after the first broken bonds, cases/bending_cone_ice.prm)");
      prm.declare_entry("sample interval", default_text(d.sample_interval), Double(0),
                        "between rows of bending.csv [s]; 0: 1/2000 of max pin displacement / pin speed");
      prm.declare_entry("stop fraction", default_text(d.stop_fraction), Double(0, 1),
                        "after a bond broke, the run ends when the flexural stress falls below this fraction of "
                        "its peak [-]");
      prm.leave_subsection();
    }

    void
    parse_run(dealii::ParameterHandler &prm, TestRunParameters &run)
    {
      prm.enter_subsection("Run");
      run.time_step       = prm.get_double("time step");
      run.local_damping   = prm.get_double("local damping");
      run.sample_interval = prm.get_double("sample interval");
      run.stop_fraction   = prm.get_double("stop fraction");
      prm.leave_subsection();
    }
  } // namespace

  double
  TestRunParameters::interval(const LoadingParameters &loading) const
  {
    return sample_interval > 0.0 ? sample_interval
                                 : loading.max_pin_displacement / loading.pin_speed / default_samples;
  }

  void
  BendingParameters::declare(dealii::ParameterHandler &prm)
  {
    const BendingParameters d;
    declare_scene_kind(prm);
    declare_beam(prm, d.beam);
    declare_loading(prm, d.loading);
    declare_run(prm, d.run);
  }

  BendingParameters
  BendingParameters::read(const std::string &file, const std::vector<std::string> &overrides,
                          dealii::ParameterHandler &prm)
  {
    declare(prm);
    read_scene_file(prm, file, overrides);
    require_scene_kind(prm, SceneKind::four_point_bending);
    BendingParameters p;
    parse_beam(prm, p.beam);
    parse_loading(prm, p.loading);
    parse_run(prm, p.run);
    p.check();
    return p;
  }

  void
  BendingParameters::check() const
  {
    using dem::Bound;
    const double d = beam.particle_diameter;
    dem::require_positive("Beam/particle diameter", d, "m");
    dem::require_in_range("Beam/length (at least the particle diameter)", beam.length, "m", d, Bound::closed,
                          HUGE_VAL, Bound::open);
    dem::require_in_range("Beam/width (at least the particle diameter)", beam.width, "m", d, Bound::closed,
                          HUGE_VAL, Bound::open);
    dem::require_positive("Beam/Bonds/tensile strength", beam.bonds.tensile_strength, "Pa");
    dem::require_positive("Beam/Bonds/shear strength", beam.bonds.shear_strength, "Pa");
    dem::require_positive("Beam/Bonds/radius ratio", beam.bonds.radius_ratio, "");
    // The supports stand under the beam's end columns at most, the pins between them.
    dem::require_in_range("Loading/span (within Beam/length)", loading.span, "m", 0.0, Bound::open, beam.length,
                          Bound::closed);
    dem::require_in_range("Loading/pin spacing (within Loading/span)", loading.pin_spacing, "m", 0.0, Bound::open,
                          loading.span, Bound::open);
    dem::require_positive("Loading/roller radius", loading.roller_radius, "m");
    dem::require_positive("Loading/pin speed", loading.pin_speed, "m/s");
    dem::require_in_range("Loading/max pin displacement (below the beam's height)", loading.max_pin_displacement,
                          "m", 0.0, Bound::open, dem::hcp_sheet_thickness(d, beam.n_layers), Bound::open);
    dem::require_in_range("Run/local damping", run.local_damping, "", 0.0, Bound::closed, 1.0, Bound::open);
    dem::require_in_range("Run/stop fraction", run.stop_fraction, "", 0.0, Bound::open, 1.0, Bound::open);
  }
} // namespace floe::cases::bending
