// DeclaredEntries: deal.II keeps its declarations in a private tree, so they are read back from
// the handler's own short .prm output (subsection / set / end lines).
#include "cases/parameters/declared_entries.h"

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cctype>
#include <limits>
#include <sstream>
#include <vector>

namespace floe::cases
{
  namespace
  {
    std::string
    lower_case(std::string text)
    {
      std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
      return text;
    }

    /// Levenshtein distance: the fewest insertions, deletions and substitutions from @p a to @p b.
    std::size_t
    edit_distance(const std::string &a, const std::string &b)
    {
      std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
      for (std::size_t j = 0; j <= b.size(); ++j)
        previous[j] = j;
      for (std::size_t i = 1; i <= a.size(); ++i)
        {
          current[0] = i;
          for (std::size_t j = 1; j <= b.size(); ++j)
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] != b[j - 1])});
          std::swap(previous, current);
        }
      return previous[b.size()];
    }

    std::string
    nearest(const std::set<std::string> &candidates, const std::string &path)
    {
      const std::string wanted = lower_case(path);
      std::string       best;
      std::size_t       best_distance = std::numeric_limits<std::size_t>::max();
      for (const std::string &candidate : candidates)
        if (const std::size_t d = edit_distance(wanted, lower_case(candidate)); d < best_distance)
          {
            best          = candidate;
            best_distance = d;
          }
      return best;
    }
  } // namespace

  DeclaredEntries::DeclaredEntries(const dealii::ParameterHandler &prm)
  {
    std::ostringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::ShortPRM);
    std::istringstream       lines(text.str());
    std::vector<std::string> sections;
    std::string              line;
    const auto               joined = [&sections](const std::string &last) {
      std::string path;
      for (const std::string &s : sections)
        path += s + "/";
      return path + last;
    };
    while (std::getline(lines, line))
      {
        line = trimmed(line);
        if (line.rfind("subsection ", 0) == 0)
          {
            sections_.insert(joined(trimmed(line.substr(11))));
            sections.push_back(trimmed(line.substr(11)));
          }
        else if (line == "end" && !sections.empty())
          sections.pop_back();
        else if (line.rfind("set ", 0) == 0)
          entries_.insert(joined(trimmed(line.substr(4, line.find('=') - 4))));
      }
  }

  bool
  DeclaredEntries::has_entry(const std::string &path) const
  {
    return entries_.count(path) > 0;
  }

  bool
  DeclaredEntries::has_section(const std::string &path) const
  {
    return sections_.count(path) > 0;
  }

  std::string
  DeclaredEntries::nearest_entry(const std::string &path) const
  {
    return nearest(entries_, path);
  }

  std::string
  DeclaredEntries::nearest_section(const std::string &path) const
  {
    return nearest(sections_, path);
  }

  std::string
  trimmed(const std::string &text)
  {
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos)
      return "";
    return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
  }

  std::string
  normalized_path(const std::string &path)
  {
    std::string result;
    std::size_t begin = 0;
    for (auto slash = path.find('/'); slash != std::string::npos; slash = path.find('/', begin))
      {
        result += trimmed(path.substr(begin, slash - begin)) + "/";
        begin = slash + 1;
      }
    return result + trimmed(path.substr(begin));
  }
} // namespace floe::cases
