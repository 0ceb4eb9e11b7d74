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
#include "tests/seakeeping/hulme_table.hpp"

namespace helmwave::testing {

/// The unit hemisphere (radius 1 m) of the given built-in spec ("hemisphere:r=1,grading=0.75") with panels
/// target panels. Reference point at the origin, length 2 m (the diameter).
inline seakeeping::SeakeepingBody unitHemisphereFromSpec(int panels, const std::string& spec) {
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
  return unitHemisphereFromSpec(panels, graded ? "hemisphere:r=1,grading=1" : "hemisphere:r=1,grading=0");
}

}  // namespace helmwave::testing
