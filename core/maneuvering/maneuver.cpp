#include "core/maneuvering/maneuver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::maneuvering {
namespace {

/// Position and velocity in the MMG frame: the RK4 state.
struct MotionState {
  double x0 = 0.0, y0 = 0.0, psi = 0.0;
  MmgVelocity velocity;
};

struct MotionRate {
  double dx0 = 0.0, dy0 = 0.0, dpsi = 0.0;
  MmgAcceleration acceleration;
  MmgLoads external;
};

MotionState advance(const MotionState& s, const MotionRate& k, double h) {
  MotionState out;
  out.x0 = s.x0 + h * k.dx0;
  out.y0 = s.y0 + h * k.dy0;
  out.psi = s.psi + h * k.dpsi;
  out.velocity.u = s.velocity.u + h * k.acceleration.du;
  out.velocity.vm = s.velocity.vm + h * k.acceleration.dvm;
  out.velocity.r = s.velocity.r + h * k.acceleration.dr;
  return out;
}

/// The steering gear: the rudder moves towards the commanded angle at a constant rate (the rate limit), so
/// its angle is an exact piecewise-linear function of time.
class SteeringGear {
 public:
  explicit SteeringGear(double rate) : rate_(rate) {}
  double angle(double time) const {
    const double travel = std::abs(command_ - start_);
    const double moved = std::min(travel, rate_ * std::max(0.0, time - orderTime_));
    return start_ + (command_ >= start_ ? moved : -moved);
  }
  void order(double time, double command) {
    start_ = angle(time);
    orderTime_ = time;
    command_ = command;
  }
  /// Time at which the rudder reaches the commanded angle (the next kink of delta(t)).
  double reachTime() const { return orderTime_ + std::abs(command_ - start_) / rate_; }
  double command() const { return command_; }

 private:
  double rate_;
  double orderTime_ = 0.0;
  double start_ = 0.0;
  double command_ = 0.0;
};

/// Cubic Hermite interpolation on [0, h] from values and derivatives at both ends.
double hermite(double p0, double p1, double d0, double d1, double h, double tau) {
  const double s = tau / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * d0 + (-2 * s3 + 3 * s2) * p1 +
         (s3 - s2) * h * d1;
}

/// Root in [0, h] of the Hermite cubic minus `level`, given that the ends straddle it (bisection, 60
/// halvings).
double hermiteRoot(double p0, double p1, double d0, double d1, double h, double level) {
  double low = 0.0;
  double high = h;
  const bool rising = p1 >= p0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    const double value = hermite(p0, p1, d0, d1, h, mid) - level;
    if ((value < 0.0) == rising) {
      low = mid;
    } else {
      high = mid;
    }
  }
  return 0.5 * (low + high);
}

double earthVelocityX(const MmgSample& s) {
  return s.velocity.u * std::cos(s.psi) - s.velocity.vm * std::sin(s.psi);
}
double earthVelocityY(const MmgSample& s) {
  return s.velocity.u * std::sin(s.psi) + s.velocity.vm * std::cos(s.psi);
}

/// First time after index `from` at which sign * psi rises through `level`; returns the sample index i (the
/// crossing lies in [t_i, t_{i+1}]) and the offset tau, or nothing.
std::optional<std::pair<std::size_t, double>> headingCrossing(const std::vector<MmgSample>& samples,
                                                              double sign, double level,
                                                              std::size_t from = 0) {
  for (std::size_t i = from; i + 1 < samples.size(); ++i) {
    const double a = sign * samples[i].psi;
    const double b = sign * samples[i + 1].psi;
    if (a < level && b >= level) {
      const double h = samples[i + 1].time - samples[i].time;
      const double tau =
          hermiteRoot(a, b, sign * samples[i].velocity.r, sign * samples[i + 1].velocity.r, h, level);
      return std::make_pair(i, tau);
    }
  }
  return std::nullopt;
}

/// Earth position (MMG) at time t_i + tau by Hermite interpolation with the earth velocities.
std::pair<double, double> positionAt(const std::vector<MmgSample>& samples, std::size_t i, double tau) {
  const auto& a = samples[i];
  const auto& b = samples[i + 1];
  const double h = b.time - a.time;
  return {hermite(a.x0, b.x0, earthVelocityX(a), earthVelocityX(b), h, tau),
          hermite(a.y0, b.y0, earthVelocityY(a), earthVelocityY(b), h, tau)};
}

/// Largest value of sign * psi within [tStart, tEnd] at a heading extreme (sign * r falling through 0); the
/// extreme is located by Hermite interpolation of r (with dr/dt) and psi evaluated by Hermite with r.
std::optional<double> headingExtreme(const std::vector<MmgSample>& samples, double sign, double tStart,
                                     double tEnd) {
  for (std::size_t i = 0; i + 1 < samples.size(); ++i) {
    const auto& a = samples[i];
    const auto& b = samples[i + 1];
    if (a.time < tStart - 1e-12 || b.time > tEnd + 1e-12) {
      continue;
    }
    const double ra = sign * a.velocity.r;
    const double rb = sign * b.velocity.r;
    if (ra > 0.0 && rb <= 0.0) {
      const double h = b.time - a.time;
      const double tau = hermiteRoot(ra, rb, sign * a.acceleration.dr, sign * b.acceleration.dr, h, 0.0);
      return sign * hermite(a.psi, b.psi, a.velocity.r, b.velocity.r, h, tau);
    }
  }
  return std::nullopt;
}

/// A number for messages, without trailing zeros ("40", "12.5").
std::string formatNumber(double value) {
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

double sideSign(TurnSide side) {
  return side == TurnSide::Starboard ? 1.0 : -1.0;
}

std::string describe(const ManeuverSettings& s) {
  if (!s.description.empty()) {
    return s.description;
  }
  std::ostringstream text;
  const char* side = s.side == TurnSide::Starboard ? "starboard" : "port";
  switch (s.kind) {
    case ManeuverKind::Turning:
      text << radiansToDegrees(s.rudderAngle) << " deg " << side << " turning";
      break;
    case ManeuverKind::ZigZag:
      text << radiansToDegrees(s.rudderAngle) << "/" << radiansToDegrees(s.zigzagHeading)
           << " zig-zag, first to " << side;
      break;
    case ManeuverKind::Schedule:
      text << "rudder schedule (" << s.schedule.size() << " orders)";
      break;
  }
  return text.str();
}

const char* kindName(ManeuverKind kind) {
  switch (kind) {
    case ManeuverKind::Turning:
      return "turning";
    case ManeuverKind::ZigZag:
      return "zigzag";
    case ManeuverKind::Schedule:
      return "schedule";
  }
  return "turning";
}

}  // namespace

std::vector<RudderOrder> loadRudderSchedule(const std::filesystem::path& file, double maxAngle) {
  std::ifstream stream(file);
  if (!stream) {
    throw FileError(file.string() + ": cannot be read (rudder schedule)");
  }
  std::vector<RudderOrder> orders;
  std::string line;
  int lineNumber = 0;
  bool headerSeen = false;
  while (std::getline(stream, line)) {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r') {
      line.pop_back();
    }
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    std::replace(line.begin(), line.end(), ';', ',');
    const auto comma = line.find(',');
    const std::string where = file.string() + ":" + formatNumber(lineNumber);
    if (comma == std::string::npos) {
      throw FileError(where + ": expected 'time_s,angle_deg', got '" + line + "'");
    }
    double time = 0.0;
    double angle = 0.0;
    try {
      std::size_t used = 0;
      const std::string timeText = line.substr(0, comma);
      const std::string angleText = line.substr(comma + 1);
      time = std::stod(timeText, &used);
      if (timeText.find_first_not_of(" \t", used) != std::string::npos) {
        throw std::invalid_argument(timeText);
      }
      angle = std::stod(angleText, &used);
      if (angleText.find_first_not_of(" \t", used) != std::string::npos) {
        throw std::invalid_argument(angleText);
      }
    } catch (const std::exception&) {
      // One non-numeric header line (e.g. "time_s,angle_deg") is allowed before the first row.
      const bool hasLetter =
          line.find_first_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_") != std::string::npos;
      if (orders.empty() && !headerSeen && hasLetter) {
        headerSeen = true;
        continue;
      }
      throw FileError(where + ": expected two numbers 'time_s,angle_deg', got '" + line + "'");
    }
    if (!std::isfinite(time) || !std::isfinite(angle)) {
      throw FileError(where + ": non-finite value");
    }
    if (!orders.empty() && time <= orders.back().time) {
      throw FileError(where + ": times must increase (" + formatNumber(time) + " s after " +
                      formatNumber(orders.back().time) + " s)");
    }
    if (time < 0.0) {
      throw FileError(where + ": negative time " + formatNumber(time) + " s");
    }
    if (std::abs(degreesToRadians(angle)) > maxAngle + 1e-12) {
      throw InputError(where + ": rudder angle " + formatNumber(angle) +
                       " deg is beyond the ship's limit of " + formatNumber(radiansToDegrees(maxAngle)) +
                       " deg");
    }
    orders.push_back({time, degreesToRadians(angle)});
  }
  if (orders.empty()) {
    throw FileError(file.string() + ": the rudder schedule has no rows 'time_s,angle_deg'");
  }
  return orders;
}

void validateManeuver(const MmgShip& ship, const ManeuverSettings& s) {
  auto fail = [](const std::string& message) { throw InputError(message); };
  if (!(s.approachSpeed > 0.0) || !std::isfinite(s.approachSpeed)) {
    fail("approach speed must be > 0 m/s, got " + formatNumber(s.approachSpeed));
  }
  const double limitDeg = radiansToDegrees(ship.rudder.maxAngle);
  if (s.kind == ManeuverKind::Turning || s.kind == ManeuverKind::ZigZag) {
    if (!(s.rudderAngle > 0.0)) {
      fail(std::string(s.kind == ManeuverKind::ZigZag ? "zig-zag rudder angle A" : "rudder angle") +
           " must be > 0 deg, got " + formatNumber(radiansToDegrees(s.rudderAngle)) +
           " deg (give the magnitude; choose the side with --side or maneuver.side)");
    }
    if (s.rudderAngle > ship.rudder.maxAngle + 1e-12) {
      fail("rudder angle " + formatNumber(radiansToDegrees(s.rudderAngle)) + " deg is beyond the limit of " +
           formatNumber(limitDeg) + " deg of ship '" + ship.name + "'");
    }
  }
  if (s.kind == ManeuverKind::ZigZag && !(s.zigzagHeading > 0.0 && s.zigzagHeading < kPi)) {
    fail("zig-zag heading angle B must be in (0, 180) deg, got " +
         formatNumber(radiansToDegrees(s.zigzagHeading)) + " deg");
  }
  if (s.kind == ManeuverKind::Schedule) {
    if (s.schedule.empty()) {
      fail("schedule maneuver: no rudder orders (give a schedule CSV)");
    }
    for (const auto& order : s.schedule) {
      if (std::abs(order.angle) > ship.rudder.maxAngle + 1e-12) {
        fail("rudder schedule: angle " + formatNumber(radiansToDegrees(order.angle)) + " deg at t = " +
             formatNumber(order.time) + " s is beyond the limit of " + formatNumber(limitDeg) + " deg");
      }
    }
  }
  if (s.rps && !(*s.rps > 0.0 && std::isfinite(*s.rps))) {
    fail("propeller revolutions must be > 0 1/s, got " + formatNumber(*s.rps));
  }
  if (s.rudderRate && !(*s.rudderRate > 0.0 && std::isfinite(*s.rudderRate))) {
    fail("rudder rate must be > 0 deg/s, got " + formatNumber(radiansToDegrees(*s.rudderRate)) + " deg/s");
  }
  if (s.duration && !(*s.duration > 0.0 && std::isfinite(*s.duration))) {
    fail("duration must be > 0 s, got " + formatNumber(*s.duration));
  }
  if (s.timeStep && !(*s.timeStep > 0.0 && std::isfinite(*s.timeStep))) {
    fail("time step must be > 0 s, got " + formatNumber(*s.timeStep));
  }
}

ManeuverIndices computeIndices(const std::vector<MmgSample>& samples, const ManeuverSettings& settings,
                               const std::vector<double>& reversalTimes) {
  ManeuverIndices indices;
  indices.rudderReversalTimes = reversalTimes;
  if (samples.size() < 2) {
    return indices;
  }
  const double u0 = std::hypot(samples.front().velocity.u, samples.front().velocity.vm);
  double sign = sideSign(settings.side);
  if (settings.kind == ManeuverKind::Schedule) {
    const auto order = std::find_if(settings.schedule.begin(), settings.schedule.end(),
                                    [](const RudderOrder& o) { return o.angle != 0.0; });
    sign = order != settings.schedule.end() && order->angle < 0.0 ? -1.0 : 1.0;
  }
  if (settings.kind != ManeuverKind::ZigZag) {
    // Heading changes measured from the initial heading psi(0) = 0; positions from the execute point.
    const auto& start = samples.front();
    if (const auto at90 = headingCrossing(samples, sign, kPi / 2)) {
      const auto [x, y] = positionAt(samples, at90->first, at90->second);
      indices.advance = x - start.x0;
      indices.transfer = std::abs(y - start.y0);
    }
    if (const auto at180 = headingCrossing(samples, sign, kPi)) {
      const auto position = positionAt(samples, at180->first, at180->second);
      indices.tacticalDiameter = std::abs(position.second - start.y0);
    }
    // Steady turning: over the last 90 deg of heading change, once the heading has changed by 360 deg or
    // more; steady when the yaw rate varies by less than 1 % there.
    const double finalHeading = sign * samples.back().psi;
    if (finalHeading >= 2 * kPi) {
      double rMin = 1e300, rMax = -1e300, diameterSum = 0.0, speedSum = 0.0;
      int count = 0;
      for (auto it = samples.rbegin(); it != samples.rend() && sign * it->psi >= finalHeading - kPi / 2;
           ++it) {
        const double r = std::abs(it->velocity.r);
        const double U = std::hypot(it->velocity.u, it->velocity.vm);
        rMin = std::min(rMin, r);
        rMax = std::max(rMax, r);
        diameterSum += 2.0 * U / r;
        speedSum += U;
        ++count;
      }
      if (count > 2 && rMax - rMin <= 0.01 * rMax) {
        indices.steadyTurningDiameter = diameterSum / count;
        indices.steadySpeedRatio = speedSum / count / u0;
      }
    }
  } else {
    // Overshoots: the heading extreme beyond +-B after the 1st and 2nd rudder reversals.
    const double B = settings.zigzagHeading;
    const double tEnd = samples.back().time;
    if (!reversalTimes.empty()) {
      const double until = reversalTimes.size() > 1 ? reversalTimes[1] : tEnd;
      if (const auto extreme = headingExtreme(samples, sign, reversalTimes[0], until)) {
        indices.firstOvershoot = *extreme - B;
      }
    }
    if (reversalTimes.size() > 1) {
      const double until = reversalTimes.size() > 2 ? reversalTimes[2] : tEnd;
      if (const auto extreme = headingExtreme(samples, -sign, reversalTimes[1], until)) {
        indices.secondOvershoot = *extreme - B;
      }
    }
  }
  return indices;
}

ManeuverResult simulateManeuver(const MmgModel& model, const ManeuverSettings& settings,
                                ProgressSink* progress) {
  const MmgShip& ship = model.ship();
  validateManeuver(ship, settings);
  const double U0 = settings.approachSpeed;
  const double timeScale = ship.lpp / U0;
  const double dt = settings.timeStep.value_or(kDefaultTimeStepFactor * timeScale);
  const double rps = settings.rps ? *settings.rps : model.selfPropulsionRps(U0);
  const double sign = sideSign(settings.side);
  SteeringGear gear(settings.rudderRate.value_or(ship.rudder.rate));

  // End of the run: the given duration, else the maneuver's natural end (with a cap).
  double tEnd = settings.duration.value_or(400.0 * timeScale);
  if (!settings.duration && settings.kind == ManeuverKind::Schedule) {
    tEnd = settings.schedule.back().time + 20.0 * timeScale;
  }
  const double turningStopHeading = degreesToRadians(720.0);
  const std::size_t zigzagStopReversals = 4;

  auto rate = [&](double time, const MotionState& s) {
    MotionRate k;
    const double delta = gear.angle(time);
    if (settings.externalLoads) {
      MmgSample probe;
      probe.time = time;
      probe.x0 = s.x0;
      probe.y0 = s.y0;
      probe.psi = s.psi;
      probe.velocity = s.velocity;
      probe.rudderAngle = delta;
      probe.rps = rps;
      k.external = toMmgFrame(settings.externalLoads(toBodyFrame(probe)));
    }
    k.acceleration = model.acceleration(s.velocity, delta, rps, k.external);
    k.dx0 = s.velocity.u * std::cos(s.psi) - s.velocity.vm * std::sin(s.psi);
    k.dy0 = s.velocity.u * std::sin(s.psi) + s.velocity.vm * std::cos(s.psi);
    k.dpsi = s.velocity.r;
    return k;
  };
  auto rk4 = [&](double time, const MotionState& s, double h) {
    const MotionRate k1 = rate(time, s);
    const MotionRate k2 = rate(time + 0.5 * h, advance(s, k1, 0.5 * h));
    const MotionRate k3 = rate(time + 0.5 * h, advance(s, k2, 0.5 * h));
    const MotionRate k4 = rate(time + h, advance(s, k3, h));
    MotionRate mean;
    mean.dx0 = (k1.dx0 + 2 * k2.dx0 + 2 * k3.dx0 + k4.dx0) / 6;
    mean.dy0 = (k1.dy0 + 2 * k2.dy0 + 2 * k3.dy0 + k4.dy0) / 6;
    mean.dpsi = (k1.dpsi + 2 * k2.dpsi + 2 * k3.dpsi + k4.dpsi) / 6;
    mean.acceleration.du =
        (k1.acceleration.du + 2 * k2.acceleration.du + 2 * k3.acceleration.du + k4.acceleration.du) / 6;
    mean.acceleration.dvm =
        (k1.acceleration.dvm + 2 * k2.acceleration.dvm + 2 * k3.acceleration.dvm + k4.acceleration.dvm) / 6;
    mean.acceleration.dr =
        (k1.acceleration.dr + 2 * k2.acceleration.dr + 2 * k3.acceleration.dr + k4.acceleration.dr) / 6;
    return advance(s, mean, h);
  };

  std::vector<MmgSample> samples;
  samples.reserve(static_cast<std::size_t>(std::min(tEnd / dt, 5e6)) + 16);
  auto record = [&](double time, const MotionState& s) {
    const MotionRate k = rate(time, s);
    MmgSample sample;
    sample.time = time;
    sample.x0 = s.x0;
    sample.y0 = s.y0;
    sample.psi = s.psi;
    sample.velocity = s.velocity;
    sample.acceleration = k.acceleration;
    sample.rudderAngle = gear.angle(time);
    sample.rps = rps;
    sample.external = k.external;
    samples.push_back(sample);
    if (settings.onAcceptedStep) {
      settings.onAcceptedStep(toBodyFrame(sample));
    }
  };

  // Execute at t = 0 from the straight run at U0.
  std::size_t nextOrder = 0;
  if (settings.kind == ManeuverKind::Turning || settings.kind == ManeuverKind::ZigZag) {
    gear.order(0.0, sign * settings.rudderAngle);
  }
  auto applyDueOrders = [&](double time) {
    while (settings.kind == ManeuverKind::Schedule && nextOrder < settings.schedule.size() &&
           settings.schedule[nextOrder].time <= time + 1e-12) {
      gear.order(settings.schedule[nextOrder].time, settings.schedule[nextOrder].angle);
      ++nextOrder;
    }
  };
  applyDueOrders(0.0);
  MotionState state;
  state.velocity.u = U0;
  double time = 0.0;
  record(time, state);
  std::vector<double> reversals;
  std::size_t stepCount = 0;

  while (time < tEnd - 1e-9 * timeScale) {
    double h = std::min(dt, tEnd - time);
    // Never step across a kink of delta(t): end the step where the rudder reaches its order or a new order
    // comes.
    const double reach = gear.reachTime();
    if (reach > time + 1e-12 * timeScale) {
      h = std::min(h, reach - time);
    }
    if (settings.kind == ManeuverKind::Schedule && nextOrder < settings.schedule.size()) {
      h = std::min(h, settings.schedule[nextOrder].time - time);
    }
    MotionState next = rk4(time, state, h);
    if (!std::isfinite(next.velocity.u) || !std::isfinite(next.velocity.vm) ||
        !std::isfinite(next.velocity.r) || std::abs(next.velocity.u) > 100.0 * U0) {
      std::ostringstream message;
      message << "MMG integration diverged at t = " << time << " s (u = " << next.velocity.u
              << " m/s): reduce the time step (" << h << " s)";
      throw SolverDivergenceError(message.str());
    }
    if (settings.kind == ManeuverKind::ZigZag) {
      // Rudder reversal when the heading change reaches B on the side of the current rudder order.
      const double side = gear.command() > 0.0 ? 1.0 : -1.0;
      const double B = settings.zigzagHeading;
      if (side * state.psi < B && side * next.psi >= B) {
        const double tau = hermiteRoot(side * state.psi, side * next.psi, side * state.velocity.r,
                                       side * next.velocity.r, h, B);
        next = rk4(time, state, tau);  // integrate exactly to the reversal instant
        time += tau;
        state = next;
        record(time, state);
        gear.order(time, -side * settings.rudderAngle);
        reversals.push_back(time);
        if (!settings.duration && reversals.size() >= zigzagStopReversals) {
          break;
        }
        continue;
      }
    }
    time += h;
    state = next;
    applyDueOrders(time);
    record(time, state);
    if (settings.kind == ManeuverKind::Turning && !settings.duration &&
        sign * state.psi >= turningStopHeading) {
      break;
    }
    if (++stepCount % 256 == 0) {
      throwIfCancelled(progress);
      if (progress) {
        progress->report(time / tEnd, "maneuver");
      }
    }
  }
  if (progress) {
    progress->report(1.0, "maneuver");
  }

  ManeuverResult result;
  result.shipName = ship.name;
  result.shipStatus = ship.status;
  result.maneuverKind = kindName(settings.kind);
  result.description = describe(settings);
  result.lpp = ship.lpp;
  result.beam = ship.beam;
  result.approachSpeed = U0;
  result.propellerRps = rps;
  result.timeStep = dt;
  result.rpsSelfPropulsion = !settings.rps.has_value();
  result.indices = computeIndices(samples, settings, reversals);
  fillTimeSeries(samples, result.series);
  return result;
}

}  // namespace helmwave::maneuvering
