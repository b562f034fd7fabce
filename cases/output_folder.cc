#include "cases/output_folder.h"

#include "dem/input_error.h"

#include <iostream>
#include <string>

namespace floe::cases
{
  namespace fs = std::filesystem;

  void
  prepare_output_folder(const fs::path &folder, const bool overwrite)
  {
    if (!fs::exists(folder))
      return;
    if (!fs::is_directory(folder))
      throw dem::InputError("the output folder '" + folder.string() + "' is a file: give -o a folder");
    if (fs::is_empty(folder))
      return;
    std::string results;
    for (const char *file : {"scene.prm", "summary.json", "checkpoint.bin", "forces.csv"})
      if (fs::exists(folder / file))
        results += (results.empty() ? "" : ", ") + std::string(file);
    if (results.empty())
      throw dem::InputError("the output folder '" + folder.string() +
                            "' is not empty and holds no run's results: give -o a new or an empty folder");
    if (!overwrite)
      throw dem::InputError("the output folder '" + folder.string() + "' holds another run's results (" + results +
                            "): continue that run with floe run --restart " + folder.string() +
                            ", give -o another folder, or --overwrite to clear this one");
    for (const fs::directory_entry &entry : fs::directory_iterator(folder))
      fs::remove_all(entry.path());
    std::cout << "cleared the output folder " << folder << " of the earlier run (--overwrite)\n";
  }
} // namespace floe::cases
