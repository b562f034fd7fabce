#include "cases/parameters/scene_kind.h"

#include "cases/parameters/scene_file.h"
#include "dem/input_error.h"

namespace floe::cases
{
  namespace
  {
    const char *const kind_entry = "scene";

    SceneKind
    parse_kind(const std::string &keyword)
    {
      return keyword == to_string(SceneKind::four_point_bending) ? SceneKind::four_point_bending : SceneKind::cone;
    }
  } // namespace

  std::string
  to_string(const SceneKind kind)
  {
    return kind == SceneKind::four_point_bending ? "four-point bending" : "cone";
  }

  void
  declare_scene_kind(dealii::ParameterHandler &prm)
  {
    prm.declare_entry(kind_entry, to_string(SceneKind::cone),
                      dealii::Patterns::Selection(to_string(SceneKind::cone) + "|" +
                                                  to_string(SceneKind::four_point_bending)),
                      "the kind of run: cone (level ice against the structure) or four-point bending (the "
                      "bond-strength calibration's test, cases.md section 1)");
  }

  void
  require_scene_kind(const dealii::ParameterHandler &prm, const SceneKind kind)
  {
    const std::string keyword = prm.get(kind_entry);
    if (parse_kind(keyword) != kind)
      throw dem::InputError("parameter 'scene' = " + keyword + ": this reader takes '" + to_string(kind) +
                            "' scenes only");
  }

  SceneKind
  read_scene_kind(const std::string &file, const std::vector<std::string> &overrides)
  {
    dealii::ParameterHandler prm;
    declare_scene_kind(prm);
    std::vector<std::string> kind_overrides;
    for (const std::string &o : overrides)
      if (o.rfind(std::string(kind_entry) + "=", 0) == 0)
        kind_overrides.push_back(o);
    read_scene_file(prm, file, kind_overrides, true);
    return parse_kind(prm.get(kind_entry));
  }
} // namespace floe::cases
