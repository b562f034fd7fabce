#include "cases/sweep_members.h"

#include "cases/parameters/declared_entries.h"
#include "dem/input_error.h"

#include <algorithm>
#include <cctype>

namespace floe::cases
{
  namespace
  {
    const std::string form = "give --vary \"section/key=v1,v2,...\"";

    /// @p setting as a part of a folder's name.
    std::string
    folder_part(std::string setting)
    {
      for (char &c : setting)
        if (!std::isalnum(static_cast<unsigned char>(c)) && std::string(".=+-").find(c) == std::string::npos)
          c = '_';
      return setting;
    }

    /// @p settings as text, for a message.
    std::string
    listed(const std::vector<std::string> &settings)
    {
      std::string text;
      for (const std::string &s : settings)
        text += (text.empty() ? "" : ", ") + s;
      return text;
    }

    SweepMember
    member(const std::vector<std::string> &settings)
    {
      SweepMember m{settings, ""};
      for (const std::string &s : settings)
        m.folder += (m.folder.empty() ? "" : ",") + folder_part(s);
      return m;
    }

    /// The members' settings: each value of each parameter in turn.
    std::vector<std::vector<std::string>>
    one_at_a_time(const std::vector<VariedParameter> &varied)
    {
      std::vector<std::vector<std::string>> settings;
      for (const VariedParameter &v : varied)
        for (const std::string &value : v.values)
          settings.push_back({v.path + "=" + value});
      return settings;
    }

    /// The members' settings: every combination, the last parameter varying fastest.
    std::vector<std::vector<std::string>>
    every_combination(const std::vector<VariedParameter> &varied)
    {
      std::vector<std::vector<std::string>> settings{{}};
      for (const VariedParameter &v : varied)
        {
          std::vector<std::vector<std::string>> longer;
          for (const std::vector<std::string> &s : settings)
            for (const std::string &value : v.values)
              {
                longer.push_back(s);
                longer.back().push_back(v.path + "=" + value);
              }
          settings = std::move(longer);
        }
      return settings;
    }
  } // namespace

  VariedParameter
  parse_varied(const std::string &option)
  {
    const std::string quoted = "option '--vary' = '" + option + "'";
    const auto        equal  = option.find('=');
    if (equal == std::string::npos || trimmed(option.substr(0, equal)).empty())
      throw dem::InputError(quoted + " names no parameter; " + form);
    VariedParameter v{trimmed(option.substr(0, equal)), {}};
    for (std::size_t begin = equal + 1, comma = begin; comma != std::string::npos; begin = comma + 1)
      {
        comma                   = option.find(',', begin);
        const std::string value = trimmed(option.substr(begin, comma == std::string::npos ? comma : comma - begin));
        if (value.empty())
          throw dem::InputError(quoted + " has an empty value; " + form);
        if (std::find(v.values.begin(), v.values.end(), value) != v.values.end())
          throw dem::InputError(quoted + " gives the value '" + value + "' twice");
        v.values.push_back(value);
      }
    return v;
  }

  std::vector<SweepMember>
  sweep_members(const std::vector<VariedParameter> &varied, const bool grid)
  {
    for (auto v = varied.begin(); v != varied.end(); ++v)
      if (std::any_of(varied.begin(), v, [&](const VariedParameter &w) { return w.path == v->path; }))
        throw dem::InputError("option '--vary': the parameter '" + v->path + "' is varied twice; give its values in "
                              "one --vary \"" + v->path + "=v1,v2,...\"");
    std::vector<SweepMember> members;
    for (const std::vector<std::string> &settings : grid ? every_combination(varied) : one_at_a_time(varied))
      {
        const SweepMember m    = member(settings);
        const auto        same = std::find_if(members.begin(), members.end(),
                                              [&](const SweepMember &n) { return n.folder == m.folder; });
        if (same != members.end())
          throw dem::InputError("option '--vary': the members '" + listed(same->settings) + "' and '" +
                                listed(m.settings) + "' would share the folder '" + m.folder +
                                "' (characters other than letters, digits and . = + - become '_')");
        members.push_back(m);
      }
    return members;
  }
} // namespace floe::cases
