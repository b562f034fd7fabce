#include "cases/bending/plot.h"

#include "cases/program.h"

#include <cstdio>
#include <stdexcept>

// FLOE_PYTHON and FLOE_PLOT_BENDING_SCRIPT come from cases/CMakeLists.txt.
namespace floe::cases::bending
{
  namespace
  {
    /// plot_bending.py's exit status without matplotlib.
    constexpr int no_matplotlib = 3;
  } // namespace

  bool
  plot_bending(const std::filesystem::path &folder)
  {
    int status = 1;
    try
      {
        status = run_program({FLOE_PYTHON, FLOE_PLOT_BENDING_SCRIPT, folder.string()});
      }
    catch (const std::runtime_error &)
      {}
    // Without matplotlib the script has said so in its one line.
    if (status != 0 && status != no_matplotlib)
      std::fprintf(stderr, "floe: no bending.png: %s could not draw it with %s (python3 with matplotlib needed)\n",
                   FLOE_PLOT_BENDING_SCRIPT, FLOE_PYTHON);
    return status == 0;
  }
} // namespace floe::cases::bending
