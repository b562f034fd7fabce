#pragma once
// `floe parameters [SCENE]`: every parameter a scene of that kind can set, as a .prm file the user
// can start from: each entry with its documentation, its valid values and its default, and the
// scene's own value where it sets one.
#include <ostream>
#include <string>
#include <vector>

namespace floe::cases
{
  /// Writes the listing for the kind of @p file (a cone scene when @p file is empty) to @p out,
  /// with @p file's values and then @p overrides. Throws dem::InputError as reading the scene does.
  void print_parameters(const std::string &file, const std::vector<std::string> &overrides, std::ostream &out);
} // namespace floe::cases
