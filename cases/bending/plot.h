#pragma once
// bending.png of a bending run's folder, drawn by plot_bending.py with the python3 found when the
// build was configured (FLOE_PYTHON, Debian's first, as floe report's). Without matplotlib the run
// says so in one line and goes on: the plot is a view of bending.csv and summary.json, not a
// result of its own.
#include <filesystem>

namespace floe::cases::bending
{
  /// Draws @p folder/bending.png from @p folder's bending.csv and summary.json; returns whether
  /// it did (when not, a line on stderr says why).
  bool plot_bending(const std::filesystem::path &folder);
} // namespace floe::cases::bending
