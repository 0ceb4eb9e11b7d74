// Drift of a turning circle per loop, on synthetic trajectories with a known answer: a steady circle plus a
// constant drift velocity D moves by exactly D T per loop (T = 2 pi / |r|), for either turning side, sampled
// at instants that do not line up with the loop; the direction is measured from the waves' travel direction.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/conventions.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/coupling/turning_drift.hpp"

namespace helmwave::coupling {
namespace {

/// A circle of speed `speed` [m/s] turning at yaw rate `yawRate` [rad/s] (negative = starboard, psi
/// decreasing), carried by the drift velocity (dx, dy) [m/s], sampled every `step` seconds for `duration`.
maneuvering::ManeuverTimeSeries driftingCircle(double speed, double yawRate, double driftX, double driftY,
                                               double step, double duration) {
  maneuvering::ManeuverTimeSeries s;
  for (double t = 0.0; t <= duration; t += step) {
    const double psi = yawRate * t;
    // Earth velocity V e_psi + D, so X = (V / r) sin(r t) + Dx t, Y = (V / r)(1 - cos(r t)) + Dy t.
    s.time.push_back(t);
    s.psi.push_back(psi);
    s.r.push_back(yawRate);
    s.x.push_back(speed / yawRate * std::sin(psi) + driftX * t);
    s.y.push_back(speed / yawRate * (1.0 - std::cos(psi)) + driftY * t);
    // Body velocity: u along the heading, v to port (e_perp = (-sin psi, cos psi)).
    s.u.push_back(speed + driftX * std::cos(psi) + driftY * std::sin(psi));
    s.v.push_back(-driftX * std::sin(psi) + driftY * std::cos(psi));
  }
  return s;
}

TEST(TurningDrift, ACircleWithAConstantDriftVelocityMovesByDriftTimesPeriodPerLoop) {
  const double speed = 4.0;
  const double driftX = -0.30;  // drifting towards -X and +Y
  const double driftY = 0.12;
  for (const double yawRate : {-0.0123, 0.0123}) {  // starboard and port turns
    const double period = 2.0 * kPi / std::abs(yawRate);
    const auto series = driftingCircle(speed, yawRate, driftX, driftY, 0.7, 4.3 * period);
    const auto loops = driftPerLoop(series);
    // Heading change 4.3 x 360 deg: instants at 360, 720, 1080, 1440 deg -> three loops.
    ASSERT_EQ(loops.size(), 3u) << yawRate;
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const auto& loop = loops[k];
      EXPECT_NEAR(loop.startTime, (k + 1) * period, 1e-9 * period) << k;
      EXPECT_NEAR(loop.endTime, (k + 2) * period, 1e-9 * period) << k;
      EXPECT_NEAR(loop.headingChange, 2.0 * kPi * (k + 1), 1e-12);
      // Exact answer D T; Hermite interpolation with the exact velocities is accurate to O(step^4).
      EXPECT_NEAR(loop.dx, driftX * period, 1e-6) << k;
      EXPECT_NEAR(loop.dy, driftY * period, 1e-6) << k;
      EXPECT_NEAR(loop.distance, std::hypot(driftX, driftY) * period, 1e-6);
      EXPECT_NEAR(loop.earthDirection, std::atan2(driftY, driftX), 1e-8);
    }
  }
}

TEST(TurningDrift, DirectionIsMeasuredFromTheWaveTravelDirectionCounterClockwise) {
  const double period = 2.0 * kPi / 0.02;
  // Drift towards +Y (earth direction +90 deg).
  const auto series = driftingCircle(5.0, -0.02, 0.0, 0.2, 0.5, 2.5 * period);
  const auto loops = driftPerLoop(series);
  ASSERT_EQ(loops.size(), 1u);
  EarthWave wave;
  wave.direction = degreesToRadians(90.0);  // waves travel towards +Y: drifted down-wave
  EXPECT_NEAR(driftDirectionFromWaves(loops[0], wave), 0.0, 1e-8);
  wave.direction = degreesToRadians(0.0);  // waves towards +X: the drift is 90 deg to their left
  EXPECT_NEAR(radiansToDegrees(driftDirectionFromWaves(loops[0], wave)), 90.0, 1e-6);
  wave.direction = degreesToRadians(180.0);  // waves towards -X: 90 deg to their right
  EXPECT_NEAR(radiansToDegrees(driftDirectionFromWaves(loops[0], wave)), -90.0, 1e-6);
  wave.direction = degreesToRadians(-90.0);  // waves towards -Y: drifted up-wave
  EXPECT_NEAR(std::abs(radiansToDegrees(driftDirectionFromWaves(loops[0], wave))), 180.0, 1e-6);
}

TEST(TurningDrift, LoopsStartAtTheChosenHeadingChangeAndNeedAFullLoop) {
  const double period = 2.0 * kPi / 0.02;
  const auto series = driftingCircle(5.0, 0.02, 0.1, 0.0, 0.5, 1.9 * period);
  EXPECT_TRUE(driftPerLoop(series).empty());  // 360 deg reached, 720 deg not
  const auto fromStart = driftPerLoop(series, 0.0);
  ASSERT_EQ(fromStart.size(), 1u);
  EXPECT_NEAR(fromStart[0].startTime, 0.0, 1e-12);
  EXPECT_NEAR(fromStart[0].dx, 0.1 * period, 1e-6);
  const auto fromHalf = driftPerLoop(series, kPi / 2);
  ASSERT_EQ(fromHalf.size(), 1u);
  EXPECT_NEAR(fromHalf[0].startTime, period / 4, 1e-9 * period);
  EXPECT_TRUE(driftPerLoop(maneuvering::ManeuverTimeSeries{}).empty());
}

}  // namespace
}  // namespace helmwave::coupling
