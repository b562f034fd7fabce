#pragma once
// `floe check | run | calibrate` of a four-point bending scene (`scene = four-point bending`):
//   check      prints the test (beam, rollers, time step and its limits, the steps it may take)
//   run        one test into the output folder: scene.prm, bending.csv, summary.json, bending.png
//   calibrate  the bond strength (sigma_max = tau_max) that reaches --target-flexural-strength
//              within --tolerance (calibration.h): one run per subfolder run_NN, a line per run,
//              calibration.json with every run and the result
// A bending run has no checkpoint, so no restart: it takes seconds to minutes.
#include "cases/command_line.h"

namespace floe::cases::bending
{
  /// Runs @p c's command on its bending scene; returns the exit status: 0 done, 4 a calibration
  /// that did not converge. Throws dem::InputError for a bad scene or command.
  int run_bending_command(const CommandLine &c);
} // namespace floe::cases::bending
