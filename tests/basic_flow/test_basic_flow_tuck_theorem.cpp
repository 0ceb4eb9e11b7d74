// The double-body m-terms against Tuck's theorem (Ogilvie & Tuck 1969, MIT report 013, "Tuck's theorem"):
// for a steady flow W tangent to the hull (W.n = 0) that runs along the waterline on z = 0, and any smooth
// phi that vanishes on z = 0 (so the waterline line integral drops out),
//   int_S m_j phi dS = -int_S n_j (W . grad phi) dS,      j = 1..6,
// with m_{1..3} = -(n.grad) W and m_{4..6} = -(n.grad)(x cross W). The left side uses the second derivatives
// of the basic flow (the panel fits of BasicFlow::mTerms), the right side only the surface velocity and an
// exact gradient, so the identity checks the m-terms on a hull without an analytic flow. Test fields: the
// harmonic polynomials phi = x z, y z, z, x^2 z - z^3 / 3 (all zero on z = 0).
//
// Measured (U = 1 m/s surge, 300 panels; residual = largest |lhs_j - rhs_j| over the fields, moments divided
// by the hull length, relative to the largest rhs component over all fields and modes): sphere (the
// hemisphere and its image) 1.5%; Wigley 32% (phi = x z, heave), 29% (x^2 z, surge), 14% (z). Before the
// sharp-edge fix of the fits (neighbours across the stem, stern and keel excluded) the Wigley residual was 25
// times the largest term (m_1 up to 800 1/s on the stern panels against 0.2-1.9 1/s from finite differences
// of the flow off the hull). What is left on the Wigley does not shrink with refinement (heave / x z: 32% at
// 300 panels, 26% at 1200): at a sharp edge the double-body velocity gradient is singular (a wedge of
// interior angle beta has grad W ~ r^(pi/(2 pi - beta) - 2)), so the m-terms near the stem and the keel are
// not resolved by any panel fit; the weak (Tuck) form avoids them where the solver can use it (the force, see
// core/seakeeping/time_domain_solver.hpp ConvectiveForceForm) but the body condition still uses them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"

namespace {

using helmwave::basic_flow::BasicFlow;
using helmwave::basic_flow::BasicFlowOptions;
using helmwave::basic_flow::Motion;

struct TestField {
  const char* name;
  std::function<double(const Eigen::Vector3d&)> value;
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> gradient;
};

std::vector<TestField> testFields() {
  return {
      {"x z", [](const Eigen::Vector3d& p) { return p.x() * p.z(); },
       [](const Eigen::Vector3d& p) { return Eigen::Vector3d(p.z(), 0.0, p.x()); }},
      {"y z", [](const Eigen::Vector3d& p) { return p.y() * p.z(); },
       [](const Eigen::Vector3d& p) { return Eigen::Vector3d(0.0, p.z(), p.y()); }},
      {"z", [](const Eigen::Vector3d& p) { return p.z(); },
       [](const Eigen::Vector3d&) { return Eigen::Vector3d(0.0, 0.0, 1.0); }},
      {"x^2 z - z^3/3",
       [](const Eigen::Vector3d& p) { return p.x() * p.x() * p.z() - p.z() * p.z() * p.z() / 3.0; },
       [](const Eigen::Vector3d& p) {
         return Eigen::Vector3d(2.0 * p.x() * p.z(), 0.0, p.x() * p.x() - p.z() * p.z());
       }},
  };
}

std::string text(const Eigen::Matrix<double, 6, 1>& values) {
  std::ostringstream stream;
  stream.precision(4);
  stream << values.transpose();
  return stream.str();
}

/// Worst relative residual of Tuck's identity over the test fields and the six modes.
double worstTuckResidual(const std::string& spec, int panels) {
  helmwave::mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = panels;
  const auto hull = helmwave::mesh::makeBuiltinHull(helmwave::ParameterSpec::parse(spec), meshOptions);
  const helmwave::mesh::PanelMesh& mesh = hull.wetted.mesh;
  BasicFlowOptions options;
  options.trailingWake = false;
  options.antisymmetricModes = false;
  const BasicFlow flow(mesh, options);
  const Motion motion{1.0, 0.0, 0.0};
  const Eigen::MatrixX3d relative = flow.relativeVelocity(motion);
  const auto mTerms = flow.mTerms(motion);
  // Moments are divided by the hull length, so that all six components are forces per unit flow.
  const Eigen::Vector3d extent = mesh.vertices().colwise().maxCoeff() - mesh.vertices().colwise().minCoeff();
  const double length = extent.maxCoeff();
  std::vector<Eigen::Matrix<double, 6, 1>> mTermSides, convectiveSides;
  double scale = 0.0;  // largest component of the exact side over all fields
  for (const TestField& field : testFields()) {
    Eigen::Matrix<double, 6, 1> mTermSide = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, 1> convectiveSide = Eigen::Matrix<double, 6, 1>::Zero();
    for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
      const Eigen::Vector3d x = mesh.centroids().row(p).transpose();
      const Eigen::Vector3d normal = mesh.normals().row(p).transpose();
      Eigen::Matrix<double, 6, 1> generalized;
      generalized << normal, x.cross(normal) / length;
      Eigen::Matrix<double, 6, 1> m = mTerms.row(p).transpose();
      m.tail<3>() /= length;
      const double area = mesh.areas()(p);
      mTermSide += area * m * field.value(x);
      convectiveSide -= area * generalized * relative.row(p).dot(field.gradient(x).transpose());
    }
    mTermSides.push_back(mTermSide);
    convectiveSides.push_back(convectiveSide);
    scale = std::max(scale, convectiveSide.cwiseAbs().maxCoeff());
  }
  double worst = 0.0;
  for (std::size_t f = 0; f < mTermSides.size(); ++f) {
    const double residual = (mTermSides[f] - convectiveSides[f]).cwiseAbs().maxCoeff() / scale;
    worst = std::max(worst, residual);
    std::printf(
        "%s, %d panels, phi = %s: int m phi [%s], -int n W.grad phi [%s] (moments / %.3g m); "
        "residual %.3g of the largest term\n",
        spec.c_str(), panels, testFields()[f].name, text(mTermSides[f]).c_str(),
        text(convectiveSides[f]).c_str(), length, residual);
  }
  return worst;
}

}  // namespace

// Sphere: the double-body flow is smooth; the identity holds to the panel discretisation (tolerance 3%,
// measured 1.5%).
TEST(BasicFlowTuckTheorem, SphereMTerms) {
  EXPECT_LT(worstTuckResidual("hemisphere:r=1", 300), 0.03);
}

// Wigley: sharp stem, stern and keel. Tolerance 40% (measured 32%; fitting through the panels across the
// edges gives 2500%).
TEST(BasicFlowTuckTheorem, WigleyMTermsAtSharpEdges) {
  EXPECT_LT(worstTuckResidual("wigley", 300), 0.40);
}
