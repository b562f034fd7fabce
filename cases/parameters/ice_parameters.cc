#include "cases/parameters/ice_parameters.h"

#include "cases/parameters/entries.h"
#include "dem/input_error.h"

#include <cmath>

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
    prm.declare_entry("lattice rows", "along drift", dealii::Patterns::Selection("along drift|across drift"),
                      "which way the HCP lattice's rows of touching spheres run: along the drift (and at +-60 "
                      "degrees to it) or across it (and at +-30 degrees to the drift); a straight crack can follow "
                      "a row");
    declare_material(prm, d.material);
    declare_interaction(prm, d.interaction);
    declare_contact_law(prm, d.contact_law);
    prm.declare_entry("drift speed", default_text(d.drift_speed), Double(0), "[m/s], along +x, after the ramp");
    prm.declare_entry("drift ramp time", default_text(d.drift_ramp_time), Double(0, 1000),
                      "the ice starts at rest and its speed rises to the drift speed over this time, as "
                      "(1 - cos(pi t / T)) / 2; 0: it drifts at full speed from t = 0 and meets the structure with "
                      "an impact, whose stress wave (about rho c v) can crack the sheet far from the structure [s]");
    prm.declare_entry("initial gap", default_text(d.initial_gap), Double(0),
                      "the clearance at t = 0 between the sheet's nearest sphere and the cone's surface [m]");
    prm.declare_entry("pusher depth", default_text(d.pusher_depth), Double(0),
                      "back strip driven at the drift speed [m]");
    prm.declare_entry("pusher", "clamped", dealii::Patterns::Selection("clamped|floating|plate"),
                      "how the pusher strip (and driven side strips) move: clamped, every component of the "
                      "velocity prescribed (the study's); floating, only the drift along x, heave, sway and spin "
                      "free, as the field's ice is held; plate, each particle pushed along x by a plate moving "
                      "with the drift, which pushes and never pulls (free ahead of it; heave, sway and spin free), "
                      "so that the strip does not hold the sheet's back square");
    prm.declare_entry("window length", default_text(d.window_length), Double(0),
                      "0: no inflow, the sheet is `length` long; > 0: the sheet is this long (`length` is not used) and "
                      "an inflow boundary feeds it at its back so that it stays this long, and rubble past the cone is "
                      "cleared [m]");
    prm.declare_entry("rubble clearance", default_text(d.rubble_clearance), Double(0),
                      "with a window: particles (rubble, and the sheet passing beside the cone) this far "
                      "downstream of the cone's back are cleared [m]");
    prm.declare_entry("channel width", default_text(d.channel_width), Double(0),
                      "with a window: 0, all the ice goes on to the rubble clearance; > 0 (at least the cone's top "
                      "diameter, at most the sheet's width), the ice farther than half this from the cone's axis, the "
                      "sheet passing beside the channel the cone cuts, is cleared as it passes the cone's back, and only "
                      "the channel goes on to the rubble clearance [m]");
    prm.declare_entry("side boundary", "free", dealii::Patterns::Selection("free|walls|driven"),
                      "the sheet's sides: free; walls (a basin's, with the ice's friction); driven (strips of the "
                      "side strip width prescribed at the drift speed)");
    prm.declare_entry("side strip width", default_text(d.side_strip_width), Double(0),
                      "width of each driven side strip [m]");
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
    lattice_rows      = prm.get("lattice rows") == "across drift" ? LatticeRows::across_drift : LatticeRows::along_drift;
    parse_material(prm, "Ice", material);
    parse_interaction(prm, interaction);
    contact_law  = parse_contact_law(prm);
    drift_speed  = prm.get_double("drift speed");
    drift_ramp_time = prm.get_double("drift ramp time");
    initial_gap  = prm.get_double("initial gap");
    pusher_depth = prm.get_double("pusher depth");
    const std::string pusher = prm.get("pusher");
    pusher_motion = pusher == "floating" ? dem::Motion::pushed : pusher == "plate" ? dem::Motion::plate : dem::Motion::prescribed;
    window_length = prm.get_double("window length");
    rubble_clearance = prm.get_double("rubble clearance");
    channel_width    = prm.get_double("channel width");
    const std::string sides = prm.get("side boundary");
    side_boundary    = sides == "walls" ? SideBoundary::walls : sides == "driven" ? SideBoundary::driven : SideBoundary::free;
    side_strip_width = prm.get_double("side strip width");
    parse_bonds(prm, "Ice", material, bonds);
    prm.leave_subsection();
    if (window_length > 0.0)
      dem::require_in_range("Ice/window length (0 for none)", window_length, "m", 4.0 * pusher_depth,
                            dem::Bound::closed, HUGE_VAL, dem::Bound::open);
    if (channel_width > 0.0 && window_length == 0.0)
      throw dem::InputError("parameter 'Ice/channel width' = " + default_text(channel_width) +
                            " m clears the ice beside a fed window's channel: it needs 'Ice/window length' > 0 "
                            "(or set it to 0)");
    // At least one period of the lattice along the drift: an inflow's batch is fed inside it.
    dem::require_in_range("Ice/pusher depth (at least the lattice's period along the drift)", pusher_depth, "m",
                          lattice_period(), dem::Bound::closed, 0.5 * sheet_length(), dem::Bound::closed);
    dem::require_in_range("Ice/side strip width", side_strip_width, "m", particle_diameter, dem::Bound::closed,
                          0.25 * width, dem::Bound::closed);
  }
} // namespace floe::cases
