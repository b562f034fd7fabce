#pragma once
// `floe report DIR [DIR ...] [-o DIR]`: the report of finished runs. For each run folder,
// report.md with its figures (PNG) beside summary.json; given several runs, one report across
// them (default folder: report/), with the statistics and the ice-load frequency against the
// drift speed beside the study's. The numbers come from each run's summary.json, which the run's
// own analysis wrote; the figures are drawn by cases/report/floe_report.py through matplotlib
// (python3-matplotlib from Debian, installed by the setup script).
namespace floe::cases
{
  /// Runs the report script on argv[0 .. argc) (the folders and options after "report");
  /// returns its exit status. Throws dem::InputError when no folder is given or one holds no
  /// summary.json.
  int write_reports(int argc, char **argv);
} // namespace floe::cases
