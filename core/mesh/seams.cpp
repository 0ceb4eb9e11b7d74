#include "core/mesh/seams.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "core/mesh/mesh_building.hpp"

namespace helmwave::mesh {
namespace {

double segmentDistance(const Eigen::Vector3d& point, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((point - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (point - (a + t * ab)).norm();
}

/// Uniform grid over segments: each segment is listed in every cell its box (grown by reach) touches.
class SegmentGrid {
 public:
  SegmentGrid(const std::vector<std::array<Eigen::Vector3d, 2>>& segments, double cell, double reach)
      : cell_(cell) {
    for (std::size_t s = 0; s < segments.size(); ++s) {
      const Eigen::Vector3d low = segments[s][0].cwiseMin(segments[s][1]).array() - reach;
      const Eigen::Vector3d high = segments[s][0].cwiseMax(segments[s][1]).array() + reach;
      const Key from = key(low);
      const Key to = key(high);
      for (long long i = from[0]; i <= to[0]; ++i) {
        for (long long j = from[1]; j <= to[1]; ++j) {
          for (long long k = from[2]; k <= to[2]; ++k) {
            cells_[Key{{i, j, k}}].push_back(static_cast<int>(s));
          }
        }
      }
    }
  }
  /// Segments whose grown box may contain point.
  const std::vector<int>& near(const Eigen::Vector3d& point) const {
    static const std::vector<int> none;
    const auto found = cells_.find(key(point));
    return found == cells_.end() ? none : found->second;
  }

 private:
  using Key = std::array<long long, 3>;
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return std::hash<long long>()(k[0] * 73856093LL ^ k[1] * 19349663LL ^ k[2] * 83492791LL);
    }
  };
  Key key(const Eigen::Vector3d& point) const {
    return {{static_cast<long long>(std::floor(point.x() / cell_)),
             static_cast<long long>(std::floor(point.y() / cell_)),
             static_cast<long long>(std::floor(point.z() / cell_))}};
  }
  double cell_;
  std::unordered_map<Key, std::vector<int>, KeyHash> cells_;
};

double diagonalOf(const PanelMesh& mesh) {
  if (mesh.empty()) {
    return 0.0;
  }
  const auto [low, high] = mesh.bounds();
  return (high - low).norm();
}

}  // namespace

OpenEdgeClasses classifyOpenEdges(const PanelMesh& mesh, const EdgeTopology& topology, double gapTolerance,
                                  double waterlineTolerance, bool exemptWaterline) {
  OpenEdgeClasses classes;
  const VertexMatrix& v = mesh.vertices();
  std::vector<std::array<Eigen::Vector3d, 2>> segments;
  segments.reserve(topology.boundaryEdges.size());
  double longest = 0.0;
  for (const auto& edge : topology.boundaryEdges) {
    segments.push_back({{v.row(edge[0]).transpose(), v.row(edge[1]).transpose()}});
    longest = std::max(longest, (segments.back()[1] - segments.back()[0]).norm());
  }
  if (segments.empty()) {
    return classes;
  }
  const double cell = std::max({longest, gapTolerance, 1e-300});
  const SegmentGrid grid(segments, cell, gapTolerance);
  for (std::size_t e = 0; e < segments.size(); ++e) {
    const auto& [a, b] = segments[e];
    if (exemptWaterline && std::abs(a.z()) <= waterlineTolerance && std::abs(b.z()) <= waterlineTolerance) {
      classes.waterline.push_back(static_cast<int>(e));
      continue;
    }
    const double allowed = std::min(gapTolerance, kSeamGapPerEdgeLength * (b - a).norm());
    double widest = 0.0;
    for (const double s : {0.25, 0.5, 0.75}) {
      const Eigen::Vector3d point = a + s * (b - a);
      double nearest = std::numeric_limits<double>::infinity();
      for (int other : grid.near(point)) {
        if (other != static_cast<int>(e)) {
          const auto& segment = segments[static_cast<std::size_t>(other)];
          nearest = std::min(nearest, segmentDistance(point, segment[0], segment[1]));
        }
      }
      widest = std::max(widest, nearest);
    }
    if (widest <= allowed) {
      classes.seams.push_back(static_cast<int>(e));
      classes.largestSeamGap = std::max(classes.largestSeamGap, widest);
    } else if (!exemptWaterline && std::abs(a.z()) <= waterlineTolerance &&
               std::abs(b.z()) <= waterlineTolerance) {
      classes.waterline.push_back(static_cast<int>(e));
    } else {
      classes.holes.push_back(static_cast<int>(e));
    }
  }
  return classes;
}

OpenEdgeClasses classifyOpenEdges(const PanelMesh& mesh, const EdgeTopology& topology) {
  const double diagonal = diagonalOf(mesh);
  return classifyOpenEdges(mesh, topology, kSeamGapRelative * diagonal, kWaterlineRelative * diagonal);
}

WaterlineRepair closeWaterline(const PanelMesh& wetted, double gapTolerance, double waterlineTolerance) {
  WaterlineRepair repair;
  VertexMatrix vertices = wetted.vertices();
  for (Eigen::Index i = 0; i < vertices.rows(); ++i) {
    if (std::abs(vertices(i, 2)) <= waterlineTolerance) {
      vertices(i, 2) = 0.0;
    }
  }
  // The waterline runs opposite to the panels' traversal: following[to] = from.
  const EdgeTopology topology = analyzeEdges(wetted);
  std::unordered_map<int, int> following;
  std::unordered_set<int> hasPredecessor;
  for (const auto& edge : topology.boundaryEdges) {
    if (vertices(edge[0], 2) == 0.0 && vertices(edge[1], 2) == 0.0) {
      following.emplace(edge[1], edge[0]);
      hasPredecessor.insert(edge[0]);
    }
  }
  // Chain ends: a chain starts where no edge arrives and stops where none leaves.
  std::vector<int> starts;
  std::vector<int> ends;
  for (const auto& [from, to] : following) {
    if (hasPredecessor.count(from) == 0) {
      starts.push_back(from);
    }
    if (following.count(to) == 0) {
      ends.push_back(to);
    }
  }
  std::sort(starts.begin(), starts.end());
  std::sort(ends.begin(), ends.end());
  // Join each end to the nearest free start within the gap, closest pairs first.
  struct Candidate {
    double distance;
    int end;
    int start;
  };
  std::vector<Candidate> candidates;
  for (int end : ends) {
    for (int start : starts) {
      const double distance = (vertices.row(end) - vertices.row(start)).norm();
      if (distance <= gapTolerance) {
        candidates.push_back({distance, end, start});
      }
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.distance != y.distance ? x.distance < y.distance : x.end < y.end;
  });
  std::vector<int> replacement(static_cast<std::size_t>(vertices.rows()));
  for (std::size_t i = 0; i < replacement.size(); ++i) {
    replacement[i] = static_cast<int>(i);
  }
  std::unordered_set<int> usedEnds;
  std::unordered_set<int> usedStarts;
  for (const Candidate& candidate : candidates) {
    if (usedEnds.count(candidate.end) != 0 || usedStarts.count(candidate.start) != 0) {
      continue;
    }
    usedEnds.insert(candidate.end);
    usedStarts.insert(candidate.start);
    vertices.row(candidate.end) = 0.5 * (vertices.row(candidate.end) + vertices.row(candidate.start));
    replacement[static_cast<std::size_t>(candidate.start)] = candidate.end;
    ++repair.joinedGaps;
    repair.largestJoinedGap = std::max(repair.largestJoinedGap, candidate.distance);
  }
  std::unordered_map<int, int> previous;
  for (const auto& [from, to] : following) {
    previous.emplace(to, from);
  }
  for (int end : ends) {
    if (usedEnds.count(end) == 0) {
      // Walk back to the start of the chain that ends here, to report both ends.
      int first = end;
      for (std::size_t guard = 0; guard < following.size() && previous.count(first) != 0; ++guard) {
        first = previous.at(first);
      }
      repair.unclosedEnds.push_back({{vertices.row(first).transpose(), vertices.row(end).transpose()}});
    }
  }
  std::vector<Panel> panels = wetted.panels();
  if (repair.joinedGaps > 0) {
    for (Panel& panel : panels) {
      for (int c = 0; c < panel.cornerCount(); ++c) {
        auto& index = panel.vertices[static_cast<std::size_t>(c)];
        index = replacement[static_cast<std::size_t>(index)];
      }
    }
  }
  repair.wetted.mesh = PanelMesh(std::move(vertices), std::move(panels));
  repair.wetted.waterlines = extractWaterlines(repair.wetted.mesh, 0.0);
  return repair;
}

}  // namespace helmwave::mesh
