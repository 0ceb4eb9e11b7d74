// Sibling runs (WaveStepper::sibling) stepped together with one multi-right-hand-side solve per step
// (WaveStepper::stepTogether, runWaves) against the same runs made one by one.
//
// Case: the coarse Wigley III of the stepper tests (wigley_support.hpp: 200 hull panels, heave and pitch
// free, double precision, 6 panels per wave length, domain 1.5 and beach 0.75 wave lengths), lambda/L 1.5. At
// zero speed five headings share one set-up, so the step's product is a gemm (kManyColumnsForGemm = 5 columns
// or more, padded to 16); at Fn 0.3 the headings 150 and 210 deg do (the same encounter frequency on a
// straight course), two columns, one gemv each. About 2 s in Release.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/seakeeping/rankine_problem.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/seakeeping/time_domain_stepper.hpp"
#include "core/waves/regular_wave.hpp"
#include "tests/seakeeping/wigley_support.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

using helmwave::testing::coarseWigleyAtSpeed;
using helmwave::testing::StepperCase;

/// The case's wave at heading chi [deg].
waves::RegularWaveParameters waveAtHeading(const StepperCase& setup, double headingDeg) {
  waves::RegularWaveParameters wave = setup.wave;
  wave.heading = degreesToRadians(headingDeg);
  return wave;
}

/// Largest |a - b| over two records of 6-vectors, relative to the largest |b| (per component, the largest
/// ratio over the components whose record is not negligible).
double recordDifference(const std::vector<Vector6d>& actual, const std::vector<Vector6d>& expected) {
  double worst = 0.0;
  double overall = 0.0;
  for (const Vector6d& sample : expected)
    overall = std::max(overall, sample.cwiseAbs().maxCoeff());
  for (int i = 0; i < 6; ++i) {
    double scale = 0.0, difference = 0.0;
    for (std::size_t s = 0; s < expected.size(); ++s) {
      scale = std::max(scale, std::abs(expected[s](i)));
      difference = std::max(difference, std::abs(actual[s](i) - expected[s](i)));
    }
    if (scale > 1e-6 * overall)
      worst = std::max(worst, difference / scale);
  }
  return worst;
}

/// Steps `steps` times: the runs one by one, and the siblings together; returns the worst relative difference
/// of their motions and forces.
double togetherAgainstAlone(const StepperCase& setup, const std::vector<double>& headingsDeg, int steps) {
  std::vector<WaveStepper> alone;
  for (const double heading : headingsDeg)
    alone.emplace_back(setup.body, waveAtHeading(setup, heading), setup.modes, setup.options);
  std::vector<WaveStepper> together;
  together.push_back(alone.front().sibling(waveAtHeading(setup, headingsDeg.front())));
  for (std::size_t h = 1; h < headingsDeg.size(); ++h)
    together.push_back(together.front().sibling(waveAtHeading(setup, headingsDeg[h])));
  EXPECT_EQ(together.front().runsSharingSetUp(), static_cast<int>(headingsDeg.size()) + 1);
  std::vector<WaveStepper*> pointers;
  for (WaveStepper& stepper : together)
    pointers.push_back(&stepper);
  std::vector<std::vector<Vector6d>> motionsAlone(headingsDeg.size()), motionsTogether(headingsDeg.size());
  std::vector<std::vector<Vector6d>> forcesAlone(headingsDeg.size()), forcesTogether(headingsDeg.size());
  for (int n = 0; n < steps; ++n) {
    for (std::size_t h = 0; h < headingsDeg.size(); ++h) {
      motionsAlone[h].push_back(alone[h].motions());
      forcesAlone[h].push_back(alone[h].force());
      motionsTogether[h].push_back(together[h].motions());
      forcesTogether[h].push_back(together[h].force());
      alone[h].step();
    }
    WaveStepper::stepTogether(pointers);
  }
  double worst = 0.0;
  for (std::size_t h = 0; h < headingsDeg.size(); ++h) {
    EXPECT_EQ(together[h].stepIndex(), steps);
    worst = std::max(worst, recordDifference(motionsTogether[h], motionsAlone[h]));
    worst = std::max(worst, recordDifference(forcesTogether[h], forcesAlone[h]));
    // The headings differ: the runs are not copies of one another.
    if (h > 0) {
      EXPECT_GT(recordDifference(forcesTogether[h], forcesTogether[0]), 1e-3);
    }
  }
  return worst;
}

}  // namespace

// Five headings at zero speed stepped together (one gemm per step) give the motions and forces of five
// separate runs to 1e-9 of each record's largest value: the same arithmetic but for the summation order of
// the product (double precision). A sibling that reused the first run's incident forcing, or a batched
// product that mixed the columns, differs by more than 1e-3 (checked between the headings).
TEST(WaveStepperSiblings, HeadingsAtZeroSpeedSteppedTogetherEqualSeparateRuns) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.speed = 0.0;
  setup.modes.free[0] = true;  // surge too: the oblique headings drive it
  EXPECT_LT(togetherAgainstAlone(setup, {180.0, 135.0, 90.0, 45.0, 0.0}, 300), 1e-9);
}

// At Fn 0.3 with the double body the headings 150 and 210 deg share the encounter frequency and so the
// set-up; stepped together (two columns: one gemv each) they are the separate runs to 1e-12 (the same
// operations).
TEST(WaveStepperSiblings, MirrorHeadingsAtSpeedShareASetUp) {
  StepperCase setup = coarseWigleyAtSpeed();
  EXPECT_LT(togetherAgainstAlone(setup, {150.0, 210.0}, 300), 1e-12);
}

// What cannot share a set-up is refused with a message: another encounter frequency (150 and 120 deg at
// speed), another frequency or amplitude, a sibling of a run already stepped, and a new slow state of a run
// whose factored problem is shared.
TEST(WaveStepperSiblings, WhatCannotShareASetUpIsRefused) {
  StepperCase setup = coarseWigleyAtSpeed();
  WaveStepper stepper(setup.body, waveAtHeading(setup, 150.0), setup.modes, setup.options);
  EXPECT_THROW(stepper.sibling(waveAtHeading(setup, 120.0)), InputError);
  waves::RegularWaveParameters other = waveAtHeading(setup, 210.0);
  other.amplitude *= 2.0;
  EXPECT_THROW(stepper.sibling(other), InputError);
  other = waveAtHeading(setup, 210.0);
  other.omega *= 1.01;
  EXPECT_THROW(stepper.sibling(other), InputError);
  WaveStepper sibling = stepper.sibling(waveAtHeading(setup, 210.0));
  EXPECT_EQ(stepper.runsSharingSetUp(), 2);
  EXPECT_THROW(stepper.setSlowState(setup.options.speed, 0.0, 0.0), InputError);
  stepper.step();
  EXPECT_THROW(stepper.sibling(waveAtHeading(setup, 210.0)), InputError);
  // Steppers at different steps are not stepped together.
  EXPECT_THROW(WaveStepper::stepTogether({&stepper, &sibling}), InputError);
  // Runs of different set-ups are not either.
  WaveStepper separate(setup.body, waveAtHeading(setup, 210.0), setup.modes, setup.options);
  sibling.step();
  separate.step();
  EXPECT_THROW(WaveStepper::stepTogether({&sibling, &separate}), InputError);
  try {
    (void)stepper.sibling(waveAtHeading(setup, 120.0));
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("step 0"), std::string::npos) << error.what();
  }
}

// runWaves gives runWave's results heading by heading (RAOs, exciting forces, the settling, the first-order
// fields the drift is made of) to 1e-8, and reports the group's size.
TEST(WaveStepperSiblings, RunWavesEqualsRunWavePerHeading) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.speed = 0.0;
  setup.options.periods = 6;
  const std::vector<double> headings{180.0, 150.0, 120.0};
  std::vector<waves::RegularWaveParameters> waves;
  for (const double heading : headings)
    waves.push_back(waveAtHeading(setup, heading));
  const std::vector<WaveResult> together = runWaves(setup.body, waves, setup.modes, setup.options);
  ASSERT_EQ(together.size(), headings.size());
  for (std::size_t h = 0; h < headings.size(); ++h) {
    const WaveResult alone = runWave(setup.body, waves[h], setup.modes, setup.options);
    EXPECT_EQ(together[h].discretisation.runsSharingSetUp, 3);
    EXPECT_EQ(alone.discretisation.runsSharingSetUp, 1);
    EXPECT_EQ(together[h].times.size(), alone.times.size());
    EXPECT_EQ(together[h].settled, alone.settled);
    EXPECT_EQ(together[h].periodsUsed, alone.periodsUsed);
    for (int j : {2, 4}) {
      const auto index = static_cast<std::size_t>(j);
      EXPECT_LT(std::abs(together[h].rao[index] - alone.rao[index]), 1e-8 * std::abs(alone.rao[index]));
      EXPECT_LT(std::abs(together[h].force[index] - alone.force[index]), 1e-8 * std::abs(alone.force[index]));
    }
    const Eigen::VectorXcd& strengths = alone.firstOrder.sourceStrengths;
    ASSERT_EQ(together[h].firstOrder.sourceStrengths.size(), strengths.size());
    EXPECT_LT((together[h].firstOrder.sourceStrengths - strengths).cwiseAbs().maxCoeff(),
              1e-8 * strengths.cwiseAbs().maxCoeff());
  }
}

// The batched product itself: solveFreeSurfaceMany on k = 1..6 and 17 columns equals k solveFreeSurface
// calls, on both sides of the gemm threshold and in both storage precisions.
TEST(WaveStepperSiblings, SolveFreeSurfaceManyEqualsSingleSolves) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.speed = 0.0;
  WaveStepper stepper(setup.body, setup.wave, setup.modes, setup.options);
  const mesh::PanelMesh& hull = stepper.hullMesh();
  const mesh::PanelMesh& surface = stepper.freeSurfaceMesh();
  for (const bem::SolvePrecision precision : {bem::SolvePrecision::Double, bem::SolvePrecision::Single}) {
    RankineProblem problem(hull, surface, std::vector<Eigen::MatrixX3d>{}, nullptr, precision);
    problem.useTransferForm();
    const Eigen::Index nH = problem.hullCount(), nF = problem.freeSurfaceCount(), n = nH + nF;
    const Eigen::MatrixXd functionalRows = Eigen::MatrixXd::Random(6, n);
    for (const Eigen::Index k : {1, 2, 3, 4, 5, 6, 17}) {
      const Eigen::MatrixXd rightHandSides = Eigen::MatrixXd::Random(n, k);
      const Eigen::MatrixXd products = problem.transferHullColumns(rightHandSides.topRows(nH));
      Eigen::MatrixXd vertical, functionals;
      problem.solveFreeSurfaceMany(rightHandSides, products, functionalRows, vertical, functionals);
      ASSERT_EQ(vertical.rows(), nF);
      ASSERT_EQ(vertical.cols(), k);
      for (Eigen::Index c = 0; c < k; ++c) {
        RankineSolution solution;
        Eigen::VectorXd single;
        const Eigen::VectorXd hullPart = rightHandSides.col(c).head(nH);
        const Eigen::VectorXd surfacePart = rightHandSides.col(c).tail(nF);
        const Eigen::VectorXd product = products.col(c);
        problem.solveFreeSurface(hullPart, surfacePart, functionalRows, solution, single, &product);
        const double tolerance = precision == bem::SolvePrecision::Double ? 1e-12 : 1e-5;
        const double scale = solution.freeSurfaceVerticalVelocity.cwiseAbs().maxCoeff();
        EXPECT_LT((vertical.col(c) - solution.freeSurfaceVerticalVelocity).cwiseAbs().maxCoeff(),
                  tolerance * scale)
            << "k " << k << " column " << c;
        EXPECT_LT((functionals.col(c) - single).cwiseAbs().maxCoeff(), 1e-12 * single.cwiseAbs().maxCoeff());
      }
    }
  }
  // Outside the transfer form it is refused.
  RankineProblem plain(hull, surface, false);
  Eigen::MatrixXd vertical, functionals;
  EXPECT_THROW(
      plain.solveFreeSurfaceMany(Eigen::MatrixXd::Zero(plain.unknownCount(), 1),
                                 Eigen::MatrixXd::Zero(plain.freeSurfaceCount(), 1),
                                 Eigen::MatrixXd::Zero(6, plain.unknownCount()), vertical, functionals),
      InputError);
}

// Haskind's relation on one grid: the damping of a forced-motion run against the one that the exciting forces
// of 13 headings (0-180 deg, one runWaves group, body fixed) give, B_jj = omega^3 / (4 pi rho g^3) int_0^2pi
// |X_j|^2 d beta (deep water; the hull is symmetric, so twice the half circle, by the trapezoid rule). The
// coarse Wigley III hull of this file (200 panels) at zero speed, lambda/L 1, on the default free surface
// (about 12 s). The two are different problems on one discretisation: measured, sway 0.963 and heave 1.047
// times the Haskind value (the MSS tanker at the defaults: -4.4 % and +4.2 %, docs/mesh-import-wamit.md);
// tolerance 6 %. On the coarse free surface of the other tests (6 panels per wave length, domain 1.5 and
// beach 0.75 wave lengths) the sway run gives half of it: a beach that short at the rest strength 0.2
// reflects the waves that sway sends abeam (with strength 1 it gives 225 against 239; docs/radiation-
// curves.md).
TEST(WaveStepperSiblings, HaskindRelationBetweenTheRadiationAndTheDiffractionRuns) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.speed = 0.0;
  setup.options.periods = 14;
  setup.options.periodLimit = 40;
  setup.modes = MotionModes{};  // body fixed
  setup.options.grid = FreeSurfaceGridOptions{};
  setup.wave.omega = waves::frequencyFromWaveLength(3.0);
  std::vector<waves::RegularWaveParameters> waves;
  for (int h = 0; h <= 12; ++h)
    waves.push_back(waveAtHeading(setup, 15.0 * h));
  const std::vector<WaveResult> results = runWaves(setup.body, waves, setup.modes, setup.options);
  const double omega = setup.wave.omega;
  const double rho = setup.options.rho;
  for (const int mode : {1, 2}) {
    double integral = 0.0;
    for (std::size_t h = 0; h < results.size(); ++h) {
      const double weight = (h == 0 || h + 1 == results.size() ? 0.5 : 1.0) * 2.0 * degreesToRadians(15.0);
      integral += weight * std::norm(results[h].force[static_cast<std::size_t>(mode)]);
    }
    const double haskind = std::pow(omega, 3) / (4.0 * kPi * rho * std::pow(kGravity, 3)) * integral;
    const RadiationResult radiation = runRadiation(setup.body, mode, omega, 0.005, setup.options);
    const double damping = radiation.damping(mode);
    EXPECT_NEAR(damping / haskind, 1.0, 0.06) << "mode " << mode;
  }
}
