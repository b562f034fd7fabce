#include "cases/program.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <stdexcept>

extern char **environ;

namespace floe::cases
{
  int
  run_program(std::vector<std::string> arguments)
  {
    std::vector<char *> argv;
    for (std::string &a : arguments)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr); // what this program printed comes before what the other prints
    pid_t pid = 0;
    if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot start '" + arguments[0] + "'");
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  }
} // namespace floe::cases
