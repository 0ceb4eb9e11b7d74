#include "core/drift/surface_fit.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "core/common/conventions.hpp"

namespace helmwave::drift {
namespace {

/// A surface-fit stencil whose weighted spread along its narrower tangential direction is below this fraction
/// of the wider one is taken as collinear (and widened by rings of neighbours).
constexpr double kCollinearStencil = 1e-2;

}  // namespace

HullNeighbourhood hullNeighbourhood(const mesh::PanelMesh& hull) {
  const Eigen::Index nH = hull.panelCount();
  const double size = (hull.vertices().colwise().maxCoeff() - hull.vertices().colwise().minCoeff()).norm();
  const double tolerance = 1e-9 * std::max(size, 1e-12);
  std::vector<std::vector<int>> vertexPanels(static_cast<std::size_t>(hull.vertexCount()));
  std::vector<int> canonical(static_cast<std::size_t>(hull.vertexCount()));
  {
    std::vector<int> order(static_cast<std::size_t>(hull.vertexCount()));
    for (std::size_t i = 0; i < order.size(); ++i)
      order[i] = static_cast<int>(i);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return hull.vertices()(a, 0) < hull.vertices()(b, 0); });
    for (std::size_t i = 0; i < order.size(); ++i) {
      const int a = order[i];
      canonical[static_cast<std::size_t>(a)] = a;
      for (std::size_t j = i; j-- > 0;) {
        const int b = order[j];
        if (hull.vertices()(a, 0) - hull.vertices()(b, 0) > tolerance)
          break;
        if ((hull.vertices().row(a) - hull.vertices().row(b)).norm() <= tolerance) {
          canonical[static_cast<std::size_t>(a)] = canonical[static_cast<std::size_t>(b)];
          break;
        }
      }
    }
  }
  for (Eigen::Index p = 0; p < nH; ++p) {
    const mesh::Panel& panel = hull.panels()[static_cast<std::size_t>(p)];
    for (int c = 0; c < panel.cornerCount(); ++c)
      vertexPanels[static_cast<std::size_t>(
                       canonical[static_cast<std::size_t>(panel.vertices[static_cast<std::size_t>(c)])])]
          .push_back(static_cast<int>(p));
  }
  HullNeighbourhood neighbourhood;
  neighbourhood.smooth.resize(static_cast<std::size_t>(nH));
  neighbourhood.atSharpEdge.assign(static_cast<std::size_t>(nH), 0);
  const double sharpEdge = std::cos(60.0 * kPi / 180.0);
  for (Eigen::Index p = 0; p < nH; ++p) {
    const Eigen::Vector3d normal = hull.normals().row(p).transpose();
    std::vector<int>& neighbours = neighbourhood.smooth[static_cast<std::size_t>(p)];
    const mesh::Panel& panel = hull.panels()[static_cast<std::size_t>(p)];
    for (int c = 0; c < panel.cornerCount(); ++c) {
      for (int q : vertexPanels[static_cast<std::size_t>(
               canonical[static_cast<std::size_t>(panel.vertices[static_cast<std::size_t>(c)])])]) {
        if (q == p || std::find(neighbours.begin(), neighbours.end(), q) != neighbours.end())
          continue;
        if (hull.normals().row(q).dot(normal.transpose()) > sharpEdge)
          neighbours.push_back(q);
        else
          neighbourhood.atSharpEdge[static_cast<std::size_t>(p)] = 1;
      }
    }
  }
  return neighbourhood;
}

std::array<Eigen::MatrixXcd, 3> surfaceFitGradient(const mesh::PanelMesh& hull,
                                                   const HullNeighbourhood& neighbourhood,
                                                   const Eigen::MatrixX3d& points,
                                                   const Eigen::MatrixXcd& values,
                                                   const Eigen::MatrixXcd& normalDerivative,
                                                   const std::vector<std::vector<ExtraPoint>>& extra) {
  const Eigen::Index nH = hull.panelCount();
  const Eigen::Index columns = values.cols();
  std::array<Eigen::MatrixXcd, 3> gradient;
  for (auto& component : gradient)
    component = Eigen::MatrixXcd::Zero(nH, columns);
  for (Eigen::Index p = 0; p < nH; ++p) {
    const Eigen::Vector3d normal = hull.normals().row(p).transpose();
    const Eigen::Vector3d centre = points.row(p).transpose();
    Eigen::Vector3d first = normal.unitOrthogonal();
    const Eigen::Vector3d second = normal.cross(first);
    const std::vector<int>& neighbours = neighbourhood.smooth[static_cast<std::size_t>(p)];
    Eigen::Matrix2d normalMatrix = Eigen::Matrix2d::Zero();
    Eigen::Matrix<std::complex<double>, 2, Eigen::Dynamic> rightHandSide =
        Eigen::Matrix<std::complex<double>, 2, Eigen::Dynamic>::Zero(2, columns);
    const auto addPoint = [&](const Eigen::Vector3d& x, const Eigen::RowVectorXcd& value) {
      const Eigen::Vector3d offset = x - centre;
      const Eigen::Vector2d tangential(offset.dot(first), offset.dot(second));
      const double distanceSquared = tangential.squaredNorm();
      if (!(distanceSquared > 0.0))
        return;
      const double weight = 1.0 / distanceSquared;
      normalMatrix += weight * tangential * tangential.transpose();
      const Eigen::RowVectorXcd difference =
          value - values.row(p) - offset.dot(normal) * normalDerivative.row(p);
      rightHandSide.row(0) += weight * tangential.x() * difference;
      rightHandSide.row(1) += weight * tangential.y() * difference;
    };
    for (int q : neighbours)
      addPoint(points.row(q).transpose(), values.row(q));
    for (const ExtraPoint& point : extra[static_cast<std::size_t>(p)])
      addPoint(point.point, point.value);
    // Neighbours in a line (a strip of --side-strips beside kept panels, whose hanging nodes share no
    // vertex with it) leave one tangential direction undetermined: widen the stencil.
    const auto collinear = [&] {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(normalMatrix, Eigen::EigenvaluesOnly);
      return !(spread.eigenvalues()(0) > kCollinearStencil * spread.eigenvalues()(1));
    };
    // Widen ring by ring: a strip in the middle of K strips reaches the panels beside its column only through
    // the strips between it and the column's top or bottom, which share the column's original corners.
    if (collinear()) {
      std::vector<int> stencil = neighbours, ring = neighbours;
      do {
        std::vector<int> nextRing;
        for (int q : ring)
          for (int r : neighbourhood.smooth[static_cast<std::size_t>(q)])
            if (r != p && std::find(stencil.begin(), stencil.end(), r) == stencil.end()) {
              stencil.push_back(r);
              nextRing.push_back(r);
            }
        for (int r : nextRing)
          addPoint(points.row(r).transpose(), values.row(r));
        ring = std::move(nextRing);
      } while (!ring.empty() && collinear());
    }
    if (std::abs(normalMatrix.determinant()) < 1e-12 * normalMatrix.squaredNorm())
      continue;  // isolated panel: no tangential gradient
    const Eigen::Matrix2d inverse = normalMatrix.inverse();
    const Eigen::Matrix<std::complex<double>, 2, Eigen::Dynamic> tangentialGradient =
        inverse.cast<std::complex<double>>() * rightHandSide;
    for (int c = 0; c < 3; ++c) {
      gradient[static_cast<std::size_t>(c)].row(p) = first(c) * tangentialGradient.row(0) +
                                                     second(c) * tangentialGradient.row(1) +
                                                     normal(c) * normalDerivative.row(p);
    }
  }
  return gradient;
}

}  // namespace helmwave::drift
