#include "cases/program.h"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <stdexcept>

extern char **environ;

namespace floe::cases
{
  namespace
  {
    /// The program running now, to which a stop signal is passed on; 0 when none.
    volatile std::sig_atomic_t running_child = 0;

    extern "C" void
    pass_on(const int signal)
    {
      if (running_child > 0)
        kill(running_child, signal);
    }

    /// While alive, SIGINT and SIGTERM sent to floe go to the program it waits for (a sweep's
    /// member writes its checkpoint and exits with 128 + the signal, which stops the sweep).
    class PassStopSignalsOn
    {
    public:
      explicit PassStopSignalsOn(const pid_t child)
      {
        struct sigaction action = {};
        action.sa_handler       = pass_on;
        sigemptyset(&action.sa_mask);
        sigaction(SIGINT, &action, &old_interrupt_);
        sigaction(SIGTERM, &action, &old_terminate_);
        running_child = child;
      }
      ~PassStopSignalsOn()
      {
        running_child = 0;
        sigaction(SIGINT, &old_interrupt_, nullptr);
        sigaction(SIGTERM, &old_terminate_, nullptr);
      }
      PassStopSignalsOn(const PassStopSignalsOn &)            = delete;
      PassStopSignalsOn &operator=(const PassStopSignalsOn &) = delete;

    private:
      struct sigaction old_interrupt_ = {}, old_terminate_ = {};
    };
  } // namespace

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
    const PassStopSignalsOn passing(pid);
    int                     status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
      continue;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  }
} // namespace floe::cases
