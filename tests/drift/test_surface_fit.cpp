// The surface fit of the near-field drift (core/drift/surface_fit.hpp) on a stencil with hanging nodes: a
// column of a hull's side cut into strips in depth between columns that were not cut, as `--side-strips`
// leaves it next to panels it keeps. The middle strips then share no vertex with the columns beside them.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/drift/surface_fit.hpp"
#include "core/mesh/panel_mesh.hpp"

using namespace helmwave;

namespace {

using Complex = std::complex<double>;

/// The side of a vertical body about the z axis, radius r(z) = radius + bulge (z / depth)^2, its angles
/// shifted by twist z^2 [deg] at depth z, facing +x: three columns of panels between the angles -15, -5, 5
/// and 15 degrees, from z = -depth to the waterline. The outer columns are one panel each; the middle column
/// is cut into `strips` panels, so the points where its strips meet lie on the outer panels' edges (hanging
/// nodes). Normals point out (+x).
mesh::PanelMesh sideWithACutColumn(int strips, double bulge, double twistDegreesPerSquareMetre = 0.0) {
  constexpr double kRadius = 5.0, kDepth = 2.0;
  const std::array<double, 4> angles{{-15.0, -5.0, 5.0, 15.0}};
  std::vector<Eigen::Vector3d> points;
  const auto vertex = [&](double angleDegrees, double z) {
    const double angle = (angleDegrees + twistDegreesPerSquareMetre * z * z) * kPi / 180.0;
    const double radius = kRadius + bulge * (z / kDepth) * (z / kDepth);
    points.emplace_back(radius * std::cos(angle), radius * std::sin(angle), z);
    return static_cast<int>(points.size()) - 1;
  };
  std::vector<mesh::Panel> panels;
  for (int column : {0, 2}) {
    const int a = vertex(angles[column], -kDepth), b = vertex(angles[column + 1], -kDepth);
    const int c = vertex(angles[column + 1], 0.0), d = vertex(angles[column], 0.0);
    panels.push_back(mesh::Panel::quad(a, b, c, d));
  }
  for (int s = 0; s < strips; ++s) {
    const double bottom = -kDepth + kDepth * s / strips, top = -kDepth + kDepth * (s + 1) / strips;
    const int a = vertex(angles[1], bottom), b = vertex(angles[2], bottom);
    const int c = vertex(angles[2], top), d = vertex(angles[1], top);
    panels.push_back(mesh::Panel::quad(a, b, c, d));
  }
  mesh::VertexMatrix vertices(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    vertices.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  return mesh::PanelMesh(vertices, panels);
}

/// A harmonic test potential and its gradient, two columns: a linear field and a smooth wave-like one,
/// phi_2 = i e^{k z} cos(k y) (k = 0.4 1/m).
struct TestField {
  static constexpr double kWaveNumber = 0.4;
  static Eigen::RowVector2cd value(const Eigen::Vector3d& x) {
    const double k = kWaveNumber;
    return {Complex(0.7 * x.x() - 0.4 * x.y() + 0.2 * x.z(), 0.3 * x.x() + 0.5 * x.z()),
            Complex(0.0, std::exp(k * x.z()) * std::cos(k * x.y()))};
  }
  static std::array<Eigen::RowVector2cd, 3> gradient(const Eigen::Vector3d& x) {
    const double k = kWaveNumber, decay = std::exp(k * x.z());
    return {{Eigen::RowVector2cd(Complex(0.7, 0.3), Complex(0.0, 0.0)),
             Eigen::RowVector2cd(Complex(-0.4, 0.0), Complex(0.0, -k * decay * std::sin(k * x.y()))),
             Eigen::RowVector2cd(Complex(0.2, 0.5), Complex(0.0, k * decay * std::cos(k * x.y())))}};
  }
};

/// The fitted gradient of TestField at the centroids, and per panel and column the largest component error.
Eigen::MatrixXd fitErrors(const mesh::PanelMesh& hull) {
  const Eigen::Index n = hull.panelCount();
  Eigen::MatrixXcd values(n, 2), normalDerivative(n, 2);
  for (Eigen::Index p = 0; p < n; ++p) {
    const Eigen::Vector3d x = hull.centroids().row(p).transpose();
    values.row(p) = TestField::value(x);
    const auto exact = TestField::gradient(x);
    normalDerivative.row(p) =
        hull.normals()(p, 0) * exact[0] + hull.normals()(p, 1) * exact[1] + hull.normals()(p, 2) * exact[2];
  }
  const drift::HullNeighbourhood neighbourhood = drift::hullNeighbourhood(hull);
  const std::vector<std::vector<drift::ExtraPoint>> noExtra(static_cast<std::size_t>(n));
  const std::array<Eigen::MatrixXcd, 3> fitted =
      drift::surfaceFitGradient(hull, neighbourhood, hull.centroids(), values, normalDerivative, noExtra);
  Eigen::MatrixXd errors = Eigen::MatrixXd::Zero(n, 2);
  for (Eigen::Index p = 0; p < n; ++p) {
    const auto exact = TestField::gradient(hull.centroids().row(p).transpose());
    for (int c = 0; c < 3; ++c)
      for (Eigen::Index k = 0; k < 2; ++k)
        errors(p, k) = std::max(errors(p, k), std::abs(fitted[static_cast<std::size_t>(c)](p, k) -
                                                       exact[static_cast<std::size_t>(c)](k)));
  }
  return errors;
}

}  // namespace

// The middle strips' only vertex-sharing neighbours are the strips above and below: a stencil in a line.
TEST(SurfaceFit, StripsBesideUncutPanelsSeeOnlyTheStripsAboveAndBelow) {
  const mesh::PanelMesh hull = sideWithACutColumn(4, 0.0);
  const drift::HullNeighbourhood neighbourhood = drift::hullNeighbourhood(hull);
  // Panels 0 and 1 are the outer columns, 2-5 the strips from the bottom up.
  EXPECT_EQ(neighbourhood.smooth[3], (std::vector<int>{2, 4}));
  EXPECT_EQ(neighbourhood.smooth[4], (std::vector<int>{3, 5}));
  EXPECT_EQ(neighbourhood.smooth[2].size(), 3u);  // the strip above and both outer panels (shared corners)
  for (char sharp : neighbourhood.atSharpEdge)
    EXPECT_EQ(sharp, 0);
}

// A linear field is fitted exactly on any stencil that spans the tangent plane. The middle strips' own
// stencil does not: without the widening to the second ring their gradient along the waterline is lost.
TEST(SurfaceFit, ALinearFieldIsExactOnStripsBesideUncutPanels) {
  const mesh::PanelMesh hull = sideWithACutColumn(4, 0.0);
  const Eigen::MatrixXd errors = fitErrors(hull);
  for (Eigen::Index p = 0; p < hull.panelCount(); ++p)
    EXPECT_LT(errors(p, 0), 1e-12) << "panel " << p;
}

// On a curved, slightly twisted side the middle strips' centroids are nearly, not exactly, in a line: the fit
// then divides by a nearly singular matrix, which turned the tanker's 4-strip head-sea drift from -6.7 into
// +23 745 (docs/mesh-import-wamit.md) before such stencils were widened. With the widening the smooth field's
// gradient on the strips is as good as on the uncut panels (first order in the panel size: within 10 % of the
// gradient's size 0.4). The twist of 1 deg/m^2 leaves a spread ratio of a few 1e-3: a threshold of 1e-3
// misses it (errors 0.6-0.7).
TEST(SurfaceFit, ASmoothFieldOnNearlyCollinearStripsIsAsGoodAsOnTheirNeighbours) {
  for (int strips : {3, 4, 8}) {
    for (double twist : {0.0, 0.2, 1.0}) {
      const mesh::PanelMesh hull = sideWithACutColumn(strips, 0.05, twist);
      const Eigen::MatrixXd errors = fitErrors(hull);
      for (Eigen::Index p = 0; p < hull.panelCount(); ++p) {
        EXPECT_LT(errors(p, 0), 1e-9) << strips << " strips, twist " << twist << ", panel " << p;
        EXPECT_LT(errors(p, 1), 0.04) << strips << " strips, twist " << twist << ", panel " << p;
      }
    }
  }
}
