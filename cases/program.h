#pragma once
// Another program run from floe and waited for: the python3 scripts that draw the figures
// (floe report, a bending run's plot, a sweep's table) and a sweep's runs (floe itself).
#include <string>
#include <vector>

namespace floe::cases
{
  /// Runs @p arguments (the program's path first), what floe printed so far flushed before it,
  /// and waits for it, passing on to it a SIGINT or SIGTERM that floe receives meanwhile; returns
  /// its exit status, or 1 when it did not exit by itself. Throws std::runtime_error when it
  /// cannot be started.
  int run_program(std::vector<std::string> arguments);
} // namespace floe::cases
