#pragma once
// Reading a scene file into a ParameterHandler whose entries are declared: the file, then the
// command line's "section/key=value" overrides, deal.II's messages for a bad file or value cut to
// their one informative line. Every kind of scene (scene_kind.h) reads its file through it.
#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace floe::cases
{
  /// Parses @p file (none when empty) into @p prm, then applies @p overrides. An entry that
  /// @p prm does not declare is an error unless @p skip_undeclared (the first pass that only
  /// asks which kind of scene it is). Throws dem::InputError naming the file or the override.
  void read_scene_file(dealii::ParameterHandler &prm, const std::string &file,
                       const std::vector<std::string> &overrides, bool skip_undeclared = false);

  /// The value of the declared entry at @p path ("section/subsection/key") of @p prm, as text.
  std::string entry_text(const dealii::ParameterHandler &prm, const std::string &path);
} // namespace floe::cases
