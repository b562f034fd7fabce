#pragma once
// summary.json and its kin (calibration.json): a JSON document written whole or not at all.
#include <nlohmann/json.hpp>

#include <filesystem>

namespace floe::cases
{
  /// Writes @p json (indented by 2) to @p path through a temporary file and a rename: whole or
  /// absent. Throws std::runtime_error when the file cannot be written.
  void write_json(const std::filesystem::path &path, const nlohmann::ordered_json &json);
} // namespace floe::cases
