#pragma once
/// @file hull_loader.hpp
/// @brief One entry point for every command that takes `--hull SPEC`: a built-in hull name with parameters,
/// or a mesh file path (STL, OBJ, PLY, OFF through assimp; WAMIT .gdf; NEMOH .dat; Helmwave's own ASCII
/// .vtp).
///
/// A mesh file is read (core/io/mesh_readers.hpp), scaled, floated (draft, then trim), oriented with normals
/// out of the body (a note says how many panels were flipped), and then either clipped at z = 0 when it is
/// closed, or taken as the wetted surface when it is open and lies below z = 0 with its open edges on z = 0.
/// Patch-built meshes are taken as they are: near-coincident vertices are welded, and open edges matched by
/// other open edges (non-conforming seams: T-junctions, hanging nodes, small cracks) count as closed, since a
/// source panel method needs no conforming mesh (core/mesh/seams.hpp).
/// The rules and every message are in docs/mesh-formats.md.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/builtin_hulls.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::io {

/// How to load and float a hull.
struct HullLoadOptions {
  /// Target wetted panel count (>= 1). Built-in hulls: meshed for it. Mesh files: above their wetted panel
  /// count, the panels are refined to exactly this count (mesh::refineToPanelCount); below it, the wetted
  /// surface is coarsened to about this many triangles by edge collapse with its waterline kept
  /// (coarsenToPanelCount, core/io/mesh_coarsening.hpp), refused (InputError) unless the count comes within
  /// 10 % of it and the volume and waterplane area within 0.1 % of the file's.
  std::optional<int> targetPanels;
  /// Draught [m]. Built-in hulls: keel to waterline. Mesh files: the mesh is moved vertically so that
  /// its lowest point is at z = -draft; without it the file's z = 0 is the calm waterline.
  std::optional<double> draft;
  /// Trim [deg], positive bow down, about x = 0 on the waterline.
  double trimDegrees = 0.0;
  /// Mesh files only: factor applied to the file's coordinates (e.g. 0.001 for millimetres).
  double scale = 1.0;
  /// Mesh files only: cut every side panel of the wetted surface into this many strips stacked in depth
  /// (mesh::splitSidePanels), after a refinement by targetPanels (a coarsening by it is refused with it). 1
  /// keeps the panels. It resolves the waterline rows that the sway and yaw damping converge with
  /// (docs/mesh-import-wamit.md).
  int sideStrips = 1;
  /// Mesh files only: cut every panel on the waterline that reaches deeper than this [m] into a top
  /// strip of this depth and the rest (mesh::splitWaterlineRow), after sideStrips; a coarsening by
  /// targetPanels is refused with it. 0 keeps the file's rows. Unset: automatic, unless targetPanels is
  /// given: a strip of kAutomaticWaterlineStripFraction of the wetted draught on every waterline panel that
  /// reaches deeper than twice that (a file whose top row is already that thin is kept). Non-negative and
  /// finite (InputError otherwise).
  std::optional<double> waterlineRowDepth;
};

/// Depth of the automatic waterline strip of a mesh file, as a fraction of its wetted draught [-]. The sway
/// and yaw radiation damping of the time-domain Rankine method converge with the depth of the hull's top
/// row (and of the zero-speed free surface's first ring, which follows it): on the MSS tanker (top row 7 %
/// of the draught) B22 and B66 rise by 3-4 % with a strip of 1.8 % and do not move from 1.8 % to 0.9 %;
/// with 2 % all six modes are within 5 % of WAMIT over T 7-20 s except A22 at 7.16 s (+6.1 %), at about
/// twice the run time (docs/mesh-import-wamit.md, "The defaults today").
inline constexpr double kAutomaticWaterlineStripFraction = 0.02;

/// Defects and repairs of a mesh file, as segments [m] in the body frame (after scaling and floating), for
/// messages and for drawing them (`render` marks them on a mesh it cannot accept).
struct MeshDefects {
  using Segment = std::array<Eigen::Vector3d, 2>;
  /// Open edges with nothing against them, off the waterline: holes (or the plane of a half hull).
  std::vector<Segment> holes;
  /// Edges shared by more than two panels.
  std::vector<Segment> nonManifold;
  /// Non-conforming seams that were accepted (T-junctions, hanging nodes, small cracks).
  std::vector<Segment> seams;
  /// Waterline chains that could not be closed (from the chain's start to its end).
  std::vector<Segment> waterlineGaps;
  /// True when any of the above makes the mesh unusable (everything except accepted seams).
  bool refused() const { return !holes.empty() || !nonManifold.empty() || !waterlineGaps.empty(); }
};

/// A loaded hull, floated.
struct LoadedHull {
  /// What was loaded ("s175 (ShipX offsets)", "box.stl (1200 triangles)").
  std::string description;
  /// The closed hull when known (built-ins, closed mesh files); empty when the file held only a wetted
  /// surface (typical GDF/NEMOH).
  mesh::PanelMesh closedHull;
  /// The mean wetted surface and its waterlines [m], body frame.
  mesh::WettedSurface wetted;
  /// Things the user should know (e.g. "normals re-oriented outward on 312 panels").
  std::vector<std::string> notes;
  /// Main dimensions when known (0 otherwise) [m].
  double length = 0.0;
  double beam = 0.0;
  double draft = 0.0;
  /// Mesh files: seams accepted (the other defects are refused by loadHull).
  MeshDefects defects;
};

/// What inspectHull found in a hull that loadHull may refuse.
struct HullInspection {
  /// The surface as read, scaled, floated and oriented where possible (all panels, above and below z = 0).
  mesh::PanelMesh surface;
  /// Its defects.
  MeshDefects defects;
  /// loadHull's message for the first defect that it refuses ("" when the hull loads).
  std::string problem;
};

/// Like loadHull, but a mesh file whose defects loadHull refuses (holes, non-manifold edges, a waterline that
/// cannot be closed) comes back with the defects instead of an exception, so that it can be drawn. Other
/// errors (unreadable or malformed file, bad options) still throw.
HullInspection inspectHull(const std::string& spec, const HullLoadOptions& options);

/// Loads spec as a built-in hull (when the part before ':' is a built-in name) or a mesh file. Throws
/// InputError (bad spec or value, --scale on a built-in, re-floating an open wetted surface), FileError
/// (missing, unreadable or malformed file, naming the file and line) or MeshError (open where a closed hull
/// is needed, non-manifold or non-orientable surface, nothing below the waterline).
LoadedHull loadHull(const std::string& spec, const HullLoadOptions& options);

}  // namespace helmwave::io
