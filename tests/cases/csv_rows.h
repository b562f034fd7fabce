#pragma once
// A CSV file the monitors wrote, as the tests read it: its lines split at commas, the header first.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace floe::test
{
  inline std::vector<std::vector<std::string>>
  csv_rows(const std::filesystem::path &path)
  {
    std::ifstream                         file(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(file, line);)
      {
        std::istringstream       fields(line);
        std::vector<std::string> row;
        for (std::string field; std::getline(fields, field, ',');)
          row.push_back(field);
        rows.push_back(row);
      }
    return rows;
  }
} // namespace floe::test
