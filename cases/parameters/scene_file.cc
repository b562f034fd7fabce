// Scene::read: every topic declares its parameters, the scene file is read, the command line's
// overrides are applied, and every topic parses its values. deal.II's own messages for a bad
// file or value are cut to their one informative line.
#include "cases/parameters/scene_file.h"

#include "cases/parameters/coupling_topic.h"
#include "cases/parameters/declared_entries.h"
#include "cases/parameters/entries.h"
#include "cases/parameters/scene_kind.h"
#include "cases/scene.h"
#include "dem/input_error.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

namespace floe::cases
{
  namespace
  {
    /// The "Additional information" of a deal.II exception, on one line, without the stack.
    std::string
    what_deal_ii_says(const std::exception &e)
    {
      std::string text = e.what();
      const auto begin = text.find("Additional information:");
      if (begin != std::string::npos)
        text = text.substr(begin + 23);
      const auto end = text.find("Stacktrace:");
      if (end != std::string::npos)
        text = text.substr(0, end);
      // Join the lines, dropping deal.II's rules of dashes and the indentation.
      std::string        one_line, line;
      std::istringstream lines(text);
      while (std::getline(lines, line))
        {
          const auto first = line.find_first_not_of(" \t");
          if (first == std::string::npos || line.find_first_not_of('-', first) == std::string::npos)
            continue;
          one_line += (one_line.empty() ? "" : " ") + line.substr(first);
        }
      return one_line;
    }

    /// Parameters that moved to another section, as (old path, new path).
    const std::pair<const char *, const char *> moved_parameters[] = {
      {"Structure/steps per exchange", "Coupling/steps per exchange"}};

    /// Why @p path is not a parameter of @p declared, and the name the user likely meant: the
    /// first of its sections that does not exist, or the entry, with the nearest declared one.
    std::string
    not_declared(const std::string &path, const DeclaredEntries &declared)
    {
      for (const auto &[old_path, new_path] : moved_parameters)
        if (path == old_path)
          return "'" + path + "' is now '" + new_path + "'";
      for (auto slash = path.find('/'); slash != std::string::npos; slash = path.find('/', slash + 1))
        if (!declared.has_section(path.substr(0, slash)))
          return "there is no section '" + path.substr(0, slash) + "'; the nearest is '" +
                 declared.nearest_section(path.substr(0, slash)) + "'";
      return "'" + path + "' is not a parameter; the nearest is '" + declared.nearest_entry(path) + "'";
    }

    /// The subsections and the key of "section/subsection/key".
    std::pair<std::vector<std::string>, std::string>
    split_path(std::string path)
    {
      std::vector<std::string> sections;
      for (auto slash = path.find('/'); slash != std::string::npos; slash = path.find('/'))
        {
          sections.push_back(path.substr(0, slash));
          path = path.substr(slash + 1);
        }
      return {sections, path};
    }

    /// Sets "section/subsection/key=value" in @p prm; spaces around the parts are allowed, as in
    /// a .prm file.
    void
    apply_override(dealii::ParameterHandler &prm, const DeclaredEntries &declared, const std::string &o)
    {
      const auto equal = o.find('=');
      if (equal == std::string::npos)
        throw dem::InputError("override '" + o + "' is not of the form section/key=value");
      const std::string path = normalized_path(o.substr(0, equal));
      if (!declared.has_entry(path))
        throw dem::InputError("override '" + o + "': " + not_declared(path, declared));
      if (const std::string why = declared.refusal(path, trimmed(o.substr(equal + 1))); !why.empty())
        throw dem::InputError("override '" + o + "': " + why);
      const auto [sections, key] = split_path(path);
      for (const std::string &section : sections)
        prm.enter_subsection(section);
      try
        {
          prm.set(key, trimmed(o.substr(equal + 1)));
        }
      catch (const std::exception &e)
        {
          throw dem::InputError("override '" + o + "': " + what_deal_ii_says(e));
        }
      for (std::size_t depth = 0; depth < sections.size(); ++depth)
        prm.leave_subsection();
    }

    /// The logical lines of a .prm file as deal.II reads them: comments cut, a line ending in a
    /// backslash joined to the next without its leading spaces, blank lines dropped; with the
    /// number of each one's first line.
    std::vector<std::pair<int, std::string>>
    scene_lines(const std::string &file)
    {
      std::ifstream                            in(file);
      std::vector<std::pair<int, std::string>> lines;
      std::string                              line, logical;
      int                                      number = 0, first = 0;
      while (std::getline(in, line))
        {
          ++number;
          if (logical.empty())
            first = number;
          const auto hash = line.find('#');
          if (hash != std::string::npos && (hash == 0 || line[hash - 1] != '\\'))
            line.erase(hash);
          // A continued line's leading spaces go, as deal.II reads it.
          const std::string part = logical.empty() ? line : line.substr(std::min(line.size(), line.find_first_not_of(" \t")));
          if (!part.empty() && part.back() == '\\')
            {
              logical += part.substr(0, part.size() - 1);
              continue;
            }
          logical += part;
          if (logical.find_first_not_of(" \t\r") != std::string::npos)
            lines.emplace_back(first, logical);
          logical.clear();
        }
      return lines;
    }

    /// Refuses a scene that is missing, not a regular file, or sets nothing (an empty file would
    /// run every default).
    void
    require_scene_file(const std::string &file)
    {
      namespace fs = std::filesystem;
      if (!fs::exists(file))
        throw dem::InputError("scene '" + file + "' does not exist");
      if (!fs::is_regular_file(file))
        throw dem::InputError("scene '" + file + "' is " + (fs::is_directory(file) ? "a directory" : "not a file") +
                              ", not a scene file (.prm)");
      if (scene_lines(file).empty())
        throw dem::InputError("scene '" + file + "' sets no parameter; an empty scene would run every default");
    }

    /// The value of a "set key = value" line's @p rest (" key = value"), as deal.II reads it;
    /// empty without an '='.
    std::string
    set_value(const std::string &rest)
    {
      const auto equal = rest.find('=');
      return equal == std::string::npos ? "" : trimmed(rest.substr(equal + 1));
    }

    /// Refuses a subsection or an entry of @p file that @p declared does not hold, naming the line
    /// and the nearest declared name (deal.II's own message gives no suggestion), and a value the
    /// entry does not take, with the values it takes.
    void
    require_declared(const std::string &file, const DeclaredEntries &declared)
    {
      std::vector<std::string> sections; // "Ice", "Ice/Bonds", ...: those entered
      for (const auto &[number, text] : scene_lines(file))
        {
          std::istringstream words(text);
          std::string        word, rest;
          words >> word;
          std::getline(words, rest);
          const std::string prefix = sections.empty() ? "" : sections.back() + "/";
          std::string       unknown;
          if (word == "subsection")
            {
              sections.push_back(prefix + normalized_path(rest));
              if (!declared.has_section(sections.back()))
                unknown = sections.back() + "/";
            }
          else if (word == "end" && !sections.empty())
            sections.pop_back();
          const std::string where = "scene '" + file + "', line " + std::to_string(number) + ": ";
          if (word == "set")
            {
              const std::string path = prefix + normalized_path(rest.substr(0, rest.find('=')));
              if (!declared.has_entry(path))
                unknown = path;
              else if (const std::string why = declared.refusal(path, set_value(rest)); !why.empty())
                throw dem::InputError(where + why);
            }
          if (!unknown.empty())
            throw dem::InputError(where + not_declared(unknown, declared));
        }
    }

    // A sheet that does not drift, on a structure that does not move, in still water, would run to
    // its end time with nothing happening and say it was done.
    void
    require_something_moves(const Scene &scene)
    {
      const bool current = scene.water.enabled && scene.water.model.current_velocity.x() != 0.0;
      if (scene.ice.drift_speed == 0.0 && scene.structure.rigid_velocity == dem::Vec3::Zero() && !current)
        throw dem::InputError("parameter 'Ice/drift speed' = 0 m/s with the structure at rest (Structure/rigid "
                              "velocity = 0, 0, 0) and no current (Water/current velocity): nothing would move the "
                              "ice to the structure; give a drift speed > 0");
    }
  } // namespace

  std::string
  entry_text(const dealii::ParameterHandler &prm, const std::string &path)
  {
    const auto [sections, key] = split_path(path);
    return prm.get(sections, key);
  }

  void
  read_scene_file(dealii::ParameterHandler &prm, const std::string &file, const std::vector<std::string> &overrides,
                  const bool skip_undeclared)
  {
    const DeclaredEntries declared(prm);
    try
      {
        if (!file.empty())
          {
            require_scene_file(file);
            if (!skip_undeclared)
              require_declared(file, declared);
            prm.parse_input(file, "", skip_undeclared);
          }
        for (const std::string &o : overrides)
          apply_override(prm, declared, o);
      }
    catch (const dem::InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw dem::InputError("scene '" + file + "': " + what_deal_ii_says(e));
      }
  }

  void
  Scene::declare(dealii::ParameterHandler &prm)
  {
    declare_scene_kind(prm);
    RunParameters::declare(prm);
    IceParameters::declare(prm);
    WaterParameters::declare(prm);
    StructureParameters::declare(prm);
    CouplingTopic::declare(prm);
    AnalysisParameters::declare(prm);
  }

  Scene
  Scene::read(const std::string &file, const std::vector<std::string> &overrides, dealii::ParameterHandler &prm)
  {
    declare(prm);
    read_scene_file(prm, file, overrides);
    require_scene_kind(prm, SceneKind::cone);
    Scene scene;
    scene.run.parse(prm);
    scene.ice.parse(prm);
    if (scene.run.end_drift > 0.0)
      {
        dem::require_positive("Ice/drift speed (with Run/end drift)", scene.ice.drift_speed, "m/s");
        scene.run.end_time = scene.ice.drift().time_to_drift(scene.run.end_drift);
        // scene.prm then says how long the run is, and a restart's --set of it cannot mislead.
        prm.enter_subsection("Run");
        prm.set("end time", default_text(scene.run.end_time));
        prm.leave_subsection();
      }
    scene.water.parse(prm);
    if (scene.water.current_follows_drift)
      scene.water.model.current_velocity = dem::Vec3(scene.ice.drift_speed, 0.0, 0.0);
    scene.structure.parse(prm);
    scene.structure.model.water.density = scene.water.enabled ? scene.water.model.density : 0.0;
    CouplingTopic::parse(prm, scene.coupling);
    scene.analysis.parse(prm);
    require_something_moves(scene);
    return scene;
  }
} // namespace floe::cases
