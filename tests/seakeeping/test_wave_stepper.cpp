// WaveStepper advanced by hand (the way a coupled caller will drive it) against runWave on the same inputs,
// and both against the record of runWave as it was before the stepper existed.
//
// Case: a coarse Wigley III (L 3 m, 200 hull panels, KG 0.170 m, k_yy 0.75 m, fresh water) at Fn 0.3 in head
// seas of lambda/L 1.5, amplitude 0.01 m, heave and pitch free, the default double-body linearisation (so
// that the m-terms, the convective force, the implicit convective damping and the double-body forcing of the
// incident wave on the free surface are all stepped), on a coarse free surface (6 panels per wave length,
// domain 1.5 and beach 0.75 wave lengths: 650 panels), automatic time step (110 steps per period), 6
// periods. About 1 s per run in Release.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/seakeeping/time_domain_stepper.hpp"
#include "core/waves/regular_wave.hpp"
#include "tests/seakeeping/wigley_support.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kRho = 1000.0;

using helmwave::testing::coarseWigleyAtSpeed;
using helmwave::testing::StepperCase;

/// The largest |value| of component i over a record.
double largestOf(const std::vector<Vector6d>& record, int i) {
  double largest = 0.0;
  for (const Vector6d& sample : record)
    largest = std::max(largest, std::abs(sample(i)));
  return largest;
}

/// |actual - expected| within relative of |expected|.
void expectRelative(double actual, double expected, double relative, const char* what) {
  EXPECT_NEAR(actual, expected, relative * std::abs(expected)) << what;
}

}  // namespace

// The stepper stepped by hand gives runWave's record (times, motions, forces, incident elevation, the saved
// hull-pressure and free-surface fields) to 1e-12 of each record's largest value (runWave is a loop over
// the same class, so they agree exactly here; the tolerance only allows a compiler to fuse operations
// differently), and the accessors have the sizes of the meshes.
//
// Both are also checked against the record of runWave before the refactor into the stepper (main at
// 296567b, this case built there and printed with 17 digits; given here to 10; re-made twice since, for the
// symmetric panel quadrature and the body velocity at the step's instant, see below): RAOs and exciting-force
// amplitudes, and the heave/pitch motions and forces at steps 385 (3.5 periods) and 657. The refactor left
// them bit-identical on the project machine; the 1e-8 relative tolerance leaves room for other BLAS kernels
// (LU and back-substitution round-off), and scaling the BDF2 impulse rate by 1 + 1e-6 already fails it.
//
// The record was made on the free-surface grid of that time, whose ring vertices lie on the rays from the
// waterline centroid, with the velocity damping at the new velocity; the case keeps both (arcLengthRings and
// trapezoidalVelocityDamping false) so that the record still applies.
TEST(WaveStepper, SteppedByHandEqualsRunWaveAndThePreRefactorRecord) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.grid.arcLengthRings = false;
  setup.options.trapezoidalVelocityDamping = false;
  const WaveResult reference = runWave(setup.body, setup.wave, setup.modes, setup.options);

  WaveStepper stepper(setup.body, setup.wave, setup.modes, setup.options);
  const Eigen::Index nH = stepper.hullMesh().panelCount();
  const Eigen::Index nF = stepper.freeSurfaceMesh().panelCount();
  EXPECT_EQ(nH, setup.body.wetted.mesh.panelCount());
  EXPECT_EQ(nF, reference.freeSurfaceMesh.panelCount());
  EXPECT_EQ(nF, 650);
  EXPECT_EQ(stepper.freeSurfaceGrid().panelCount(), nF);
  EXPECT_EQ(stepper.stepIndex(), 0);
  EXPECT_EQ(stepper.time(), 0.0);
  EXPECT_EQ(stepper.rampFactor(), 0.0);
  EXPECT_EQ(stepper.stepsPerPeriod(), 110);
  EXPECT_EQ(stepper.timeStep(), reference.discretisation.timeStep);
  EXPECT_EQ(stepper.encounterFrequency(), reference.omegaE);
  EXPECT_TRUE(stepper.doubleBody());
  EXPECT_EQ(stepper.hullRelativeVelocity().rows(), nH);
  EXPECT_EQ(stepper.infiniteFrequencySourceStrengths().rows(), nH + nF);
  EXPECT_EQ(stepper.infiniteFrequencySourceStrengths().cols(), 6);
  EXPECT_TRUE(stepper.infiniteFrequencyAddedMass() == reference.infiniteFrequencyAddedMass);

  const int steps = stepper.stepsPerPeriod() * setup.options.periods;
  ASSERT_EQ(reference.times.size(), static_cast<std::size_t>(steps + 1));
  double motionScale[6], forceScale[6];
  for (int i = 0; i < 6; ++i) {
    motionScale[i] = largestOf(reference.motions, i);
    forceScale[i] = largestOf(reference.forcesTime, i);
  }
  std::vector<Vector6d> motions, forces;
  std::size_t snapshot = 0;
  for (;;) {
    const int n = stepper.stepIndex();
    const auto s = static_cast<std::size_t>(n);
    ASSERT_EQ(stepper.solution().hullPotential.size(), nH);
    ASSERT_EQ(stepper.solution().hullPotentialX.size(), nH);
    ASSERT_EQ(stepper.solution().freeSurfaceVerticalVelocity.size(), nF);
    ASSERT_EQ(stepper.solution().sourceStrengths.size(), nH + nF);
    ASSERT_EQ(stepper.sourceStrengths().size(), nH + nF);
    ASSERT_EQ(stepper.freeSurfaceElevation().size(), nF);
    ASSERT_EQ(stepper.freeSurfacePotential().size(), nF);
    ASSERT_EQ(stepper.totalFreeSurfaceElevation().size(), nF);
    ASSERT_EQ(stepper.hullPressure().size(), nH);
    EXPECT_EQ(stepper.time(), reference.times[s]);
    EXPECT_NEAR(stepper.incidentElevation(), reference.incidentElevation[s], 1e-12 * setup.wave.amplitude);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(stepper.motions()(i), reference.motions[s](i), 1e-12 * motionScale[i]) << n << " " << i;
      EXPECT_NEAR(stepper.force()(i), reference.forcesTime[s](i), 1e-12 * forceScale[i]) << n << " " << i;
    }
    if (snapshot < reference.snapshotTimes.size() && stepper.time() == reference.snapshotTimes[snapshot]) {
      const Eigen::VectorXd& pressure = reference.hullPressure[snapshot];
      const Eigen::VectorXd& elevation = reference.freeSurfaceElevation[snapshot];
      EXPECT_LE((stepper.hullPressure() - pressure).cwiseAbs().maxCoeff(),
                1e-12 * pressure.cwiseAbs().maxCoeff());
      EXPECT_LE((stepper.totalFreeSurfaceElevation() - elevation).cwiseAbs().maxCoeff(),
                1e-12 * elevation.cwiseAbs().maxCoeff());
      ++snapshot;
    }
    motions.push_back(stepper.motions());
    forces.push_back(stepper.force());
    if (n == steps)
      break;
    stepper.step();
  }
  EXPECT_EQ(snapshot, reference.snapshotTimes.size());
  EXPECT_EQ(stepper.rampFactor(), 1.0);
  EXPECT_EQ(stepper.discretisation().steps, steps);
  // Surge, sway, roll and yaw are held fixed.
  for (const Vector6d& motion : motions) {
    EXPECT_EQ(motion(0), 0.0);
    EXPECT_EQ(motion(1), 0.0);
    EXPECT_EQ(motion(3), 0.0);
    EXPECT_EQ(motion(5), 0.0);
  }

  // The record of runWave before the refactor (main at 296567b), re-made on 24 Dec when bem::panelQuadrature
  // began to split quadrilaterals along their shorter diagonal (the double-body flow's averaged influences;
  // the values moved by 1e-6 to 2e-4 relative, the heave force's imaginary part most), and again on 24 Dec
  // (session 16) for the step's time levels: the free surface's kinematic forcing by psi_j takes the body
  // velocity at the step's instant instead of the staggered symplectic-Euler velocity half a step earlier,
  // and the free surface's convection and the dynamic forcing are centred (TimeDomainOptions::
  // centredFreeSurfaceStep). Two first-order errors in dt removed (docs/seakeeping.md, "Time levels of the
  // step"); heave RAO +1.9 %, pitch RAO +0.6 %, the heave force's imaginary part +27 %. With the code
  // otherwise unchanged, the time loop is still guarded to 1e-8.
  constexpr double kOld = 1e-8;
  expectRelative(reference.discretisation.timeStep, 0.009564025103821120, 1e-12, "dt");
  const std::complex<double> heaveRao = reference.rao[2], pitchRao = reference.rao[4];
  expectRelative(heaveRao.real(), 1.072976420, kOld, "heave RAO re");
  expectRelative(heaveRao.imag(), -0.06862774108, kOld, "heave RAO im");
  expectRelative(pitchRao.real(), -1.034506334, kOld, "pitch RAO re");
  expectRelative(pitchRao.imag(), -2.430608050, kOld, "pitch RAO im");
  expectRelative(reference.force[2].real(), 3627.056477, kOld, "heave force re");
  expectRelative(reference.force[2].imag(), -270.0025129, kOld, "heave force im");
  expectRelative(reference.force[4].real(), -1331.625068, kOld, "pitch moment re");
  expectRelative(reference.force[4].imag(), -3057.230578, kOld, "pitch moment im");
  struct Sample {
    std::size_t step;
    double heave, pitch, heaveForce, pitchMoment, surgeForce;
  };
  for (const Sample& old :
       {Sample{385, -0.01161861812, 0.01231041582, -38.30918943, 15.03070585, 1.640326047},
        Sample{657, 0.009924624163, -0.01270687110, 33.79768393, -16.68225945, -2.226087400}}) {
    SCOPED_TRACE("step " + std::to_string(old.step));
    expectRelative(motions[old.step](2), old.heave, kOld, "heave");
    expectRelative(motions[old.step](4), old.pitch, kOld, "pitch");
    expectRelative(forces[old.step](2), old.heaveForce, kOld, "heave force");
    expectRelative(forces[old.step](4), old.pitchMoment, kOld, "pitch moment");
    expectRelative(forces[old.step](0), old.surgeForce, kOld, "surge force");
  }
}

// hullPressure() and force() take the time derivative of the potential with the same second-order backward
// difference: on the fixed coarse Wigley at zero speed (no m-terms, no motion) the pressure integrated over
// the hull, -sum p n dS with the generalized normals about body.reference, is the force of every step from
// step 2 on, to 1e-9 of the largest force. The one-step difference the pressure used before (centred half a
// step early) differs from the force by about omega dt / 2 of it (1.6-3.2 % here) and fails.
TEST(WaveStepper, HullPressureIntegratesToTheForceOfAFixedBody) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.speed = 0.0;
  setup.modes = MotionModes{};
  WaveStepper stepper(setup.body, setup.wave, setup.modes, setup.options);
  const Eigen::MatrixXd weightedNormals =
      generalizedNormals(stepper.hullMesh(), setup.body.reference).array().colwise() *
      stepper.hullMesh().areas().array();
  const int steps = stepper.stepsPerPeriod() * 3;
  std::vector<Vector6d> forces, integrals;
  for (int n = 0; n < steps; ++n) {
    stepper.step();
    forces.push_back(stepper.force());
    integrals.push_back(-(weightedNormals.transpose() * stepper.hullPressure()));
  }
  for (int i : {0, 2, 4}) {
    const double scale = largestOf(forces, i);
    ASSERT_GT(scale, 0.0);
    double worst = 0.0;
    for (std::size_t n = 2; n < forces.size(); ++n)
      worst = std::max(worst, std::abs(integrals[n](i) - forces[n](i)));
    EXPECT_LT(worst, 1e-9 * scale) << "mode " << i;
  }
}

// The default single-precision solve (bem::SolvePrecision::Single: float influence matrix, LU factors and
// output rows) against double precision on the coarse Wigley III at Fn 0.3 in head seas: the heave and pitch
// RAOs and the force amplitudes agree within 1e-5 relative (measured 1e-7), while the matrices take half the
// memory. A wrong single-precision path (e.g. the output rows left in double but the strengths not converted,
// or a missing pivot) moves them by far more.
TEST(WaveStepper, SinglePrecisionSolveGivesTheDoublePrecisionResult) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.solvePrecision = bem::SolvePrecision::Double;
  const WaveResult reference = runWave(setup.body, setup.wave, setup.modes, setup.options);
  setup.options.solvePrecision = bem::SolvePrecision::Single;
  const WaveResult single = runWave(setup.body, setup.wave, setup.modes, setup.options);
  EXPECT_EQ(reference.discretisation.solvePrecision, "double");
  EXPECT_EQ(single.discretisation.solvePrecision, "single");
  for (const int mode : {2, 4}) {
    const auto m = static_cast<std::size_t>(mode);
    EXPECT_LT(std::abs(single.rao[m] - reference.rao[m]), 1e-5 * std::abs(reference.rao[m])) << mode;
    EXPECT_LT(std::abs(single.force[m] - reference.force[m]), 1e-5 * std::abs(reference.force[m])) << mode;
  }
  // The run's own bytes (memoryBytes adds the process's resident memory, which depends on what ran before).
  EXPECT_LT(single.discretisation.estimate.runBytes, reference.discretisation.estimate.runBytes);
}

// A free mode whose equation grows (here heave with a negative restoring coefficient) stops the run with the
// mode named, at 100 wave amplitudes, long before the free-surface limit; the same run with the hull's own
// restoring goes through.
TEST(WaveStepper, AGrowingModeIsReportedByNameAtItsOwnLimit) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.body.restoring(2, 2) = -setup.body.restoring(2, 2);
  WaveStepper stepper(setup.body, setup.wave, setup.modes, setup.options);
  const int steps = stepper.stepsPerPeriod() * setup.options.periods;
  bool diverged = false;
  try {
    for (int n = 0; n < steps; ++n)
      stepper.step();
  } catch (const SolverDivergenceError& error) {
    diverged = true;
    const std::string message = error.what();
    EXPECT_NE(message.find("the body motion diverged"), std::string::npos) << message;
    EXPECT_NE(message.find("heave"), std::string::npos) << message;
    EXPECT_NE(message.find("unstable slow state"), std::string::npos) << message;
  }
  EXPECT_TRUE(diverged);

  const StepperCase sound = coarseWigleyAtSpeed();
  WaveStepper stable(sound.body, sound.wave, sound.modes, sound.options);
  for (int n = 0; n < steps; ++n)
    stable.step();
  EXPECT_LT(std::abs(stable.motions()(2)), 10.0 * sound.wave.amplitude);
}

// The transfer form (TimeDomainOptions::transferSolve: d phi/dz on the free surface and the force functionals
// from the right-hand side, no back-substitution per step, the source strengths solved only when asked for)
// against the back-substitution form on the same case, in double precision: forces, motions, hull pressure,
// source strengths and the free-surface elevation agree to 1e-9 of their largest values, on a straight course
// (Tuck's m-term force, one steady flow) and with a slow state that changes during the run (the three unit
// flows superposed, the pressure-integral force), where the convective functional rows are recombined at
// every setSlowState. Both forms use the same functional rows; those are checked against the full hull
// outputs by the pre-refactor record above (straight course) and by
// ManeuveringStepper.SuperposedUnitFlowsEqualTheRunOfOneSlowState (changing slow state). Dropping the
// transfer of the functional rows (rows of the strengths applied to the right-hand side) fails this test.
TEST(WaveStepper, TransferFormGivesTheBackSubstitutionResult) {
  for (const bool maneuvering : {false, true}) {
    StepperCase setup = coarseWigleyAtSpeed();
    if (maneuvering)
      setup.options.variableSlowState = true;
    TimeDomainOptions backSubstitution = setup.options;
    backSubstitution.transferSolve = false;
    WaveStepper transfer(setup.body, setup.wave, setup.modes, setup.options);
    WaveStepper reference(setup.body, setup.wave, setup.modes, backSubstitution);
    const int steps = 3 * transfer.stepsPerPeriod();
    std::vector<Vector6d> forces, referenceForces, motions, referenceMotions;
    double pressureError = 0.0, pressureScale = 0.0, strengthError = 0.0, strengthScale = 0.0;
    double elevationError = 0.0, elevationScale = 0.0;
    for (int n = 0; n < steps; ++n) {
      if (maneuvering && n == steps / 2) {
        // A drifting, yawing ship from half-way on.
        const double u = setup.options.speed;
        transfer.setSlowState(0.95 * u, 0.05 * u, 0.1 * u / 3.0);
        reference.setSlowState(0.95 * u, 0.05 * u, 0.1 * u / 3.0);
      }
      transfer.step();
      reference.step();
      forces.push_back(transfer.force());
      referenceForces.push_back(reference.force());
      motions.push_back(transfer.motions());
      referenceMotions.push_back(reference.motions());
      if (n % 37 == 0) {
        const Eigen::VectorXd pressure = reference.hullPressure();
        pressureError = std::max(pressureError, (transfer.hullPressure() - pressure).cwiseAbs().maxCoeff());
        pressureScale = std::max(pressureScale, pressure.cwiseAbs().maxCoeff());
        const Eigen::VectorXd strengths = reference.sourceStrengths();
        strengthError =
            std::max(strengthError, (transfer.sourceStrengths() - strengths).cwiseAbs().maxCoeff());
        strengthScale = std::max(strengthScale, strengths.cwiseAbs().maxCoeff());
        EXPECT_LE(
            (transfer.solution().hullPotential - reference.solution().hullPotential).cwiseAbs().maxCoeff(),
            1e-9 * reference.solution().hullPotential.cwiseAbs().maxCoeff());
      }
      elevationError = std::max(
          elevationError,
          (transfer.freeSurfaceElevation() - reference.freeSurfaceElevation()).cwiseAbs().maxCoeff());
      elevationScale = std::max(elevationScale, reference.freeSurfaceElevation().cwiseAbs().maxCoeff());
    }
    for (const int i : {0, 2, 4}) {
      const double scale = largestOf(referenceForces, i);
      ASSERT_GT(scale, 0.0);
      for (std::size_t s = 0; s < forces.size(); ++s)
        ASSERT_NEAR(forces[s](i), referenceForces[s](i), 1e-9 * scale) << "force " << i << " at step " << s;
    }
    for (const int i : {2, 4}) {
      const double scale = largestOf(referenceMotions, i);
      for (std::size_t s = 0; s < motions.size(); ++s)
        ASSERT_NEAR(motions[s](i), referenceMotions[s](i), 1e-9 * scale)
            << "motion " << i << " at step " << s;
    }
    EXPECT_LE(pressureError, 1e-9 * pressureScale);
    EXPECT_LE(strengthError, 1e-9 * strengthScale);
    EXPECT_LE(elevationError, 1e-9 * elevationScale);
    EXPECT_GT(pressureScale, 0.0);
    EXPECT_GT(elevationScale, 0.0);
  }
}

// The step's time levels at forward speed (docs/seakeeping.md, "Time levels of the step"): forced heave of
// the coarse Wigley III at Fn 0.2, omega 7 rad/s, at the automatic 40 and at 160 steps per period. With the
// centred free-surface step (the default) B33 moves by less than 0.5 % and B53 by less than 1 % (measured
// 0.23 % and 0.23 %: second order, the differences fall by 4 per halving); with the convection and the
// dynamic forcing at the start of the step (centredFreeSurfaceStep false, the scheme before) B53 moves by 6 %
// (first order, the differences fall by 2), towards the same limit. About 5 s.
TEST(WaveStepper, CentredFreeSurfaceStepConvergesAtSecondOrder) {
  for (const bool centred : {true, false}) {
    StepperCase setup = coarseWigleyAtSpeed();
    setup.options.periods = 10;
    setup.options.speed = 0.2 * std::sqrt(kGravity * 3.0);
    setup.options.centredFreeSurfaceStep = centred;
    const RadiationResult automatic = runRadiation(setup.body, 2, 7.0, 0.005, setup.options);
    setup.options.stepsPerPeriod = 4 * automatic.discretisation.steps / setup.options.periods;
    const RadiationResult fine = runRadiation(setup.body, 2, 7.0, 0.005, setup.options);
    const double heave = automatic.damping(2) / fine.damping(2) - 1.0;
    const double pitch = automatic.damping(4) / fine.damping(4) - 1.0;
    std::printf("centred %d: B33 %+.3f %%, B53 %+.3f %% from %d to %d steps per period\n", centred,
                100.0 * heave, 100.0 * pitch, automatic.discretisation.steps / setup.options.periods,
                setup.options.stepsPerPeriod);
    if (centred) {
      EXPECT_LT(std::abs(heave), 0.005);
      EXPECT_LT(std::abs(pitch), 0.01);
    } else {
      EXPECT_GT(std::abs(pitch), 0.03);
    }
  }
}
