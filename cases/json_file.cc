#include "cases/json_file.h"

#include <fstream>
#include <stdexcept>

namespace floe::cases
{
  void
  write_json(const std::filesystem::path &path, const nlohmann::ordered_json &json)
  {
    const std::filesystem::path partial = path.string() + ".part";
    {
      std::ofstream out(partial);
      out << json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
      if (!out.flush())
        throw std::runtime_error("cannot write '" + partial.string() + "'");
    }
    std::filesystem::rename(partial, path);
  }
} // namespace floe::cases
