// The slow maneuvering state (u, v, r) in the time-domain wave problem (issue 13 item 1, the prerequisite of
// the direct coupling of issue 14): the unit flows of u, v and r superposed, and WaveStepper::setSlowState.
//
// Each test compares two runs that must agree by construction; each fails when one part of the slow-state
// machinery is left out or has a wrong sign (checked by breaking it, see the comments). About 5 s in all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_stepper.hpp"
#include "core/waves/regular_wave.hpp"
#include "tests/seakeeping/wigley_support.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kRho = 1000.0;

using helmwave::testing::StepperCase;

/// The coarse Wigley III at Fn 0.3 of wigley_support.hpp with a fixed 120 steps per period.
StepperCase coarseWigleyAtSpeed() {
  StepperCase setup = helmwave::testing::coarseWigleyAtSpeed();
  setup.options.stepsPerPeriod = 120;
  return setup;
}

/// Largest |a - b| over the six components of the motions and forces of two steppers, relative to the
/// largest |b| of each kind.
struct Difference {
  double motion = 0.0;
  double force = 0.0;
  Vector6d motionSize = Vector6d::Zero();
  Vector6d forceSize = Vector6d::Zero();
};

/// Steps both steppers `steps` times and returns their largest differences and b's largest values.
Difference stepTogether(WaveStepper& a, WaveStepper& b, int steps) {
  Difference difference;
  for (int n = 0; n < steps; ++n) {
    a.step();
    b.step();
    difference.motionSize = difference.motionSize.cwiseMax(b.motions().cwiseAbs());
    difference.forceSize = difference.forceSize.cwiseMax(b.force().cwiseAbs());
    for (int i = 0; i < 6; ++i) {
      difference.motion = std::max(difference.motion, std::abs(a.motions()(i) - b.motions()(i)));
      difference.force = std::max(difference.force, std::abs(a.force()(i) - b.force()(i)));
    }
  }
  return difference;
}

/// The drifting and turning Wigley of the slow-state tests: drift angle 3 deg at the case's speed U and
/// r = 0.1 U / L, the wave turned to heading pi + beta / 2 so that the encounter frequency stays that of the
/// straight course. Returns (u, v, r) [m/s, m/s, rad/s].
Eigen::Vector3d driftingTurn(StepperCase& setup) {
  const double speed = setup.options.speed;
  const double beta = degreesToRadians(3.0);
  setup.wave.heading = kPi + 0.5 * beta;
  return Eigen::Vector3d(speed * std::cos(beta), speed * std::sin(beta), 0.1 * speed / 3.0);
}

}  // namespace

// A run prepared for a changing slow state (three unit flows with the lifting double body, three blocks of
// hull output rows) at the straight course (u, 0, 0) gives the straight-course run: the surge unit flow of
// a symmetric hull is the non-lifting one, and the superposition u * (unit flow) is the flow of u. Agreement
// to 1e-7 of the largest value over 2.5 periods (heave and pitch free, the m-terms and convective damping
// stepped). Scaling the sway unit flow into the surge one (a wrong weight) or dropping the yaw-rate block
// from the weights fails it only when v or r are non-zero, which the next test covers.
TEST(ManeuveringStepper, UnitFlowsAtTheStraightCourseGiveTheStraightRun) {
  // Both convective force forms (a changing slow state's automatic one is the pressure integral; the straight
  // course's the m-term form), each the same in the two runs.
  for (const ConvectiveForceForm form :
       {ConvectiveForceForm::TuckMTerms, ConvectiveForceForm::PressureIntegral}) {
    StepperCase setup = coarseWigleyAtSpeed();
    setup.options.convectiveForce = form;
    WaveStepper straight(setup.body, setup.wave, setup.modes, setup.options);
    TimeDomainOptions variable = setup.options;
    variable.variableSlowState = true;
    WaveStepper superposed(setup.body, setup.wave, setup.modes, variable);
    ASSERT_EQ(straight.timeStep(), superposed.timeStep());
    EXPECT_EQ(superposed.slowState(), Eigen::Vector3d(setup.options.speed, 0.0, 0.0));
    const Difference difference = stepTogether(superposed, straight, 300);
    ASSERT_GT(difference.motionSize(2), 1e-3);
    EXPECT_LT(difference.motion, 1e-7 * difference.motionSize.maxCoeff()) << convectiveForceFormName(form);
    EXPECT_LT(difference.force, 1e-7 * difference.forceSize.maxCoeff()) << convectiveForceFormName(form);
  }
}

// setSlowState at the start gives the run built at that state: a Wigley drifting and turning (drift angle
// 3 deg, r = 0.1 U / L) built so, against one built at (U, 0, 0) and switched before its first step, both
// with three unit flows and the same time step. The frame speed and the encounter frequency are the same in
// both (heading pi + beta/2), so the two free-surface grids are the same. They must agree to 1e-9 over 2.5
// periods. Leaving out any of the updates of setSlowState fails it: the problem's direction weights
// (W.grad phi on the hull), the convective damping K_w of the psi_j, the m-terms, the upwind operator.
TEST(ManeuveringStepper, SetSlowStateEqualsTheRunBuiltAtThatState) {
  StepperCase setup = coarseWigleyAtSpeed();
  setup.options.variableSlowState = true;
  const Eigen::Vector3d state = driftingTurn(setup);
  const double u = state(0), v = state(1), r = state(2);
  TimeDomainOptions turning = setup.options;
  turning.speed = u;
  turning.sway = v;
  turning.yawRate = r;
  WaveStepper built(setup.body, setup.wave, setup.modes, turning);
  WaveStepper switched(setup.body, setup.wave, setup.modes, setup.options);
  ASSERT_EQ(built.timeStep(), switched.timeStep());
  ASSERT_NEAR(built.encounterFrequency(), switched.encounterFrequency(), 1e-12);
  ASSERT_EQ(built.freeSurfaceMesh().panelCount(), switched.freeSurfaceMesh().panelCount());
  switched.setSlowState(u, v, r);
  waves::RegularWaveParameters wave = setup.wave;
  wave.speed = u;
  wave.sway = v;
  switched.setIncidentWave(wave);
  EXPECT_EQ(switched.slowState(), Eigen::Vector3d(u, v, r));
  const Difference difference = stepTogether(switched, built, 300);
  ASSERT_GT(difference.motionSize(2), 1e-3);
  // The drift angle and yaw rate make a sway force and yaw moment on the fixed sway and yaw modes.
  EXPECT_GT(difference.forceSize(1), 1e-3 * difference.forceSize(2));
  EXPECT_LT(difference.motion, 1e-9 * difference.motionSize.maxCoeff());
  EXPECT_LT(difference.force, 1e-9 * difference.forceSize.maxCoeff());
  // A slow state on a run not prepared for it is refused.
  WaveStepper fixedState(setup.body, setup.wave, setup.modes, coarseWigleyAtSpeed().options);
  EXPECT_THROW(fixedState.setSlowState(u, v, r), InputError);
}

// The incident forcing (hull condition, incident pressure, double-body forcing on the free surface) is made
// from its complex amplitudes once per incident wave and slow state, not evaluated at every step
// (WaveStepper::refreshIncidentHarmonics). Each of setIncidentWave and setSlowState must make them anew:
// - a new wave alone (the phase moved by 1 rad, which leaves the grid and the time step as they are) gives
// the
//   run built with that wave;
// - a new slow state alone (a yaw rate, which leaves the wave in the moving frame as it is) gives the run
//   built at that state.
// Both to 1e-9 of the largest values over 2.5 periods. Keeping the amplitudes of the old wave or of the old
// slow state fails them (checked by removing either renewal).
TEST(ManeuveringStepper, ANewWaveOrSlowStateAloneRenewsTheIncidentForcing) {
  {
    StepperCase setup = coarseWigleyAtSpeed();
    waves::RegularWaveParameters moved = setup.wave;
    moved.phase = 1.0;
    StepperCase builtCase = setup;
    builtCase.wave = moved;
    WaveStepper built(builtCase.body, builtCase.wave, builtCase.modes, builtCase.options);
    WaveStepper switched(setup.body, setup.wave, setup.modes, setup.options);
    moved.speed = setup.options.speed;
    switched.setIncidentWave(moved);
    const Difference difference = stepTogether(switched, built, 300);
    ASSERT_GT(difference.motionSize(2), 1e-3);
    EXPECT_LT(difference.motion, 1e-9 * difference.motionSize.maxCoeff()) << "new wave";
    EXPECT_LT(difference.force, 1e-9 * difference.forceSize.maxCoeff()) << "new wave";
  }
  {
    StepperCase setup = coarseWigleyAtSpeed();
    setup.options.variableSlowState = true;
    const double yawRate = 0.1 * setup.options.speed / 3.0;
    TimeDomainOptions turning = setup.options;
    turning.yawRate = yawRate;
    WaveStepper built(setup.body, setup.wave, setup.modes, turning);
    WaveStepper switched(setup.body, setup.wave, setup.modes, setup.options);
    switched.setSlowState(setup.options.speed, 0.0, yawRate);
    const Difference difference = stepTogether(switched, built, 300);
    ASSERT_GT(difference.motionSize(2), 1e-3);
    EXPECT_LT(difference.motion, 1e-9 * difference.motionSize.maxCoeff()) << "new slow state";
    EXPECT_LT(difference.force, 1e-9 * difference.forceSize.maxCoeff()) << "new slow state";
  }
}

// The superposed unit flows against a run built for one fixed slow state (no unit flows: its steady flow, its
// direction field W.grad on the hull and its convective force rows are made directly for (u, v, r)), for the
// same drifting and turning Wigley as above. This is the check of the superposition of the convective force
// rows of the unit flows (WaveStepper's functional rows, weighted by u, v, r at every setSlowState), which
// the two runs above share: weighting the sway and yaw-rate rows by 0 instead of v and r moves the forces by
// 4 % of the largest one and fails it. Agreement to 1e-8 of the largest values over 2.5 periods, all six
// force components.
TEST(ManeuveringStepper, SuperposedUnitFlowsEqualTheRunOfOneSlowState) {
  StepperCase setup = coarseWigleyAtSpeed();
  const Eigen::Vector3d state = driftingTurn(setup);
  TimeDomainOptions fixedState = setup.options;
  fixedState.speed = state(0);
  fixedState.sway = state(1);
  fixedState.yawRate = state(2);
  TimeDomainOptions variable = fixedState;
  variable.variableSlowState = true;
  WaveStepper single(setup.body, setup.wave, setup.modes, fixedState);
  WaveStepper superposed(setup.body, setup.wave, setup.modes, variable);
  ASSERT_EQ(single.timeStep(), superposed.timeStep());
  ASSERT_EQ(single.freeSurfaceMesh().panelCount(), superposed.freeSurfaceMesh().panelCount());
  const Difference difference = stepTogether(superposed, single, 300);
  ASSERT_GT(difference.motionSize(2), 1e-3);
  EXPECT_GT(difference.forceSize(1), 1e-3 * difference.forceSize(2));
  EXPECT_LT(difference.motion, 1e-8 * difference.motionSize.maxCoeff());
  EXPECT_LT(difference.force, 1e-8 * difference.forceSize.maxCoeff());
}

// A vertical cylinder (four-fold symmetric mesh) moving sideways, v = U, in a wave of heading chi + 90 deg
// is the cylinder moving ahead, u = U, in a wave of heading chi, turned by 90 degrees: the same encounter
// frequency, and forces F_x(B) = -F_y(A), F_y(B) = F_x(A), heave and yaw moment equal. Neumann-Kelvin, body
// held fixed, oblique waves (chi = 150 deg), 3 periods. This checks the sway part of the uniform stream,
// its m-terms in the incident pressure and free-surface conditions, and the sway of the incident wave
// (encounter frequency omega - k (u cos chi + v sin chi)): dropping the sway from the incident wave's
// encounter frequency, or from W, fails it by far more than the 1e-6 allowed.
TEST(ManeuveringStepper, SwayingCylinderIsTheSurgingCylinderTurned) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 160;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("cylinder:r=1,draft=2"), meshOptions);
  SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length;
  const double mass = kRho * computeHydrostatics(hull.wetted.mesh).volume;
  body.mass = rigidBodyMass(mass, Eigen::Vector3d(1.0, 1.0, 1.0));
  body.restoring = hydrostaticRestoring(hull.wetted.mesh, kRho, body.reference, body.reference);
  TimeDomainOptions options;
  options.rho = kRho;
  options.linearisation = FreeSurfaceLinearisation::NeumannKelvin;
  options.stepsPerPeriod = 80;
  options.grid.panelsPerWavelength = 6.0;
  options.grid.domainWavelengths = 1.5;
  options.grid.beachWavelengths = 0.75;
  options.solvePrecision = bem::SolvePrecision::Double;  // two equivalent runs compared to 1e-6
  const double speed = 0.4;
  waves::RegularWaveParameters wave;
  wave.amplitude = 0.05;
  wave.omega = 2.0;
  wave.heading = degreesToRadians(150.0);
  TimeDomainOptions ahead = options;
  ahead.speed = speed;
  TimeDomainOptions sideways = options;
  sideways.sway = speed;
  waves::RegularWaveParameters turned = wave;
  turned.heading += 0.5 * kPi;
  const MotionModes fixed;
  WaveStepper surging(body, wave, fixed, ahead);
  WaveStepper swaying(body, turned, fixed, sideways);
  ASSERT_NEAR(swaying.encounterFrequency(), surging.encounterFrequency(), 1e-12);
  ASSERT_EQ(swaying.timeStep(), surging.timeStep());
  double size = 0.0, difference = 0.0;
  for (int n = 0; n < 3 * 80; ++n) {
    surging.step();
    swaying.step();
    const Vector6d& a = surging.force();
    const Vector6d& b = swaying.force();
    Vector6d expected;
    expected << -a(1), a(0), a(2), -a(4), a(3), a(5);
    size = std::max(size, a.cwiseAbs().maxCoeff());
    difference = std::max(difference, (b - expected).cwiseAbs().maxCoeff());
  }
  ASSERT_GT(size, 1.0);
  EXPECT_LT(difference, 1e-6 * size);
}
