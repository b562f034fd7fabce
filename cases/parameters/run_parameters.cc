#include "cases/parameters/run_parameters.h"

#include "cases/parameters/entries.h"
#include "dem/input_error.h"

namespace floe::cases
{
  using dealii::Patterns::Double;
  using dealii::Patterns::Integer;

  void
  RunParameters::declare(dealii::ParameterHandler &prm)
  {
    const RunParameters d;
    prm.enter_subsection("Run");
    prm.declare_entry("end time", default_text(d.end_time), Double(0), "simulated time [s]");
    prm.declare_entry("end drift", default_text(d.end_drift), Double(0),
                      "[m]; > 0: the run ends when the ice has drifted this far (the end time follows from Ice/drift speed and its ramp)");
    prm.declare_entry("time step", default_text(d.time_step), Double(0),
                      "[s]; 0: the time step fraction of the stable bound (floe check prints the bound and its limits)");
    prm.declare_entry("time step fraction", default_text(d.time_step_fraction), Double(0, 1),
                      "the step as a fraction of the stable bound, where time step is 0 [-]");
    prm.declare_entry("frame interval", default_text(d.frame_interval), Double(0), "between VTK frames [s]");
    prm.declare_entry("force interval", default_text(d.force_interval), Double(0),
                      "between rows of forces.csv and response.csv [s]");
    prm.declare_entry("progress interval", default_text(d.progress_interval), Double(0),
                      "wall time between progress lines [s]");
    prm.declare_entry("checkpoint interval", default_text(d.checkpoint_interval), Double(0),
                      "simulated time between checkpoints [s]; 0: only when interrupted (SIGINT, SIGTERM)");
    prm.declare_entry("threads", std::to_string(d.threads), Integer(0, 1024), "0: all cores");
    prm.leave_subsection();
  }

  void
  RunParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Run");
    end_time            = prm.get_double("end time");
    end_drift           = prm.get_double("end drift");
    time_step           = prm.get_double("time step");
    time_step_fraction  = prm.get_double("time step fraction");
    frame_interval      = prm.get_double("frame interval");
    force_interval      = prm.get_double("force interval");
    progress_interval   = prm.get_double("progress interval");
    checkpoint_interval = prm.get_double("checkpoint interval");
    threads             = prm.get_integer("threads");
    prm.leave_subsection();
    dem::require_positive("Run/end time", end_time, "s");
    dem::require_in_range("Run/time step fraction", time_step_fraction, "", 0.0, dem::Bound::open, 1.0,
                          dem::Bound::closed);
    dem::require_positive("Run/frame interval", frame_interval, "s");
    dem::require_positive("Run/force interval", force_interval, "s");
  }
} // namespace floe::cases
