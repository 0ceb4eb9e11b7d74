#include "core/mesh/mesh_checks.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <sstream>
#include <unordered_map>

#include "core/common/errors.hpp"

namespace helmwave::mesh {
namespace {

std::uint64_t edgeKey(int a, int b) {
  const auto low = static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::min(a, b)));
  const auto high = static_cast<std::uint64_t>(static_cast<std::uint32_t>(std::max(a, b)));
  return (low << 32) | high;
}

/// One use of an edge by a panel: the panel and whether it runs from the smaller to the larger index.
struct EdgeUse {
  int panel;
  bool forward;
};

using EdgeMap = std::unordered_map<std::uint64_t, std::vector<EdgeUse>>;

EdgeMap buildEdgeMap(const PanelMesh& mesh) {
  EdgeMap edges;
  edges.reserve(static_cast<std::size_t>(mesh.panelCount()) * 2);
  for (std::size_t p = 0; p < mesh.panels().size(); ++p) {
    const Panel& panel = mesh.panels()[p];
    const int corners = panel.cornerCount();
    for (int c = 0; c < corners; ++c) {
      const int a = panel.vertices[static_cast<std::size_t>(c)];
      const int b = panel.vertices[static_cast<std::size_t>((c + 1) % corners)];
      if (a == b) {
        continue;
      }
      edges[edgeKey(a, b)].push_back(EdgeUse{static_cast<int>(p), a < b});
    }
  }
  return edges;
}

std::string pointText(const Eigen::RowVector3d& point) {
  std::ostringstream text;
  text.precision(6);
  text << "(" << point(0) << ", " << point(1) << ", " << point(2) << ")";
  return text.str();
}

/// True when some panel of group has an open edge (used by that panel alone) with an end off z = 0.
bool openOffWaterline(const PanelMesh& mesh, const EdgeMap& edges, const std::vector<int>& group,
                      double onWaterline) {
  for (int p : group) {
    const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    const int corners = panel.cornerCount();
    for (int c = 0; c < corners; ++c) {
      const int a = panel.vertices[static_cast<std::size_t>(c)];
      const int b = panel.vertices[static_cast<std::size_t>((c + 1) % corners)];
      if (a != b && edges.at(edgeKey(a, b)).size() == 1 &&
          (std::abs(mesh.vertices()(a, 2)) > onWaterline || std::abs(mesh.vertices()(b, 2)) > onWaterline)) {
        return true;
      }
    }
  }
  return false;
}

/// Number of crossings of the ray origin + t direction (t > 0) with the panels of mesh (quads as two
/// triangles; Moeller-Trumbore).
int rayCrossings(const PanelMesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  int crossings = 0;
  auto crosses = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d e1 = b - a;
    const Eigen::Vector3d e2 = c - a;
    const Eigen::Vector3d h = direction.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-300) {
      return false;
    }
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(h) / det;
    if (u < 0.0 || u > 1.0) {
      return false;
    }
    const Eigen::Vector3d q = s.cross(e1);
    const double w = direction.dot(q) / det;
    return w >= 0.0 && u + w <= 1.0 && e2.dot(q) / det > 0.0;
  };
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    const Eigen::Vector3d a = mesh.corner(p, 0);
    const Eigen::Vector3d b = mesh.corner(p, 1);
    const Eigen::Vector3d c = mesh.corner(p, 2);
    crossings += crosses(a, b, c) ? 1 : 0;
    if (!mesh.panels()[static_cast<std::size_t>(p)].isTriangle()) {
      crossings += crosses(a, c, mesh.corner(p, 3)) ? 1 : 0;
    }
  }
  return crossings;
}

/// +1 when the normals of group point out of the body that the whole mesh (closed, or closed by z = 0)
/// bounds, -1 when into it, 0 when undecided: from points just off a few of its panels along their normals,
/// a ray mostly downward (never reaching z = 0 from below) crosses the surface an even number of times
/// outside and an odd number inside; the majority of the `samples` rays (odd: no tie) decides.
int outwardVote(const PanelMesh& mesh, const std::vector<int>& group, double size, int samples) {
  const std::size_t stride = std::max<std::size_t>(1, group.size() / static_cast<std::size_t>(samples));
  int vote = 0;
  int sample = 0;
  for (std::size_t i = 0; i < group.size() && sample < samples; i += stride, ++sample) {
    const int p = group[i];
    if (!(mesh.areas()(p) > 0.0)) {
      continue;
    }
    const double offset = std::min(0.05 * std::sqrt(mesh.areas()(p)), 1e-3 * size);
    const Eigen::Vector3d origin =
        mesh.centroids().row(p).transpose() + offset * mesh.normals().row(p).transpose();
    // Irrational-looking tilts keep the ray off edges and vertices of regular meshes.
    const Eigen::Vector3d direction =
        Eigen::Vector3d(0.1234567 * (1 + sample % 3), -0.0765432 * (1 + sample % 2), -1.0).normalized();
    vote += rayCrossings(mesh, origin, direction) % 2 == 0 ? 1 : -1;
  }
  return vote > 0 ? 1 : (vote < 0 ? -1 : 0);
}

}  // namespace

EdgeTopology analyzeEdges(const PanelMesh& mesh) {
  EdgeTopology topology;
  const EdgeMap edges = buildEdgeMap(mesh);
  topology.edgeCount = edges.size();
  for (std::size_t p = 0; p < mesh.panels().size(); ++p) {
    // Walk panels in order so that the result does not depend on the hash order.
    const Panel& panel = mesh.panels()[p];
    const int corners = panel.cornerCount();
    for (int c = 0; c < corners; ++c) {
      const int a = panel.vertices[static_cast<std::size_t>(c)];
      const int b = panel.vertices[static_cast<std::size_t>((c + 1) % corners)];
      if (a == b) {
        continue;
      }
      const auto& uses = edges.at(edgeKey(a, b));
      if (uses.size() == 1) {
        topology.boundaryEdges.push_back({{a, b}});
        topology.boundaryEdgePanels.push_back(static_cast<int>(p));
      } else if (uses.size() > 2 && uses.front().panel == static_cast<int>(p)) {
        topology.nonManifoldEdges.push_back({{std::min(a, b), std::max(a, b)}});
        topology.nonManifoldEdgeUse.push_back(static_cast<int>(uses.size()));
      }
    }
  }
  return topology;
}

std::vector<Eigen::Index> findDegeneratePanels(const PanelMesh& mesh, double relativeTolerance) {
  std::vector<Eigen::Index> degenerate;
  if (mesh.empty()) {
    return degenerate;
  }
  const auto [low, high] = mesh.bounds();
  const double diagonal = (high - low).norm();
  const double threshold = relativeTolerance * diagonal * diagonal;
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    bool repeated = false;
    for (int i = 0; i < panel.cornerCount(); ++i) {
      for (int j = i + 1; j < panel.cornerCount(); ++j) {
        repeated = repeated ||
                   panel.vertices[static_cast<std::size_t>(i)] == panel.vertices[static_cast<std::size_t>(j)];
      }
    }
    if (repeated || !(mesh.areas()(p) > threshold)) {
      degenerate.push_back(p);
    }
  }
  return degenerate;
}

std::vector<Eigen::Index> findNonFiniteVertices(const VertexMatrix& vertices) {
  std::vector<Eigen::Index> bad;
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    if (!vertices.row(v).allFinite()) {
      bad.push_back(v);
    }
  }
  return bad;
}

double enclosedVolume(const PanelMesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    volume += mesh.centroids()(p, 2) * mesh.normals()(p, 2) * mesh.areas()(p);
  }
  return volume;
}

OrientationResult orientPanels(const PanelMesh& mesh) {
  const EdgeMap edges = buildEdgeMap(mesh);
  const std::size_t panelTotal = mesh.panels().size();
  std::vector<int> component(panelTotal, -1);
  std::vector<char> flip(panelTotal, 0);
  OrientationResult result;
  std::vector<std::vector<int>> members;
  for (std::size_t seed = 0; seed < panelTotal; ++seed) {
    if (component[seed] >= 0) {
      continue;
    }
    const int id = result.components++;
    members.emplace_back();
    std::deque<int> queue{static_cast<int>(seed)};
    component[seed] = id;
    while (!queue.empty()) {
      const int p = queue.front();
      queue.pop_front();
      members.back().push_back(p);
      const Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
      const int corners = panel.cornerCount();
      for (int c = 0; c < corners; ++c) {
        const int a = panel.vertices[static_cast<std::size_t>(c)];
        const int b = panel.vertices[static_cast<std::size_t>((c + 1) % corners)];
        if (a == b) {
          continue;
        }
        const auto& uses = edges.at(edgeKey(a, b));
        if (uses.size() != 2) {
          continue;  // boundary or non-manifold: no orientation constraint across it
        }
        const bool forwardHere = a < b;
        for (const EdgeUse& use : uses) {
          if (use.panel == p) {
            continue;
          }
          // Two consistently oriented panels traverse a shared edge in opposite directions.
          const char neighbourFlip =
              static_cast<char>(flip[static_cast<std::size_t>(p)] ^ (use.forward == forwardHere));
          const auto q = static_cast<std::size_t>(use.panel);
          if (component[q] < 0) {
            component[q] = id;
            flip[q] = neighbourFlip;
            queue.push_back(use.panel);
          } else if (flip[q] != neighbourFlip) {
            throw MeshError("the surface is not orientable: panel " + std::to_string(use.panel) +
                            " cannot be oriented consistently with its neighbour panel " + std::to_string(p) +
                            " (Moebius-like or self-overlapping surface)");
          }
        }
      }
    }
  }
  std::vector<Panel> panels = mesh.panels();
  for (std::size_t p = 0; p < panelTotal; ++p) {
    if (flip[p]) {
      Panel& panel = panels[p];
      if (panel.isTriangle()) {
        std::swap(panel.vertices[1], panel.vertices[2]);
      } else {
        std::swap(panel.vertices[1], panel.vertices[3]);
      }
    }
  }
  PanelMesh consistent(mesh.vertices(), panels);
  // Outward: flip a whole component when its enclosed volume is negative.
  const auto [low, high] =
      mesh.empty() ? std::make_pair(Eigen::Vector3d::Zero().eval(), Eigen::Vector3d::Zero().eval())
                   : mesh.bounds();
  const Eigen::Vector3d extent = high - low;
  const double volumeScale = std::max(extent(0) * extent(1) * extent(2), std::pow(extent.norm(), 3) * 1e-6);
  const double onWaterline = 1e-6 * extent.norm();
  for (const auto& group : members) {
    double volume = 0.0;
    for (int p : group) {
      volume += consistent.centroids()(p, 2) * consistent.normals()(p, 2) * consistent.areas()(p);
    }
    // The volume test holds for a part that is closed or closed by the plane z = 0. A patch of a
    // non-conforming mesh (open along its seams) is oriented by whether its normals point out of the whole.
    int outward = 0;
    if (openOffWaterline(consistent, edges, group, onWaterline)) {
      // 9 rays per patch; fewer (down to 1) when patches times panels is large, to bound the work.
      const double work = static_cast<double>(members.size()) * static_cast<double>(mesh.panelCount());
      const int samples = work > 0.0 ? 2 * std::clamp(static_cast<int>(1e7 / work), 0, 4) + 1 : 9;
      outward = outwardVote(consistent, group, extent.norm(), samples);
    } else if (std::abs(volume) > 1e-9 * volumeScale) {
      outward = volume > 0.0 ? 1 : -1;
    }
    if (outward == 0) {
      ++result.undecidedComponents;
      continue;
    }
    if (outward < 0) {
      for (int p : group) {
        const auto index = static_cast<std::size_t>(p);
        flip[index] = static_cast<char>(!flip[index]);
        Panel& panel = panels[index];
        if (panel.isTriangle()) {
          std::swap(panel.vertices[1], panel.vertices[2]);
        } else {
          std::swap(panel.vertices[1], panel.vertices[3]);
        }
      }
    }
  }
  for (char f : flip) {
    result.flippedPanels += f ? 1 : 0;
  }
  result.mesh = PanelMesh(mesh.vertices(), std::move(panels));
  return result;
}

std::vector<VertexMatrix> boundaryLoops(const PanelMesh& mesh) {
  const EdgeTopology topology = analyzeEdges(mesh);
  if (!topology.nonManifoldEdges.empty()) {
    const auto& edge = topology.nonManifoldEdges.front();
    throw MeshError("edge between vertices " + std::to_string(edge[0]) + " and " + std::to_string(edge[1]) +
                    " is shared by " + std::to_string(topology.nonManifoldEdgeUse.front()) +
                    " panels (non-manifold)");
  }
  // The waterline runs opposite to the panels' traversal: next[to] = from.
  std::unordered_map<int, int> next;
  for (const auto& edge : topology.boundaryEdges) {
    if (!next.emplace(edge[1], edge[0]).second) {
      throw MeshError("the open boundary touches itself at vertex " + std::to_string(edge[1]) + " " +
                      pointText(mesh.vertices().row(edge[1])));
    }
  }
  std::vector<VertexMatrix> loops;
  std::unordered_map<int, bool> used;
  for (const auto& edge : topology.boundaryEdges) {
    const int start = edge[1];
    if (used[start]) {
      continue;
    }
    std::vector<int> chain;
    int current = start;
    while (!used[current]) {
      used[current] = true;
      chain.push_back(current);
      const auto found = next.find(current);
      if (found == next.end()) {
        throw MeshError("the open boundary is not a closed loop: it ends at vertex " +
                        std::to_string(current) + " " + pointText(mesh.vertices().row(current)));
      }
      current = found->second;
    }
    if (current != start) {
      throw MeshError("the open boundary is not a simple closed loop at vertex " + std::to_string(current) +
                      " " + pointText(mesh.vertices().row(current)));
    }
    VertexMatrix loop(static_cast<Eigen::Index>(chain.size()), 3);
    for (std::size_t i = 0; i < chain.size(); ++i) {
      loop.row(static_cast<Eigen::Index>(i)) = mesh.vertices().row(chain[i]);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

void requireClosed(const PanelMesh& mesh, const std::string& what) {
  const EdgeTopology topology = analyzeEdges(mesh);
  if (!topology.boundaryEdges.empty()) {
    const auto& edge = topology.boundaryEdges.front();
    throw MeshError(what + ": the surface is open where a closed hull is needed: " +
                    std::to_string(topology.boundaryEdges.size()) + " open edges, the first between " +
                    pointText(mesh.vertices().row(edge[0])) + " and " +
                    pointText(mesh.vertices().row(edge[1])) + " (panel " +
                    std::to_string(topology.boundaryEdgePanels.front()) + ")");
  }
  if (!topology.nonManifoldEdges.empty()) {
    const auto& edge = topology.nonManifoldEdges.front();
    throw MeshError(what + ": " + std::to_string(topology.nonManifoldEdges.size()) +
                    " edges are shared by more than two panels (non-manifold), the first between " +
                    pointText(mesh.vertices().row(edge[0])) + " and " +
                    pointText(mesh.vertices().row(edge[1])));
  }
}

}  // namespace helmwave::mesh
