#include "cases/parameters/ice_parameters.h"

#include "cases/parameters/entries.h"
#include "dem/input_error.h"

namespace floe::cases
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void
  IceParameters::declare(dealii::ParameterHandler &prm)
  {
    const IceParameters d;
    prm.enter_subsection("Ice");
    prm.declare_entry("width", default_text(d.width), Double(0), "across the drift (y) [m]");
    prm.declare_entry("length", default_text(d.length), Double(0), "along the drift (x) [m]");
    prm.declare_entry("particle diameter", default_text(d.particle_diameter), Double(0), "d [m]");
    prm.declare_entry("layers", std::to_string(d.n_layers), Integer(1, 100),
                      "HCP layers: 2 of 12.3 mm make 22.3 mm, near the study's 23 mm (cases.md 5)");
    declare_material(prm, d.material);
    declare_interaction(prm, d.interaction);
    declare_contact_law(prm, d.contact_law);
    prm.declare_entry("drift speed", default_text(d.drift_speed), Double(0), "[m/s], along +x");
    prm.declare_entry("initial gap", default_text(d.initial_gap), Double(0),
                      "sheet front to the structure's waterline [m]");
    prm.declare_entry("pusher depth", default_text(d.pusher_depth), Double(0),
                      "back strip driven at the drift speed [m]");
    declare_bonds(prm, d.bonds);
    prm.leave_subsection();
  }

  void
  IceParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Ice");
    width             = prm.get_double("width");
    length            = prm.get_double("length");
    particle_diameter = prm.get_double("particle diameter");
    n_layers          = prm.get_integer("layers");
    parse_material(prm, material);
    parse_interaction(prm, interaction);
    contact_law  = parse_contact_law(prm);
    drift_speed  = prm.get_double("drift speed");
    initial_gap  = prm.get_double("initial gap");
    pusher_depth = prm.get_double("pusher depth");
    parse_bonds(prm, material, bonds);
    prm.leave_subsection();
    dem::require_in_range("Ice/pusher depth", pusher_depth, "m", particle_diameter, dem::Bound::closed,
                          0.5 * length, dem::Bound::closed);
  }
} // namespace floe::cases
