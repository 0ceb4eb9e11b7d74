// Mean drift force on a fixed vertical circular cylinder (r = 1 m, draft 4 m) in deep-water regular waves
// against the exact MacCamy-Fuchs result (maccamy_fuchs.hpp), near field and far field each, and the
// oracle itself against its short-wave limit 2/3 rho g A^2 a.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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

/// The numerics of one fixed-cylinder run; the defaults are the mesh and grid most tests here were written
/// for, the CLI's defaults before 24 Dec (seventeenth session): `cylinder:r=1,draft=4,grading=0.5`, 800
/// panels, the free-surface grid from the waterline segment, automatic time step, 20 periods. atTheDefaults()
/// gives today's CLI defaults.
struct CylinderCase {
  std::string spec = "cylinder:r=1,draft=4,grading=0.5";
  int hullPanels = 800;
  /// Start the free-surface grid at the height of the hull's top row (--fs-first-spacing hull-row).
  bool firstSpacingFromHullRow = false;
  /// The zero-speed automatic start from the hull's top row (--fs-first-spacing auto, the CLI default).
  bool firstSpacingFromHullRowAtZeroSpeed = false;
  /// Control-cylinder radius [m] (0: the default of core/drift).
  double controlRadius = 0.0;
  seakeeping::FreeSurfaceGridOptions grid;
  drift::WaterlineElevation elevation = drift::WaterlineElevation::FreeSurfaceExtrapolated;
  drift::HullVelocity hullVelocity = drift::HullVelocity::SurfaceFit;
  /// Time steps per period (0: automatic).
  int stepsPerPeriod = 0;
  /// Simulated periods.
  int periods = 20;
};

/// The waterline-graded cylinder of docs/drift.md: rows clustered toward the waterline (grading=1, top row
/// 0.022 m on 800 panels) and the free-surface grid starting at the same size.
CylinderCase gradedWaterline(int hullPanels = 800) {
  CylinderCase graded;
  graded.spec = "cylinder:r=1,draft=4,grading=1";
  graded.hullPanels = hullPanels;
  graded.firstSpacingFromHullRow = true;
  return graded;
}

/// `helmwave-cli seakeeping --hull cylinder:r=1,draft=4` with no numerical flags (grading 1, 2400 panels, the
/// zero-speed free-surface start from the hull's top row, 14 periods).
CylinderCase atTheDefaults() {
  CylinderCase defaults;
  defaults.spec = "cylinder:r=1,draft=4";
  defaults.hullPanels = mesh::kCylinderDefaultPanels;
  defaults.firstSpacingFromHullRowAtZeroSpeed = true;
  defaults.periods = seakeeping::TimeDomainOptions{}.periods;
  return defaults;
}

CylinderRun runFixedCylinder(double ka, const CylinderCase& numerics = {}) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = numerics.hullPanels;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse(numerics.spec), meshOptions);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = 2.0;
  body.reference = Eigen::Vector3d(0.0, 0.0, -2.0);
  seakeeping::TimeDomainOptions options;
  options.rho = kRho;
  options.periods = numerics.periods;
  options.stepsPerPeriod = numerics.stepsPerPeriod;
  options.firstSpacingFromHullRow = numerics.firstSpacingFromHullRow;
  options.firstSpacingFromHullRowAtZeroSpeed = numerics.firstSpacingFromHullRowAtZeroSpeed;
  options.grid = numerics.grid;
  waves::RegularWaveParameters wave;
  wave.amplitude = 0.05;
  wave.omega = std::sqrt(ka * kGravity);
  wave.heading = 0.0;  // travelling towards +x
  const seakeeping::WaveResult result = seakeeping::runWave(body, wave, seakeeping::MotionModes{}, options);
  drift::MeanDriftOptions driftOptions;
  driftOptions.rho = kRho;
  driftOptions.controlRadius = numerics.controlRadius;
  driftOptions.waterlineElevation = numerics.elevation;
  driftOptions.hullVelocity = numerics.hullVelocity;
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
  const seakeeping::DiscretisationReport& used = result.discretisation;
  std::printf(
      "k a %.2f: exact %.4f near %.4f (%+.1f %%) far %.4f (%+.1f %%), spread %.3g, terms wl %.4f v2 %.4f, "
      "%ld hull + %ld free-surface panels, %d steps, %.0f s (%s%s), settled %d after %.1f s, %d periods\n",
      ka, run.exact, run.nearField, 100.0 * (run.nearField / run.exact - 1.0), run.farField,
      100.0 * (run.farField / run.exact - 1.0), run.spread, loads.nearField.waterline(0) / scale,
      loads.nearField.velocitySquared(0) / scale, static_cast<long>(used.hullPanels),
      static_cast<long>(used.freeSurfacePanels), used.steps,
      used.setupSeconds + used.stepSeconds * used.steps, numerics.spec.c_str(),
      numerics.firstSpacingFromHullRow ? ", hull-row" : "", result.settled ? 1 : 0, result.steadyStartTime,
      result.periodsUsed);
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

// k a = 1 (wave length 2 pi a), the 800-panel grading-0.5 mesh (the default before 24 Dec): near field within
// 7 % of the exact value (measured -5.8 % with the rest beach of 0.2; -3.6 % with the beach of 1, whose
// reflection happened to help, docs/radiation-curves.md; a sign error in either term or a missing waterline
// term is off by > 30 %), far field within 8 % (measured -6.8 %, -4.6 % at beach 1: it falls with the control
// radius, docs/drift.md), the transverse force and yaw moment zero by symmetry, the period-to-period spread
// small. The default mesh is within 2.4 % (DefaultsMatchMacCamyFuchsOverKaRange).
TEST(CylinderDrift, FixedCylinderMatchesMacCamyFuchsAtKaOne) {
  const CylinderRun run = runFixedCylinder(1.0);
  EXPECT_NEAR(run.nearField / run.exact, 1.0, 0.07);
  EXPECT_NEAR(run.farField / run.exact, 1.0, 0.08);
  EXPECT_LT(std::abs(run.nearFieldSway), 1e-3 * run.exact);
  EXPECT_LT(std::abs(run.nearFieldYaw), 1e-3 * run.exact);
  EXPECT_TRUE(run.settled);
  EXPECT_LT(run.spread, 0.05);
}

// Short waves, k a = 2 and 3 (3.1 and 2.1 m waves on a 1 m cylinder): with the rows graded toward the
// waterline and the free-surface grid starting at the top row's height (docs/drift.md, "Measured accuracy"),
// the near field is within 5 % at both (measured -0.7 % and -1.5 %) and the far field within 5 % at k a = 2
// (-3.4 %) and 10 % at k a = 3 (-7.6 %: the scattered wave is 10 % weak with 32 panels around, 10.7 per wave
// length). The grading-0.5 mesh gives -7.9 % / -13.9 % and -5.6 % / -15.3 %. With the beach of 1 the
// transient detector flagged the 20-period record at k a = 2; with the rest beach of 0.2 (since 24 Dec,
// eighteenth session) it settles from 2.8 s with the near and far field at -0.9 % and -3.1 % and a
// period-to-period spread of 1.6 % (within 2 % required). About 3 s per run.
TEST(CylinderDrift, GradedWaterlineMatchesMacCamyFuchsAtShortWaves) {
  for (const double ka : {2.0, 3.0}) {
    const CylinderRun run = runFixedCylinder(ka, gradedWaterline());
    EXPECT_NEAR(run.nearField / run.exact, 1.0, 0.05) << "k a " << ka;
    EXPECT_NEAR(run.farField / run.exact, 1.0, ka < 2.5 ? 0.05 : 0.10) << "k a " << ka;
    EXPECT_LT(std::abs(run.nearFieldSway), 1e-3 * run.exact);
    EXPECT_LT(run.spread, 0.02) << "k a " << ka;
  }
}

// The acceptance at the CLI defaults (grading 1, 2400 panels, the zero-speed free-surface start from
// the hull's top row): near and far field within 5 % of MacCamy-Fuchs at k a 0.5, 1 and 3 (measured +1.5 /
// +1.4 %, +2.4 / +2.3 % and -1.1 / -3.7 %; the whole range 0.5-3 in docs/drift.md, "The cylinder at the
// defaults"). The defaults before 24 Dec (grading 0.5, 800 panels, the segment start) gave a far field of
// -15 % at k a 3. About 30 s.
TEST(CylinderDrift, DefaultsMatchMacCamyFuchsOverKaRange) {
  for (const double ka : {0.5, 1.0, 3.0}) {
    const CylinderRun run = runFixedCylinder(ka, atTheDefaults());
    EXPECT_NEAR(run.nearField / run.exact, 1.0, 0.05) << "k a " << ka;
    EXPECT_NEAR(run.farField / run.exact, 1.0, 0.05) << "k a " << ka;
    EXPECT_LT(std::abs(run.nearFieldSway), 1e-3 * run.exact);
  }
}

// Diagnostics (not in CI; scripts/validate-drift): the range k a 0.5-3 on the grading-0.5 mesh and on
// the waterline-graded one, at 800 and 1600 panels, and at the CLI defaults.
TEST(CylinderDrift, DISABLED_KaRange) {
  for (const int panels : {800, 1600}) {
    CylinderCase plain;
    plain.hullPanels = panels;
    for (const CylinderCase& numerics : {plain, gradedWaterline(panels)})
      for (const double ka : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0})
        runFixedCylinder(ka, numerics);
  }
  for (const double ka : {0.5, 1.0, 1.5, 2.0, 2.5, 3.0})
    runFixedCylinder(ka, atTheDefaults());
}

TEST(CylinderDrift, DISABLED_WaterlineElevationChoice) {
  for (const double ka : {1.0, 2.0}) {
    for (const auto choice :
         {drift::WaterlineElevation::FreeSurfaceExtrapolated, drift::WaterlineElevation::FreeSurfaceFirstRing,
          drift::WaterlineElevation::SourcePotential}) {
      CylinderCase numerics;
      numerics.elevation = choice;
      runFixedCylinder(ka, numerics);
    }
  }
}

namespace {

/// One case from the environment: HW_KA (comma list of k a, default 1), HW_SPEC (hull spec), HW_PANELS (hull
/// panels, default 800), HW_HULL_ROW (set: free-surface grid from the hull's top row), HW_AUTO_FIRST (set:
/// the zero-speed automatic start from the top row, the CLI default), HW_RADIUS (control radius [m]),
/// HW_STEPS (steps per period), HW_PERIODS, HW_FS_PPW, HW_FS_AROUND, HW_FS_FIRST [m], HW_FS_GROWTH,
/// HW_FS_DOMAIN, HW_FS_BEACH (FreeSurfaceGridOptions), HW_ELEVATION (first | source), HW_SOURCE_VELOCITY
/// (set: HullVelocity::SourceDerivative).
CylinderCase caseFromEnvironment() {
  const auto number = [](const char* name, double fallback) {
    const char* text = std::getenv(name);
    return text != nullptr ? std::atof(text) : fallback;
  };
  CylinderCase numerics;
  if (const char* spec = std::getenv("HW_SPEC"))
    numerics.spec = spec;
  numerics.hullPanels = static_cast<int>(number("HW_PANELS", 800));
  numerics.firstSpacingFromHullRow = std::getenv("HW_HULL_ROW") != nullptr;
  numerics.firstSpacingFromHullRowAtZeroSpeed = std::getenv("HW_AUTO_FIRST") != nullptr;
  numerics.controlRadius = number("HW_RADIUS", 0.0);
  numerics.stepsPerPeriod = static_cast<int>(number("HW_STEPS", 0));
  numerics.periods = static_cast<int>(number("HW_PERIODS", 20));
  seakeeping::FreeSurfaceGridOptions& grid = numerics.grid;
  grid.panelsPerWavelength = number("HW_FS_PPW", grid.panelsPerWavelength);
  grid.panelsAround = static_cast<int>(number("HW_FS_AROUND", grid.panelsAround));
  grid.firstSpacing = number("HW_FS_FIRST", grid.firstSpacing);
  grid.growthRatio = number("HW_FS_GROWTH", grid.growthRatio);
  grid.domainWavelengths = number("HW_FS_DOMAIN", grid.domainWavelengths);
  grid.beachWavelengths = number("HW_FS_BEACH", grid.beachWavelengths);
  if (const char* choice = std::getenv("HW_ELEVATION"))
    numerics.elevation = std::string(choice) == "first" ? drift::WaterlineElevation::FreeSurfaceFirstRing
                                                        : drift::WaterlineElevation::SourcePotential;
  if (std::getenv("HW_SOURCE_VELOCITY") != nullptr)
    numerics.hullVelocity = drift::HullVelocity::SourceDerivative;
  return numerics;
}

}  // namespace

TEST(CylinderDrift, DISABLED_OnePoint) {
  const CylinderCase numerics = caseFromEnvironment();
  const char* list = std::getenv("HW_KA");
  for (const char* cursor = list != nullptr ? list : "1"; *cursor != '\0';) {
    char* end = nullptr;
    const double ka = std::strtod(cursor, &end);
    if (end == cursor)
      break;
    runFixedCylinder(ka, numerics);
    cursor = *end == ',' ? end + 1 : end;
  }
}

TEST(CylinderDrift, DISABLED_ControlRadius) {
  for (const double ka : {1.0, 2.0}) {
    for (const double radius : {1.5, 2.0, 2.5}) {
      CylinderCase numerics;
      numerics.controlRadius = radius;
      runFixedCylinder(ka, numerics);
    }
  }
}

TEST(CylinderDrift, DISABLED_ConvergenceSweep) {
  for (const double ka : {1.0, 2.0}) {
    for (const int panels : {400, 800, 1600, 3200}) {
      CylinderCase numerics;
      numerics.hullPanels = panels;
      runFixedCylinder(ka, numerics);
    }
    for (const double radius : {2.0, 3.0, 4.0}) {
      CylinderCase numerics;
      numerics.controlRadius = radius;
      runFixedCylinder(ka, numerics);
    }
    CylinderCase fine;
    fine.grid.panelsPerWavelength = 20.0;
    runFixedCylinder(ka, fine);
  }
}

namespace {

/// A fixed-cylinder wave run of unit amplitude for the field diagnostics below, set from the environment:
/// HW_KA (default defaultKa), HW_PANELS (800), HW_SPEC (cylinder:r=1,draft=4), HW_HULL_ROW (first
/// free-surface ring as high as the top hull row), HW_FS_AROUND (free-surface panels around).
struct DiagnosticRun {
  double ka = 0.0;
  seakeeping::SeakeepingBody body;
  waves::RegularWaveParameters wave;
  seakeeping::WaveResult result;
};

DiagnosticRun diagnosticCylinderRun(double defaultKa) {
  DiagnosticRun run;
  run.ka = std::getenv("HW_KA") ? std::atof(std::getenv("HW_KA")) : defaultKa;
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = std::getenv("HW_PANELS") ? std::atoi(std::getenv("HW_PANELS")) : 800;
  const char* spec = std::getenv("HW_SPEC");
  const auto hull = mesh::makeBuiltinHull(
      ParameterSpec::parse(spec != nullptr ? spec : "cylinder:r=1,draft=4"), meshOptions);
  run.body.wetted = hull.wetted;
  run.body.length = 2.0;
  seakeeping::TimeDomainOptions options;
  options.rho = kRho;
  options.periods = 20;
  options.stepsPerPeriod = 0;
  options.firstSpacingFromHullRow = std::getenv("HW_HULL_ROW") != nullptr;
  if (const char* around = std::getenv("HW_FS_AROUND"))
    options.grid.panelsAround = std::atoi(around);
  run.wave.amplitude = 1.0;
  run.wave.omega = std::sqrt(run.ka * kGravity);
  run.wave.heading = 0.0;
  run.result = seakeeping::runWave(run.body, run.wave, seakeeping::MotionModes{}, options);
  return run;
}

}  // namespace

// Diagnostic: the first-order potential and velocity on the cylinder wall against MacCamy-Fuchs, by row.
TEST(CylinderDrift, DISABLED_FirstOrderWallField) {
  const auto& [ka, body, wave, result] = diagnosticCylinderRun(2.0);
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
    const Eigen::Vector3d c1 = result.freeSurfaceMesh.centroids().row(i + around).transpose();
    const std::complex<double> zeta0 = result.firstOrder.freeSurfaceElevation(i);
    const std::complex<double> zeta1 = result.firstOrder.freeSurfaceElevation(i + around);
    const double r0 = std::hypot(c.x(), c.y()) - 1.0, r1 = std::hypot(c1.x(), c1.y()) - 1.0;
    const std::complex<double> extrapolatedZeta = zeta0 - r0 * (zeta1 - zeta0) / (r1 - r0);
    const double theta = std::atan2(c.y(), c.x());
    const std::complex<double> incidentZeta(incident.elevation(c.x(), c.y(), 0.0),
                                            -incident.elevation(c.x(), c.y(), 0.5 * kPi / omega));
    std::printf("ring0 theta %6.2f r %.3f |zeta| %.4f extrapolated %.4f exact(wall) %.4f\n", theta,
                std::hypot(c.x(), c.y()), std::abs(incidentZeta + zeta0),
                std::abs(incidentZeta + extrapolatedZeta),
                std::abs(drift::testing::macCamyFuchsWall(ka, theta).first));
  }
}

// Diagnostic: the first-order field on the control cylinder R against MacCamy-Fuchs (HW_RADIUS and the
// variables of diagnosticCylinderRun).
TEST(CylinderDrift, DISABLED_ControlSurfaceField) {
  using Complex = std::complex<double>;
  const double radius = std::getenv("HW_RADIUS") ? std::atof(std::getenv("HW_RADIUS")) : 1.5;
  const auto& [ka, body, wave, result] = diagnosticCylinderRun(3.0);
  const seakeeping::SourceField field(body.wetted.mesh, result.freeSurfaceMesh);
  const waves::RegularWave incident(wave);
  const double omega = wave.omega, k = ka;
  const double kr = k * radius;
  const int modes = static_cast<int>(kr) + 30;
  std::vector<Complex> radial, scatteredRadial;
  for (int m = 0; m < modes; ++m) {
    const Complex ratio = 0.5 * (drift::testing::besselJ(m - 1, ka) - drift::testing::besselJ(m + 1, ka)) /
                          drift::testing::hankelDerivative(m, ka);
    const Complex factor = (m == 0 ? 1.0 : 2.0) * std::pow(Complex(0.0, -1.0), m);
    radial.push_back(factor * (drift::testing::besselJ(m, kr) - ratio * drift::testing::hankel(m, kr)));
    scatteredRadial.push_back(-factor * ratio * drift::testing::hankel(m, kr));
  }
  for (const double z : {0.0, -0.02, -0.1, -0.3}) {
    const int count = 12;
    Eigen::MatrixX3d points(count + 1, 3);
    for (int a = 0; a <= count; ++a) {
      const double theta = kPi * a / count;
      points.row(a) << radius * std::cos(theta), radius * std::sin(theta), z;
    }
    Eigen::MatrixXcd potential;
    std::array<Eigen::MatrixXcd, 3> velocity;
    field.evaluate(points, result.firstOrder.sourceStrengths, potential, velocity);
    for (int a = 0; a <= count; ++a) {
      const double theta = kPi * a / count;
      const Eigen::Vector3d x = points.row(a).transpose();
      Complex exact = 0.0, exactScattered = 0.0;
      for (int m = 0; m < modes; ++m) {
        exact += radial[static_cast<std::size_t>(m)] * std::cos(m * theta);
        exactScattered += scatteredRadial[static_cast<std::size_t>(m)] * std::cos(m * theta);
      }
      exact *= std::exp(k * z);  // zeta-like: Phi / C
      exactScattered *= std::exp(k * z);
      const Complex scattered = potential(a, 0) / Complex(0.0, kGravity / omega);
      const Complex incidentPhi(incident.potential(x, 0.0), -incident.potential(x, 0.5 * kPi / omega));
      const Complex phi = (incidentPhi + potential(a, 0)) / Complex(0.0, kGravity / omega);
      std::printf(
          "z %5.2f theta %6.1f |phi/C| %.4f exact %.4f ratio %.4f | scattered ratio %.4f phase %+.1f deg\n",
          z, theta * 180.0 / kPi, std::abs(phi), std::abs(exact), std::abs(phi) / std::abs(exact),
          std::abs(scattered) / std::abs(exactScattered), std::arg(scattered / exactScattered) * 180.0 / kPi);
    }
  }
}
