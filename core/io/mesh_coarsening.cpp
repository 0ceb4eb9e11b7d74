// The only translation unit that includes CGAL (header-only, Debian's libcgal-dev 5.5), so that its
// compile time is paid once.
#include "core/io/mesh_coarsening.hpp"

// GCC 12 reports a "potential null pointer dereference" inside CGAL's snapping code once it is inlined here
// (snap_vertices.h: the first element of a container just found non-empty); the warning is about CGAL, not
// our code, so it is silenced for the CGAL headers only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/internal/Snapping/snap.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Constrained_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_placement.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#pragma GCC diagnostic pop

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/mesh/mesh_checks.hpp"
#include "core/mesh/seams.hpp"

namespace helmwave::io {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using TriangleMesh = CGAL::Surface_mesh<Point>;
using VertexIndex = TriangleMesh::Vertex_index;
using EdgeIndex = TriangleMesh::Edge_index;
using HalfedgeIndex = TriangleMesh::Halfedge_index;
namespace simplification = CGAL::Surface_mesh_simplification;
namespace repair = CGAL::Polygon_mesh_processing;

std::string pointText(const Point& point) {
  std::ostringstream text;
  text.precision(6);
  text << "(" << point.x() << ", " << point.y() << ", " << point.z() << ")";
  return text.str();
}

/// 4 sqrt(3) area / (sum of squared edge lengths): 1 for an equilateral triangle, 0 for a degenerate one.
double triangleQuality(const Point& a, const Point& b, const Point& c) {
  const double twiceArea = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length());
  const double squaredEdges = (b - a).squared_length() + (c - b).squared_length() + (a - c).squared_length();
  return squaredEdges > 0.0 ? 2.0 * std::sqrt(3.0) * twiceArea / squaredEdges : 0.0;
}

/// Edge-collapse filter (CGAL asks it right before each collapse): refuses a placement that makes a triangle
/// of the collapsed edge's star worse than kCoarseningMinimumTriangleQuality (unless it was already worse),
/// that turns a triangle's normal by more than the angle whose cosine is minimumNormalCosine, or whose
/// volume change would take the sum of the absolute volume changes of the collapses made above volumeBudget
/// [m^3] (volumeSpent, updated), or that lies outside the input's bounding box.
struct CollapseGuard {
  double minimumNormalCosine = 0.0;
  double volumeBudget = 0.0;
  double* volumeSpent = nullptr;
  /// Corners of the input's bounding box [m]: a placement outside it (below the keel, beyond the ends or
  /// the beam) is refused, so that the main dimensions stay the file's.
  Eigen::Vector3d low = Eigen::Vector3d::Zero();
  Eigen::Vector3d high = Eigen::Vector3d::Zero();

  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(
      const Profile& profile, boost::optional<typename Profile::Point> placement) const {
    if (!placement) {
      return placement;
    }
    const Eigen::Vector3d place(placement->x(), placement->y(), placement->z());
    if ((place.array() < low.array()).any() || (place.array() > high.array()).any()) {
      return boost::none;
    }
    const auto& points = profile.vertex_point_map();
    const auto& triangles = profile.triangles();
    // Signed volume of the tetrahedron (origin, a, b, c) times 6: the surface's volume is the sum over its
    // triangles (closed by the waterplane, whose vertices do not move).
    const auto tetrahedron = [](const Point& a, const Point& b, const Point& c) {
      return CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN));
    };
    double volumeChange = 0.0;
    // The first triangles are the (at most two) incident to the collapsed edge, which disappear; in the
    // others, v1 is the vertex that moves to the placement.
    auto triangle = triangles.begin();
    const int removed = (profile.left_face_exists() ? 1 : 0) + (profile.right_face_exists() ? 1 : 0);
    for (int r = 0; r < removed; ++r, ++triangle) {
      volumeChange -=
          tetrahedron(get(points, triangle->v0), get(points, triangle->v1), get(points, triangle->v2));
    }
    for (; triangle != triangles.end(); ++triangle) {
      const Point& a = get(points, triangle->v0);
      const Point& b = get(points, triangle->v1);
      const Point& c = get(points, triangle->v2);
      const double after = triangleQuality(a, *placement, c);
      if (after < kCoarseningMinimumTriangleQuality && after < triangleQuality(a, b, c)) {
        return boost::none;
      }
      const auto normalBefore = CGAL::cross_product(b - a, c - a);
      const auto normalAfter = CGAL::cross_product(*placement - a, c - a);
      const double lengths = std::sqrt(normalBefore.squared_length() * normalAfter.squared_length());
      if (!(CGAL::scalar_product(normalBefore, normalAfter) >= minimumNormalCosine * lengths)) {
        return boost::none;
      }
      volumeChange += tetrahedron(a, *placement, c) - tetrahedron(a, b, c);
    }
    volumeChange = std::abs(volumeChange) / 6.0;
    if (*volumeSpent + volumeChange > volumeBudget) {
      return boost::none;
    }
    *volumeSpent += volumeChange;  // the filter is asked right before the collapse is made
    return placement;
  }
};

/// Stops the collapses once the mesh has at most targetFaces faces.
struct FaceCountStop {
  std::size_t targetFaces;
  template <typename Cost, typename Profile>
  bool operator()(const Cost& /*cost*/, const Profile& profile, std::size_t /*initialEdges*/,
                  std::size_t /*currentEdges*/) const {
    return profile.surface_mesh().number_of_faces() <= targetFaces;
  }
};

std::vector<HalfedgeIndex> borderHalfedges(const TriangleMesh& surface) {
  std::vector<HalfedgeIndex> border;
  repair::border_halfedges(surface, std::back_inserter(border));
  return border;
}

}  // namespace

CoarsenedSurface coarsenToPanelCount(const mesh::PanelMesh& wetted, Eigen::Index targetPanels,
                                     double gapTolerance, double waterlineTolerance) {
  CoarsenedSurface result;
  const mesh::EdgeTopology topology = mesh::analyzeEdges(wetted);
  const mesh::OpenEdgeClasses openEdges =
      mesh::classifyOpenEdges(wetted, topology, gapTolerance, waterlineTolerance);
  result.seamSnapTolerance = 2.0 * openEdges.largestSeamGap + waterlineTolerance;

  TriangleMesh surface;
  std::vector<VertexIndex> vertexOf;
  vertexOf.reserve(static_cast<std::size_t>(wetted.vertexCount()));
  for (Eigen::Index v = 0; v < wetted.vertexCount(); ++v) {
    vertexOf.push_back(
        surface.add_vertex(Point(wetted.vertices()(v, 0), wetted.vertices()(v, 1), wetted.vertices()(v, 2))));
  }
  auto addTriangle = [&](int a, int b, int c, Eigen::Index panel) {
    const auto at = [&](int v) { return vertexOf[static_cast<std::size_t>(v)]; };
    if (surface.add_face(at(a), at(b), at(c)) == TriangleMesh::null_face()) {
      std::ostringstream message;
      message
          << "wetted panel " << panel + 1
          << " cannot be joined to its neighbours for coarsening (an edge used twice in the same direction, "
             "or a vertex where separate fans of panels meet): the surface is not an oriented 2-manifold";
      throw MeshError(message.str());
    }
  };
  for (Eigen::Index p = 0; p < wetted.panelCount(); ++p) {
    const auto& corners = wetted.panels()[static_cast<std::size_t>(p)].vertices;
    if (wetted.panels()[static_cast<std::size_t>(p)].isTriangle()) {
      addTriangle(corners[0], corners[1], corners[2], p);
    } else if ((wetted.corner(p, 2) - wetted.corner(p, 0)).norm() <=
               (wetted.corner(p, 3) - wetted.corner(p, 1)).norm()) {
      addTriangle(corners[0], corners[1], corners[2], p);
      addTriangle(corners[0], corners[2], corners[3], p);
    } else {
      addTriangle(corners[0], corners[1], corners[3], p);
      addTriangle(corners[1], corners[2], corners[3], p);
    }
  }

  // Close the seams: vertices of open edges off z = 0 snap onto the open edges and vertices of the other
  // side within the tolerance (splitting those edges), then coincident open edges are stitched. Waterline
  // vertices get tolerance 0, so they are not moved.
  const auto onWaterline = [&](VertexIndex v) {
    return std::abs(surface.point(v).z()) <= waterlineTolerance;
  };
  auto snapTolerance = surface.add_property_map<VertexIndex, double>("v:snap_tolerance", 0.0).first;
  Eigen::Index openEdgesOffWaterline = 0;
  for (const HalfedgeIndex h : borderHalfedges(surface)) {
    const bool waterlineEdge = onWaterline(surface.source(h)) && onWaterline(surface.target(h));
    openEdgesOffWaterline += waterlineEdge ? 0 : 1;
    for (const VertexIndex v : {surface.source(h), surface.target(h)}) {
      snapTolerance[v] = onWaterline(v) ? 0.0 : result.seamSnapTolerance;
    }
  }
  if (openEdgesOffWaterline > 0) {
    repair::experimental::snap_borders(surface, snapTolerance);
    repair::stitch_borders(surface);
  }
  surface.remove_property_map(snapTolerance);

  const std::vector<HalfedgeIndex> border = borderHalfedges(surface);
  std::vector<HalfedgeIndex> unclosed;
  std::copy_if(border.begin(), border.end(), std::back_inserter(unclosed), [&](HalfedgeIndex h) {
    return !onWaterline(surface.source(h)) || !onWaterline(surface.target(h));
  });
  if (!unclosed.empty()) {
    throw MeshError("its seams could not be closed for coarsening: " + std::to_string(unclosed.size()) +
                    " open edges off the waterline remain after snapping within " +
                    std::to_string(result.seamSnapTolerance) + " m, the first between " +
                    pointText(surface.point(surface.source(unclosed.front()))) + " and " +
                    pointText(surface.point(surface.target(unclosed.front()))) +
                    "; use it at its own panel count or more");
  }
  auto constrained = surface.add_property_map<EdgeIndex, bool>("e:waterline", false).first;
  for (const HalfedgeIndex h : border) {
    constrained[surface.edge(h)] = true;
    for (const VertexIndex v : {surface.source(h), surface.target(h)}) {
      const Point& p = surface.point(v);
      surface.point(v) = Point(p.x(), p.y(), 0.0);
    }
  }
  result.closedSeamEdges = openEdgesOffWaterline;
  result.waterlineEdges = static_cast<Eigen::Index>(border.size());
  result.trianglesBeforeCollapse = static_cast<Eigen::Index>(surface.number_of_faces());

  double volumeSpent = 0.0;
  const auto [low, high] = wetted.bounds();
  const CollapseGuard guard{std::cos(degreesToRadians(kCoarseningMaximumNormalTurnDegrees)),
                            kCoarseningVolumeBudget * std::abs(mesh::enclosedVolume(wetted)), &volumeSpent,
                            low, high};
  using Placement =
      simplification::Constrained_placement<simplification::LindstromTurk_placement<TriangleMesh>,
                                            decltype(constrained)>;
  simplification::edge_collapse(
      surface, FaceCountStop{static_cast<std::size_t>(std::max<Eigen::Index>(targetPanels, 1))},
      CGAL::parameters::edge_is_constrained_map(constrained)
          .get_cost(simplification::Edge_length_cost<TriangleMesh>())
          .get_placement(Placement(constrained))
          .filter(guard));
  surface.collect_garbage();
  result.collapseVolumeChange = volumeSpent;

  mesh::VertexMatrix vertices(static_cast<Eigen::Index>(surface.number_of_vertices()), 3);
  for (const VertexIndex v : surface.vertices()) {
    const Point& p = surface.point(v);
    vertices.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  std::vector<mesh::Panel> panels;
  panels.reserve(surface.number_of_faces());
  for (const auto face : surface.faces()) {
    std::array<int, 3> corners{};
    std::size_t corner = 0;
    for (const VertexIndex v : CGAL::vertices_around_face(surface.halfedge(face), surface)) {
      corners[corner++] = static_cast<int>(v.idx());
    }
    panels.push_back(mesh::Panel::triangle(corners[0], corners[1], corners[2]));
  }
  result.mesh = mesh::PanelMesh(std::move(vertices), std::move(panels));
  return result;
}

}  // namespace helmwave::io
