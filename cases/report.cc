#include "cases/report.h"

#include "cases/program.h"
#include "dem/input_error.h"

#include <filesystem>
#include <string>
#include <vector>

namespace floe::cases
{
  namespace
  {
    const std::string usage = "usage: floe report DIR [DIR ...] [-o DIR]";
  } // namespace

  int
  write_reports(const int argc, char **argv)
  {
    std::vector<std::string> arguments{FLOE_PYTHON, FLOE_REPORT_SCRIPT};
    int                      folders = 0;
    for (int k = 0; k < argc; ++k)
      {
        const std::string a = argv[k];
        arguments.push_back(a);
        if (a == "-o")
          {
            if (++k >= argc)
              throw dem::InputError("option '-o' needs a folder; " + usage);
            arguments.push_back(argv[k]);
            continue;
          }
        if (!std::filesystem::is_regular_file(std::filesystem::path(a) / "summary.json"))
          throw dem::InputError("'" + a + "' holds no summary.json: give the output folder of a finished run; " + usage);
        ++folders;
      }
    if (folders == 0)
      throw dem::InputError(usage);
    return run_program(std::move(arguments));
  }
} // namespace floe::cases
