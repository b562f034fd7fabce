#include "cases/command_line.h"

#include "dem/input_error.h"

#include <filesystem>

namespace floe::cases
{
  namespace
  {
    const std::string usage = "usage: floe run|check SCENE.prm [--set section/key=value ...] [-o DIR]"
                              " | floe run --restart DIR [--set \"Run/end time=T\"]"
                              " | floe calibrate SCENE.prm --target-flexural-strength SIGMA [--tolerance T]"
                              " [--set ...] [-o DIR]"
                              " | floe sweep SCENE.prm --vary \"section/key=v1,v2,...\" [--vary ...] [--grid]"
                              " [--reference K] [--set ...] [-o DIR]";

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
          if (k + 1 >= argc)
            throw dem::InputError("option '" + option + "' needs a value; " + usage);
          if (option == "--set")
            c.overrides.push_back(argv[++k]);
          else if (option == "-o" && !c.restart)
            c.output = argv[++k];
          else if (option == "--target-flexural-strength" && c.command == "calibrate")
            c.target_flexural_strength = number(option, argv[++k]);
          else if (option == "--tolerance" && c.command == "calibrate")
            c.tolerance = number(option, argv[++k]);
          else if (option == "--vary" && c.command == "sweep")
            c.varied.push_back(argv[++k]);
          else if (option == "--reference" && c.command == "sweep")
            c.reference = index(option, argv[++k]);
          else
            throw dem::InputError("unknown option '" + option + "'; " + usage);
        }
    }
  } // namespace

  CommandLine
  parse_command_line(int argc, char **argv)
  {
    if (argc < 3)
      throw dem::InputError(usage);
    CommandLine c;
    c.command    = argv[1];
    c.scene_file = argv[2];
    if (c.command != "run" && c.command != "check" && c.command != "calibrate" && c.command != "sweep")
      throw dem::InputError("unknown command '" + c.command + "'; " + usage);
    int first_option = 3;
    if (c.scene_file == "--restart")
      {
        if (argc < 4 || c.command != "run")
          throw dem::InputError(usage);
        c.restart    = true;
        c.output     = argv[3];
        c.scene_file = (std::filesystem::path(c.output) / "scene.prm").string();
        first_option = 4;
      }
    parse_options(argc, argv, first_option, c);
    for (const std::string &o : c.overrides)
      if (c.restart && o.rfind("Run/", 0) != 0)
        throw dem::InputError("override '" + o + "': a restart continues the run's own scene; only Run/... "
                              "(the end time, output intervals) may change");
    if (c.command == "sweep" && c.varied.empty())
      throw dem::InputError("floe sweep needs at least one --vary \"section/key=v1,v2,...\"; " + usage);
    if (c.output.empty())
      c.output = "out/" + std::filesystem::path(c.scene_file).stem().string() +
                 (c.command == "calibrate" ? "-calibration" : c.command == "sweep" ? "-sweep" : "");
    return c;
  }
} // namespace floe::cases
