// Hemisphere in regular waves at zero speed: the heave exciting force of the fixed body against the Haskind
// relation with Hulme's damping (an exact consequence of Green's theorem, independent of this solver), and
// the free-heave RAO against the frequency-domain equation with Hulme's added mass and damping.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "core/common/conventions.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kRho = 1000.0;

struct WaveCase {
  SeakeepingBody body;
  TimeDomainOptions options;
  waves::RegularWaveParameters wave;
};

WaveCase hemisphereInWaves(double ka) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 324;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1"), meshOptions);
  WaveCase setup;
  setup.body.wetted = hull.wetted;
  setup.body.length = 2.0;
  setup.body.reference = Eigen::Vector3d(0, 0, -0.2);
  const double mass = kRho * computeHydrostatics(hull.wetted.mesh).volume;
  setup.body.mass = rigidBodyMass(mass, Eigen::Vector3d(0.5, 0.5, 0.5));
  setup.body.restoring =
      hydrostaticRestoring(hull.wetted.mesh, kRho, setup.body.reference, setup.body.reference);
  setup.options.rho = kRho;
  setup.options.periods = 12;
  setup.wave.amplitude = 0.01;
  setup.wave.omega = std::sqrt(ka * kGravity);
  setup.wave.heading = kPi;
  return setup;
}

}  // namespace

// Haskind (deep water, axisymmetric heave): B33 = k |f3|^2 / (4 rho g c_g), c_g = g / (2 omega), so
// |f3| = sqrt(4 rho g c_g B33 / k) per unit wave amplitude. Hulme K a = 1: b33 = 0.2484 -> |f3| = 2.22e4 N/m
// for a = 1 m. Tolerance 6% (the coarse-mesh damping itself is within 2%; the force enters as its square
// root).
TEST(HemisphereWaves, HeaveExcitingForceMatchesHaskind) {
  const double ka = 1.0;
  WaveCase setup = hemisphereInWaves(ka);
  // 20 periods: the transient detector needs two-period block fits and a fitted decay to agree, which this
  // diffraction record reaches after 9 periods (12 periods: not settled, the force 0.76 % off the later
  // value).
  setup.options.periods = 20;
  const WaveResult result = runWave(setup.body, setup.wave, MotionModes{}, setup.options);
  const double omega = setup.wave.omega;
  const double k = ka;
  const double damping = 0.2484 * kRho * omega * 2.0 / 3.0 * kPi;
  const double groupVelocity = kGravity / (2.0 * omega);
  const double haskind = std::sqrt(4.0 * kRho * kGravity * groupVelocity * damping / k);
  EXPECT_NEAR(std::abs(result.force[2]) / haskind, 1.0, 0.06)
      << std::abs(result.force[2]) << " vs " << haskind;
  EXPECT_TRUE(result.settled);
  // The surge exciting force (head seas) is of the same order; sway, roll and yaw vanish by symmetry.
  EXPECT_GT(std::abs(result.force[0]), 0.1 * haskind);
  EXPECT_LT(std::abs(result.force[1]), 1e-6 * haskind);
  EXPECT_LT(std::abs(result.force[5]), 1e-6 * haskind);
}

// Free heave at K a = 0.8 (near the heave resonance of the free-floating hemisphere, K a ~ 1/(2/3 + a33) ~
// 0.9): the time-domain RAO (A_inf on the left, memory through the free surface) equals f3 / (C33 - omega^2
// (m + A33) + i omega B33) with Hulme's a33 = 0.4698, b33 = 0.2899 and the force f3 of the fixed run, within
// 6% in amplitude and 5 degrees in phase.
TEST(HemisphereWaves, FreeHeaveRaoMatchesFrequencyDomain) {
  const double ka = 0.8;
  WaveCase setup = hemisphereInWaves(ka);
  const WaveResult fixed = runWave(setup.body, setup.wave, MotionModes{}, setup.options);
  MotionModes heave;
  heave.free[2] = true;
  setup.options.periods = 16;
  const WaveResult free = runWave(setup.body, setup.wave, heave, setup.options);
  const double omega = setup.wave.omega;
  const double displaced = kRho * 2.0 / 3.0 * kPi;
  const double mass = setup.body.mass(2, 2);
  const std::complex<double> impedance(
      setup.body.restoring(2, 2) - omega * omega * (mass + 0.4698 * displaced),
      omega * 0.2899 * displaced * omega);
  const std::complex<double> expected = fixed.force[2] / impedance;
  EXPECT_NEAR(std::abs(free.rao[2]) / std::abs(expected), 1.0, 0.06)
      << std::abs(free.rao[2]) << " vs " << std::abs(expected);
  EXPECT_NEAR(std::remainder(std::arg(free.rao[2]) - std::arg(expected), 2 * kPi), 0.0,
              degreesToRadians(5.0));
}

// Free surge at K a = 1 (no restoring): the time-domain RAO equals f1 / (-omega^2 (m + A11) + i omega B11)
// with A11, B11 from a forced-surge run and f1 from the fixed run, both on the same mesh and grid, within 4 %
// in amplitude and 3 degrees in phase. The start-up leaves the free surge drifting at a steady velocity;
// folded into the harmonic fit it made the RAO 9 % low here (and the MSS tanker's head-sea surge 11-23 % low
// against WAMIT), so the RAO is fitted with the drift as a trend (fitHarmonicWithTrend).
TEST(HemisphereWaves, FreeSurgeRaoMatchesFrequencyDomain) {
  const double ka = 1.0;
  WaveCase setup = hemisphereInWaves(ka);
  const WaveResult fixed = runWave(setup.body, setup.wave, MotionModes{}, setup.options);
  const double omega = setup.wave.omega;
  const RadiationResult forced = runRadiation(setup.body, 0, omega, 0.01, setup.options);
  MotionModes surge;
  surge.free[0] = true;
  const WaveResult free = runWave(setup.body, setup.wave, surge, setup.options);
  const std::complex<double> impedance(-omega * omega * (setup.body.mass(0, 0) + forced.addedMass(0)),
                                       omega * forced.damping(0));
  const std::complex<double> expected = fixed.force[0] / impedance;
  EXPECT_NEAR(std::abs(free.rao[0]) / std::abs(expected), 1.0, 0.04)
      << std::abs(free.rao[0]) << " vs " << std::abs(expected);
  EXPECT_NEAR(std::remainder(std::arg(free.rao[0]) - std::arg(expected), 2 * kPi), 0.0,
              degreesToRadians(3.0));
}
