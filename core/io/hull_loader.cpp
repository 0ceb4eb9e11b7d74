#include "core/io/hull_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/mesh_coarsening.hpp"
#include "core/io/mesh_readers.hpp"
#include "core/mesh/clipping.hpp"
#include "core/mesh/mesh_checks.hpp"
#include "core/mesh/refinement.hpp"
#include "core/mesh/seams.hpp"

namespace helmwave::io {
namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) {
    return {};
  }
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::string pointText(const Eigen::RowVector3d& point) {
  std::ostringstream text;
  text.precision(6);
  text << "(" << point(0) << ", " << point(1) << ", " << point(2) << ")";
  return text.str();
}

std::string shortNumber(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

std::string joinedNames() {
  std::string names;
  for (const std::string& name : mesh::builtinHullNames()) {
    names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}

LoadedHull loadBuiltin(const std::string& spec, const HullLoadOptions& options) {
  if (options.scale != 1.0) {
    throw InputError("--scale applies to mesh files only, not to the built-in hull '" + spec + "'");
  }
  if (options.sideStrips != 1) {
    throw InputError("--side-strips applies to mesh files only, not to the built-in hull '" + spec +
                     "' (its rows follow --panels)");
  }
  if (options.waterlineRowDepth) {
    throw InputError("--waterline-row-depth applies to mesh files only, not to the built-in hull '" + spec +
                     "' (its rows follow --panels)");
  }
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = options.targetPanels;
  meshOptions.draft = options.draft;
  meshOptions.trimDegrees = options.trimDegrees;
  mesh::BuiltinHull hull = mesh::makeBuiltinHull(ParameterSpec::parse(spec), meshOptions);
  LoadedHull loaded;
  loaded.description = hull.description;
  loaded.closedHull = std::move(hull.closedHull);
  loaded.wetted = std::move(hull.wetted);
  loaded.length = hull.length;
  loaded.beam = hull.beam;
  loaded.draft = hull.draft;
  return loaded;
}

std::string panelSummary(const mesh::PanelMesh& surface) {
  Eigen::Index triangles = 0;
  for (const mesh::Panel& panel : surface.panels()) {
    triangles += panel.isTriangle() ? 1 : 0;
  }
  const Eigen::Index quads = surface.panelCount() - triangles;
  std::string text;
  if (quads > 0) {
    text += std::to_string(quads) + (quads == 1 ? " quadrilateral" : " quadrilaterals");
  }
  if (triangles > 0) {
    text += (text.empty() ? "" : ", ") + std::to_string(triangles) +
            (triangles == 1 ? " triangle" : " triangles");
  }
  return text;
}

MeshDefects::Segment segmentOf(const mesh::PanelMesh& surface, const std::array<int, 2>& edge) {
  return {{surface.vertices().row(edge[0]).transpose(), surface.vertices().row(edge[1]).transpose()}};
}

std::string segmentText(const MeshDefects::Segment& segment) {
  return pointText(segment[0].transpose()) + " and " + pointText(segment[1].transpose());
}

/// Where panel p of the file is defined: "panel 12 (line 40 of the file)"; a symmetry copy names the line
/// of the panel it mirrors.
std::string panelPlace(const MeshFileContents& contents, int panel) {
  std::string text = "panel " + std::to_string(panel + 1);
  const auto index = static_cast<std::size_t>(panel);
  if (index < contents.sourceLines.size() && contents.sourceLines[index] > 0) {
    text += " (line " + std::to_string(contents.sourceLines[index]) + " of the file)";
  }
  return text;
}

/// A relative change as a signed percentage with 3 significant digits ("+0.0152 %").
std::string signedPercent(double ratio) {
  std::ostringstream text;
  text.precision(3);
  text << std::showpos << 100.0 * ratio << " %";
  return text.str();
}

/// `--panels N` below the file's wetted panel count: the wetted surface coarsened by edge collapse
/// (mesh_coarsening.hpp), with a note of the counts and of the change in volume and waterplane area.
/// Refused (InputError naming N) when the count does not come within kCoarsenedCountTolerance of N (the
/// waterline edges are kept, each with a triangle of its own, and the collapses are guarded) or when the
/// volume or waterplane area would change by more than kCoarsenedHydrostaticsTolerance.
mesh::WettedSurface coarsenedWetted(const std::string& fileName, const mesh::WettedSurface& wetted,
                                    int target, double gapTolerance, double waterlineTolerance,
                                    std::vector<std::string>& notes) {
  const std::string request = "--panels " + std::to_string(target) + ": ";
  CoarsenedSurface coarse;
  try {
    coarse = coarsenToPanelCount(wetted.mesh, target, gapTolerance, waterlineTolerance);
  } catch (const MeshError& error) {
    throw MeshError(request + fileName + ": " + error.what());
  }
  const Eigen::Index reached = coarse.mesh.panelCount();
  if (static_cast<double>(reached) > (1.0 + kCoarsenedCountTolerance) * target) {
    throw InputError(
        request + fileName + "'s wetted surface cannot be coarsened below " + std::to_string(reached) +
        " panels: every further edge collapse would move one of its " +
        std::to_string(coarse.waterlineEdges) +
        " waterline edges (the free-surface grid starts on them), change the volume by more than " +
        shortNumber(100.0 * kCoarseningVolumeBudget) + " % in all, turn a panel by more than " +
        shortNumber(kCoarseningMaximumNormalTurnDegrees) +
        " deg, leave the file's bounding box or make a sliver; ask for --panels " + std::to_string(reached) +
        " or more");
  }
  mesh::WaterlineRepair loops = mesh::closeWaterline(coarse.mesh, gapTolerance, waterlineTolerance);
  if (!loops.unclosedEnds.empty()) {  // not expected: the waterline edges are kept by construction
    throw MeshError(request + "coarsening " + fileName + " left its waterline open at " +
                    pointText(loops.unclosedEnds.front()[0].transpose()));
  }
  const hydrostatics::Hydrostatics before = hydrostatics::computeHydrostatics(wetted);
  hydrostatics::Hydrostatics after;
  try {
    after = hydrostatics::computeHydrostatics(loops.wetted);
  } catch (const MeshError& error) {
    throw MeshError(request + "coarsening " + fileName + " to " + std::to_string(reached) +
                    " panels: " + error.what());
  }
  const double volumeChange = after.volume / before.volume - 1.0;
  const double waterplaneChange =
      before.waterplaneArea > 0.0 ? after.waterplaneArea / before.waterplaneArea - 1.0 : 0.0;
  const std::string changes =
      "volume " + signedPercent(volumeChange) + ", waterplane area " + signedPercent(waterplaneChange);
  if (std::abs(volumeChange) > kCoarsenedHydrostaticsTolerance ||
      std::abs(waterplaneChange) > kCoarsenedHydrostaticsTolerance) {
    throw InputError(request + "coarsened to " + std::to_string(reached) + " panels, " + fileName +
                     " would change by more than " + shortNumber(100.0 * kCoarsenedHydrostaticsTolerance) +
                     " % (" + changes + "): ask for more panels");
  }
  std::string note = request + "coarsened from " + std::to_string(wetted.mesh.panelCount()) + " to " +
                     std::to_string(reached) +
                     " panels (triangles; edge collapse, CGAL) with the waterline kept (" +
                     std::to_string(coarse.waterlineEdges) + " edges)";
  if (coarse.closedSeamEdges > 0) {
    note += " and " + std::to_string(coarse.closedSeamEdges) + " seam edges closed first";
  }
  notes.push_back(note + ": " + changes);
  return std::move(loops.wetted);
}

/// The state of a mesh file's loading, kept when it fails so that inspectHull can show it.
struct FileLoad {
  LoadedHull hull;
  mesh::PanelMesh surface;
};

void loadFile(const std::string& spec, const HullLoadOptions& options, FileLoad& state) {
  const std::filesystem::path path(spec);
  MeshFileContents contents = readMeshFile(path);
  LoadedHull& loaded = state.hull;
  MeshDefects& defects = loaded.defects;
  loaded.notes = contents.notes;
  const std::string fileName = path.filename().string();
  loaded.description = fileName + " (" + contents.format + ", " + panelSummary(contents.mesh) + ")";
  mesh::PanelMesh& surface = state.surface;
  surface = options.scale == 1.0 ? contents.mesh : contents.mesh.scaled(options.scale);

  const mesh::EdgeTopology topology = mesh::analyzeEdges(surface);
  if (!topology.nonManifoldEdges.empty()) {
    for (const auto& edge : topology.nonManifoldEdges) {
      defects.nonManifold.push_back(segmentOf(surface, edge));
    }
    throw MeshError(spec + ": " + std::to_string(topology.nonManifoldEdges.size()) +
                    " edges are shared by more than two panels (non-manifold), the first between " +
                    segmentText(defects.nonManifold.front()) +
                    "; remove the duplicated or overlapping panels at the source");
  }
  const auto [fileLow, fileHigh] = surface.bounds();
  const double size = (fileHigh - fileLow).norm();
  const double tolerance = mesh::kWaterlineRelative * size;
  const double gapTolerance = mesh::kSeamGapRelative * size;
  // Every open edge tested (no waterline exemption): open edges matched by others are seams; a mesh whose
  // open edges are all seams is closed for the panel method (a closed hull built of patches).
  const mesh::OpenEdgeClasses openEdges =
      mesh::classifyOpenEdges(surface, topology, gapTolerance, tolerance, /*exemptWaterline=*/false);
  std::vector<int> unmatched = openEdges.waterline;
  unmatched.insert(unmatched.end(), openEdges.holes.begin(), openEdges.holes.end());
  const bool closed = unmatched.empty();

  // Floating position: lowest point at z = -draft, then trim about the origin (positive bow down).
  if (!std::isfinite(options.trimDegrees) || std::abs(options.trimDegrees) >= 90.0) {
    throw InputError("--trim must be between -90 and 90 degrees (got " + shortNumber(options.trimDegrees) +
                     ")");
  }
  if (!closed && (options.draft || options.trimDegrees != 0.0)) {
    // An open wetted surface ends on its own waterline; moving it would leave open edges off z = 0.
    const bool endsOnWaterline = std::abs(fileHigh(2)) <= tolerance;
    const bool sameDraft = options.draft && std::abs(-fileLow(2) - *options.draft) <= tolerance;
    if (endsOnWaterline && (options.trimDegrees != 0.0 || !sameDraft)) {
      throw InputError(spec + ": the file holds an open wetted surface (it ends on z = 0), which cannot be " +
                       "re-floated with --draft or --trim; give a closed hull to float it differently");
    }
  }
  if (options.draft) {
    surface = mesh::floatAtDraft(surface, *options.draft, options.trimDegrees);
  } else if (options.trimDegrees != 0.0) {
    surface = mesh::positionHull(surface, 0.0, options.trimDegrees);
  }
  for (int e : openEdges.seams) {
    defects.seams.push_back(segmentOf(surface, topology.boundaryEdges[static_cast<std::size_t>(e)]));
  }
  // After floating: the unmatched open edges must be the waterline of a wetted surface.
  std::vector<int> holes;
  for (int e : unmatched) {
    const auto& edge = topology.boundaryEdges[static_cast<std::size_t>(e)];
    if (std::abs(surface.vertices()(edge[0], 2)) > tolerance ||
        std::abs(surface.vertices()(edge[1], 2)) > tolerance) {
      holes.push_back(e);
      defects.holes.push_back(segmentOf(surface, edge));
    }
  }
  std::sort(holes.begin(), holes.end());
  const auto [low, high] = surface.bounds();
  if (!closed && high(2) > tolerance) {
    const int first = unmatched.front();
    throw MeshError(spec + ": the mesh is open (" + std::to_string(unmatched.size()) +
                    " open edges that no other panel edge meets, the first between " +
                    segmentText(segmentOf(surface, topology.boundaryEdges[static_cast<std::size_t>(first)])) +
                    ", " +
                    panelPlace(contents, topology.boundaryEdgePanels[static_cast<std::size_t>(first)]) +
                    ") and reaches above the waterline (z up to " + shortNumber(high(2)) +
                    " m): a closed hull is needed to cut it at z = 0");
  }
  if (!holes.empty()) {
    const int first = holes.front();
    throw MeshError(
        spec + ": the mesh has open edges below the waterline where a closed hull is needed: " +
        std::to_string(holes.size()) + " open edges that no other panel edge meets within " +
        shortNumber(gapTolerance) + " m (a hole, not a seam), the first between " +
        segmentText(segmentOf(surface, topology.boundaryEdges[static_cast<std::size_t>(first)])) + ", " +
        panelPlace(contents, topology.boundaryEdgePanels[static_cast<std::size_t>(first)]) +
        "; if the file describes half of a symmetric hull, set its symmetry flag (GDF ISX/ISY, NEMOH ISYM), "
        "otherwise close the hole at the source (`render --hull FILE` marks it in red)");
  }

  mesh::OrientationResult oriented = mesh::orientPanels(surface);
  if (oriented.flippedPanels > 0) {
    loaded.notes.push_back("normals of " + std::to_string(oriented.flippedPanels) + " of " +
                           std::to_string(surface.panelCount()) + " panels flipped to point out of the body");
  }
  if (oriented.undecidedComponents > 0) {
    loaded.notes.push_back(std::to_string(oriented.undecidedComponents) +
                           " part(s) of the mesh enclose no volume: their outward side could not be decided");
  }
  surface = std::move(oriented.mesh);
  if (!openEdges.seams.empty()) {
    loaded.notes.push_back(
        std::to_string(openEdges.seams.size()) +
        " open edges are non-conforming seams (T-junctions, hanging nodes or cracks up to " +
        shortNumber(openEdges.largestSeamGap) + " m wide) of " + std::to_string(oriented.components) +
        " patches: accepted, a source panel method needs no conforming mesh");
  }

  mesh::PanelMesh wetted;
  if (topology.closed()) {
    loaded.closedHull = surface;
    wetted = mesh::clipAtWaterline(surface).mesh;
  } else if (closed) {
    // A closed hull of patches: cut it panel by panel, then weld the cut points that seams share.
    loaded.closedHull = surface;
    wetted = mesh::clipAtWaterline(surface).mesh.withMergedVertices(kWeldRelative * size);
  } else {
    wetted = surface;
    loaded.notes.push_back("the mesh is open and lies below z = 0: it is taken as the wetted surface");
  }
  bool coarsen = false;
  if (options.targetPanels) {
    const int target = *options.targetPanels;
    if (target < 1) {
      throw InputError("--panels must be a positive panel count (got " + std::to_string(target) + ")");
    }
    if (target > wetted.panelCount()) {
      loaded.notes.push_back("--panels " + std::to_string(target) + ": the file's " +
                             std::to_string(wetted.panelCount()) +
                             " wetted panels refined by splitting the largest (surface and waterline kept)");
      wetted = mesh::refineToPanelCount(wetted, target);
    } else if (target == wetted.panelCount()) {
      loaded.notes.push_back("--panels " + std::to_string(target) +
                             " is the file's count of wetted panels: kept");
    } else {
      coarsen = true;  // once the waterline is closed (below)
    }
  }
  // The row options cut the file's rows; a coarsened surface (triangles by edge collapse) has none.
  const auto refuseRowsOnACoarsenedSurface = [&](const std::string& option) {
    if (coarsen) {
      throw InputError(option + " with --panels " + std::to_string(*options.targetPanels) +
                       " below the file's count: a coarsened surface has no rows to split; give one of them");
    }
  };
  if (options.sideStrips < 1) {
    throw InputError("--side-strips must be a positive number of strips (got " +
                     std::to_string(options.sideStrips) + ")");
  }
  if (options.sideStrips > 1) {
    refuseRowsOnACoarsenedSurface("--side-strips " + std::to_string(options.sideStrips));
    const Eigen::Index before = wetted.panelCount();
    wetted = mesh::splitSidePanels(wetted, options.sideStrips);
    loaded.notes.push_back("--side-strips " + std::to_string(options.sideStrips) +
                           ": side panels cut in depth, " + std::to_string(before) + " -> " +
                           std::to_string(wetted.panelCount()) +
                           " wetted panels (surface and waterline kept)");
  }
  // The waterline strip: the depth given, none (0), or the automatic one unless the user chose the panel
  // count; one cut below for all.
  std::optional<double> stripDepth;
  double cutDeeperThan = 0.0;
  std::string stripOrigin;
  if (options.waterlineRowDepth) {
    const double depth = *options.waterlineRowDepth;
    if (!(depth >= 0.0) || !std::isfinite(depth)) {
      throw InputError("--waterline-row-depth must be a depth in m, or 0 to keep the file's rows (got " +
                       shortNumber(depth) + ")");
    }
    if (depth > 0.0) {
      refuseRowsOnACoarsenedSurface("--waterline-row-depth " + shortNumber(depth));
      stripDepth = depth;
      stripOrigin = "--waterline-row-depth " + shortNumber(depth);
    }
  } else if (const double draught = -wetted.bounds().first.z(); draught > 0.0) {
    const double depth = kAutomaticWaterlineStripFraction * draught;
    const std::string share = shortNumber(100.0 * kAutomaticWaterlineStripFraction) + " % of the draught";
    if (!options.targetPanels) {
      stripDepth = depth;
      cutDeeperThan = 2.0 * depth;
      stripOrigin = "waterline strip of " + shortNumber(depth) + " m (automatic: " + share +
                    ", on panels reaching deeper than " + shortNumber(cutDeeperThan) +
                    " m; --waterline-row-depth 0 keeps the file's rows)";
    } else if (!coarsen && mesh::splitWaterlineRow(wetted, depth, 2.0 * depth).panelCount() >
                               wetted.panelCount()) {  // a coarsened surface takes no strip at all
      loaded.notes.push_back("no automatic waterline strip with --panels: --waterline-row-depth " +
                             shortNumber(depth) + " (" + share + ") adds one");
    }
  }
  if (stripDepth) {
    const Eigen::Index before = wetted.panelCount();
    wetted = mesh::splitWaterlineRow(wetted, *stripDepth, cutDeeperThan);
    if (options.waterlineRowDepth || wetted.panelCount() > before) {
      loaded.notes.push_back(stripOrigin + ": " + std::to_string(wetted.panelCount() - before) +
                             " panels on the waterline cut into a top strip and the rest, " +
                             std::to_string(before) + " -> " + std::to_string(wetted.panelCount()) +
                             " wetted panels (surface and waterline kept)");
    }
  }
  mesh::WaterlineRepair waterline = mesh::closeWaterline(wetted, gapTolerance, tolerance);
  if (waterline.joinedGaps > 0) {
    loaded.notes.push_back("waterline: " + std::to_string(waterline.joinedGaps) +
                           " crack(s) where seams meet it closed (up to " +
                           shortNumber(waterline.largestJoinedGap) + " m)");
  }
  if (!waterline.unclosedEnds.empty()) {
    defects.waterlineGaps = waterline.unclosedEnds;
    const auto& gap = waterline.unclosedEnds.front();
    throw MeshError(spec +
                    ": the waterline cannot be found: " + std::to_string(waterline.unclosedEnds.size()) +
                    " chain(s) of open edges on z = 0 do not close, the first runs from " +
                    pointText(gap[0].transpose()) + " to " + pointText(gap[1].transpose()) +
                    " with no other chain within " + shortNumber(gapTolerance) +
                    " m of its end; close the gap at the source (`render --hull FILE` marks it)");
  }
  loaded.wetted = std::move(waterline.wetted);
  if (loaded.wetted.mesh.empty()) {
    throw MeshError(spec + ": no panel lies below the waterline z = 0 (give --draft?)");
  }
  if (coarsen) {
    loaded.wetted = coarsenedWetted(fileName, loaded.wetted, *options.targetPanels, gapTolerance, tolerance,
                                    loaded.notes);
  }
  const auto [wetLow, wetHigh] = loaded.wetted.mesh.bounds();
  loaded.length = wetHigh(0) - wetLow(0);
  loaded.beam = wetHigh(1) - wetLow(1);
  loaded.draft = -wetLow(2);
}

}  // namespace

LoadedHull loadHull(const std::string& spec, const HullLoadOptions& options) {
  const std::string text = trimmed(spec);
  if (text.empty()) {
    throw InputError("--hull needs a built-in hull name or a mesh file path");
  }
  const std::string name = trimmed(text.substr(0, text.find(':')));
  if (mesh::isBuiltinHullName(name)) {
    return loadBuiltin(text, options);
  }
  std::error_code error;
  if (!std::filesystem::exists(text, error) && !std::filesystem::path(text).has_extension()) {
    throw InputError("unknown hull '" + text + "': not a built-in hull (" + joinedNames() +
                     ") and no such mesh file");
  }
  FileLoad state;
  loadFile(text, options, state);
  return std::move(state.hull);
}

HullInspection inspectHull(const std::string& spec, const HullLoadOptions& options) {
  HullInspection inspection;
  const std::string text = trimmed(spec);
  if (mesh::isBuiltinHullName(trimmed(text.substr(0, text.find(':'))))) {
    LoadedHull hull = loadHull(text, options);
    inspection.surface = hull.closedHull.empty() ? hull.wetted.mesh : hull.closedHull;
    return inspection;
  }
  FileLoad state;
  try {
    loadFile(text, options, state);
    inspection.surface = state.hull.closedHull.empty() ? state.hull.wetted.mesh : state.hull.closedHull;
  } catch (const MeshError& error) {
    if (!state.hull.defects.refused()) {
      throw;
    }
    inspection.problem = error.what();
    inspection.surface = state.surface;
  }
  inspection.defects = std::move(state.hull.defects);
  return inspection;
}

}  // namespace helmwave::io
