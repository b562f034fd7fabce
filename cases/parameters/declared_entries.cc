// DeclaredEntries: deal.II keeps its declarations in a private tree, so they are read back from
// the handler's own JSON output (an entry is an object holding "value", with its
// "pattern_description"; a section is any other object).
#include "cases/parameters/declared_entries.h"

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/patterns.h>

#include <nlohmann/json.hpp>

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

    /// The name of a section (a set's element) or of an entry (a map's key).
    const std::string &name_of(const std::string &section) { return section; }
    const std::string &name_of(const std::pair<const std::string, std::string> &entry) { return entry.first; }

    template <typename Names>
    std::string
    nearest(const Names &candidates, const std::string &path)
    {
      const std::string wanted = lower_case(path);
      std::string       best;
      std::size_t       best_distance = std::numeric_limits<std::size_t>::max();
      for (const auto &candidate : candidates)
        if (const std::size_t d = edit_distance(wanted, lower_case(name_of(candidate))); d < best_distance)
          {
            best          = name_of(candidate);
            best_distance = d;
          }
      return best;
    }
  } // namespace

  DeclaredEntries::DeclaredEntries(const dealii::ParameterHandler &prm)
  {
    std::ostringstream text;
    prm.print_parameters(text, dealii::ParameterHandler::JSON);
    const auto walk = [this](const auto &self, const nlohmann::json &section, const std::string &prefix) -> void {
      for (const auto &[name, item] : section.items())
        if (item.contains("value"))
          patterns_[prefix + name] = item.at("pattern_description").template get<std::string>();
        else
          {
            sections_.insert(prefix + name);
            self(self, item, prefix + name + "/");
          }
    };
    walk(walk, nlohmann::json::parse(text.str()), "");
  }

  std::string
  DeclaredEntries::refusal(const std::string &path, const std::string &value) const
  {
    const std::string &description = patterns_.at(path);
    if (dealii::Patterns::pattern_factory(description)->match(value))
      return "";
    return "'" + path + "' = '" + value + "' is not valid: it takes " + pattern_in_words(description);
  }

  std::string
  pattern_in_words(const std::string &description)
  {
    std::string text = trimmed(description);
    if (text.size() >= 2 && text.front() == '[' && text.back() == ']')
      text = trimmed(text.substr(1, text.size() - 2));
    const auto word_end = text.find(' ');
    const std::string kind = text.substr(0, word_end);
    std::string       rest = word_end == std::string::npos ? "" : trimmed(text.substr(word_end));
    if (rest.rfind("range ", 0) == 0) // "[Integer range 1...2147483647 (inclusive)]"
      rest = rest.substr(6);
    if (kind == "Bool")
      return "true or false";
    if (kind == "Selection")
      {
        std::string choices = rest;
        for (std::size_t bar = choices.find('|'); bar != std::string::npos; bar = choices.find('|', bar))
          choices.replace(bar, 1, ", ");
        return "one of " + choices;
      }
    if ((kind == "Double" || kind == "Integer") && rest.find("...") != std::string::npos)
      {
        const std::string what = kind == "Double" ? "a number" : "an integer";
        const std::string low = rest.substr(0, rest.find("...")), after = rest.substr(rest.find("...") + 3);
        const std::string high = after.substr(0, after.find(' '));
        // deal.II writes an unbounded side as -MAX_DOUBLE, MAX_DOUBLE or the int's limits.
        const auto unbounded = [](const std::string &bound) {
          return bound.find("MAX_") != std::string::npos || bound == "2147483647" || bound == "-2147483648";
        };
        const bool no_low = unbounded(low), no_high = unbounded(high);
        if (no_low && no_high)
          return what;
        if (no_high)
          return what + " >= " + low;
        if (no_low)
          return what + " <= " + high;
        return what + " in [" + low + ", " + high + "]";
      }
    if (kind == "Double" || kind == "Integer")
      return kind == "Double" ? "a number" : "an integer";
    return text;
  }

  bool
  DeclaredEntries::has_entry(const std::string &path) const
  {
    return patterns_.count(path) > 0;
  }

  bool
  DeclaredEntries::has_section(const std::string &path) const
  {
    return sections_.count(path) > 0;
  }

  std::string
  DeclaredEntries::nearest_entry(const std::string &path) const
  {
    return nearest(patterns_, path);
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
