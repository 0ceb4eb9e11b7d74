// The straight-course double-body flow of a mirror-symmetric hull is mirror-symmetric: at mirror panels (y ->
// -y) the relative velocity W has equal x and z and opposite y components, and the m-terms m1, m3, m5 are
// equal, m2, m4, m6 opposite, to 1e-9 of their largest values. The S-175 (mirror-symmetric wetted mesh) at
// unit surge, no trailing sheet. With the panel quadrature split along the 0-2 diagonal of every
// quadrilateral, W differed by 0.019 U between the two bow-face panels beside the centre plane and the
// m-terms by 0.3 % of their largest value at the transom (bem::panelQuadrature).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"

namespace {

using helmwave::basic_flow::BasicFlow;
using helmwave::basic_flow::BasicFlowOptions;
using helmwave::basic_flow::Motion;

}  // namespace

TEST(BasicFlowMirror, StraightCourseFlowOfTheS175IsMirrorSymmetric) {
  helmwave::mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 800;
  const auto hull = helmwave::mesh::makeBuiltinHull(helmwave::ParameterSpec::parse("s175"), meshOptions);
  const helmwave::mesh::PanelMesh& mesh = hull.wetted.mesh;
  BasicFlowOptions options;
  options.trailingWake = false;
  options.antisymmetricModes = false;
  const BasicFlow flow(mesh, options);
  const Motion surge{1.0, 0.0, 0.0};
  const Eigen::MatrixX3d relative = flow.relativeVelocity(surge);
  const Eigen::MatrixXd mTerms = flow.mTerms(surge);
  const Eigen::MatrixX3d& centroids = mesh.centroids();
  const Eigen::Index n = mesh.panelCount();
  double worstVelocity = 0.0, worstMTerm = 0.0, velocityScale = 0.0, mTermScale = 0.0;
  Eigen::Index worstVelocityPanel = -1, worstMTermPanel = -1;
  for (Eigen::Index p = 0; p < n; ++p) {
    Eigen::Index mirror = -1;
    double nearest = 1e300;
    for (Eigen::Index q = 0; q < n; ++q) {
      const double distance = std::hypot(centroids(q, 0) - centroids(p, 0), centroids(q, 1) + centroids(p, 1),
                                         centroids(q, 2) - centroids(p, 2));
      if (distance < nearest) {
        nearest = distance;
        mirror = q;
      }
    }
    ASSERT_LT(nearest, 1e-9 * hull.length) << "panel " << p << " has no mirror";
    const Eigen::Vector3d flip(1.0, -1.0, 1.0);
    const double velocityError =
        (relative.row(p).transpose() - relative.row(mirror).transpose().cwiseProduct(flip)).norm();
    if (velocityError > worstVelocity) {
      worstVelocity = velocityError;
      worstVelocityPanel = p;
    }
    velocityScale = std::max(velocityScale, relative.row(p).norm());
    const double signs[6] = {1.0, -1.0, 1.0, -1.0, 1.0, -1.0};
    for (int j = 0; j < 6; ++j) {
      const double error = std::abs(mTerms(p, j) - signs[j] * mTerms(mirror, j));
      if (error > worstMTerm) {
        worstMTerm = error;
        worstMTermPanel = p;
      }
      mTermScale = std::max(mTermScale, std::abs(mTerms(p, j)));
    }
  }
  EXPECT_LT(worstVelocity, 1e-9 * velocityScale)
      << "worst panel " << worstVelocityPanel << " at " << centroids.row(worstVelocityPanel);
  EXPECT_LT(worstMTerm, 1e-9 * mTermScale)
      << "worst panel " << worstMTermPanel << " at " << centroids.row(worstMTermPanel) << ": m "
      << mTerms.row(worstMTermPanel);
}
