#pragma once
// The members of a parameter sweep (`floe sweep`, cases.md section 4): from its --vary options,
// each "section/key=v1,v2,...", the runs it makes, each a list of "section/key=value" settings
// and the name of its folder. One option at a time (each of its values, the other keys left at
// the scene's value), or with --grid every combination. Only the options' form is checked here;
// whether the scene declares a key and takes a value is for Scene::read to say.
#include <string>
#include <vector>

namespace floe::cases
{
  /// One --vary option: the parameter's path and the values it takes, in the order given.
  struct VariedParameter
  {
    std::string              path;   ///< "section/key"
    std::vector<std::string> values; ///< each without surrounding blanks
  };

  /// Parses "section/key=v1,v2,..." (a value holds no comma). Throws dem::InputError naming the
  /// option and its value when there is no '=', no path, an empty value or a value given twice.
  VariedParameter parse_varied(const std::string &option);

  /// One run of the sweep.
  struct SweepMember
  {
    std::vector<std::string> settings; ///< "section/key=value", one per key the member sets
    std::string              folder;   ///< its folder's name: the settings, joined by ','
  };

  /// The members of a sweep over @p varied: without @p grid, each value of each parameter in
  /// turn; with it, every combination, the last parameter varying fastest. A folder's name is its
  /// settings with '/', blanks and every character other than letters, digits and ". = + -" as
  /// '_' ("Run/time step=1e-6" is "Run_time_step=1e-6"). Throws dem::InputError when a parameter
  /// is varied twice or two members' folders would have the same name.
  std::vector<SweepMember> sweep_members(const std::vector<VariedParameter> &varied, bool grid);
} // namespace floe::cases
