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
    prm.leave_subsection();
  }

  void
  CouplingTopic::parse(dealii::ParameterHandler &prm, coupling::CouplingParameters &parameters)
  {
    prm.enter_subsection("Coupling");
    parameters.steps_per_exchange = prm.get_integer("steps per exchange");
    prm.leave_subsection();
    parameters.check();
  }
} // namespace floe::cases
