#include "core/coupling/turning_drift.hpp"

#include <cmath>
#include <utility>

#include "core/common/conventions.hpp"

namespace helmwave::coupling {
namespace {

/// The cubic in s = (t - t0)/h in [0, 1] with given values and time derivatives at both ends.
struct HermiteCubic {
  double c0 = 0.0, c1 = 0.0, c2 = 0.0, c3 = 0.0;

  HermiteCubic(double v0, double v1, double rate0, double rate1, double h) {
    const double slope0 = rate0 * h;
    const double slope1 = rate1 * h;
    c0 = v0;
    c1 = slope0;
    c2 = 3.0 * (v1 - v0) - 2.0 * slope0 - slope1;
    c3 = 2.0 * (v0 - v1) + slope0 + slope1;
  }
  double operator()(double s) const { return ((c3 * s + c2) * s + c1) * s + c0; }

  /// s in [0, 1] where the cubic equals level, given cubic(0) < level <= cubic(1) (bisection to 1e-15).
  double crossing(double level) const {
    double below = 0.0;
    double above = 1.0;
    while (above - below > 1e-15) {
      const double s = 0.5 * (below + above);
      ((*this)(s) < level ? below : above) = s;
    }
    return above;
  }
};

/// Earth velocity of midship from the body-frame velocity (u forward, v to port) and the heading.
std::pair<double, double> earthVelocity(const maneuvering::ManeuverTimeSeries& s, std::size_t i) {
  const double c = std::cos(s.psi[i]);
  const double n = std::sin(s.psi[i]);
  return {s.u[i] * c - s.v[i] * n, s.u[i] * n + s.v[i] * c};
}

/// An instant of a given heading change and the position there.
struct HeadingInstant {
  double time = 0.0;
  double x = 0.0;
  double y = 0.0;
};

}  // namespace

std::vector<LoopDrift> driftPerLoop(const maneuvering::ManeuverTimeSeries& series,
                                    double startHeadingChange) {
  std::vector<LoopDrift> loops;
  const std::size_t n = series.size();
  if (n < 2) {
    return loops;
  }
  const double psi0 = series.psi.front();
  const double sense = series.psi.back() >= psi0 ? 1.0 : -1.0;
  std::vector<HeadingInstant> instants;
  double level = startHeadingChange;
  if (level <= 0.0) {  // a loop from the very start: the first sample is the first instant
    instants.push_back({series.time.front(), series.x.front(), series.y.front()});
    level += 2.0 * kPi;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double a = sense * (series.psi[i] - psi0);
    const double b = sense * (series.psi[i + 1] - psi0);
    while (a < level && b >= level) {
      const double h = series.time[i + 1] - series.time[i];
      const HermiteCubic heading(a, b, sense * series.r[i], sense * series.r[i + 1], h);
      const double s = heading.crossing(level);
      const auto [vx0, vy0] = earthVelocity(series, i);
      const auto [vx1, vy1] = earthVelocity(series, i + 1);
      instants.push_back({series.time[i] + s * h, HermiteCubic(series.x[i], series.x[i + 1], vx0, vx1, h)(s),
                          HermiteCubic(series.y[i], series.y[i + 1], vy0, vy1, h)(s)});
      level += 2.0 * kPi;
    }
  }
  for (std::size_t k = 0; k + 1 < instants.size(); ++k) {
    LoopDrift loop;
    loop.startTime = instants[k].time;
    loop.endTime = instants[k + 1].time;
    loop.headingChange = startHeadingChange + 2.0 * kPi * static_cast<double>(k);
    loop.dx = instants[k + 1].x - instants[k].x;
    loop.dy = instants[k + 1].y - instants[k].y;
    loop.distance = std::hypot(loop.dx, loop.dy);
    loop.earthDirection = std::atan2(loop.dy, loop.dx);
    loops.push_back(loop);
  }
  return loops;
}

double driftDirectionFromWaves(const LoopDrift& loop, const EarthWave& wave) {
  const double angle = loop.earthDirection - wave.direction;
  return std::atan2(std::sin(angle), std::cos(angle));
}

}  // namespace helmwave::coupling
