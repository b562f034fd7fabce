#pragma once
// summary.json of a bending run (cases.md section 1's outputs): the scene and version, the test's
// geometry and inputs, the peak flexural strength with its time and deflection, the apparent
// modulus with its two points beside the input E, the beam's size and the run's cost. Written as
// cases/run.cc writes a cone run's summary (nlohmann ordered_json, cases/json_file.h).
#include "cases/bending/bending_curve.h"
#include "cases/bending/four_point_bending.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace floe::cases::bending
{
  nlohmann::ordered_json bending_summary(const std::string &scene_file, const BendingParameters &parameters,
                                         const FourPointBending &test, const std::vector<BendingSample> &curve,
                                         double wall_seconds);
} // namespace floe::cases::bending
