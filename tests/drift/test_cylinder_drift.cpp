// Mean drift force on a fixed vertical circular cylinder (r = 1 m, draft 4 m) in deep-water regular waves
// against the exact MacCamy-Fuchs result (maccamy_fuchs.hpp), near field and far field each, and the
// oracle itself against its short-wave limit 2/3 rho g A^2 a.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/common/conventions.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/source_field.hpp"
#include "tests/drift/maccamy_fuchs.hpp"

using namespace helmwave;

namespace {

constexpr double kRho = 1025.0;

struct CylinderRun {
  double exact = 0.0;
  double nearField = 0.0;
  double farField = 0.0;
  double nearFieldSway = 0.0;
  double nearFieldYaw = 0.0;
  double spread = 0.0;
  bool settled = false;
};

CylinderRun runFixedCylinder(
    double ka, int hullPanels, double controlRadius = 0.0,
    const seakeeping::FreeSurfaceGridOptions& grid = {},
    drift::WaterlineElevation elevation = drift::WaterlineElevation::FreeSurfaceExtrapolated) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = hullPanels;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("cylinder:r=1,draft=4"), meshOptions);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = 2.0;
  body.reference = Eigen::Vector3d(0.0, 0.0, -2.0);
  seakeeping::TimeDomainOptions options;
  options.rho = kRho;
  options.periods = 20;
  options.stepsPerPeriod = 0;  // automatic, as the CLI
  options.grid = grid;
  waves::RegularWaveParameters wave;
  wave.amplitude = 0.05;
  wave.omega = std::sqrt(ka * kGravity);
  wave.heading = 0.0;  // travelling towards +x
  const seakeeping::WaveResult result = seakeeping::runWave(body, wave, seakeeping::MotionModes{}, options);
  drift::MeanDriftOptions driftOptions;
  driftOptions.rho = kRho;
  driftOptions.controlRadius = controlRadius;
  driftOptions.waterlineElevation = elevation;
  const drift::MeanDriftLoads loads = drift::computeMeanDrift(body, result, wave, driftOptions);
  const double scale = kRho * kGravity * wave.amplitude * wave.amplitude * 1.0;
  CylinderRun run;
  run.exact = drift::testing::macCamyFuchsDriftCoefficient(ka);
  run.nearField = loads.nearField.total()(0) / scale;
  run.nearFieldSway = loads.nearField.total()(1) / scale;
  run.nearFieldYaw = loads.nearField.total()(5) / scale;
  run.farField = loads.farField ? loads.farField->forceX / scale : std::nan("");
  run.spread = loads.periodSpread;
  run.settled = result.settled;
  std::printf(
      "k a %.2f: exact %.4f near %.4f (%+.1f %%) far %.4f (%+.1f %%), spread %.3g, terms wl %.4f v2 %.4f\n",
      ka, run.exact, run.nearField, 100.0 * (run.nearField / run.exact - 1.0), run.farField,
      100.0 * (run.farField / run.exact - 1.0), run.spread, loads.nearField.waterline(0) / scale,
      loads.nearField.velocitySquared(0) / scale);
  return run;
}

}  // namespace

// The oracle: the short-wave limit of total reflection on the lit half is 2/3 rho g A^2 a; at k a = 40 the
// exact value is within 2 % of it. At k a -> 0 the drift force vanishes (as (k a)^3).
TEST(MacCamyFuchsOracle, TendsToTheShortWaveLimit) {
  EXPECT_NEAR(drift::testing::macCamyFuchsDriftCoefficient(40.0), 2.0 / 3.0, 0.02 * 2.0 / 3.0);
  EXPECT_LT(drift::testing::macCamyFuchsDriftCoefficient(0.1), 0.01);
  EXPECT_GT(drift::testing::macCamyFuchsDriftCoefficient(1.0),
            drift::testing::macCamyFuchsDriftCoefficient(0.5));
}

// The far-field formula of core/drift, evaluated with the exact field on control cylinders of 2 and 4 radii,
// gives the near-field value (momentum conservation): checks its terms and signs independently of the panels.
TEST(MacCamyFuchsOracle, FarFieldFormulaAgreesWithNearField) {
  for (const double ka : {0.5, 1.0, 2.0}) {
    const double nearField = drift::testing::macCamyFuchsDriftCoefficient(ka);
    for (const double ratio : {2.0, 4.0})
      EXPECT_NEAR(drift::testing::macCamyFuchsFarFieldCoefficient(ka, ratio) / nearField, 1.0, 1e-6)
          << "k a " << ka << ", R/a " << ratio;
  }
}

// k a = 1 (wave length 2 pi a), default numerics and the default 800-panel mesh: near field within 5 % of the
// exact value (measured -4.5 %; a sign error in either term or a missing waterline term is off by > 30 %),
// far field within 8 % (measured -4.6 %: it falls with the control radius, docs/drift.md), the transverse
// force and yaw moment zero by symmetry, the period-to-period spread small.
TEST(CylinderDrift, FixedCylinderMatchesMacCamyFuchsAtKaOne) {
  const CylinderRun run = runFixedCylinder(1.0, 800);
  EXPECT_NEAR(run.nearField / run.exact, 1.0, 0.05);
  EXPECT_NEAR(run.farField / run.exact, 1.0, 0.08);
  EXPECT_LT(std::abs(run.nearFieldSway), 1e-3 * run.exact);
  EXPECT_LT(std::abs(run.nearFieldYaw), 1e-3 * run.exact);
  EXPECT_TRUE(run.settled);
  EXPECT_LT(run.spread, 0.05);
}

// Convergence sweep (not in CI; scripts/validate-drift): hull panels, free-surface resolution and control
// radius at k a = 1 and 2.
TEST(CylinderDrift, DISABLED_WaterlineElevationChoice) {
  for (const double ka : {1.0, 2.0}) {
    for (const auto choice :
         {drift::WaterlineElevation::FreeSurfaceExtrapolated, drift::WaterlineElevation::FreeSurfaceFirstRing,
          drift::WaterlineElevation::SourcePotential})
      runFixedCylinder(ka, 800, 0.0, {}, choice);
  }
}

// The range k a 0.5-3 at the default 800 panels and at 1600 (scripts/validate-drift).
TEST(CylinderDrift, DISABLED_KaRange) {
  for (const int panels : {800, 1600})
    for (const double ka : {0.5, 1.0, 1.5, 2.0, 3.0})
      runFixedCylinder(ka, panels);
}

TEST(CylinderDrift, DISABLED_ControlRadius) {
  for (const double ka : {1.0, 2.0})
    for (const double radius : {1.5, 2.0, 2.5})
      runFixedCylinder(ka, 800, radius);
}

TEST(CylinderDrift, DISABLED_FineMeshes) {
  for (const double ka : {1.0, 2.0})
    for (const int panels : {1600, 3200})
      runFixedCylinder(ka, panels);
}

TEST(CylinderDrift, DISABLED_ConvergenceSweep) {
  for (const double ka : {1.0, 2.0}) {
    for (const int panels : {400, 800, 1600})
      runFixedCylinder(ka, panels);
    for (const double radius : {2.0, 3.0, 4.0})
      runFixedCylinder(ka, 800, radius);
    seakeeping::FreeSurfaceGridOptions fine;
    fine.panelsPerWavelength = 20.0;
    runFixedCylinder(ka, 800, 0.0, fine);
  }
}

// Diagnostic: the first-order potential and velocity on the cylinder wall against MacCamy-Fuchs, by row.
TEST(CylinderDrift, DISABLED_FirstOrderWallField) {
  const double ka = 2.0;
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 800;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("cylinder:r=1,draft=4"), meshOptions);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = 2.0;
  seakeeping::TimeDomainOptions options;
  options.rho = kRho;
  options.periods = 20;
  waves::RegularWaveParameters wave;
  wave.amplitude = 1.0;
  wave.omega = std::sqrt(ka * kGravity);
  wave.heading = 0.0;
  const seakeeping::WaveResult result = seakeeping::runWave(body, wave, seakeeping::MotionModes{}, options);
  const seakeeping::SourceField field(body.wetted.mesh, result.freeSurfaceMesh);
  const Eigen::MatrixX3d points = field.hullCollocationPoints();
  Eigen::MatrixXcd potential;
  std::array<Eigen::MatrixXcd, 3> velocity;
  field.evaluate(points, result.firstOrder.sourceStrengths, potential, velocity);
  const waves::RegularWave incident(wave);
  const double omega = wave.omega, k = ka;
  const std::complex<double> amplitude(0.0, kGravity / omega);  // C = i g A / omega
  for (Eigen::Index p = 0; p < points.rows(); ++p) {
    const Eigen::Vector3d x = points.row(p).transpose();
    if (std::abs(std::hypot(x.x(), x.y()) - 1.0) > 0.05 || x.z() < -1.5)
      continue;
    const double theta = std::atan2(x.y(), x.x());
    if (std::abs(theta) > 0.2 && std::abs(std::abs(theta) - kPi) > 0.2)
      continue;
    const auto [s, ds] = drift::testing::macCamyFuchsWall(ka, theta);
    const std::complex<double> exactPhi = amplitude * std::exp(k * x.z()) * s;
    const std::complex<double> incidentPhi(incident.potential(x, 0.0),
                                           -incident.potential(x, 0.5 * kPi / omega));
    const Eigen::Vector3d v0 = incident.velocity(x, 0.0), v1 = incident.velocity(x, 0.5 * kPi / omega);
    const std::complex<double> phi = incidentPhi + potential(p, 0);
    const std::complex<double> vz = std::complex<double>(v0.z(), -v1.z()) + velocity[2](p, 0);
    const std::complex<double> vx = std::complex<double>(v0.x(), -v1.x()) + velocity[0](p, 0);
    const std::complex<double> vy = std::complex<double>(v0.y(), -v1.y()) + velocity[1](p, 0);
    const std::complex<double> vTheta = -std::sin(theta) * vx + std::cos(theta) * vy;
    const std::complex<double> vR = std::cos(theta) * vx + std::sin(theta) * vy;
    std::printf(
        "theta %6.2f z %6.3f |phi| %.4f exact %.4f | vz %.4f exact %.4f | vtheta %.4f exact %.4f | vr %.2e\n",
        theta, x.z(), std::abs(phi), std::abs(exactPhi), std::abs(vz), std::abs(k * exactPhi),
        std::abs(vTheta), std::abs(amplitude * std::exp(k * x.z()) * ds), std::abs(vR));
  }
  const Eigen::Index around = result.firstOrder.freeSurfaceAround;
  for (Eigen::Index i = 0; i < around; i += around / 8) {
    const Eigen::Vector3d c = result.freeSurfaceMesh.centroids().row(i).transpose();
    const double theta = std::atan2(c.y(), c.x());
    const std::complex<double> incidentZeta(incident.elevation(c.x(), c.y(), 0.0),
                                            -incident.elevation(c.x(), c.y(), 0.5 * kPi / omega));
    std::printf("ring0 theta %6.2f r %.3f |zeta| %.4f exact(wall) %.4f\n", theta, std::hypot(c.x(), c.y()),
                std::abs(incidentZeta + result.firstOrder.freeSurfaceElevation(i)),
                std::abs(drift::testing::macCamyFuchsWall(ka, theta).first));
  }
}
