#pragma once
// Which kind of run a scene file asks for: the top-level entry `scene`, "cone" (the default, so
// that a file without it is a cone scene: level ice against the structure) or "four-point
// bending" (the bond-strength calibration's test, cases.md section 1). A first pass reads only
// this entry, skipping the others; the kind's own reader then declares its entries and reads the
// file again, refusing any it does not declare.
#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace floe::cases
{
  enum class SceneKind
  {
    cone,
    four_point_bending
  };

  /// The keyword of @p kind in a scene file ("cone", "four-point bending").
  std::string to_string(SceneKind kind);

  /// Declares the entry `scene` (default cone) in @p prm, at the top level.
  void declare_scene_kind(dealii::ParameterHandler &prm);

  /// Throws dem::InputError unless @p prm's `scene` says @p kind.
  void require_scene_kind(const dealii::ParameterHandler &prm, SceneKind kind);

  /// The kind of the scene in @p file (none: cone), an override "scene=..." in @p overrides
  /// taking precedence. Throws dem::InputError for a file that cannot be read or an unknown kind.
  SceneKind read_scene_kind(const std::string &file, const std::vector<std::string> &overrides);
} // namespace floe::cases
