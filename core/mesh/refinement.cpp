#include "core/mesh/refinement.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <tuple>
#include <utility>
#include <vector>

#include "core/common/errors.hpp"

namespace helmwave::mesh {
namespace {

double panelArea(const std::vector<Eigen::Vector3d>& points, const Panel& panel) {
  const auto at = [&](int c) {
    return points[static_cast<std::size_t>(panel.vertices[static_cast<std::size_t>(c)])];
  };
  if (panel.isTriangle()) {
    return 0.5 * (at(1) - at(0)).cross(at(2) - at(0)).norm();
  }
  return 0.5 * (at(2) - at(0)).cross(at(3) - at(1)).norm();
}

/// The mesh's vertices as a growable list.
std::vector<Eigen::Vector3d> pointsOf(const PanelMesh& mesh) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(mesh.vertexCount()));
  for (Eigen::Index v = 0; v < mesh.vertexCount(); ++v) {
    points.push_back(mesh.vertices().row(v).transpose());
  }
  return points;
}

PanelMesh meshFrom(const std::vector<Eigen::Vector3d>& points, std::vector<Panel> panels) {
  VertexMatrix vertices(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) {
    vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  return PanelMesh(std::move(vertices), std::move(panels));
}

/// Points on the mesh's edges, each made once: the neighbours that divide the same edge share them.
class EdgePoints {
 public:
  explicit EdgePoints(std::vector<Eigen::Vector3d>& points) : points_(points) {}
  /// The point at fraction k / n of the edge from vertex a to vertex b (0 < k < n).
  int at(int a, int b, int k, int n) {
    const auto key = std::make_tuple(std::min(a, b), std::max(a, b), a < b ? k : n - k, n);
    const auto [found, added] = made_.emplace(key, 0);
    if (added) {
      const Eigen::Vector3d from = points_[static_cast<std::size_t>(a)];
      const Eigen::Vector3d to = points_[static_cast<std::size_t>(b)];
      const double t = static_cast<double>(k) / n;
      // Halves as 0.5 (a + b), so that refineToPanelCount's midpoints are what they were.
      const Eigen::Vector3d point =
          2 * k == n ? Eigen::Vector3d(0.5 * (from + to)) : Eigen::Vector3d((1.0 - t) * from + t * to);
      points_.push_back(point);
      found->second = static_cast<int>(points_.size()) - 1;
    }
    return found->second;
  }

 private:
  std::vector<Eigen::Vector3d>& points_;
  std::map<std::tuple<int, int, int, int>, int> made_;
};

}  // namespace

PanelMesh refineToPanelCount(const PanelMesh& mesh, Eigen::Index targetPanels) {
  if (targetPanels <= mesh.panelCount()) {
    return mesh;
  }
  std::vector<Eigen::Vector3d> points = pointsOf(mesh);
  points.reserve(static_cast<std::size_t>(mesh.vertexCount() + 2 * (targetPanels - mesh.panelCount())));
  std::vector<Panel> panels = mesh.panels();
  // Largest area first; the index breaks ties so that the result does not depend on the queue.
  using Entry = std::pair<double, Eigen::Index>;
  auto before = [](const Entry& x, const Entry& y) {
    return x.first != y.first ? x.first < y.first : x.second > y.second;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(before)> largest(before);
  for (std::size_t p = 0; p < panels.size(); ++p) {
    largest.emplace(panelArea(points, panels[p]), static_cast<Eigen::Index>(p));
  }
  // An edge's midpoint is made once: a neighbour that splits the same edge later shares it.
  EdgePoints edgePoints(points);
  auto midpoint = [&](int a, int b) { return edgePoints.at(a, b, 1, 2); };
  auto length = [&](int a, int b) {
    return (points[static_cast<std::size_t>(a)] - points[static_cast<std::size_t>(b)]).norm();
  };
  while (static_cast<Eigen::Index>(panels.size()) < targetPanels) {
    const Eigen::Index index = largest.top().second;
    largest.pop();
    const Panel panel = panels[static_cast<std::size_t>(index)];
    const auto& v = panel.vertices;
    Panel first;
    Panel second;
    if (panel.isTriangle()) {
      int longest = 0;
      for (int c = 1; c < 3; ++c) {
        if (length(v[static_cast<std::size_t>(c)], v[static_cast<std::size_t>((c + 1) % 3)]) >
            length(v[static_cast<std::size_t>(longest)], v[static_cast<std::size_t>((longest + 1) % 3)])) {
          longest = c;
        }
      }
      const int a = v[static_cast<std::size_t>(longest)];
      const int b = v[static_cast<std::size_t>((longest + 1) % 3)];
      const int c = v[static_cast<std::size_t>((longest + 2) % 3)];
      const int m = midpoint(a, b);
      first = Panel::triangle(a, m, c);
      second = Panel::triangle(m, b, c);
    } else {
      // Split across the longer pair of opposite edges: (0-1, 2-3) or (1-2, 3-0).
      const bool across01 =
          length(v[0], v[1]) + length(v[2], v[3]) >= length(v[1], v[2]) + length(v[3], v[0]);
      const int s = across01 ? 0 : 1;
      const int a = v[static_cast<std::size_t>(s)];
      const int b = v[static_cast<std::size_t>(s + 1)];
      const int c = v[static_cast<std::size_t>((s + 2) % 4)];
      const int d = v[static_cast<std::size_t>((s + 3) % 4)];
      const int ab = midpoint(a, b);
      const int cd = midpoint(c, d);
      first = Panel::quad(a, ab, cd, d);
      second = Panel::quad(ab, b, c, cd);
    }
    panels[static_cast<std::size_t>(index)] = first;
    panels.push_back(second);
    largest.emplace(panelArea(points, first), index);
    largest.emplace(panelArea(points, second), static_cast<Eigen::Index>(panels.size()) - 1);
  }
  return meshFrom(points, std::move(panels));
}

PanelMesh splitSidePanels(const PanelMesh& mesh, int strips) {
  if (strips <= 1) {
    return mesh;
  }
  std::vector<Eigen::Vector3d> points = pointsOf(mesh);
  // Division point k of the edge a-b (k = 1 .. strips-1 counted from a), made once for both panels beside it.
  EdgePoints edgePoints(points);
  auto division = [&](int a, int b, int k) { return edgePoints.at(a, b, k, strips); };
  std::vector<Panel> panels;
  panels.reserve(mesh.panels().size() * static_cast<std::size_t>(strips));
  for (std::size_t p = 0; p < mesh.panels().size(); ++p) {
    const Panel& panel = mesh.panels()[p];
    if (panel.isTriangle() ||
        std::abs(mesh.normals()(static_cast<Eigen::Index>(p), 2)) >= kSidePanelNormalZLimit) {
      panels.push_back(panel);
      continue;
    }
    const auto& v = panel.vertices;
    const auto rise = [&](int a, int b) {
      return std::abs(points[static_cast<std::size_t>(a)].z() - points[static_cast<std::size_t>(b)].z());
    };
    // Divide the pair (1-2, 3-0) or (0-1, 2-3), whichever rises more; s is the first corner of the kept pair.
    const bool divide12 = rise(v[1], v[2]) + rise(v[3], v[0]) >= rise(v[0], v[1]) + rise(v[2], v[3]);
    const int s = divide12 ? 0 : 1;
    const int a = v[static_cast<std::size_t>(s)];
    const int b = v[static_cast<std::size_t>(s + 1)];
    const int c = v[static_cast<std::size_t>((s + 2) % 4)];
    const int d = v[static_cast<std::size_t>((s + 3) % 4)];
    // Edge a-b is kept; b-c and d-a are divided: strip k runs from fraction k to k+1 along b->c and a->d.
    int previousB = b;
    int previousA = a;
    for (int k = 1; k <= strips; ++k) {
      const int nextB = k == strips ? c : division(b, c, k);
      const int nextA = k == strips ? d : division(a, d, k);
      panels.push_back(Panel::quad(previousA, previousB, nextB, nextA));
      previousA = nextA;
      previousB = nextB;
    }
  }
  return meshFrom(points, std::move(panels));
}

PanelMesh splitWaterlineRow(const PanelMesh& mesh, double depth, double cutDeeperThan) {
  if (!(depth > 0.0) || !std::isfinite(depth)) {
    throw InputError("the depth of the waterline strip must be a positive length in m");
  }
  if (!(cutDeeperThan == 0.0 || (cutDeeperThan >= depth && std::isfinite(cutDeeperThan)))) {
    throw InputError("the depth below which a waterline panel is cut must be at least the strip's depth");
  }
  std::vector<Eigen::Vector3d> points = pointsOf(mesh);
  const double size =
      mesh.vertexCount() > 0
          ? (mesh.vertices().colwise().maxCoeff() - mesh.vertices().colwise().minCoeff()).norm()
          : 0.0;
  const double onWaterline = 1e-9 * std::max(size, 1.0);
  const auto z = [&](int vertex) { return points[static_cast<std::size_t>(vertex)].z(); };
  // The point `depth` below the waterline on the edge from waterline vertex w to vertex q, made once per
  // edge so that both panels beside it share it.
  std::map<std::pair<int, int>, int> divisions;
  const auto division = [&](int w, int q) {
    const auto [found, added] = divisions.emplace(std::make_pair(std::min(w, q), std::max(w, q)), 0);
    if (added) {
      const Eigen::Vector3d from = points[static_cast<std::size_t>(w)];
      const Eigen::Vector3d to = points[static_cast<std::size_t>(q)];
      points.push_back(from + (depth / (from.z() - to.z())) * (to - from));
      found->second = static_cast<int>(points.size()) - 1;
    }
    return found->second;
  };
  std::vector<Panel> panels;
  panels.reserve(mesh.panels().size() + mesh.panels().size() / 4);
  const double reaches = -(1.0 + 1e-9) * std::max(depth, cutDeeperThan);
  for (const Panel& panel : mesh.panels()) {
    const int corners = panel.cornerCount();
    const auto corner = [&](int c) { return panel.vertices[static_cast<std::size_t>(c % corners)]; };
    // s: the first corner of the waterline edge (corners s and s + 1 on z = 0, the others deeper than depth).
    int s = -1;
    for (int c = 0; c < corners; ++c) {
      bool below = true;
      for (int k = 2; k < corners; ++k) {
        below = below && z(corner(c + k)) < reaches;
      }
      if (std::abs(z(corner(c))) <= onWaterline && std::abs(z(corner(c + 1))) <= onWaterline && below) {
        s = c;
      }
    }
    if (s < 0) {
      panels.push_back(panel);
      continue;
    }
    const int a = corner(s);
    const int b = corner(s + 1);
    // Edges b-c and d-a rise from the waterline (c = d: the apex of a triangle); the top strip runs from a-b
    // down to depth.
    const int c = corner(s + 2);
    const int d = corner(s + corners - 1);
    const int belowB = division(b, c);
    const int belowA = division(a, d);
    panels.push_back(Panel::quad(a, b, belowB, belowA));
    panels.push_back(corners == 4 ? Panel::quad(belowA, belowB, c, d) : Panel::triangle(belowA, belowB, c));
  }
  return meshFrom(points, std::move(panels));
}

}  // namespace helmwave::mesh
