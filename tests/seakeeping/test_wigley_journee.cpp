// Wigley III heave and pitch RAOs in head seas against Journee's experiments (coarse mesh, issue 5
// acceptance; the fine-mesh sweep is scripts/validate-wigley, results in docs/seakeeping-wigley.md).
//
// Reference: J.M.J. Journee, "Experiments and Calculations on 4 Wigley Hullforms in Head Waves", Delft
// University of Technology, Ship Hydromechanics Laboratory, Report 0909 (1992), Tables 10-III (zero speed)
// and 8-III (Fn 0.3), as transcribed in resources/reference/journee1992_wigley.csv (provenance there).
// Model: L 3 m, B 0.3 m, T 0.1875 m (Wigley III, alpha 0), KG 0.170 m, k_yy 0.75 m, fresh water; heave and
// pitch free. Pitch is compared in the report's normalisation theta_a L / (2 pi zeta_a).
//
// Tolerances: the 400-panel mesh is within 0.5% of the 800-panel result at zero speed
// (docs/seakeeping-wigley.md), and the linear potential method differs from the tank by up to about 10% away
// from resonance, so amplitudes must agree within 15%, phases within 20 degrees. What a wrong method gives: a
// heave or pitch sign error moves a phase by 180 degrees; pitch normalised with k instead of 2 pi / L is off
// by the factor lambda/L (1.5-2); at Fn 0.3 the zero-speed heave (0.76 at lambda/L 2) is outside the band
// 0.84-1.14.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "core/common/conventions.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/regular_wave.hpp"
#include "tests/seakeeping/journee_components.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kLength = 3.0;
constexpr double kRho = 1000.0;  // Journee's tank: fresh water

struct HeavePitch {
  std::complex<double> heave;  // m/m
  std::complex<double> pitch;  // rad/m
};

/// The body the CLI builds for `seakeeping --hull wigley --panels 400 --kg 0.170 --radii-of-gyration
/// 0.105,0.75,0.75 --rho 1000` (app/cli/seakeeping_command.cpp), so that these numbers equal the coarse mode
/// of scripts/validate-wigley.
SeakeepingBody wigleyThree() {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 400;
  const auto hull =
      mesh::makeBuiltinHull(ParameterSpec::parse("wigley:L=3,B=0.3,T=0.1875,alpha=0"), meshOptions);
  SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length;
  body.reference = floatingCentreOfGravity(hull.wetted.mesh, 0.170, hull.draft);
  const double mass = kRho * computeHydrostatics(hull.wetted.mesh).volume;
  body.mass = rigidBodyMass(mass, Eigen::Vector3d(0.105, 0.75, 0.75));
  body.restoring = hydrostaticRestoring(hull.wetted.mesh, kRho, body.reference, body.reference);
  return body;
}

HeavePitch headSeasRao(const SeakeepingBody& body, double froude, double lambdaOverL) {
  waves::RegularWaveParameters wave;
  wave.amplitude = 0.01;
  wave.omega = waves::frequencyFromWaveLength(lambdaOverL * kLength);
  wave.heading = kPi;  // head seas
  MotionModes modes;
  modes.free[2] = true;
  modes.free[4] = true;
  TimeDomainOptions options;
  options.rho = kRho;
  options.speed = froude * std::sqrt(kGravity * kLength);
  options.stepsPerPeriod = 0;  // automatic, as the CLI
  options.periodLimit = 40;    // a record that has not settled is extended, as the CLI does without --periods
  const WaveResult result = runWave(body, wave, modes, options);
  EXPECT_TRUE(result.settled) << "Fn " << froude << " lambda/L " << lambdaOverL;
  return {result.rao[2], result.rao[4]};
}

/// theta_a L / (2 pi zeta_a): Journee's pitch normalisation.
double journeePitch(std::complex<double> pitchRadPerM) {
  return std::abs(pitchRadPerM) * kLength / (2.0 * kPi);
}

double phaseDegrees(std::complex<double> value) {
  return radiansToDegrees(std::arg(value));
}

/// Difference of two angles wrapped to [-180, 180) deg.
double angleDifference(double a, double b) {
  return std::remainder(a - b, 360.0);
}

}  // namespace

// Zero speed, lambda/L 1.5 and 2.0: Journee Table 10-III heave 0.57 / 0.74, pitch 0.57 / 0.50, heave phase
// -3 / -5 deg, pitch phase 264 / 262 deg (= -96 / -98). Measured here (400 panels): heave 0.599 / 0.761,
// pitch 0.528 / 0.450, heave phase +1 / 0 deg, pitch phase -92 / -91 deg. Run time about 20 s idle.
TEST(WigleyJournee, ZeroSpeedHeaveAndPitchMatchTable10III) {
  const SeakeepingBody body = wigleyThree();
  struct Point {
    double lambdaOverL, heave, pitch, heavePhase, pitchPhase;
  };
  for (const Point& point : {Point{1.5, 0.57, 0.57, -3.0, 264.0}, Point{2.0, 0.74, 0.50, -5.0, 262.0}}) {
    const HeavePitch rao = headSeasRao(body, 0.0, point.lambdaOverL);
    SCOPED_TRACE("lambda/L " + std::to_string(point.lambdaOverL));
    std::cout << "Fn 0 lambda/L " << point.lambdaOverL << ": heave " << std::abs(rao.heave) << " phase "
              << phaseDegrees(rao.heave) << ", pitch " << journeePitch(rao.pitch) << " phase "
              << phaseDegrees(rao.pitch) << "\n";
    EXPECT_NEAR(std::abs(rao.heave), point.heave, 0.15 * point.heave);
    EXPECT_NEAR(journeePitch(rao.pitch), point.pitch, 0.15 * point.pitch);
    EXPECT_LT(std::abs(angleDifference(phaseDegrees(rao.heave), point.heavePhase)), 20.0);
    EXPECT_LT(std::abs(angleDifference(phaseDegrees(rao.pitch), point.pitchPhase)), 20.0);
  }
}

namespace {

/// Fn 0.3 heave (free heave and pitch, head seas) against Journee's Table 8-III value within the relative
/// tolerance; prints the pitch, for which the transcription has no data at speed (Table 8-III of the archive
/// has it: docs/drift.md).
void expectFroude03Heave(double lambdaOverL, double journeeHeave, double tolerance) {
  const SeakeepingBody body = wigleyThree();
  const HeavePitch rao = headSeasRao(body, 0.3, lambdaOverL);
  EXPECT_NEAR(std::abs(rao.heave), journeeHeave, tolerance * journeeHeave) << "lambda/L " << lambdaOverL;
  std::cout << "Fn 0.3 lambda/L " << lambdaOverL << ": heave " << std::abs(rao.heave) << " (Journee "
            << journeeHeave << "), pitch " << journeePitch(rao.pitch)
            << " (not in the transcription; Table 8-III's pitch: the component test below)\n";
}

}  // namespace

// Fn 0.3, lambda/L 2.0: Journee Table 8-III heave 0.99 (no pitch data at speed in the transcription).
// Measured (400 hull, 3630 free-surface panels, double body, the default): 1.030 (Neumann-Kelvin 1.033).
// Tolerance 15% as above; the zero-speed value is 0.76, so a run that lost the forward-speed terms (encounter
// frequency, m-terms, convection) fails the band 0.84-1.14. Fn 0.3 rather than Fn 0.2: the Fn 0.2 free
// surface must resolve the 0.75 m Kelvin wave and that run takes several minutes.
TEST(WigleyJournee, ForwardSpeedHeaveMatchesTable8III) {
  expectFroude03Heave(2.0, 0.99, 0.15);
}

// Fn 0.3, lambda/L 1.25, the heave resonance: Journee Table 8-III heave 1.28. Measured (400 hull panels, the
// default double-body linearisation with the m-term force): 1.274 (-0.5%). Tolerance 10%: near resonance the
// heave is set by the forward-speed damping and cross-coupling, which is what this checks. A wrong
// forward-speed force fails it: Neumann-Kelvin with the pressure-integral force gives 1.994 (+56%), with the
// m-term form 1.483 (+16%) (docs/seakeeping-wigley.md).
TEST(WigleyJournee, ForwardSpeedHeaveResonanceMatchesTable8III) {
  expectFroude03Heave(1.25, 1.28, 0.10);
}

// Fn 0.3 near the coupled resonance, lambda/L 1.0 and 1.25, against the heave and pitch that Journee's own
// component tests imply (forced oscillation, Tables 2-III and 3-III, and restrained wave loads, Table 6-III,
// through the equation of motion: journee_components.hpp): heave 0.958 / 1.383, pitch 0.834 / 1.788. His
// free-motion runs (Table 8-III) give pitch 0.745 at lambda/L 1.0, 12 % below his components, which no linear
// code can follow (docs/seakeeping-wigley.md, "Journee's motions against his own components"). Measured here
// (400 hull panels, the defaults): heave 0.955 / 1.396, pitch 0.860 / 1.895 (+3.1 / +6.0 %). Tolerance 8 %:
// the components carry the interpolation of A and B between measured frequencies 0.5 apart in omega'. A wrong
// forward-speed model fails it (400 panels, lambda/L 1.25): Neumann-Kelvin gives heave 2.164 (+57 %) and
// pitch 2.260 (+26 %), the encounter-frequency (strip-theory) model pitch 1.266 (-29 %).
TEST(WigleyJournee, ForwardSpeedHeaveAndPitchMatchJourneesComponentsAtFroude03) {
  const SeakeepingBody body = wigleyThree();
  for (const double lambdaOverL : {1.0, 1.25}) {
    const auto [componentHeave, componentPitch] = helmwave::testing::journeeComponentRao(0.3, lambdaOverL);
    const HeavePitch rao = headSeasRao(body, 0.3, lambdaOverL);
    std::cout << "Fn 0.3 lambda/L " << lambdaOverL << ": heave " << std::abs(rao.heave) << " (components "
              << componentHeave << "), pitch " << journeePitch(rao.pitch) << " (components " << componentPitch
              << ")\n";
    EXPECT_NEAR(std::abs(rao.heave), componentHeave, 0.08 * componentHeave) << "lambda/L " << lambdaOverL;
    EXPECT_NEAR(journeePitch(rao.pitch), componentPitch, 0.08 * componentPitch) << "lambda/L " << lambdaOverL;
  }
  // The reference itself: the values scripts/wigley-component-check printed from the same tables.
  EXPECT_NEAR(helmwave::testing::journeeComponentRao(0.3, 1.0).second, 0.834, 0.002);
  EXPECT_NEAR(helmwave::testing::journeeComponentRao(0.3, 1.25).first, 1.383, 0.002);
}
