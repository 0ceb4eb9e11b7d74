#pragma once
/// @file builtin_hulls.hpp
/// @brief Built-in hull shapes by spec ("s175", "wigley:L=3,B=0.3,T=0.1875", "sphere:r=1",
/// "hemisphere:r=1", "cylinder:r=1,draft=4", "spheroid:a=5,b=1", "box:L=,B=,T=").

#include <optional>
#include <string>
#include <vector>

#include "core/common/parameter_spec.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::mesh {

/// Default waterline grading of the built-in hemisphere's wet rows [-] (0 uniform in the polar angle, 1
/// half-sine clustering toward the waterline) and its default wetted panel count: together with the
/// zero-speed free-surface start from the hull's top row they meet Hulme (1982) within 4 % over K a 0.2-3
/// (docs/seakeeping-hemisphere.md, "Defaults at zero speed").
inline constexpr double kHemisphereDefaultGrading = 0.75;
inline constexpr int kHemisphereDefaultPanels = 1200;
/// Default cosine clustering of the built-in vertical cylinder's wet rows toward the keel corner and the
/// waterline [-] and its default wetted panel count: with the zero-speed free-surface start from the hull's
/// top row the fixed cylinder's mean drift is within 2.4 % (near field) and 3.7 % (far field) of
/// MacCamy-Fuchs over k a 0.5-3 (docs/drift.md, "The cylinder at the defaults").
inline constexpr double kCylinderDefaultGrading = 1.0;
inline constexpr int kCylinderDefaultPanels = 2400;

/// Meshing options for a built-in hull.
struct HullMeshOptions {
  /// Target number of wetted panels (the result is close to it, not exact); nullopt = the hull's default.
  std::optional<int> targetPanels;
  /// Draught [m] (keel to calm waterline); nullopt = the hull's design draught.
  std::optional<double> draft;
  /// Trim [deg], positive bow down, about the midship point on the waterline.
  double trimDegrees = 0.0;
};

/// A built-in hull in the body frame (x forward from midship, y to port, z up, calm waterline z = 0).
struct BuiltinHull {
  /// Human-readable description with all parameters ("sphere r=1 m").
  std::string description;
  /// The closed hull surface (for clipping, rendering, unbounded-fluid checks) [m].
  PanelMesh closedHull;
  /// The mean wetted surface at the requested draught and trim, with its waterlines. For the fully
  /// submerged `sphere` this is the closed sphere centred at the origin with no waterline.
  WettedSurface wetted;
  /// Length between perpendiculars (or overall length of simple shapes) [m].
  double length = 0.0;
  /// Beam [m].
  double beam = 0.0;
  /// Draught used [m].
  double draft = 0.0;
};

/// True when name (the part before ':') is a built-in hull.
bool isBuiltinHullName(const std::string& name);
/// Names of all built-in hulls, for help texts and error messages.
std::vector<std::string> builtinHullNames();
/// Help text listing every built-in hull spec with its parameters, defaults and floating position (for
/// --help of the commands that take --hull).
std::string builtinHullSpecHelp();
/// Builds a built-in hull; throws InputError naming the spec and the parameter at fault.
BuiltinHull makeBuiltinHull(const ParameterSpec& spec, const HullMeshOptions& options);

}  // namespace helmwave::mesh
