#include "core/bem/influence_matrix.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/parallel_for.hpp"

namespace helmwave::bem {

namespace {

/// Dunavant degree-5 rule on a triangle: barycentric points and weights (sum 1).
struct TriangleRule {
  std::array<std::array<double, 3>, 7> points;
  std::array<double, 7> weights;
};

const TriangleRule& dunavant7() {
  static const TriangleRule rule = [] {
    const double a1 = 0.059715871789770, b1 = 0.470142064105115;
    const double a2 = 0.797426985353087, b2 = 0.101286507323456;
    const double w1 = 0.132394152788506, w2 = 0.125939180544827;
    TriangleRule r;
    r.points = {{{{1.0 / 3, 1.0 / 3, 1.0 / 3}},
                 {{a1, b1, b1}},
                 {{b1, a1, b1}},
                 {{b1, b1, a1}},
                 {{a2, b2, b2}},
                 {{b2, a2, b2}},
                 {{b2, b2, a2}}}};
    r.weights = {{0.225, w1, w1, w1, w2, w2, w2}};
    return r;
  }();
  return rule;
}

}  // namespace

std::vector<SourcePanel> makeSourcePanels(const mesh::PanelMesh& mesh) {
  std::vector<SourcePanel> panels;
  panels.reserve(static_cast<std::size_t>(mesh.panelCount()));
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    const mesh::Panel& panel = mesh.panels()[static_cast<std::size_t>(p)];
    std::array<Eigen::Vector3d, 4> corners;
    for (int c = 0; c < panel.cornerCount(); ++c) {
      corners[static_cast<std::size_t>(c)] = mesh.corner(p, c);
    }
    try {
      panels.push_back(makeSourcePanel(corners.data(), panel.cornerCount()));
    } catch (const MeshError& error) {
      throw MeshError("panel " + std::to_string(p) + ": " + error.what());
    }
  }
  return panels;
}

SourcePanel mirroredInZ(const SourcePanel& panel) {
  std::array<Eigen::Vector3d, 4> corners;
  for (int c = 0; c < panel.cornerCount; ++c) {
    Eigen::Vector3d p = panel.corners[static_cast<std::size_t>(panel.cornerCount - 1 - c)];
    p.z() = -p.z();
    corners[static_cast<std::size_t>(c)] = p;
  }
  return makeSourcePanel(corners.data(), panel.cornerCount);
}

PanelQuadrature panelQuadrature(const SourcePanel& panel) {
  PanelQuadrature quadrature;
  const TriangleRule& rule = dunavant7();
  const auto addTriangle = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                               double share) {
    const double area = 0.5 * (b - a).cross(c - a).norm();
    for (std::size_t k = 0; k < rule.weights.size(); ++k) {
      quadrature.points.push_back(rule.points[k][0] * a + rule.points[k][1] * b + rule.points[k][2] * c);
      quadrature.weights.push_back(share * rule.weights[k] * area);
    }
  };
  const auto& v = panel.corners;
  if (panel.cornerCount == 4) {
    // Split along the shorter diagonal (a property of the shape, not of where the vertex list starts; a
    // mirror image computes the same lengths from the same coordinates up to sign), or along both with half
    // the weight each when they are exactly equal (a rectangle).
    const double first = (v[2] - v[0]).squaredNorm();
    const double second = (v[3] - v[1]).squaredNorm();
    if (first <= second) {
      const double share = first == second ? 0.5 : 1.0;
      addTriangle(v[0], v[1], v[2], share);
      addTriangle(v[0], v[2], v[3], share);
    }
    if (second <= first) {
      const double share = first == second ? 0.5 : 1.0;
      addTriangle(v[1], v[2], v[3], share);
      addTriangle(v[1], v[3], v[0], share);
    }
  } else {
    addTriangle(v[0], v[1], v[2], 1.0);
  }
  return quadrature;
}

double averagedNormalDerivative(const SourcePanel& target, const PanelQuadrature& source) {
  double sum = 0.0;
  for (std::size_t k = 0; k < source.points.size(); ++k) {
    sum += source.weights[k] * panelSolidAngle(target, source.points[k]);
  }
  return sum / target.area;
}

Eigen::Vector3d averagedGradient(const SourcePanel& target, const PanelQuadrature& source) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < source.points.size(); ++k) {
    sum -= source.weights[k] * exactSourceInfluence(target, source.points[k]).gradient;
  }
  return sum / target.area;
}

Eigen::MatrixX3d panelCentroids(const std::vector<SourcePanel>& panels) {
  Eigen::MatrixX3d result(static_cast<Eigen::Index>(panels.size()), 3);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    result.row(static_cast<Eigen::Index>(i)) = panels[i].centroid.transpose();
  }
  return result;
}

Eigen::MatrixX3d panelNormals(const std::vector<SourcePanel>& panels) {
  Eigen::MatrixX3d result(static_cast<Eigen::Index>(panels.size()), 3);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    result.row(static_cast<Eigen::Index>(i)) = panels[i].normal.transpose();
  }
  return result;
}

namespace {

InfluenceMatrices assemble(const std::vector<SourcePanel>& sources, const Eigen::MatrixX3d& points,
                           const Eigen::MatrixX3d& normals, const std::vector<int>& selfIndex,
                           const AssemblyRequest& request, const std::vector<SourcePanel>* targets,
                           ProgressSink* progress) {
  const Eigen::Index rows = points.rows();
  const Eigen::Index columns = static_cast<Eigen::Index>(sources.size());
  if (normals.rows() != rows) {
    throw InputError("assembleInfluence: " + std::to_string(rows) + " points but " +
                     std::to_string(normals.rows()) + " normals");
  }
  // Inverse map: for source j, the point lying on it (or -1).
  std::vector<int> pointOnSource(static_cast<std::size_t>(columns), -1);
  for (std::size_t i = 0; i < selfIndex.size(); ++i) {
    const int j = selfIndex[i];
    if (j >= 0 && j < columns) {
      pointOnSource[static_cast<std::size_t>(j)] = static_cast<int>(i);
    }
  }
  InfluenceMatrices result;
  if (request.potential) {
    result.potential.resize(rows, columns);
  }
  if (request.normalDerivative) {
    result.normalDerivative.resize(rows, columns);
  }
  const double imageSign = request.image == ImagePlane::OddInZ ? -1.0 : 1.0;
  // Transposed copies so that a column sweep reads contiguous memory.
  const Eigen::Matrix3Xd pointColumns = points.transpose();
  const Eigen::Matrix3Xd normalColumns = normals.transpose();
  std::atomic<std::size_t> done{0};
  std::mutex progressMutex;
  const std::size_t reportEvery = std::max<std::size_t>(1, static_cast<std::size_t>(columns) / 100);
  parallelFor(0, static_cast<std::size_t>(columns), [&](std::size_t column) {
    if (progress != nullptr && column % 16 == 0) {
      throwIfCancelled(progress);
    }
    const SourcePanel& source = sources[column];
    const Eigen::Index j = static_cast<Eigen::Index>(column);
    const int onPanel = pointOnSource[column];
    double* potentialColumn = request.potential ? result.potential.col(j).data() : nullptr;
    double* derivativeColumn = request.normalDerivative ? result.normalDerivative.col(j).data() : nullptr;
    for (Eigen::Index i = 0; i < rows; ++i) {
      const Eigen::Vector3d x = pointColumns.col(i);
      const SourceInfluence influence = i == onPanel ? exactSourceInfluence(source, source.centroid)
                                                     : sourceInfluence(source, x, request.options);
      if (potentialColumn != nullptr) {
        potentialColumn[i] = influence.potential;
      }
      if (derivativeColumn != nullptr) {
        derivativeColumn[i] = normalColumns.col(i).dot(influence.gradient);
      }
    }
    if (request.image != ImagePlane::None) {
      const SourcePanel image = mirroredInZ(source);
      for (Eigen::Index i = 0; i < rows; ++i) {
        const SourceInfluence influence = sourceInfluence(image, pointColumns.col(i), request.options);
        if (potentialColumn != nullptr) {
          potentialColumn[i] += imageSign * influence.potential;
        }
        if (derivativeColumn != nullptr) {
          derivativeColumn[i] += imageSign * normalColumns.col(i).dot(influence.gradient);
        }
      }
    }
    if (targets != nullptr && derivativeColumn != nullptr && request.averagingFactor > 0.0) {
      // Close targets: replace the centroid value by the average over the target panel (flux-conserving).
      const bool withImage = request.image != ImagePlane::None;
      const SourcePanel image = withImage ? mirroredInZ(source) : source;
      const PanelQuadrature quadrature = panelQuadrature(source);
      const PanelQuadrature imageQuadrature = withImage ? panelQuadrature(image) : PanelQuadrature{};
      for (Eigen::Index i = 0; i < rows; ++i) {
        if (i == onPanel) {
          continue;  // the average of the self term is -2 pi, as at the centroid
        }
        const SourcePanel& target = (*targets)[static_cast<std::size_t>(i)];
        const double reach = request.averagingFactor * std::max(target.diameter, source.diameter);
        const Eigen::Vector3d x = pointColumns.col(i);
        const Eigen::Vector3d normal = normalColumns.col(i);
        if ((x - source.centroid).squaredNorm() < reach * reach) {
          derivativeColumn[i] += averagedNormalDerivative(target, quadrature) -
                                 normal.dot(sourceInfluence(source, x, request.options).gradient);
        }
        if (withImage && (x - image.centroid).squaredNorm() < reach * reach) {
          derivativeColumn[i] +=
              imageSign * (averagedNormalDerivative(target, imageQuadrature) -
                           normal.dot(sourceInfluence(image, x, request.options).gradient));
        }
      }
    }
    const std::size_t finished = done.fetch_add(1) + 1;
    if (progress != nullptr && finished % reportEvery == 0) {
      const std::lock_guard<std::mutex> lock(progressMutex);
      progress->report(static_cast<double>(finished) / static_cast<double>(columns),
                       "assembling influence matrix");
    }
  });
  return result;
}

}  // namespace

InfluenceMatrices assembleInfluence(const std::vector<SourcePanel>& sources, const Eigen::MatrixX3d& points,
                                    const Eigen::MatrixX3d& normals, const std::vector<int>& selfIndex,
                                    const AssemblyRequest& request, ProgressSink* progress) {
  return assemble(sources, points, normals, selfIndex, request, nullptr, progress);
}

InfluenceMatrices assembleSelfInfluence(const std::vector<SourcePanel>& panels,
                                        const AssemblyRequest& request, ProgressSink* progress) {
  std::vector<int> self(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i) {
    self[i] = static_cast<int>(i);
  }
  return assemble(panels, panelCentroids(panels), panelNormals(panels), self, request, &panels, progress);
}

}  // namespace helmwave::bem
