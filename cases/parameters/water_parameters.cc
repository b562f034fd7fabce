#include "cases/parameters/water_parameters.h"

#include "cases/parameters/entries.h"
#include "dem/input_error.h"

#include <cmath>
#include <cstdlib>

namespace floe::cases
{
  using dealii::Patterns::Anything;
  using dealii::Patterns::Bool;
  using dealii::Patterns::Double;

  void
  WaterParameters::declare(dealii::ParameterHandler &prm)
  {
    const WaterParameters d;
    prm.enter_subsection("Water");
    prm.declare_entry("enabled", d.enabled ? "true" : "false", Bool(), "buoyancy and drag of the water");
    prm.declare_entry("current velocity", "drift", Anything(),
                      "the water's velocity along +x in the structure's frame [m/s], or drift: the ice's drift "
                      "speed (the water moves with the far-field ice; 0: still water)");
    prm.declare_entry("density", default_text(d.model.density), Double(0), "rho_w [kg/m^3]");
    prm.declare_entry("drag coefficient", default_text(d.model.drag_coefficient), Double(0), "C_d [-]");
    prm.declare_entry("rotational drag coefficient", default_text(d.model.rotational_drag_coefficient), Double(0),
                      "C_r [-]");
    prm.leave_subsection();
  }

  void
  WaterParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Water");
    enabled                           = prm.get_bool("enabled");
    const std::string current         = prm.get("current velocity");
    current_follows_drift             = current == "drift";
    if (!current_follows_drift)
      {
        char *end                   = nullptr;
        model.current_velocity.x() = std::strtod(current.c_str(), &end);
        if (end == current.c_str() || *end != '\0' || !std::isfinite(model.current_velocity.x()))
          throw dem::InputError("'Water/current velocity' = '" + current + "' is neither 'drift' nor a speed in m/s");
      }
    model.density                     = prm.get_double("density");
    model.drag_coefficient            = prm.get_double("drag coefficient");
    model.rotational_drag_coefficient = prm.get_double("rotational drag coefficient");
    prm.leave_subsection();
  }
} // namespace floe::cases
