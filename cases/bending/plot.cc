#include "cases/bending/plot.h"

#include <cstdio>
#include <cstdlib>
#include <string>

// FLOE_PYTHON3 (the interpreter, "" when none was found) and FLOE_PLOT_BENDING_SCRIPT come from
// cases/CMakeLists.txt, for this file only.
namespace floe::cases::bending
{
  namespace
  {
    /// @p text in single quotes for the shell, its own single quotes escaped.
    std::string
    quoted(const std::string &text)
    {
      std::string q = "'";
      for (const char c : text)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    }
  } // namespace

  bool
  plot_bending(const std::filesystem::path &folder)
  {
    const std::string python = FLOE_PYTHON3;
    if (python.empty())
      {
        std::fprintf(stderr, "floe: no bending.png: no python3 was found when floe was built\n");
        return false;
      }
    const std::string command = quoted(python) + " " + quoted(FLOE_PLOT_BENDING_SCRIPT) + " " + quoted(folder.string());
    const int status = std::system(command.c_str());
    if (status == 0)
      return true;
    std::fprintf(stderr, "floe: no bending.png: %s could not draw it (python3 with matplotlib needed)\n",
                 FLOE_PLOT_BENDING_SCRIPT);
    return false;
  }
} // namespace floe::cases::bending
