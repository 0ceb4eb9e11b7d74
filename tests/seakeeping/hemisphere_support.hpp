#pragma once
/// @file hemisphere_support.hpp
/// @brief The unit floating hemisphere and Hulme's (1982) table for the seakeeping tests.

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::testing {

/// The unit hemisphere (radius 1 m) of the given built-in spec ("hemisphere:r=1,grading=0.75") with panels
/// target panels. Reference point at the origin, length 2 m (the diameter).
inline seakeeping::SeakeepingBody unitHemisphere(int panels, const std::string& spec) {
  mesh::HullMeshOptions options;
  options.targetPanels = panels;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse(spec), options);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = 2.0;
  return body;
}

/// The unit hemisphere with wet rows clustered toward the waterline (graded: hemisphere:grading=1) or uniform
/// in the polar angle (grading=0, the mesh the tests were written for; the built-in default is 0.75).
inline seakeeping::SeakeepingBody unitHemisphere(int panels, bool graded) {
  return unitHemisphere(panels,
                        std::string(graded ? "hemisphere:r=1,grading=1" : "hemisphere:r=1,grading=0"));
}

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
