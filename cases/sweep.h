#pragma once
// `floe sweep SCENE.prm --vary "section/key=v1,v2,..." [--vary ...] [--grid] [--reference K]
// [--set section/key=value ...] [-o DIR]`: a cost and accuracy study (cases.md section 4). The
// scene runs once per member (sweep_members.h), each as a child `floe run` into its own folder
// DIR/<member>, so that a run that fails or is interrupted is a folder of its own; then
// cases/report/floe_sweep.py writes the table (sweep.csv, sweep.json, sweep.md) and the plot
// (sweep.png) of every member's load statistics and ice-load frequency, as its summary.json has
// them, against the reference member's and the study's, beside its wall time and particle-steps.
// Every member's scene is read before the first run, so that a key the scene does not declare or
// a bad value stops the sweep before anything is written. A member whose folder holds a run that
// finished at the sweep's end time is not rerun, one with a checkpoint is continued (floe run
// --restart), one that became unstable is kept: a sweep that was interrupted goes on when it is
// given again.
#include "cases/command_line.h"

namespace floe::cases
{
  /// Runs the sweep that @p c asks for, then writes its table; returns the exit status: 0 when
  /// every member is done, else the status of the first that is not (2 an input error of its
  /// run, 3 unstable), or 128 + the signal as soon as a member is interrupted (the sweep stops
  /// there, without its table). Throws dem::InputError before any run for a malformed --vary, a
  /// member whose scene cannot be read, a --reference beyond the members, or a member folder
  /// holding a run past the sweep's end time.
  int run_sweep(const CommandLine &c);
} // namespace floe::cases
