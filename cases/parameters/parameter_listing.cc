// The listing is written from deal.II's JSON description of the declared entries (value, default,
// documentation and the pattern's description), since its .prm output leaves out the valid values.
#include "cases/parameters/parameter_listing.h"

#include "cases/bending/bending_parameters.h"
#include "cases/parameters/scene_file.h"
#include "cases/parameters/scene_kind.h"
#include "cases/scene.h"

#include <deal.II/base/parameter_handler.h>

#include <nlohmann/json.hpp>

#include <sstream>

namespace floe::cases
{
  namespace
  {
    constexpr std::size_t line_length = 100;

    /// @p text as "# " comment lines of at most line_length characters, indented by @p indent.
    void
    write_comment(std::ostream &out, const std::string &indent, const std::string &text)
    {
      std::istringstream words(text);
      std::string        word, line;
      while (words >> word)
        {
          if (!line.empty() && indent.size() + 2 + line.size() + 1 + word.size() > line_length)
            {
              out << indent << "# " << line << '\n';
              line.clear();
            }
          line += (line.empty() ? "" : " ") + word;
        }
      if (!line.empty())
        out << indent << "# " << line << '\n';
    }

    /// deal.II's "[Double 0...2 (inclusive)]" without its brackets.
    std::string
    without_brackets(std::string text)
    {
      if (text.size() >= 2 && text.front() == '[' && text.back() == ']')
        text = text.substr(1, text.size() - 2);
      while (!text.empty() && text.back() == ' ')
        text.pop_back();
      return text;
    }

    /// The entries of @p section (deal.II's JSON: an entry is an object holding "value"), then its
    /// subsections, each nested one indentation deeper.
    void
    write_section(std::ostream &out, const nlohmann::json &section, const std::string &indent)
    {
      for (const auto &[name, entry] : section.items())
        if (entry.contains("value"))
          {
            write_comment(out, indent, entry.at("documentation").get<std::string>());
            write_comment(out, indent,
                          "values: " + without_brackets(entry.at("pattern_description").get<std::string>()) +
                            "; default: " + entry.at("default_value").get<std::string>());
            out << indent << "set " << name << " = " << entry.at("value").get<std::string>() << "\n\n";
          }
      for (const auto &[name, subsection] : section.items())
        if (!subsection.contains("value"))
          {
            out << indent << "subsection " << name << '\n';
            write_section(out, subsection, indent + "  ");
            out << indent << "end\n\n";
          }
    }
  } // namespace

  void
  print_parameters(const std::string &file, const std::vector<std::string> &overrides, std::ostream &out)
  {
    dealii::ParameterHandler prm;
    const SceneKind kind = file.empty() ? SceneKind::cone : read_scene_kind(file, overrides);
    if (kind == SceneKind::four_point_bending)
      bending::BendingParameters::declare(prm);
    else
      Scene::declare(prm);
    read_scene_file(prm, file, overrides);
    std::ostringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::JSON);
    write_comment(out, "",
                  "The parameters of a " + to_string(kind) + " scene" +
                    (file.empty() ? std::string(", at their defaults") : ", with the values of " + file) +
                    ": each with what it is, the values it takes and its default. A scene file sets only "
                    "those it changes.");
    out << '\n';
    write_section(out, nlohmann::json::parse(json.str()), "");
  }
} // namespace floe::cases
