// Table coupling of the mean wave loads into the MMG maneuver, with synthetic drift tables on the S-175 (35
// deg turning at Fn 0.15; its MMG coefficients are the unverified candidate set, which does not matter for
// these checks of the coupling itself):
// - the lookup point (chi = chi0 - psi, U, beta, r) and the dimensional scales;
// - zeta_a = 0 reproduces the calm-water maneuver sample for sample;
// - a force that pushes the ship down-wave (C_XW = c cos chi, C_YW = c sin chi: constant in the earth frame)
//   drifts the circle with a down-wave component, deflected towards the turning side, mirrored for the other
//   side and independent of the initial heading; a heading-independent table (a body-fixed force, rotation
//   invariant) does not drift it;
// - the drift scales with zeta_a^2 and the X and Y parts superpose at small amplitude.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/coupling/table_coupling.hpp"
#include "core/coupling/turning_drift.hpp"
#include "core/maneuvering/maneuver.hpp"
#include "tests/coupling/synthetic_tables.hpp"

namespace helmwave::coupling {
namespace {

using testing::syntheticTable;

const maneuvering::MmgShip& s175() {
  static const maneuvering::MmgShip ship = maneuvering::loadShip("s175");
  return ship;
}

const maneuvering::MmgModel& model() {
  static const maneuvering::MmgModel instance(s175());
  return instance;
}

LoadScales scales() {
  return {s175().lpp, s175().beam, s175().density};
}

/// The wave of the paper's cases: lambda = L, heading chi0 [deg] at the start.
EarthWave wave(double amplitude, double headingDeg) {
  const double lambda = s175().lpp;
  return makeEarthWave(amplitude, std::sqrt(2.0 * kPi * kGravity / lambda), degreesToRadians(headingDeg));
}

/// c cos chi, c sin chi: a force of c rho g zeta^2 B^2/L fixed in the earth frame, pointing down-wave.
DriftTable downWaveTable(double cx = 5.0, double cy = 5.0) {
  return syntheticTable([=](double, double h, double, double, double) {
    const double chi = degreesToRadians(h);
    return DriftCoefficients{cx * std::cos(chi), cy * std::sin(chi), 0.0};
  });
}

maneuvering::ManeuverSettings turning(maneuvering::TurnSide side, double duration = 2600.0) {
  maneuvering::ManeuverSettings s;
  s.kind = maneuvering::ManeuverKind::Turning;
  s.side = side;
  s.rudderAngle = degreesToRadians(35.0);
  s.approachSpeed = 0.15 * std::sqrt(kGravity * s175().lpp);
  s.duration = duration;
  return s;
}

/// The maneuver with table-coupled loads (or calm water when table is null).
maneuvering::ManeuverResult run(const maneuvering::ManeuverSettings& settings, const DriftTable* table,
                                const EarthWave& incident) {
  maneuvering::ManeuverSettings s = settings;
  std::unique_ptr<TableWaveLoads> loads;
  if (table) {
    loads = std::make_unique<TableWaveLoads>(DriftTableInterpolator(*table, "synthetic"), incident, scales());
    s.externalLoads = externalLoadFunction(*loads);
  }
  return maneuvering::simulateManeuver(model(), s);
}

/// The drift of the second loop (heading change 720 -> 1080 deg, past the transient of the first).
LoopDrift settledLoop(const maneuvering::ManeuverResult& result) {
  const auto loops = driftPerLoop(result.series);
  EXPECT_GE(loops.size(), 2u);
  return loops.size() >= 2 ? loops[1] : LoopDrift{};
}

double directionDeg(const LoopDrift& loop, const EarthWave& incident) {
  return radiansToDegrees(driftDirectionFromWaves(loop, incident));
}

TEST(TableCoupling, LookupPointAndScalesFollowTheConventions) {
  const EarthWave incident = wave(1.5, 180.0);
  // C_XW = 2 + speed/10, C_YW = sin chi, C_NW = 0.01 (chi in degrees through the table).
  const DriftTable table = syntheticTable([](double u, double h, double, double, double) {
    return DriftCoefficients{2.0 + u / 10.0, std::sin(degreesToRadians(h)), 0.01};
  });
  const TableWaveLoads loads(DriftTableInterpolator(table, "scales"), incident, scales());
  maneuvering::BodyFrameState state;
  state.psi =
      degreesToRadians(-90.0);  // heading towards -Y: a wave travelling towards -X comes from starboard
  state.u = 6.0;
  state.v = 0.8;  // to port
  state.r = -0.01;
  const DriftTableQuery q = loads.query(state);
  EXPECT_NEAR(radiansToDegrees(q.heading), 270.0, 1e-12);  // chi = chi0 - psi = 180 + 90
  EXPECT_NEAR(q.speed, std::hypot(6.0, 0.8), 1e-12);
  EXPECT_NEAR(q.driftAngle, std::atan2(-0.8, 6.0), 1e-15);  // negative: midship moves to port
  EXPECT_EQ(q.yawRate, -0.01);
  EXPECT_NEAR(q.waveLength, 175.0, 1e-9);
  const maneuvering::BodyFrameLoads f = loads(state);
  const double rhoGZeta2 = s175().density * kGravity * 1.5 * 1.5;
  const double B = 25.4;
  const double L = 175.0;
  EXPECT_NEAR(f.X, rhoGZeta2 * B * B / L * (2.0 + q.speed / 10.0), 1e-9 * std::abs(f.X));
  // sin(270 deg) = -1, the grid has 270 deg exactly: Y to starboard.
  EXPECT_NEAR(f.Y, -rhoGZeta2 * B * B / L, 1e-9 * std::abs(f.Y));
  EXPECT_NEAR(f.N, rhoGZeta2 * B * B * 0.01, 1e-9 * std::abs(f.N));
  // A table of another ship is refused.
  DriftTable other = table;
  other.metadata.length = 3.5;
  EXPECT_THROW(TableWaveLoads(DriftTableInterpolator(other, "model"), incident, scales()), InputError);
}

TEST(TableCoupling, EncounterFrequencyAndRelativeHeadingOfTheEarthFixedWave) {
  const EarthWave incident = wave(1.0, 180.0);
  maneuvering::BodyFrameState state;
  state.u = 6.0;
  EXPECT_NEAR(encounterFrequency(incident, state), incident.omega + incident.waveNumber * 6.0,
              1e-12);  // head
  state.psi = kPi;     // now following seas
  EXPECT_NEAR(relativeHeading(incident, state.psi), 0.0, 1e-12);
  EXPECT_NEAR(encounterFrequency(incident, state), incident.omega - incident.waveNumber * 6.0, 1e-12);
  state.psi = kPi / 2;  // heading +Y: the wave (towards -X) travels towards +y, i.e. comes from starboard
  state.v = 0.5;        // sway to port, along the wave: only v counts in omega_e
  EXPECT_NEAR(radiansToDegrees(relativeHeading(incident, state.psi)), 90.0, 1e-12);
  EXPECT_NEAR(encounterFrequency(incident, state), incident.omega - incident.waveNumber * 0.5, 1e-12);
}

TEST(TableCoupling, ZeroAmplitudeReproducesTheCalmWaterManeuverExactly) {
  const DriftTable table = downWaveTable();
  for (const auto side : {maneuvering::TurnSide::Starboard, maneuvering::TurnSide::Port}) {
    const auto calm = run(turning(side, 1500.0), nullptr, wave(0.0, 180.0));
    const auto zero = run(turning(side, 1500.0), &table, wave(0.0, 180.0));
    ASSERT_EQ(calm.series.size(), zero.series.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < calm.series.size(); ++i) {
      largest = std::max(
          {largest, std::abs(calm.series.x[i] - zero.series.x[i]),
           std::abs(calm.series.y[i] - zero.series.y[i]), std::abs(calm.series.psi[i] - zero.series.psi[i]),
           std::abs(calm.series.u[i] - zero.series.u[i]), std::abs(calm.series.r[i] - zero.series.r[i])});
      EXPECT_EQ(zero.series.waveSurgeForce[i], 0.0);
    }
    EXPECT_LE(largest, 1e-9);
  }
}

TEST(TableCoupling, ADownWaveForceDriftsTheCircleDownWaveDeflectedTowardsTheTurn) {
  const DriftTable table = downWaveTable();
  const EarthWave head = wave(0.5, 180.0);
  const LoopDrift starboard = settledLoop(run(turning(maneuvering::TurnSide::Starboard), &table, head));
  const LoopDrift port = settledLoop(run(turning(maneuvering::TurnSide::Port), &table, head));
  const double L = s175().lpp;
  const double calmDrift =
      settledLoop(run(turning(maneuvering::TurnSide::Starboard), nullptr, head)).distance;
  // Measured: 0.236 L per loop at -44.2 deg (starboard) and 0.239 L at +43.8 deg (port); calm 1e-6 L.
  EXPECT_GT(starboard.distance / L, 0.1);
  EXPECT_LT(calmDrift, 1e-3 * starboard.distance);
  const double starboardDeg = directionDeg(starboard, head);
  const double portDeg = directionDeg(port, head);
  // A down-wave component (|direction| < 90 deg), deflected to the turning side: clockwise (negative) for a
  // starboard turn, counter-clockwise for a port turn; mirror images up to the hull's propeller asymmetry.
  EXPECT_LT(starboardDeg, -10.0);
  EXPECT_GT(starboardDeg, -80.0);
  EXPECT_GT(portDeg, 10.0);
  EXPECT_LT(portDeg, 80.0);
  EXPECT_NEAR(starboardDeg, -portDeg, 3.0);
  EXPECT_NEAR(starboard.distance, port.distance, 0.05 * starboard.distance);
  // The force is fixed in the earth frame: once settled, the drift does not depend on the initial heading.
  for (const double heading : {90.0, 0.0, 225.0}) {
    const EarthWave other = wave(0.5, heading);
    const LoopDrift loop = settledLoop(run(turning(maneuvering::TurnSide::Starboard), &table, other));
    EXPECT_NEAR(directionDeg(loop, other), starboardDeg, 1.0) << heading;
    EXPECT_NEAR(loop.distance, starboard.distance, 0.01 * starboard.distance) << heading;
  }
  // A heading-independent table is a body-fixed force: the turning is rotation invariant and the circle
  // closes.
  const DriftTable bodyFixed = syntheticTable([](double, double, double, double, double) {
    return DriftCoefficients{-5.0, 2.0, 0.0};
  });
  const LoopDrift closed = settledLoop(run(turning(maneuvering::TurnSide::Starboard), &bodyFixed, head));
  EXPECT_LT(closed.distance, 0.01 * starboard.distance);
}

TEST(TableCoupling, SwayForceAloneAlsoDriftsDownWave) {
  // C_YW = c sin chi: the sway force pushes the ship down-wave whenever it is beam-on; its mean over a loop
  // is down-wave. A sign error in chi or in Y would make the circle drift up-wave.
  const DriftTable table = downWaveTable(0.0, 5.0);
  const EarthWave head = wave(0.5, 180.0);
  for (const auto side : {maneuvering::TurnSide::Starboard, maneuvering::TurnSide::Port}) {
    const LoopDrift loop = settledLoop(run(turning(side), &table, head));
    EXPECT_GT(std::cos(driftDirectionFromWaves(loop, head)), 0.3) << directionDeg(loop, head);
    EXPECT_GT(loop.distance / s175().lpp, 0.03);
  }
}

TEST(TableCoupling, DriftScalesWithAmplitudeSquaredAndThePartsSuperpose) {
  const DriftTable both = downWaveTable();
  const auto side = maneuvering::TurnSide::Starboard;
  const LoopDrift small = settledLoop(run(turning(side), &both, wave(0.25, 180.0)));
  const LoopDrift larger = settledLoop(run(turning(side), &both, wave(0.5, 180.0)));
  // Loads scale with zeta_a^2 by construction; the drift does at small amplitude (measured ratio 4.002).
  EXPECT_NEAR(larger.distance / small.distance, 4.0, 0.4);
  EXPECT_NEAR(directionDeg(larger, wave(0.5, 180.0)), directionDeg(small, wave(0.25, 180.0)), 2.0);
  // Linear response: the drift of X and Y together is the vector sum of the drifts of each alone.
  const DriftTable xOnly = downWaveTable(5.0, 0.0);
  const DriftTable yOnly = downWaveTable(0.0, 5.0);
  const LoopDrift x = settledLoop(run(turning(side), &xOnly, wave(0.5, 180.0)));
  const LoopDrift y = settledLoop(run(turning(side), &yOnly, wave(0.5, 180.0)));
  EXPECT_NEAR(x.dx + y.dx, larger.dx, 0.05 * larger.distance);
  EXPECT_NEAR(x.dy + y.dy, larger.dy, 0.05 * larger.distance);
}

TEST(TableCoupling, HalfCircleTableGivesTheSameManeuverAsTheFullOne) {
  testing::SyntheticGrid half;
  half.headings = testing::headingsEvery(15.0, 180.0);
  const DriftTable mirrored = syntheticTable(
      [](double, double h, double, double, double) {
        const double chi = degreesToRadians(h);
        return DriftCoefficients{5.0 * std::cos(chi), 5.0 * std::sin(chi), 0.0};
      },
      half);
  const DriftTable full = downWaveTable();
  const auto a = run(turning(maneuvering::TurnSide::Port, 1500.0), &mirrored, wave(0.5, 180.0));
  const auto b = run(turning(maneuvering::TurnSide::Port, 1500.0), &full, wave(0.5, 180.0));
  ASSERT_EQ(a.series.size(), b.series.size());
  EXPECT_NEAR(a.series.x.back(), b.series.x.back(), 1e-6);
  EXPECT_NEAR(a.series.y.back(), b.series.y.back(), 1e-6);
}

TEST(TableCoupling, WaveInputChecks) {
  // Breaking: H/lambda > 1/7 is refused, with the numbers.
  const double omega = std::sqrt(2.0 * kPi * kGravity / 100.0);  // lambda = 100 m
  try {
    makeEarthWave(7.2, omega, 0.0, "--wave-amplitude");
    ADD_FAILURE() << "a breaking wave was accepted";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("--wave-amplitude: the wave is steeper than breaking: H/lambda = 0.144 > 1/7"),
              std::string::npos)
        << message;
  }
  EXPECT_NO_THROW(makeEarthWave(7.1, omega, 0.0));
  EXPECT_THROW(makeEarthWave(1e9, omega, 0.0), InputError);
  EXPECT_THROW(makeEarthWave(-1.0, omega, 0.0), InputError);
  EXPECT_THROW(makeEarthWave(1.0, 0.0, 0.0), InputError);
  EXPECT_THROW(makeEarthWave(1.0, omega, std::nan("")), InputError);
  // Linear range: k zeta_a > 0.1 is accepted with a warning; the paper's zeta_a = 0.01 L at lambda/L 0.7 is
  // not.
  const double k = 2.0 * kPi / 100.0;
  EXPECT_FALSE(linearRangeWarning(makeEarthWave(0.099 / k, omega, 0.0)).has_value());
  const auto warning = linearRangeWarning(makeEarthWave(0.101 / k, omega, 0.0));
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("beyond the linear range: k zeta_a = 0.101 > 0.1"), std::string::npos) << *warning;
  const double lambda07 = 0.7 * 175.0;
  EXPECT_FALSE(
      linearRangeWarning(makeEarthWave(1.75, std::sqrt(2.0 * kPi * kGravity / lambda07), 0.0)).has_value());
}

}  // namespace
}  // namespace helmwave::coupling
