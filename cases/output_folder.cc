#include "cases/output_folder.h"

#include "dem/input_error.h"

#include <algorithm>
#include <array>
#include <iostream>
#include <string>

namespace floe::cases
{
  namespace fs = std::filesystem;

  namespace
  {
    /// What a run (and floe report) writes into its folder: files, and the folders of frames.
    constexpr std::array<const char *, 5> marks{"scene.prm", "summary.json", "checkpoint.bin", "forces.csv",
                                                "cracks.csv"};
    constexpr std::array<const char *, 4> frame_folders{"particles", "surface", "cracks", "structure"};
    constexpr std::array<const char *, 5> output_extensions{".csv", ".pvd", ".vtu", ".vtp", ".png"};

    bool
    is_run_output(const fs::directory_entry &entry)
    {
      const std::string name = entry.path().filename().string();
      if (entry.is_directory())
        return std::find(frame_folders.begin(), frame_folders.end(), name) != frame_folders.end();
      const std::string extension = entry.path().extension().string();
      return std::find(marks.begin(), marks.end(), name) != marks.end() || name == "report.md" ||
             name == "checkpoint.bin.part" || name == "structure.pvd.part" ||
             std::find(output_extensions.begin(), output_extensions.end(), extension) != output_extensions.end();
    }
  } // namespace

  bool
  output_folder_to_clear(const fs::path &folder, const bool overwrite)
  {
    if (!fs::exists(folder))
      return false;
    if (!fs::is_directory(folder))
      throw dem::InputError("the output folder '" + folder.string() + "' is a file: give -o a folder");
    std::string results, foreign;
    for (const char *file : marks)
      if (fs::exists(folder / file))
        results += (results.empty() ? "" : ", ") + std::string(file);
    for (const fs::directory_entry &entry : fs::directory_iterator(folder))
      if (!is_run_output(entry))
        foreign += (foreign.empty() ? "" : ", ") + entry.path().filename().string();
    if (results.empty() && foreign.empty())
      return false;
    if (results.empty() || !foreign.empty())
      throw dem::InputError("the output folder '" + folder.string() + "' holds what no run writes (" +
                            (foreign.empty() ? "no run's results" : foreign) +
                            "): give -o a new or an empty folder");
    if (!overwrite)
      throw dem::InputError("the output folder '" + folder.string() + "' holds another run's results (" + results +
                            "): continue that run with floe run --restart " + folder.string() +
                            ", give -o another folder, or --overwrite to clear this one");
    return true;
  }

  void
  clear_output_folder(const fs::path &folder)
  {
    for (const fs::directory_entry &entry : fs::directory_iterator(folder))
      if (is_run_output(entry))
        fs::remove_all(entry.path());
    std::cout << "cleared the output folder " << folder << " of the earlier run (--overwrite)\n";
  }
} // namespace floe::cases
