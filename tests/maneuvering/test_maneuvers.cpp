// Maneuvers with the MMG model: step convergence, invariants (equilibrium, mirror symmetry, Froude scaling),
// event handling (rudder reversals, heading crossings), steady turning against an independent steady-state
// solution, the external-load interface and its frame conversion, input validation, and the IMO criteria.
//
// Published reference values: the simulated indices of Yasukawa & Yoshimura (2015) for KVLCC2 L7 could not be
// found as numbers (the paper shows them in figures only; no public reproduction quoting them was found), so
// there is no 2 % comparison here; see docs/mmg.md, "Validation".
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/maneuvering/maneuver.hpp"

namespace helmwave::maneuvering {
namespace {

const MmgModel& kvlcc2() {
  static const MmgModel model(loadShip("kvlcc2_l7"));
  return model;
}

ManeuverSettings turning(double rudderDeg, TurnSide side, double speed = 1.179) {
  ManeuverSettings s;
  s.kind = ManeuverKind::Turning;
  s.side = side;
  s.rudderAngle = degreesToRadians(rudderDeg);
  s.approachSpeed = speed;
  return s;
}

ManeuverSettings zigzag(double a, double b, TurnSide side, double speed = 1.179) {
  ManeuverSettings s;
  s.kind = ManeuverKind::ZigZag;
  s.side = side;
  s.rudderAngle = degreesToRadians(a);
  s.zigzagHeading = degreesToRadians(b);
  s.approachSpeed = speed;
  return s;
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(Maneuvers, TurningIndicesConvergeWithTheTimeStep) {
  // The default step kDefaultTimeStepFactor L/U0 is chosen by this test: halving it twice changes the indices
  // by less than 1e-5 (relative); the error of a 20x larger step is larger and falls by roughly 2^4 per
  // halving (RK4; at least 2^2.5 required) -- so the test would fail if the integration or the event
  // interpolation were of low order.
  const double T = 7.0 / 1.179;
  auto run = [&](double factor) {
    ManeuverSettings s = turning(35.0, TurnSide::Starboard);
    s.timeStep = factor * T;
    s.duration = 120.0;
    return simulateManeuver(kvlcc2(), s).indices;
  };
  const ManeuverIndices fine = run(kDefaultTimeStepFactor / 4);
  const ManeuverIndices standard = run(kDefaultTimeStepFactor);
  EXPECT_LT(relative(*standard.advance, *fine.advance), 1e-5);
  EXPECT_LT(relative(*standard.transfer, *fine.transfer), 1e-5);
  EXPECT_LT(relative(*standard.tacticalDiameter, *fine.tacticalDiameter), 1e-5);
  const ManeuverIndices coarse = run(0.8);
  const ManeuverIndices medium = run(0.4);
  const double errorCoarse = std::abs(*coarse.tacticalDiameter - *fine.tacticalDiameter);
  const double errorMedium = std::abs(*medium.tacticalDiameter - *fine.tacticalDiameter);
  EXPECT_GT(errorCoarse, 0.0);
  EXPECT_GT(errorCoarse / errorMedium, std::pow(2.0, 2.5)) << errorCoarse << " " << errorMedium;
}

TEST(Maneuvers, ZigZagOvershootsConvergeWithTheTimeStep) {
  const double T = 7.0 / 1.179;
  auto run = [&](double factor) {
    ManeuverSettings s = zigzag(10.0, 10.0, TurnSide::Starboard);
    s.timeStep = factor * T;
    return simulateManeuver(kvlcc2(), s).indices;
  };
  const ManeuverIndices fine = run(kDefaultTimeStepFactor / 4);
  const ManeuverIndices standard = run(kDefaultTimeStepFactor);
  EXPECT_NEAR(*standard.firstOvershoot, *fine.firstOvershoot, degreesToRadians(1e-4));
  EXPECT_NEAR(*standard.secondOvershoot, *fine.secondOvershoot, degreesToRadians(1e-4));
  ASSERT_EQ(standard.rudderReversalTimes.size(), fine.rudderReversalTimes.size());
  for (std::size_t i = 0; i < fine.rudderReversalTimes.size(); ++i) {
    EXPECT_NEAR(standard.rudderReversalTimes[i], fine.rudderReversalTimes[i], 1e-4);
  }
}

TEST(Maneuvers, StraightRunAtTheSelfPropulsionPointStaysInEquilibrium) {
  ManeuverSettings s;
  s.kind = ManeuverKind::Schedule;
  s.schedule = {{0.0, 0.0}};
  s.approachSpeed = 1.179;
  s.duration = 100.0;
  const ManeuverResult result = simulateManeuver(kvlcc2(), s);
  EXPECT_TRUE(result.rpsSelfPropulsion);
  EXPECT_NEAR(result.propellerRps, 11.85159031587916, 1e-9);
  EXPECT_NEAR(result.series.u.back(), 1.179, 1e-9);
  EXPECT_NEAR(result.series.x.back(), 117.9, 1e-6);
  EXPECT_EQ(result.series.y.back(), 0.0);
  EXPECT_EQ(result.series.psi.back(), 0.0);
  // With 10 % fewer revolutions the ship slows down.
  s.rps = 0.9 * result.propellerRps;
  EXPECT_LT(simulateManeuver(kvlcc2(), s).series.u.back(), 1.16);
}

TEST(Maneuvers, MirrorSymmetryOfTheSymmetricModelAndAsymmetryOfTheRealOne) {
  MmgShip ship = loadShip("kvlcc2_l7");
  ship.rudder.gammaMinus = ship.rudder.gammaPlus;
  ship.propeller.C2Minus = ship.propeller.C2Plus;
  const MmgModel symmetric(ship);
  const ManeuverResult starboard = simulateManeuver(symmetric, turning(35.0, TurnSide::Starboard));
  const ManeuverResult port = simulateManeuver(symmetric, turning(35.0, TurnSide::Port));
  ASSERT_EQ(starboard.series.size(), port.series.size());
  for (std::size_t i = 0; i < port.series.size(); i += 97) {
    EXPECT_NEAR(starboard.series.x[i], port.series.x[i], 1e-9);
    EXPECT_NEAR(starboard.series.y[i], -port.series.y[i], 1e-9);
    EXPECT_NEAR(starboard.series.psi[i], -port.series.psi[i], 1e-12);
  }
  EXPECT_NEAR(*starboard.indices.tacticalDiameter, *port.indices.tacticalDiameter, 1e-9);
  const ManeuverResult zzStarboard = simulateManeuver(symmetric, zigzag(20, 20, TurnSide::Starboard));
  const ManeuverResult zzPort = simulateManeuver(symmetric, zigzag(20, 20, TurnSide::Port));
  EXPECT_NEAR(*zzStarboard.indices.firstOvershoot, *zzPort.indices.firstOvershoot, 1e-10);
  EXPECT_NEAR(*zzStarboard.indices.secondOvershoot, *zzPort.indices.secondOvershoot, 1e-10);
  // Helmwave frame: a starboard turn has psi decreasing and y < 0 (y to port).
  EXPECT_LT(starboard.series.psi.back(), 0.0);
  EXPECT_LT(starboard.series.r.back(), 0.0);
  // With the real gamma_R+/- and C2+/- the two sides differ (Yasukawa & Yoshimura 2015 also show different
  // port and starboard turning circles for KVLCC2).
  const ManeuverResult realStarboard = simulateManeuver(kvlcc2(), turning(35.0, TurnSide::Starboard));
  const ManeuverResult realPort = simulateManeuver(kvlcc2(), turning(35.0, TurnSide::Port));
  EXPECT_GT(relative(*realStarboard.indices.steadyTurningDiameter, *realPort.indices.steadyTurningDiameter),
            1e-3);
}

TEST(Maneuvers, SteadyTurningMatchesTheIndependentSteadyStateSolution) {
  // Independent oracle: solve du/dt = dv/dt = dr/dt = 0 at delta = 35 deg by Newton iteration (numerical
  // Jacobian) and compare the steady diameter 2U/r and speed ratio with the values taken from the time
  // series.
  const ManeuverResult result = simulateManeuver(kvlcc2(), turning(35.0, TurnSide::Starboard));
  const double n = result.propellerRps;
  const double delta = degreesToRadians(35.0);
  Eigen::Vector3d x(0.5, -0.1, 0.1);  // generic start (u, v_m, r), far from the answer
  auto residual = [&](const Eigen::Vector3d& q) {
    const MmgAcceleration a = kvlcc2().acceleration({q[0], q[1], q[2]}, delta, n, {});
    return Eigen::Vector3d(a.du, a.dvm, a.dr);
  };
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix3d jacobian;
    const Eigen::Vector3d f = residual(x);
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d step = x;
      step[j] += 1e-7;
      jacobian.col(j) = (residual(step) - f) / 1e-7;
    }
    x -= jacobian.partialPivLu().solve(f);
  }
  ASSERT_LT(residual(x).norm(), 1e-10);
  const double U = std::hypot(x[0], x[1]);
  EXPECT_NEAR(*result.indices.steadyTurningDiameter / (2.0 * U / x[2]), 1.0, 1e-4);
  EXPECT_NEAR(*result.indices.steadySpeedRatio, U / 1.179, 1e-4);
  // And the geometric diameter of the last loop of the track (max - min of X over the last 360 deg).
  const auto& s = result.series;
  double xMin = 1e9, xMax = -1e9;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.psi[i] <= s.psi.back() + 2 * kPi) {
      xMin = std::min(xMin, s.x[i]);
      xMax = std::max(xMax, s.x[i]);
    }
  }
  EXPECT_NEAR((xMax - xMin) / *result.indices.steadyTurningDiameter, 1.0, 2e-3);
}

TEST(Maneuvers, ZigZagReversesAtTheExactHeadingAndMeasuresTheOvershoots) {
  const ManeuverResult result = simulateManeuver(kvlcc2(), zigzag(10.0, 10.0, TurnSide::Port));
  const auto& s = result.series;
  const auto& reversals = result.indices.rudderReversalTimes;
  ASSERT_EQ(reversals.size(), 4u);
  // Helmwave frame: first to port -> psi increases to +10 deg first, then -10 deg, ...
  for (std::size_t k = 0; k < reversals.size(); ++k) {
    const auto at = std::find(s.time.begin(), s.time.end(), reversals[k]);
    ASSERT_NE(at, s.time.end()) << "no sample at the reversal instant";
    const double expected = degreesToRadians(k % 2 == 0 ? 10.0 : -10.0);
    EXPECT_NEAR(s.psi[at - s.time.begin()], expected, 1e-8);
  }
  // The overshoot equals the heading extreme of the densely sampled series (within 1e-3 deg).
  double maxPsi = -1e9, minPsi = 1e9;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.time[i] >= reversals[0] && s.time[i] <= reversals[1]) {
      maxPsi = std::max(maxPsi, s.psi[i]);
    }
    if (s.time[i] >= reversals[1] && s.time[i] <= reversals[2]) {
      minPsi = std::min(minPsi, s.psi[i]);
    }
  }
  EXPECT_NEAR(radiansToDegrees(*result.indices.firstOvershoot), radiansToDegrees(maxPsi) - 10.0, 1e-3);
  EXPECT_NEAR(radiansToDegrees(*result.indices.secondOvershoot), -radiansToDegrees(minPsi) - 10.0, 1e-3);
  // The rudder moves at the rate limit: 10 deg at 15.8 deg/s after t = 0, and -20 deg of travel after a
  // reversal.
  const auto reach =
      std::find_if(s.time.begin(), s.time.end(), [](double t) { return t >= 10.0 / 15.8 - 1e-12; });
  EXPECT_NEAR(s.time[reach - s.time.begin()], 10.0 / 15.8, 1e-12);
  EXPECT_NEAR(s.rudderAngle[reach - s.time.begin()], degreesToRadians(-10.0),
              1e-12);  // port = negative delta
}

TEST(Maneuvers, FroudeScalingKeepsTheNonDimensionalIndices) {
  const MmgModel full(loadShip("kvlcc2"));
  const double lambda = 45.714;
  const ManeuverResult model = simulateManeuver(kvlcc2(), zigzag(20, 20, TurnSide::Starboard));
  const ManeuverResult ship =
      simulateManeuver(full, zigzag(20, 20, TurnSide::Starboard, 1.179 * std::sqrt(lambda)));
  EXPECT_NEAR(*ship.indices.firstOvershoot, *model.indices.firstOvershoot, 1e-8);
  EXPECT_NEAR(ship.indices.rudderReversalTimes[1] / model.indices.rudderReversalTimes[1], std::sqrt(lambda),
              1e-7);
  EXPECT_NEAR(ship.propellerRps * std::sqrt(lambda), model.propellerRps, 1e-7);
}

TEST(Maneuvers, ExternalLoadsEnterInHelmwavesFrame) {
  // A constant yaw moment about z UP (Helmwave frame) turns the ship to PORT (psi increases), and the series
  // report the loads as given.
  ManeuverSettings s;
  s.kind = ManeuverKind::Schedule;
  s.schedule = {{0.0, 0.0}};
  s.approachSpeed = 1.179;
  s.duration = 30.0;
  s.externalLoads = [](const BodyFrameState&) { return BodyFrameLoads{-2.0, 0.0, 5.0}; };
  const ManeuverResult result = simulateManeuver(kvlcc2(), s);
  EXPECT_GT(result.series.psi.back(), 0.0);
  EXPECT_GT(result.series.r.back(), 0.0);
  EXPECT_DOUBLE_EQ(result.series.waveSurgeForce.back(), -2.0);
  EXPECT_DOUBLE_EQ(result.series.waveYawMoment.back(), 5.0);
  // A pure sway force to port pushes the ship to port (v > 0) at the start.
  s.externalLoads = [](const BodyFrameState&) { return BodyFrameLoads{0.0, 3.0, 0.0}; };
  s.duration = 3.0;
  const ManeuverResult sway = simulateManeuver(kvlcc2(), s);
  EXPECT_GT(sway.series.v.back(), 0.0);
  EXPECT_GT(sway.series.y.back(), 0.0);
  EXPECT_DOUBLE_EQ(sway.series.waveSwayForce.back(), 3.0);
  // The callback receives the state in Helmwave's frame: during a starboard turn r < 0.
  double lastR = 0.0;
  ManeuverSettings t = turning(35.0, TurnSide::Starboard);
  t.duration = 30.0;
  t.externalLoads = [&](const BodyFrameState& state) {
    lastR = state.r;
    return BodyFrameLoads{};
  };
  simulateManeuver(kvlcc2(), t);
  EXPECT_LT(lastR, 0.0);
}

TEST(Maneuvers, OnAcceptedStepSeesEverySampleOnceAndNoRungeKuttaStage) {
  // A zig-zag has every kind of step: RK4 stages, steps shortened at the rudder's kinks, and trial steps that
  // are discarded and re-integrated to the exact reversal instant. The observer must see exactly the recorded
  // samples, in time order, with the recorded state; the load callback is called far more often.
  ManeuverSettings s = zigzag(20.0, 20.0, TurnSide::Starboard);
  std::vector<BodyFrameState> seen;
  std::size_t loadCalls = 0;
  s.onAcceptedStep = [&](const BodyFrameState& state) { seen.push_back(state); };
  s.externalLoads = [&](const BodyFrameState&) {
    ++loadCalls;
    return BodyFrameLoads{};
  };
  const ManeuverResult result = simulateManeuver(kvlcc2(), s);
  const auto& series = result.series;
  ASSERT_EQ(seen.size(), series.size());
  ASSERT_EQ(result.indices.rudderReversalTimes.size(), 4u);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].time, series.time[i]) << i;
    EXPECT_EQ(seen[i].psi, series.psi[i]) << i;
    EXPECT_EQ(seen[i].v, series.v[i]) << i;
    EXPECT_EQ(seen[i].r, series.r[i]) << i;
    EXPECT_EQ(seen[i].rudderAngle, series.rudderAngle[i]) << i;
    if (i > 0) {
      EXPECT_GT(seen[i].time, seen[i - 1].time) << i;
    }
  }
  // Each reversal instant is a sample the observer saw.
  for (double t : result.indices.rudderReversalTimes) {
    EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [&](const BodyFrameState& x) { return x.time == t; }))
        << t;
  }
  // 4 stages per step plus one per sample plus the discarded trial steps.
  EXPECT_GE(loadCalls, 5 * (series.size() - 1));
  // The observer changes nothing.
  ManeuverSettings plain = zigzag(20.0, 20.0, TurnSide::Starboard);
  const ManeuverResult reference = simulateManeuver(kvlcc2(), plain);
  ASSERT_EQ(reference.series.size(), series.size());
  EXPECT_EQ(reference.series.psi.back(), series.psi.back());
}

TEST(Maneuvers, InvalidSettingsGiveClearMessages) {
  auto message = [](const ManeuverSettings& s) {
    try {
      validateManeuver(kvlcc2().ship(), s);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message(turning(40.0, TurnSide::Starboard)).find("beyond the limit of 35"), std::string::npos);
  EXPECT_NE(message(turning(35.0, TurnSide::Starboard, -1.0)).find("approach speed must be > 0"),
            std::string::npos);
  EXPECT_NE(message(zigzag(10.0, 0.0, TurnSide::Starboard)).find("zig-zag heading angle B"),
            std::string::npos);
  ManeuverSettings empty;
  empty.kind = ManeuverKind::Schedule;
  empty.approachSpeed = 1.0;
  EXPECT_NE(message(empty).find("no rudder orders"), std::string::npos);
}

std::filesystem::path scheduleFile(const std::string& name, const std::string& text) {
  const auto directory = std::filesystem::path(HELMWAVE_BINARY_DIR) / "test_scratch" / "schedules";
  std::filesystem::create_directories(directory);
  std::ofstream(directory / name) << text;
  return directory / name;
}

TEST(Maneuvers, RudderScheduleCsvIsReadAndFollowedAtTheRateLimit) {
  const double limit = degreesToRadians(35.0);
  const auto orders =
      loadRudderSchedule(scheduleFile("ok.csv", "time_s,angle_deg\n0,0\n5,20\n# comment\n30,-10\n"), limit);
  ASSERT_EQ(orders.size(), 3u);
  EXPECT_DOUBLE_EQ(orders[1].time, 5.0);
  EXPECT_NEAR(orders[2].angle, degreesToRadians(-10.0), 1e-15);
  ManeuverSettings s;
  s.kind = ManeuverKind::Schedule;
  s.schedule = orders;
  s.approachSpeed = 1.179;
  s.duration = 40.0;
  const ManeuverResult result = simulateManeuver(kvlcc2(), s);
  const auto& series = result.series;
  // The first sample at or after t (its time and rudder angle [deg]).
  auto sampleAt = [&](double t) {
    const auto it =
        std::find_if(series.time.begin(), series.time.end(), [&](double x) { return x >= t - 1e-12; });
    const auto i = static_cast<std::size_t>(it - series.time.begin());
    return std::make_pair(series.time[i], radiansToDegrees(series.rudderAngle[i]));
  };
  auto angleAt = [&](double t) { return sampleAt(t).second; };
  EXPECT_NEAR(sampleAt(5.0).first, 5.0, 1e-12);  // a sample exactly at the order
  EXPECT_NEAR(angleAt(5.0), 0.0, 1e-9);          // order at 5 s, rudder still at 0
  const auto moving = sampleAt(5.0 + 10.0 / 15.8);
  EXPECT_NEAR(moving.second, 15.8 * (moving.first - 5.0), 1e-9);  // moving at 15.8 deg/s
  EXPECT_NEAR(angleAt(5.0 + 20.0 / 15.8), 20.0, 1e-9);            // reached, a sample exactly at the kink
  EXPECT_NEAR(angleAt(30.0 + 30.0 / 15.8), -10.0, 1e-9);
  auto message = [&](const std::string& name, const std::string& text) {
    try {
      loadRudderSchedule(scheduleFile(name, text), limit);
    } catch (const Error& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(message("beyond.csv", "0,0\n10,40\n").find("beyond.csv:2: rudder angle 40 deg is beyond"),
            std::string::npos);
  EXPECT_NE(message("order.csv", "0,0\n10,5\n10,6\n").find("order.csv:3: times must increase"),
            std::string::npos);
  EXPECT_NE(message("bad.csv", "0,0\n10;x\n").find("bad.csv:2: expected two numbers"), std::string::npos);
  EXPECT_NE(message("empty.csv", "time_s,angle_deg\n").find("has no rows"), std::string::npos);
}

TEST(Maneuvers, Kvlcc2MeetsTheImoManeuveringCriteria) {
  // IMO Resolution MSC.137(76) (2002) criteria, which the KVLCC2 design is known to meet: advance < 4.5 L,
  // tactical diameter < 5 L; 10/10 first overshoot <= 5 + (L/V)/2 deg for 10 s <= L/V < 30 s (L/V = 5.94 s
  // for L7 -> <= 10 deg), second <= first-limit + 15 deg; 20/20 first overshoot <= 25 deg. Loose, but
  // independent.
  for (TurnSide side : {TurnSide::Starboard, TurnSide::Port}) {
    const ManeuverIndices turn = simulateManeuver(kvlcc2(), turning(35.0, side)).indices;
    EXPECT_LT(*turn.advance / 7.0, 4.5);
    EXPECT_LT(*turn.tacticalDiameter / 7.0, 5.0);
    const ManeuverIndices zz10 = simulateManeuver(kvlcc2(), zigzag(10, 10, side)).indices;
    EXPECT_LT(radiansToDegrees(*zz10.firstOvershoot), 10.0);
    EXPECT_LT(radiansToDegrees(*zz10.secondOvershoot), 25.0);
    const ManeuverIndices zz20 = simulateManeuver(kvlcc2(), zigzag(20, 20, side)).indices;
    EXPECT_LT(radiansToDegrees(*zz20.firstOvershoot), 25.0);
  }
}

}  // namespace
}  // namespace helmwave::maneuvering
