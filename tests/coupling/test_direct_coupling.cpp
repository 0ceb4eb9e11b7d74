// Direct coupling (core/coupling/direct_coupling.hpp): the time-domain wave problem advanced with the
// maneuver, loads from the near-field drift of the last encounter period.
//
// Case: the coarse Wigley III of tests/seakeeping (L 3 m, 200 panels, heave and pitch free, fresh water) at
// Fn 0.2 in head seas of lambda/L 1.25, double body, coarse free surface (6 panels per wave length, domain
// 1.5, beach 0.75), 100 steps per encounter period. About 6 s in all.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/coupling/direct_coupling.hpp"
#include "core/coupling/drift_table_builder.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/dispersion.hpp"
#include "tests/seakeeping/wigley_support.hpp"

using namespace helmwave;

namespace {

constexpr double kRho = 1000.0;
constexpr double kLength = 3.0;

seakeeping::SeakeepingBody coarseWigley() {
  return helmwave::testing::coarseWigleyIII(200, kRho);
}

coupling::DirectCouplingOptions coarseOptions() {
  coupling::DirectCouplingOptions options;
  options.numerics.rho = kRho;
  options.numerics.stepsPerPeriod = 100;
  options.numerics.periods = 14;
  options.numerics.grid.panelsPerWavelength = 6.0;
  options.numerics.grid.domainWavelengths = 1.5;
  options.numerics.grid.beachWavelengths = 0.75;
  options.modes = seakeeping::MotionModes{};
  options.modes.free[2] = options.modes.free[4] = true;
  options.warmUpPeriods = 12.0;
  return options;
}

}  // namespace

// On a straight course the direct coupling's loads are the drift of the same wave run made by runWave
// (computeMeanDrift of its steady window), and they stay there while the maneuver advances: at every
// accepted sample the slow state and the incident wave are frozen again from the pose, and a wrong phase
// of the earth-fixed wave at the moving ship (e.g. the sign of k X) restarts the response with a transient
// that moves the loads by far more than the 0.5 % allowed (14 %; found 0.04 %; a phase taken at the step
// grid's time instead of the sample's, up to half a step off, gave 0.5 %). The yaw moment about midship is
// N_G + x_G Y. Both wave-problem states: the straight-course one (the default: the convective force of a
// straight course) and the full slow state (the pressure integral of a maneuvering run).
void expectStraightCourseLoadsOfTheWaveRun(bool straightCourseWaveProblem) {
  const seakeeping::SeakeepingBody body = coarseWigley();
  const double speed = 0.2 * std::sqrt(kGravity * kLength);
  const coupling::EarthWave wave =
      coupling::makeEarthWave(0.01, waves::frequencyFromWaveLength(1.25 * kLength), kPi);
  coupling::DirectCouplingOptions options = coarseOptions();
  options.straightCourseWaveProblem = straightCourseWaveProblem;
  coupling::DirectWaveLoads direct(body, wave, speed, options);

  waves::RegularWaveParameters parameters;
  parameters.amplitude = wave.amplitude;
  parameters.omega = wave.omega;
  parameters.heading = kPi;
  parameters.speed = speed;
  seakeeping::TimeDomainOptions numerics = options.numerics;
  numerics.speed = speed;
  // The full slow state is a maneuvering run: its automatic convective force is the pressure integral.
  if (!straightCourseWaveProblem)
    numerics.convectiveForce = seakeeping::ConvectiveForceForm::PressureIntegral;
  const seakeeping::WaveResult result = seakeeping::runWave(body, parameters, options.modes, numerics);
  ASSERT_TRUE(result.settled);
  drift::MeanDriftOptions driftOptions;
  driftOptions.rho = kRho;
  driftOptions.farField = false;
  const seakeeping::Vector6d reference =
      drift::computeMeanDrift(body, result, parameters, driftOptions).nearField.total();
  ASSERT_LT(reference(0), 0.0);  // added resistance
  EXPECT_NEAR(direct.loads().X, reference(0), 0.005 * std::abs(reference(0)));
  EXPECT_NEAR(direct.loads().N, drift::yawMomentAboutOrigin(reference, body.reference),
              0.005 * std::abs(reference(0)) * kLength);

  // Advance along the straight course for three encounter periods, an accepted sample every T_e / 9.
  const double period = 2.0 * kPi / result.omegaE;
  maneuvering::BodyFrameState state;
  state.u = speed;
  for (int sample = 1; sample <= 27; ++sample) {
    state.time = sample * period / 9.0;
    state.x = speed * state.time;
    direct.advance(state);
    EXPECT_NEAR(direct.loads().X, reference(0), 0.005 * std::abs(reference(0))) << "t = " << state.time;
  }
  EXPECT_GT(direct.records().size(), 9u);
  for (const coupling::DirectCouplingRecord& entry : direct.records()) {
    EXPECT_NEAR(entry.encounterFrequency, result.omegaE, 1e-9);
    EXPECT_NEAR(entry.relativeHeading, kPi, 1e-12);
  }
}

TEST(DirectCoupling, StraightCourseLoadsAreTheDriftOfTheWaveRunAndStayThere) {
  expectStraightCourseLoadsOfTheWaveRun(true);
}

TEST(DirectCoupling, StraightCourseLoadsOfTheFullSlowStateAreThoseOfTheWaveRunToo) {
  expectStraightCourseLoadsOfTheWaveRun(false);
}

// The frozen wave follows the ship's heading: after a turn to psi = -90 deg (starboard) the head sea of the
// start comes from port, chi = chi0 - psi = 270 deg, and its encounter frequency is the beam-sea one,
// omega - k v sin chi with the sway v. A sample earlier than the last one is refused.
TEST(DirectCoupling, TheFrozenWaveFollowsTheHeading) {
  const seakeeping::SeakeepingBody body = coarseWigley();
  const double speed = 0.2 * std::sqrt(kGravity * kLength);
  const coupling::EarthWave wave =
      coupling::makeEarthWave(0.01, waves::frequencyFromWaveLength(1.25 * kLength), kPi);
  coupling::DirectCouplingOptions options = coarseOptions();
  options.warmUpPeriods = 3.0;
  options.updateFraction = 0.0;
  options.straightCourseWaveProblem = false;  // the sway velocity enters the encounter frequency
  coupling::DirectWaveLoads direct(body, wave, speed, options);
  maneuvering::BodyFrameState turned;
  turned.time = 0.05;
  turned.psi = -0.5 * kPi;
  turned.u = speed;
  turned.v = 0.02 * speed;
  direct.advance(turned);  // freezes the turned state for the next interval
  turned.time = 0.1;
  direct.advance(turned);
  const coupling::DirectCouplingRecord& last = direct.records().back();
  EXPECT_NEAR(last.relativeHeading, 1.5 * kPi, 1e-12);
  EXPECT_NEAR(last.encounterFrequency, wave.omega - wave.waveNumber * turned.v * std::sin(1.5 * kPi), 1e-12);
  turned.time = 0.0;
  EXPECT_THROW(direct.advance(turned), InputError);
  EXPECT_THROW(coupling::DirectWaveLoads(body, coupling::makeEarthWave(0.0, wave.omega, kPi), speed, options),
               InputError);
}

// The automatic convective force of a maneuvering ship is the pressure integral (docs/coupling.md, "The
// convective force of a maneuvering ship"): in the direct coupling, in every row of a table that tabulates
// drift angle or yaw rate (its straight-course rows too, so that the interpolation does not cross from one
// form to the other), and in a run with sway or yaw rate; a straight-course run and a straight-course table
// keep Tuck's m-term form, and a form the user names is kept.
TEST(DirectCoupling, AManeuveringShipsConvectiveForceIsThePressureIntegral) {
  using seakeeping::ConvectiveForceForm;
  seakeeping::TimeDomainOptions straight;
  straight.speed = 1.0;
  EXPECT_FALSE(seakeeping::isManeuveringRun(straight));
  seakeeping::TimeDomainOptions drifting = straight;
  drifting.sway = 0.1;
  seakeeping::TimeDomainOptions yawing = straight;
  yawing.yawRate = -0.01;
  seakeeping::TimeDomainOptions variable = straight;
  variable.variableSlowState = true;
  seakeeping::TimeDomainOptions surgeOnly = variable;  // the straight-course wave problem of a maneuver
  surgeOnly.surgeOnlySlowState = true;
  EXPECT_FALSE(seakeeping::isManeuveringRun(surgeOnly));
  for (const auto& options : {drifting, yawing, variable}) {
    EXPECT_TRUE(seakeeping::isManeuveringRun(options));
    EXPECT_EQ(seakeeping::resolvedConvectiveForceForm(options.convectiveForce, options.linearisation, true),
              ConvectiveForceForm::PressureIntegral);
  }
  EXPECT_EQ(seakeeping::resolvedConvectiveForceForm(ConvectiveForceForm::Automatic,
                                                    seakeeping::FreeSurfaceLinearisation::DoubleBody, false),
            ConvectiveForceForm::TuckMTerms);
  EXPECT_EQ(seakeeping::resolvedConvectiveForceForm(ConvectiveForceForm::TuckMTerms,
                                                    seakeeping::FreeSurfaceLinearisation::DoubleBody, true),
            ConvectiveForceForm::TuckMTerms);

  const seakeeping::SeakeepingBody body = coarseWigley();
  coupling::DriftTableRunSettings settings;
  settings.length = kLength;
  settings.beam = 0.3;
  const auto form = [&](bool maneuvering) {
    const coupling::DriftTable table =
        coupling::emptyDriftTable("wigley", body, settings, maneuvering, "test");
    for (const auto& [key, value] : table.metadata.other) {
      if (key == "convective_force")
        return value;
    }
    return std::string("(missing)");
  };
  EXPECT_EQ(form(true), "pressure-integral");
  EXPECT_EQ(form(false), "tuck-m-terms");
}

// The direct coupling fits the incident wave's drift terms interval by interval: within a frozen interval the
// body-frame wave is one harmonic, so the weighted sum of the samples is alpha Q + beta conj(Q) per interval
// (coupling::harmonicRunCoefficients). Against the sum over the samples themselves for three runs of
// different frequencies (a turn changes omega_e from one interval to the next) and arbitrary complex
// weights: equal to 1e-13. Leaving out beta (which vanishes only when the run's frequency is the fit's and
// the window one whole period) fails it by O(1).
TEST(DirectCoupling, IntervalSumsOfTheIncidentTermsAreTheSumsOverTheSamples) {
  const std::vector<coupling::HarmonicRun> runs{{0, 7, 0.81}, {7, 11, 0.78}, {18, 5, 0.74}};
  const std::vector<std::complex<double>> amplitudes{{1.3, -0.4}, {-0.2, 0.9}, {0.5, 0.5}};
  std::vector<double> times;
  Eigen::VectorXcd weights(23);
  for (int n = 0; n < 23; ++n) {
    times.push_back(40.0 + 0.37 * n);
    weights(n) = std::complex<double>(std::cos(0.3 * n) + 0.1, std::sin(0.7 * n));
  }
  std::complex<double> direct = 0.0;
  for (std::size_t run = 0; run < runs.size(); ++run)
    for (std::size_t n = runs[run].first; n < runs[run].first + runs[run].count; ++n)
      direct += weights(static_cast<Eigen::Index>(n)) *
                (amplitudes[run] * std::polar(1.0, runs[run].omega * times[n])).real();
  const std::vector<std::array<std::complex<double>, 2>> coefficients =
      coupling::harmonicRunCoefficients(times, weights, runs);
  ASSERT_EQ(coefficients.size(), runs.size());
  std::complex<double> byRuns = 0.0;
  for (std::size_t run = 0; run < runs.size(); ++run)
    byRuns += coefficients[run][0] * amplitudes[run] + coefficients[run][1] * std::conj(amplitudes[run]);
  EXPECT_LT(std::abs(byRuns - direct), 1e-13 * std::abs(direct));
  EXPECT_GT(std::abs(direct), 1.0);
  EXPECT_THROW(coupling::harmonicRunCoefficients(times, weights, {{20, 5, 0.7}}), InputError);
}

// coupling::mirrorSymmetricBody, which lets a drift table take its rows over 180 deg from their mirror
// images: the Wigley III with its centre of gravity on the centre plane is symmetric; moved 1 mm off it, or
// with a product of inertia coupling roll and pitch, or with one panel moved, it is not.
TEST(DriftTableMirror, ASymmetricBodyIsRecognisedAndAnyAsymmetryRefused) {
  const seakeeping::SeakeepingBody body = coarseWigley();
  EXPECT_TRUE(coupling::mirrorSymmetricBody(body));
  seakeeping::SeakeepingBody offCentre = body;
  offCentre.reference.y() = 1e-3;
  EXPECT_FALSE(coupling::mirrorSymmetricBody(offCentre));
  seakeeping::SeakeepingBody product = body;
  product.mass(3, 4) = product.mass(4, 3) = 1e-3 * product.mass(4, 4);
  EXPECT_FALSE(coupling::mirrorSymmetricBody(product));
  seakeeping::SeakeepingBody skewed = body;
  mesh::VertexMatrix vertices = skewed.wetted.mesh.vertices();
  vertices(0, 1) += 1e-3;
  skewed.wetted.mesh = mesh::PanelMesh(vertices, skewed.wetted.mesh.panels());
  EXPECT_FALSE(coupling::mirrorSymmetricBody(skewed));
}

// The direct coupling's refits flagged at the sharp-edge threshold (0.1 counts, 0.099 does not) and the
// largest share, as the maneuver command reports them.
TEST(DirectCouplingRecords, SharpEdgeShareIsCountedAtTheThreshold) {
  std::vector<coupling::DirectCouplingRecord> records(4);
  EXPECT_EQ(coupling::recordsWithSharpEdgeShare(records), 0U);
  EXPECT_EQ(coupling::largestSharpEdgeShare(records), 0.0);
  records[0].sharpEdgeShare = 0.099;
  records[1].sharpEdgeShare = 0.1;
  records[3].sharpEdgeShare = 0.46;
  EXPECT_EQ(coupling::recordsWithSharpEdgeShare(records), 2U);
  EXPECT_EQ(coupling::largestSharpEdgeShare(records), 0.46);
}
