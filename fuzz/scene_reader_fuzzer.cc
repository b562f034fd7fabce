// libFuzzer target for the scene reader (cases/parameters/scene_file.h, Scene::read): the input
// is a scene file whose lines starting with "--set " are taken out as command-line overrides
// (the text after it, as floe run's --set gets it). Reading it either gives a scene or an input
// error (dem::InputError, structure::ParameterError) naming what is wrong; any other exception,
// a crash or a sanitizer's report is a defect.
#include "cases/scene.h"
#include "dem/input_error.h"
#include "structure/parameter_error.h"

#include <deal.II/base/parameter_handler.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
  /// A file of this process's own for the scene part of each input.
  const std::string &
  scene_path()
  {
    static const std::string path = "/tmp/floe-fuzz-scene-" + std::to_string(getpid()) + ".prm";
    return path;
  }
} // namespace

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *bytes, const std::size_t size)
{
  const std::string          input(reinterpret_cast<const char *>(bytes), size);
  const std::string          option = "--set ";
  std::vector<std::string>   overrides;
  std::ostringstream         scene;
  std::istringstream         lines(input);
  for (std::string line; std::getline(lines, line);)
    if (line.compare(0, option.size(), option) == 0)
      overrides.push_back(line.substr(option.size()));
    else
      scene << line << '\n';
  {
    std::ofstream file(scene_path(), std::ios::binary | std::ios::trunc);
    file << scene.str();
  }
  try
    {
      dealii::ParameterHandler prm;
      floe::cases::Scene::read(scene_path(), overrides, prm);
    }
  catch (const floe::dem::InputError &)
    {
    }
  catch (const floe::structure::ParameterError &)
    {
    }
  return 0;
}
