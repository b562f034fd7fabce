#include "cases/command_line.h"

#include "cases/parameters/declared_entries.h"
#include "dem/input_error.h"

#include <deal.II/base/config.h>

#include <filesystem>

namespace floe::cases
{
  namespace
  {
    const std::string usage = "usage: floe run|check SCENE.prm [--set section/key=value ...] [-o DIR] (run: [--overwrite];"
                              " check: [--modes])"
                              " | floe run --restart DIR [--set \"Run/end time=T\"]"
                              " | floe calibrate SCENE.prm --target-flexural-strength SIGMA [--tolerance T]"
                              " [--set ...] [-o DIR]"
                              " | floe sweep SCENE.prm --vary \"section/key=v1,v2,...\" [--vary ...] [--grid]"
                              " [--reference K] [--set ...] [-o DIR]"
                              " | floe report DIR [DIR ...] | floe parameters [SCENE.prm] [--set ...]";

    /// The number after @p option.
    double
    number(const std::string &option, const std::string &text)
    {
      std::size_t end = 0;
      try
        {
          const double x = std::stod(text, &end);
          if (end == text.size())
            return x;
        }
      catch (const std::exception &)
        {}
      throw dem::InputError("option '" + option + "' = '" + text + "' is not a number; " + usage);
    }

    /// The member's index after @p option: a whole number, 0 or more.
    std::size_t
    index(const std::string &option, const std::string &text)
    {
      constexpr std::size_t max_digits = 9; // far more members than a sweep runs
      if (!text.empty() && text.size() <= max_digits && text.find_first_not_of("0123456789") == std::string::npos)
        return std::stoul(text);
      throw dem::InputError("option '" + option + "' = '" + text + "' is not a member's index (0, 1, 2, ...); " +
                            usage);
    }

    /// Whether @p option, which takes a value, belongs to @p c's command.
    bool
    takes_value(const std::string &option, const CommandLine &c)
    {
      return option == "--set" || (option == "-o" && !c.restart && c.command != "parameters") ||
             (c.command == "calibrate" && (option == "--target-flexural-strength" || option == "--tolerance")) ||
             (c.command == "sweep" && (option == "--vary" || option == "--reference"));
    }

    /// The options after the scene (or the restart's folder), from argv[@p first].
    void
    parse_options(int argc, char **argv, const int first, CommandLine &c)
    {
      for (int k = first; k < argc; ++k)
        {
          const std::string option = argv[k];
          if (option == "--grid" && c.command == "sweep")
            {
              c.grid = true;
              continue;
            }
          if (option == "--modes" && c.command == "check")
            {
              c.converge_modes = true;
              continue;
            }
          if (option == "--overwrite" && c.command == "run" && !c.restart)
            {
              c.overwrite = true;
              continue;
            }
          if (option == "--modes" || option == "--grid" || option == "--overwrite")
            throw dem::InputError("option '" + option + "' is for " +
                                  (option == "--modes" ? "floe check" : option == "--grid" ? "floe sweep" : "a new floe run") +
                                  ", not floe " + c.command + (c.restart ? " --restart" : "") + "; " + usage);
          if (!takes_value(option, c))
            throw dem::InputError((option.rfind('-', 0) == 0 ? "unknown option '" + option + "'"
                                                             : "unexpected argument '" + option + "' (one scene at a time)") +
                                  " for floe " + c.command + "; " + usage);
          if (k + 1 >= argc)
            throw dem::InputError("option '" + option + "' needs a value; " + usage);
          const std::string value = argv[++k];
          if (option == "--set")
            c.overrides.push_back(value);
          else if (option == "-o")
            c.output = value;
          else if (option == "--target-flexural-strength")
            c.target_flexural_strength = number(option, value);
          else if (option == "--tolerance")
            c.tolerance = number(option, value);
          else if (option == "--vary")
            c.varied.push_back(value);
          else
            c.reference = index(option, value);
        }
    }
  } // namespace

  CommandLine
  parse_command_line(int argc, char **argv)
  {
    CommandLine c;
    c.command = argc >= 2 ? argv[1] : "";
    if (c.command == "--help" || c.command == "-h" || c.command == "help" || c.command == "--version" ||
        c.command == "version")
      {
        c.command = c.command.find("version") != std::string::npos ? "version" : "help";
        return c;
      }
    if (c.command != "run" && c.command != "check" && c.command != "calibrate" && c.command != "sweep" &&
        c.command != "parameters")
      throw dem::InputError((c.command.empty() ? "no command" : "unknown command '" + c.command + "'") + "; " +
                            usage + "; floe --help says more");
    int first_option = 2;
    if (argc > 2 && (c.command != "parameters" || argv[2][0] != '-'))
      c.scene_file = argv[first_option++];
    else if (c.command != "parameters")
      throw dem::InputError("floe " + c.command + " needs a scene; " + usage);
    if (c.scene_file == "--restart")
      {
        if (argc < 4 || c.command != "run")
          throw dem::InputError(usage);
        c.restart    = true;
        c.output     = argv[3];
        c.scene_file = (std::filesystem::path(c.output) / "scene.prm").string();
        first_option = 4;
      }
    if (c.command == "parameters")
      {
        parse_options(argc, argv, first_option, c);
        return c;
      }
    parse_options(argc, argv, first_option, c);
    for (const std::string &o : c.overrides)
      if (c.restart && normalized_path(o).rfind("Run/", 0) != 0)
        throw dem::InputError("override '" + o + "': a restart continues the run's own scene; only Run/... "
                              "(the end time, output intervals) may change");
    if (c.command == "sweep" && c.varied.empty())
      throw dem::InputError("floe sweep needs at least one --vary \"section/key=v1,v2,...\"; " + usage);
    if (c.output.empty())
      c.output = "out/" + std::filesystem::path(c.scene_file).stem().string() +
                 (c.command == "calibrate" ? "-calibration" : c.command == "sweep" ? "-sweep" : "");
    return c;
  }

  std::string
  help_text()
  {
    return "floe: level ice, a sheet of bonded spheres, drifting against a cone on a shaft (rigid, elastic\n"
           "or modal), and the four-point bending test that calibrates the ice's bond strength.\n"
           "\n"
           "  floe run SCENE.prm [--set section/key=value ...] [-o DIR] [--overwrite]\n"
           "      runs the scene into DIR (default out/<scene name>): forces, summary.json, report.md,\n"
           "      VTK for ParaView, checkpoints. SIGINT or SIGTERM writes a checkpoint and stops.\n"
           "      A DIR holding an earlier run is refused; --overwrite clears it first.\n"
           "  floe run --restart DIR [--set \"Run/end time=T\"]\n"
           "      continues the run in DIR from its checkpoint (only Run/... may change)\n"
           "  floe check SCENE.prm [--modes] [--set ...]\n"
           "      reads the scene and prints what it would build, its time step and expected run time;\n"
           "      --modes: also how many of a flexible structure's natural frequencies are converged, against\n"
           "      the structure meshed twice as finely (minutes on a fine mesh)\n"
           "  floe calibrate SCENE.prm --target-flexural-strength SIGMA [--tolerance T] [--set ...] [-o DIR]\n"
           "      a four-point bending scene: the bond strength that gives the flexural strength SIGMA [Pa]\n"
           "  floe sweep SCENE.prm --vary \"section/key=v1,v2,...\" [--vary ...] [--grid] [--reference K]\n"
           "             [--set ...] [-o DIR]\n"
           "      runs the scene over the values, each into its own folder, and tabulates their results\n"
           "  floe report DIR [DIR ...] [-o DIR]\n"
           "      writes report.md and the figures of finished runs again\n"
           "  floe parameters [SCENE.prm] [--set ...]\n"
           "      prints every parameter of the scene's kind with its documentation, valid values,\n"
           "      default and the scene's value: a .prm file to start a scene from\n"
           "  floe --help | floe --version\n"
           "\n"
           "--set takes a parameter's path as a scene file nests it, spaces allowed: --set \"Ice/drift speed = 0.2\".\n"
           "Exit status: 0 done; 1 an error of the program or the machine; 2 an input error (nothing\n"
           "written); 3 the run became unstable (what it wrote is kept); 4 a calibration that did not\n"
           "converge; 128 + the signal when interrupted (a checkpoint written).\n";
  }

  std::string
  version_text()
  {
    return std::string("floe ") + FLOE_VERSION + ", deal.II " + DEAL_II_PACKAGE_VERSION;
  }
} // namespace floe::cases
