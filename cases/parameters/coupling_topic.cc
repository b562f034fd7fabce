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
                      "DEM steps per exchange window (elastic and modal): the structure advances once per window "
                      "of this many DEM steps, under the window's mean load (implicit: 'structure substeps' times)");
    prm.declare_entry("refuse beyond stability bound", d.refuse_beyond_stability_bound ? "true" : "false",
                      dealii::Patterns::Bool(),
                      "whether a window beyond the explicit exchange's stability bound (printed by floe check) is "
                      "refused before the run; false runs it, and the run's interface energy checks stop it if "
                      "it grows");
    prm.declare_entry("exchange", coupling::to_string(d.exchange), dealii::Patterns::Selection("explicit|implicit"),
                      "explicit: each window exchanged once, the structure a window ahead under the last window's "
                      "load (within the stability bound floe check prints); implicit: each window repeated from its "
                      "start until the surface's motion at its end is the structure's answer to the window's own "
                      "load (two DEM passes a window or more; beyond the explicit bound, for a light or soft "
                      "structure or a long window)");
    prm.declare_entry("implicit tolerance", std::to_string(d.implicit_tolerance), dealii::Patterns::Double(0.0, 1.0),
                      "implicit: a window has converged when the structure's answer and the DEM's guess of the "
                      "surface's motion at its end (at each substep's end) differ by at most this share of the "
                      "motion over the window [-]");
    prm.declare_entry("implicit max iterations", std::to_string(d.implicit_max_iterations),
                      dealii::Patterns::Integer(1, d.max_iterations_limit),
                      "implicit: iterations of a window at most; a window not converged by then takes its best "
                      "guess and is counted in summary.json");
    prm.declare_entry("implicit initial relaxation", std::to_string(d.implicit_initial_relaxation),
                      dealii::Patterns::Double(0.0, 1.0),
                      "implicit: the relaxation of each window's first iteration, Aitken's initial factor in (0, 1] "
                      "(later ones follow from the residuals)");
    prm.declare_entry("structure substeps", std::to_string(d.structure_substeps),
                      dealii::Patterns::Integer(1, d.max_steps_per_exchange),
                      "implicit: structural steps per window, dividing 'steps per exchange': the structure advances "
                      "this many times across each window, each under the mean load of its own DEM steps, and the DEM "
                      "sees the surface move between their ends (waveform iteration: a long window with the "
                      "structure's and the load's time resolution of a short one; the bound floe check prints is on "
                      "the substep)");
    prm.leave_subsection();
  }

  void
  CouplingTopic::parse(dealii::ParameterHandler &prm, coupling::CouplingParameters &parameters)
  {
    prm.enter_subsection("Coupling");
    parameters.steps_per_exchange            = prm.get_integer("steps per exchange");
    parameters.refuse_beyond_stability_bound = prm.get_bool("refuse beyond stability bound");
    parameters.exchange                      = coupling::exchange_from_string(prm.get("exchange"));
    parameters.implicit_tolerance            = prm.get_double("implicit tolerance");
    parameters.implicit_max_iterations       = prm.get_integer("implicit max iterations");
    parameters.implicit_initial_relaxation   = prm.get_double("implicit initial relaxation");
    parameters.structure_substeps            = prm.get_integer("structure substeps");
    prm.leave_subsection();
    parameters.check();
  }
} // namespace floe::cases
