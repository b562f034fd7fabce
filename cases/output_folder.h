#pragma once
// The output folder of a new run. A folder that already holds a run's results (scene.prm,
// summary.json, a checkpoint, forces.csv) would otherwise end up with another run's files
// (frames, response.csv, structure.pvd, a checkpoint of another scene) beside the new ones: it is
// refused unless the user asks to overwrite it, and then cleared, with a word saying so. A folder
// with other files in it is refused either way: clearing it could delete what is not ours.
#include <filesystem>

namespace floe::cases
{
  /// Makes @p folder ready for a new run (see above); throws dem::InputError naming the folder,
  /// what it holds and what to do.
  void prepare_output_folder(const std::filesystem::path &folder, bool overwrite);
} // namespace floe::cases
