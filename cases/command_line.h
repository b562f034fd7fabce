#pragma once
// The command line of `floe`:
//   floe run   SCENE.prm [--set section/key=value ...] [-o DIR]
//   floe run   --restart DIR [--set "Run/end time=T"]
//   floe check SCENE.prm [--set section/key=value ...]
#include <string>
#include <vector>

namespace floe::cases
{
  struct CommandLine
  {
    std::string              command;    ///< run | check
    std::string              scene_file; ///< for a restart: DIR/scene.prm
    std::string              output;     ///< the output folder (default out/<scene name>)
    std::vector<std::string> overrides;  ///< "section/key=value"
    bool                     restart = false; ///< continue the run in `output`
  };

  /// Throws dem::InputError with the usage for a command line that is not one of the above; a
  /// restart may override only Run/... values.
  CommandLine parse_command_line(int argc, char **argv);
} // namespace floe::cases
