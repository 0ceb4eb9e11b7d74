// Linear wave kinematics: dispersion (deep and finite depth) and the incident wave in the moving body frame,
// checked against the analytic relations they must satisfy (Laplace, linear free-surface conditions).
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/waves/dispersion.hpp"
#include "core/waves/regular_wave.hpp"

using namespace helmwave;
using namespace helmwave::waves;

// Deep water: k = omega^2 / g exactly; lambda = g T^2 / (2 pi) (T = 10 s gives 156.08 m with standard g;
// the Shore Protection Manual's 1.5613 T^2 = 156.13 m uses g = 9.81).
TEST(Dispersion, DeepWater) {
  const double omega = 2.0 * kPi / 10.0;
  EXPECT_DOUBLE_EQ(deepWaterWaveNumber(omega), omega * omega / kGravity);
  EXPECT_NEAR(waveLength(omega), 156.08, 0.01);
  EXPECT_NEAR(frequencyFromWaveLength(waveLength(omega)), omega, 1e-12);
}

// Finite depth: the root satisfies omega^2 = g k tanh(k h) to 1e-12 relative, tends to the deep-water value
// for k h >> 1 and to the shallow-water value omega / sqrt(g h) for k h << 1 (within (kh)^2/6).
TEST(Dispersion, FiniteDepthRootAndLimits) {
  for (double depth : {0.5, 2.0, 10.0, 50.0, 1000.0}) {
    for (double omega : {0.1, 0.5, 1.0, 3.0, 8.0}) {
      const double k = waveNumber(omega, depth);
      EXPECT_NEAR(kGravity * k * std::tanh(k * depth) / (omega * omega), 1.0, 1e-12) << depth << " " << omega;
      EXPECT_NEAR(waveFrequency(k, depth), omega, 1e-12 * omega);
    }
  }
  EXPECT_NEAR(waveNumber(3.0, 1000.0), 9.0 / kGravity, 1e-14);
  const double shallowDepth = 0.1;
  const double omega = 0.05;
  const double kShallow = omega / std::sqrt(kGravity * shallowDepth);
  EXPECT_NEAR(waveNumber(omega, shallowDepth) / kShallow, 1.0, 1e-5);
  // Finite depth shortens the wave (tanh(k h) < 1 needs a larger k).
  EXPECT_GT(waveNumber(0.5, 5.0), deepWaterWaveNumber(0.5));
}

TEST(Dispersion, RejectsBadInput) {
  EXPECT_THROW(waveNumber(-1.0), InputError);
  EXPECT_THROW(waveNumber(1.0, 0.0), InputError);
  EXPECT_THROW(waveNumber(std::nan("")), InputError);
}

// omega_e = omega - k U cos(chi): head seas raise it, following seas lower it, beam seas leave it.
TEST(Dispersion, EncounterFrequency) {
  const double omega = 1.2;
  const double k = deepWaterWaveNumber(omega);
  EXPECT_NEAR(encounterFrequency(omega, k, 5.0, kPi), omega + k * 5.0, 1e-14);
  EXPECT_NEAR(encounterFrequency(omega, k, 5.0, 0.0), omega - k * 5.0, 1e-14);
  EXPECT_NEAR(encounterFrequency(omega, k, 5.0, kPi / 2), omega, 1e-12);
}

// Group velocity: half the phase velocity in deep water, equal to it in shallow water.
TEST(Dispersion, GroupVelocity) {
  EXPECT_NEAR(groupVelocity(1.0), 0.5 * kGravity / 1.0, 1e-12);
  const double omega = 0.01;
  EXPECT_NEAR(groupVelocity(omega, 0.1) / std::sqrt(kGravity * 0.1), 1.0, 1e-4);
}

namespace {
/// Second-order central-difference Laplacian of the wave potential.
double numericalLaplacian(const RegularWave& wave, const Eigen::Vector3d& p, double t, double h) {
  double sum = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e(axis) = h;
    sum += wave.potential(p + e, t) - 2.0 * wave.potential(p, t) + wave.potential(p - e, t);
  }
  return sum / (h * h);
}
}  // namespace

// The incident potential is harmonic, its gradient is the velocity, and on z = 0 it satisfies the linear
// kinematic (D zeta/Dt = phi_z) and dynamic (D phi/Dt = -g zeta) conditions with D/Dt = d/dt - U d/dx the
// earth-fixed derivative in the frame moving at U; checked with finite differences (relative 1e-5).
class IncidentWaveConditions : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(IncidentWaveConditions, LaplaceAndFreeSurface) {
  const auto [depth, speed, headingDegrees] = GetParam();
  RegularWaveParameters parameters;
  parameters.amplitude = 0.7;
  parameters.omega = 1.3;
  parameters.heading = degreesToRadians(headingDegrees);
  parameters.speed = speed;
  parameters.depth = depth;
  const RegularWave wave(parameters);
  const double k = wave.waveNumber();
  const double scale = kGravity * parameters.amplitude / parameters.omega;  // potential scale [m^2/s]
  const double h = 1e-3 / k;
  const double dt = 1e-4 / parameters.omega;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.3, -1.1, 0.0), Eigen::Vector3d(-2.0, 0.7, 0.0)}) {
    for (double t : {0.0, 0.9, 2.3}) {
      // Laplace below the surface.
      const Eigen::Vector3d below(p.x(), p.y(), -0.4 / k);
      EXPECT_NEAR(numericalLaplacian(wave, below, t, h) / (scale * k * k), 0.0, 1e-5);
      // Velocity is the gradient.
      for (int axis = 0; axis < 3; ++axis) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e(axis) = h;
        const double gradient = (wave.potential(below + e, t) - wave.potential(below - e, t)) / (2 * h);
        EXPECT_NEAR(wave.velocity(below, t)(axis) / (scale * k), gradient / (scale * k), 1e-6);
      }
      // Body-frame time derivative.
      const double rate = (wave.potential(p, t + dt) - wave.potential(p, t - dt)) / (2 * dt);
      EXPECT_NEAR(wave.potentialRateInBodyFrame(p, t) / scale, rate / scale, 1e-6);
      // Earth-fixed derivatives.
      const auto earthRate = [&](auto&& field) {
        const double dFieldDt = (field(p, t + dt) - field(p, t - dt)) / (2 * dt);
        const Eigen::Vector3d ex(h, 0, 0);
        const double dFieldDx = (field(p + ex, t) - field(p - ex, t)) / (2 * h);
        return dFieldDt - speed * dFieldDx;
      };
      const auto zeta = [&](const Eigen::Vector3d& q, double time) {
        return wave.elevation(q.x(), q.y(), time);
      };
      const auto phi = [&](const Eigen::Vector3d& q, double time) { return wave.potential(q, time); };
      const double amplitudeRate = parameters.amplitude * parameters.omega;
      EXPECT_NEAR(earthRate(zeta) / amplitudeRate, wave.velocity(p, t).z() / amplitudeRate, 1e-5);
      EXPECT_NEAR(earthRate(phi) / scale / parameters.omega,
                  -kGravity * wave.elevation(p.x(), p.y(), t) / scale / parameters.omega, 1e-5);
      // Dynamic pressure on z = 0 equals rho g zeta.
      EXPECT_NEAR(wave.dynamicPressure(p, t, 1000.0), 1000.0 * kGravity * wave.elevation(p.x(), p.y(), t),
                  1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(DepthSpeedHeading, IncidentWaveConditions,
                         ::testing::Values(std::make_tuple(kInfiniteDepth, 0.0, 180.0),
                                           std::make_tuple(kInfiniteDepth, 3.0, 180.0),
                                           std::make_tuple(kInfiniteDepth, 2.0, 45.0),
                                           std::make_tuple(8.0, 1.5, 120.0),
                                           std::make_tuple(3.0, 0.0, 90.0)));

// Conventions: the crest is at the origin at t = 0, and in head seas (chi = 180 deg) it travels towards -x,
// so a point ahead of the origin (x > 0) sees the crest earlier (phase lead k x).
TEST(IncidentWave, HeadSeasPhaseConvention) {
  RegularWaveParameters parameters;
  parameters.omega = 1.0;
  parameters.heading = kPi;
  const RegularWave wave(parameters);
  EXPECT_NEAR(wave.elevation(0, 0, 0), 1.0, 1e-15);
  const double k = wave.waveNumber();
  EXPECT_NEAR(wave.phase(1.0, 0.0, 0.0), k * 1.0, 1e-14);
  EXPECT_NEAR(wave.encounterFrequency(), 1.0, 1e-15);
}

// The analytic slope of the elevation against central differences, at an oblique heading and a phase offset,
// with forward speed (the double-body forcing of the free surface uses it, WaveStepper).
TEST(IncidentWave, ElevationGradientIsTheSlopeOfTheElevation) {
  RegularWaveParameters parameters;
  parameters.omega = 0.8;
  parameters.amplitude = 1.5;
  parameters.heading = 2.2;
  parameters.speed = 4.0;
  parameters.phase = 0.7;
  const RegularWave wave(parameters);
  const double delta = 1e-5 * wave.waveLength();
  for (const double x : {-30.0, 0.0, 17.0}) {
    for (const double t : {0.0, 3.3}) {
      const double y = 0.4 * x - 5.0;
      const Eigen::Vector2d slope = wave.elevationGradient(x, y, t);
      const double dx = (wave.elevation(x + delta, y, t) - wave.elevation(x - delta, y, t)) / (2.0 * delta);
      const double dy = (wave.elevation(x, y + delta, t) - wave.elevation(x, y - delta, t)) / (2.0 * delta);
      const double scale = parameters.amplitude * wave.waveNumber();
      EXPECT_NEAR(slope.x(), dx, 1e-7 * scale);
      EXPECT_NEAR(slope.y(), dy, 1e-7 * scale);
    }
  }
}
