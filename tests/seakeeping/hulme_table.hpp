#pragma once
/// @file hulme_table.hpp
/// @brief Hulme's (1982) floating-hemisphere table (resources/reference/hulme1982_hemisphere.csv) for the
/// tests; standard library only, so that the CLI tests can read it too.

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace helmwave::testing {

/// Hulme's table rows of one mode (heave or surge) as (K a, a, b), b NaN where the transcription has none
/// (resources/reference/hulme1982_hemisphere.csv).
inline std::vector<std::array<double, 3>> hulmeRows(const std::string& mode) {
  std::ifstream file(std::string(HELMWAVE_RESOURCE_DIR) + "/reference/hulme1982_hemisphere.csv");
  std::string line;
  std::vector<std::array<double, 3>> rows;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("mode", 0) == 0)
      continue;
    std::stringstream fields(line);
    std::string name, ka, a, b;
    std::getline(fields, name, ',');
    std::getline(fields, ka, ',');
    std::getline(fields, a, ',');
    std::getline(fields, b, ',');
    if (name == mode)
      rows.push_back({std::stod(ka), std::stod(a), b.empty() ? NAN : std::stod(b)});
  }
  return rows;
}

}  // namespace helmwave::testing
