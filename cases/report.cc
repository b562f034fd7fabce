#include "cases/report.h"

#include "dem/input_error.h"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <string>
#include <vector>

extern char **environ;

namespace floe::cases
{
  namespace
  {
    const std::string usage = "usage: floe report DIR [DIR ...] [-o DIR]";

    /// Runs @p arguments (the program first) and waits for it; its exit status, or 1.
    int
    run_program(std::vector<std::string> arguments)
    {
      std::vector<char *> argv;
      for (std::string &a : arguments)
        argv.push_back(a.data());
      argv.push_back(nullptr);
      pid_t pid = 0;
      if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
        throw std::runtime_error("cannot start '" + arguments[0] + "' for the report");
      int status = 0;
      waitpid(pid, &status, 0);
      return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    }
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
