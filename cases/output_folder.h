#pragma once
// The output folder of a new run. A folder that already holds a run's results (scene.prm,
// summary.json, a checkpoint, forces.csv) would otherwise end up with another run's files
// (frames, response.csv, structure.pvd, a checkpoint of another scene) beside the new ones: it is
// refused unless the user asks to overwrite it, and then cleared, with a word saying so, once the
// new run has been built (so that a scene refused while building leaves the old run as it was).
// A folder holding anything a run does not write (another file, a folder of another name) is
// refused either way: clearing it could delete what is not ours.
#include <filesystem>

namespace floe::cases
{
  /// Whether @p folder, where a new run is to write, holds an earlier run to clear first (only
  /// with @p overwrite); throws dem::InputError naming the folder, what it holds and what to do
  /// where it cannot be used (see above).
  bool output_folder_to_clear(const std::filesystem::path &folder, bool overwrite);

  /// Removes the earlier run's files from @p folder and says so.
  void clear_output_folder(const std::filesystem::path &folder);
} // namespace floe::cases
