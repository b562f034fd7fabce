// The scene reader refuses what it does not understand, naming the file, the line and the name the
// user most likely meant; the command line takes a .prm file's spacing; `floe parameters` writes a
// scene that reads back to the defaults.
#include "cases/bending/bending_parameters.h"
#include "cases/command_line.h"
#include "cases/parameters/parameter_listing.h"
#include "cases/scene.h"
#include "dem/input_error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace floe;

namespace
{
  /// A file @p name in the test's temporary folder holding @p text.
  std::string
  scene_file(const std::string &name, const std::string &text)
  {
    const std::string file = testing::TempDir() + name;
    std::ofstream(file) << text;
    return file;
  }

  /// The message of the InputError that reading the cone scene @p file with @p overrides throws,
  /// or "" when it reads.
  std::string
  refusal(const std::string &file, const std::vector<std::string> &overrides = {})
  {
    try
      {
        dealii::ParameterHandler prm;
        cases::Scene::read(file, overrides, prm);
      }
    catch (const dem::InputError &e)
      {
        return e.what();
      }
    return "";
  }

  /// The command line of @p words (after "floe").
  cases::CommandLine
  command_line(std::vector<std::string> words)
  {
    words.insert(words.begin(), "floe");
    std::vector<char *> argv;
    for (std::string &w : words)
      argv.push_back(w.data());
    return cases::parse_command_line(static_cast<int>(argv.size()), argv.data());
  }
} // namespace

TEST(SceneReader, AMisspeltKeyOrSectionIsRefusedWithItsLineAndTheNearestName)
{
  // A misspelt key would otherwise run the default silently.
  const std::string key = refusal(scene_file("key.prm", "# drift\n\nsubsection Ice\n  set drift sped = 0.08\nend\n"));
  EXPECT_NE(key.find("key.prm', line 4: 'Ice/drift sped' is not a parameter; the nearest is 'Ice/drift speed'"),
            std::string::npos)
    << key;
  const std::string section = refusal(scene_file("section.prm", "subsection Icee\n  set drift speed = 0.08\nend\n"));
  EXPECT_NE(section.find("line 1: there is no section 'Icee'; the nearest is 'Ice'"), std::string::npos) << section;
  const std::string nested =
    refusal(scene_file("nested.prm", "subsection Ice\n  subsection Bond\n    set tensile strength = 1e5\n  end\nend\n"));
  EXPECT_NE(nested.find("line 2: there is no section 'Ice/Bond'; the nearest is 'Ice/Bonds'"), std::string::npos)
    << nested;
  // A line continued with a backslash is one line, numbered by its first; a comment is no key.
  const std::string continued =
    refusal(scene_file("continued.prm", "subsection Run\n  set end \\\n      tme = 1 # end time\nend\n"));
  EXPECT_NE(continued.find("line 2: 'Run/end tme' is not a parameter; the nearest is 'Run/end time'"),
            std::string::npos)
    << continued;
  // A parameter that moved says where to.
  EXPECT_NE(refusal(scene_file("moved.prm", "subsection Structure\n  set steps per exchange = 2\nend\n"))
              .find("'Structure/steps per exchange' is now 'Coupling/steps per exchange'"),
            std::string::npos);
  // The bending scene's reader is the same.
  try
    {
      dealii::ParameterHandler prm;
      cases::bending::BendingParameters::read(
        scene_file("beam.prm", "set scene = four-point bending\nsubsection Beam\n  set lenght = 4\nend\n"), {}, prm);
      FAIL() << "the misspelt beam entry was read";
    }
  catch (const dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("line 3: 'Beam/lenght' is not a parameter; the nearest is 'Beam/length'"),
                std::string::npos)
        << e.what();
    }
}

// A value outside the entry's values is refused in words, naming the entry and the values it
// takes, in a file (with its line) and on the command line, not in deal.II's pattern syntax.
TEST(SceneReader, AValueAnEntryDoesNotTakeIsRefusedWithTheValuesItTakes)
{
  const std::string number = refusal(scene_file("number.prm", "subsection Ice\n  set drift speed = abc\nend\n"));
  EXPECT_NE(number.find("number.prm', line 2: 'Ice/drift speed' = 'abc' is not valid: it takes a number >= 0"),
            std::string::npos)
    << number;
  const std::string choice = refusal(scene_file("choice.prm", "subsection Structure\n  set mode = flexible\nend\n"));
  EXPECT_NE(choice.find("'Structure/mode' = 'flexible' is not valid: it takes one of rigid, elastic, modal"),
            std::string::npos)
    << choice;
  const std::string integer = refusal("", {"Coupling/steps per exchange = 0"});
  EXPECT_NE(integer.find("'Coupling/steps per exchange' = '0' is not valid: it takes an integer in [1, 100000]"),
            std::string::npos)
    << integer;
  const std::string flag = refusal("", {"Structure/flooded=maybe"});
  EXPECT_NE(flag.find("'Structure/flooded' = 'maybe' is not valid: it takes true or false"), std::string::npos) << flag;
  for (const std::string &message : {number, choice, integer, flag})
    EXPECT_EQ(message.find("pattern"), std::string::npos) << message;
  EXPECT_EQ(refusal("", {"Ice/drift speed = 0.05", "Structure/mode = modal"}), ""); // valid values still read
}

TEST(SceneReader, AModulusBeyondAnySolidAndASceneWhereNothingMovesAreRefused)
{
  // A modulus of 1e300 Pa once reached the time step as 0 s and was reported as 'time_step'.
  const std::string stiff = refusal("", {"Ice/youngs modulus=1e300"});
  EXPECT_NE(stiff.find("'Ice/youngs modulus' = '1e300' is not valid: it takes a number in [0, 1e+15]"),
            std::string::npos)
    << stiff;
  EXPECT_NE(refusal("", {"Structure/density=1e9"}).find("'Structure/density'"), std::string::npos);
  const std::string still = refusal("", {"Ice/drift speed=0"});
  EXPECT_NE(still.find("'Ice/drift speed' = 0 m/s with the structure at rest"), std::string::npos) << still;
  // Something else moving the ice or the structure is a scene.
  EXPECT_EQ(refusal("", {"Ice/drift speed=0", "Structure/rigid velocity=-0.05, 0, 0"}), "");
  EXPECT_EQ(refusal("", {"Ice/drift speed=0", "Water/current velocity=0.1"}), "");
}

TEST(SceneReader, AnOverrideTakesAFilesSpacingAndNamesAWrongSection)
{
  dealii::ParameterHandler prm;
  const cases::Scene       spaced = cases::Scene::read("", {" Ice / drift speed = 0.05 "}, prm);
  EXPECT_DOUBLE_EQ(spaced.ice.drift_speed, 0.05);
  // The value is trimmed only at its ends: a path keeps its own spaces and slashes.
  dealii::ParameterHandler prm_with_file;
  cases::Scene::read("", {"Structure/stl file = meshes / a cone.stl "}, prm_with_file);
  prm_with_file.enter_subsection("Structure");
  EXPECT_EQ(prm_with_file.get("stl file"), "meshes / a cone.stl");
  prm_with_file.leave_subsection();
  const std::string section = refusal("", {"Icee/drift speed=0.05"});
  EXPECT_NE(section.find("override 'Icee/drift speed=0.05': there is no section 'Icee'; the nearest is 'Ice'"),
            std::string::npos)
    << section;
  const std::string key = refusal("", {"Ice/drift sped=0.05"});
  EXPECT_NE(key.find("'Ice/drift sped' is not a parameter; the nearest is 'Ice/drift speed'"), std::string::npos)
    << key;
  // A restart's override is recognised as Run/... with the spaces too.
  EXPECT_NO_THROW(command_line({"run", "--restart", "out/x", "--set", " Run / end time = 2"}));
}

TEST(SceneReader, ADirectoryAMissingOrAnEmptySceneIsRefusedNotRunWithTheDefaults)
{
  EXPECT_NE(refusal(testing::TempDir()).find("is a directory"), std::string::npos);
  EXPECT_NE(refusal(testing::TempDir() + "no-such-scene.prm").find("does not exist"), std::string::npos);
  EXPECT_NE(refusal(scene_file("empty.prm", "")).find("sets no parameter"), std::string::npos);
  EXPECT_NE(refusal(scene_file("comments.prm", "# only a comment\n\n")).find("sets no parameter"), std::string::npos);
}

TEST(SceneReader, TheParameterListingIsASceneOfEveryEntryThatReadsBackToItsValues)
{
  // The defaults: every entry listed with its values and default, and the listing a valid scene.
  std::ostringstream defaults;
  cases::print_parameters("", {}, defaults);
  const std::string listing = defaults.str();
  std::size_t       entries = 0, documented = 0;
  for (std::size_t at = listing.find("\nset "); at != std::string::npos; at = listing.find("\nset ", at + 1))
    ++entries;
  for (std::size_t at = listing.find("  set "); at != std::string::npos; at = listing.find("  set ", at + 1))
    ++entries;
  for (std::size_t at = listing.find("# values: "); at != std::string::npos; at = listing.find("# values: ", at + 1))
    ++documented;
  EXPECT_GT(entries, 50U);
  EXPECT_EQ(documented, entries);
  EXPECT_NE(listing.find("set drift speed = 0.1\n"), std::string::npos) << listing.substr(0, 2000);
  dealii::ParameterHandler prm;
  const cases::Scene       read_back = cases::Scene::read(scene_file("listing.prm", listing), {}, prm);
  dealii::ParameterHandler prm_defaults;
  const cases::Scene       by_default = cases::Scene::read("", {}, prm_defaults);
  EXPECT_EQ(read_back.ice.drift_speed, by_default.ice.drift_speed);
  EXPECT_EQ(read_back.ice.bonds.tensile_strength, by_default.ice.bonds.tensile_strength);
  EXPECT_EQ(read_back.run.end_time, by_default.run.end_time);

  // A scene's own values, and its kind's entries: the bending scene lists the beam.
  std::ostringstream beam;
  cases::print_parameters(FLOE_CASES_DIR "/bending_cone_ice.prm", {"Beam/layers=3"}, beam);
  EXPECT_NE(beam.str().find("set scene = four-point bending"), std::string::npos);
  EXPECT_NE(beam.str().find("set layers = 3\n"), std::string::npos);
  EXPECT_EQ(beam.str().find("subsection Ice"), std::string::npos);
}

TEST(CommandLine, HelpVersionAndParametersNeedNoSceneAndAStrayArgumentIsNamed)
{
  EXPECT_EQ(command_line({"--help"}).command, "help");
  EXPECT_EQ(command_line({"help"}).command, "help");
  EXPECT_EQ(command_line({"--version"}).command, "version");
  EXPECT_NE(cases::version_text().find("deal.II"), std::string::npos);
  for (const char *command : {"run", "check", "calibrate", "sweep", "report", "parameters", "--restart"})
    EXPECT_NE(cases::help_text().find(command), std::string::npos) << command;
  const cases::CommandLine listing = command_line({"parameters", "--set", "Ice/width=2"});
  EXPECT_EQ(listing.command, "parameters");
  EXPECT_EQ(listing.scene_file, "");
  EXPECT_EQ(listing.overrides, std::vector<std::string>{"Ice/width=2"});
  try
    {
      command_line({"run", "scene.prm", "extra"});
      FAIL() << "the stray argument was taken";
    }
  catch (const dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("unexpected argument 'extra'"), std::string::npos) << e.what();
    }
  EXPECT_THROW(command_line({"run"}), dem::InputError);
  // The modes' convergence is a check's option, not a run's.
  EXPECT_TRUE(command_line({"check", "scene.prm", "--modes"}).converge_modes);
  EXPECT_FALSE(command_line({"check", "scene.prm"}).converge_modes);
  try
    {
      command_line({"run", "scene.prm", "--modes"});
      FAIL() << "floe run took --modes";
    }
  catch (const dem::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find("option '--modes' is for floe check, not floe run"), std::string::npos)
        << e.what();
    }
}
