#pragma once
// The command line of `floe`:
//   floe run   SCENE.prm [--set section/key=value ...] [-o DIR] [--overwrite]
//   floe run   --restart DIR [--set "Run/end time=T"]
//   floe check SCENE.prm [--set section/key=value ...]
//   floe calibrate SCENE.prm --target-flexural-strength SIGMA [--tolerance T] [--set ...] [-o DIR]
//     (a four-point bending scene: the bond strength that gives the flexural strength SIGMA [Pa])
//   floe sweep SCENE.prm --vary "section/key=v1,v2,..." [--vary ...] [--grid] [--reference K]
//              [--set section/key=value ...] [-o DIR]
//     (the scene over the values, each run in its own folder, and their table: cases/sweep.h)
//   floe parameters [SCENE.prm] [--set ...]   (every parameter, documented: parameter_listing.h)
//   floe --help | floe --version
#include <cstddef>
#include <string>
#include <vector>

namespace floe::cases
{
  struct CommandLine
  {
    std::string              command;    ///< run | check | calibrate | sweep | parameters | help | version
    std::string              scene_file; ///< for a restart: DIR/scene.prm
    std::string              output;     ///< the output folder (default out/<scene name>)
    std::vector<std::string> overrides;  ///< "section/key=value"
    bool                     restart = false; ///< continue the run in `output`
    double                   target_flexural_strength = 0.0;  ///< calibrate: [Pa]
    double                   tolerance                = 0.02; ///< calibrate: relative [-]
    std::vector<std::string> varied;        ///< sweep: "section/key=v1,v2,...", one per --vary
    bool                     grid = false;  ///< sweep: every combination of the varied values
    std::size_t              reference = 0; ///< sweep: the member the others are compared with
    bool                     converge_modes = false; ///< check: the modes against a finer mesh
    bool                     overwrite = false; ///< run: clear an output folder of an earlier run
  };

  /// Throws dem::InputError with the usage for a command line that is not one of the above; a
  /// restart may override only Run/... values. The default output
  /// folder is out/<scene name> (calibrate: out/<scene name>-calibration; sweep:
  /// out/<scene name>-sweep). A sweep needs at least one --vary; the range of --reference is the
  /// sweep's to check (it knows its members).
  CommandLine parse_command_line(int argc, char **argv);

  /// What `floe --help` prints: every command, what it does and its options.
  std::string help_text();

  /// What `floe --version` prints: floe's version and deal.II's.
  std::string version_text();
} // namespace floe::cases
