#include "cases/parameters/coupling_topic.h"

namespace floe::cases
{
  void
  CouplingTopic::declare(dealii::ParameterHandler &prm)
  {
    const coupling::CouplingParameters d;
    prm.enter_subsection("Coupling");
    prm.declare_entry("steps per exchange", std::to_string(d.steps_per_exchange),
                      dealii::Patterns::Integer(1, d.max_steps_per_exchange),
                      "DEM steps per structural step (elastic and modal): the structure advances once "
                      "per window of this many DEM steps, under the window's mean load");
    prm.declare_entry("refuse beyond stability bound", d.refuse_beyond_stability_bound ? "true" : "false",
                      dealii::Patterns::Bool(),
                      "whether a window beyond the explicit exchange's stability bound (printed by floe check) is "
                      "refused before the run; false runs it, and the run's interface energy checks stop it if "
                      "it grows");
    prm.leave_subsection();
  }

  void
  CouplingTopic::parse(dealii::ParameterHandler &prm, coupling::CouplingParameters &parameters)
  {
    prm.enter_subsection("Coupling");
    parameters.steps_per_exchange            = prm.get_integer("steps per exchange");
    parameters.refuse_beyond_stability_bound = prm.get_bool("refuse beyond stability bound");
    prm.leave_subsection();
    parameters.check();
  }
} // namespace floe::cases
