#pragma once
// Run control (section "Run"): how long, which step, how often each output is written, and on
// how many threads.
#include "dem/time_step.h"

#include <deal.II/base/parameter_handler.h>

namespace floe::cases
{
  struct RunParameters
  {
    double       end_time            = 0.5;  ///< simulated time [s]
    /// The ice's drift at which the run ends [m], so that runs at several drift speeds cover the
    /// same length of ice; 0: at end_time. Scene::read() turns it into end_time.
    double       end_drift           = 0.0;
    double       time_step           = 0.0;  ///< [s]; 0: the time step fraction of the stable bound
    double       time_step_fraction  = dem::default_step_fraction; ///< of the stable bound [-]
    double       frame_interval      = 0.02; ///< between VTK frames [s]
    double       force_interval      = 2e-4; ///< between rows of forces.csv and response.csv [s]
    double       progress_interval   = 10.0; ///< wall time between progress lines [s]
    double       checkpoint_interval = 0.1;  ///< simulated time between checkpoints [s]; 0: on interrupt only
    unsigned int threads             = 0;    ///< 0: all cores

    static void declare(dealii::ParameterHandler &prm);
    void        parse(dealii::ParameterHandler &prm);
  };
} // namespace floe::cases
