// Scene::read: every topic declares its parameters, the scene file is read, the command line's
// overrides are applied, and every topic parses its values. deal.II's own messages for a bad
// file or value are cut to their one informative line.
#include "cases/parameters/scene_file.h"

#include "cases/parameters/coupling_topic.h"
#include "cases/parameters/entries.h"
#include "cases/parameters/scene_kind.h"
#include "cases/scene.h"
#include "dem/input_error.h"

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

    /// @p message, with where a parameter went if the message says it is not declared and it
    /// moved: an override names its whole path, a scene file's line only the key.
    std::string
    with_moves(std::string message)
    {
      if (message.find("declared") == std::string::npos)
        return message;
      for (const auto &[old_path, new_path] : moved_parameters)
        {
          const std::string key = std::string(old_path).substr(std::string(old_path).rfind('/') + 1);
          if (message.find(std::string("override '") + old_path) != std::string::npos ||
              message.find("<" + key + ">") != std::string::npos)
            message += std::string(" ('") + old_path + "' is now '" + new_path + "')";
        }
      return message;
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

    /// Sets "section/subsection/key=value" in @p prm.
    void
    apply_override(dealii::ParameterHandler &prm, const std::string &o)
    {
      const auto equal = o.find('=');
      if (equal == std::string::npos)
        throw dem::InputError("override '" + o + "' is not of the form section/key=value");
      const auto [sections, key] = split_path(o.substr(0, equal));
      for (const std::string &section : sections)
        prm.enter_subsection(section);
      try
        {
          prm.set(key, o.substr(equal + 1));
        }
      catch (const std::exception &e)
        {
          throw dem::InputError(with_moves("override '" + o + "': " + what_deal_ii_says(e)));
        }
      for (std::size_t depth = 0; depth < sections.size(); ++depth)
        prm.leave_subsection();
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
    try
      {
        if (!file.empty())
          prm.parse_input(file, "", skip_undeclared);
        for (const std::string &o : overrides)
          apply_override(prm, o);
      }
    catch (const dem::InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw dem::InputError(with_moves("scene '" + file + "': " + what_deal_ii_says(e)));
      }
  }

  Scene
  Scene::read(const std::string &file, const std::vector<std::string> &overrides, dealii::ParameterHandler &prm)
  {
    declare_scene_kind(prm);
    RunParameters::declare(prm);
    IceParameters::declare(prm);
    WaterParameters::declare(prm);
    StructureParameters::declare(prm);
    CouplingTopic::declare(prm);
    AnalysisParameters::declare(prm);
    read_scene_file(prm, file, overrides);
    require_scene_kind(prm, SceneKind::cone);
    Scene scene;
    scene.run.parse(prm);
    scene.ice.parse(prm);
    if (scene.run.end_drift > 0.0)
      {
        dem::require_positive("Ice/drift speed (with Run/end drift)", scene.ice.drift_speed, "m/s");
        scene.run.end_time = scene.run.end_drift / scene.ice.drift_speed;
        // scene.prm then says how long the run is, and a restart's --set of it cannot mislead.
        prm.enter_subsection("Run");
        prm.set("end time", default_text(scene.run.end_time));
        prm.leave_subsection();
      }
    scene.water.parse(prm);
    if (scene.water.current_follows_drift)
      scene.water.model.current_velocity = dem::Vec3(scene.ice.drift_speed, 0.0, 0.0);
    scene.structure.parse(prm);
    CouplingTopic::parse(prm, scene.coupling);
    scene.analysis.parse(prm);
    return scene;
  }
} // namespace floe::cases
