#pragma once
/// @file turning_drift.hpp
/// @brief The drift of a turning circle per loop: the earth displacement of midship between successive
/// instants at which the heading change is the same modulo 360 deg (issue 14). Sign conventions:
/// docs/conventions.md, "Drift of a turning circle".

#include <vector>

#include "core/common/conventions.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/maneuvering/maneuver_result.hpp"

namespace helmwave::coupling {

/// One loop of a turning circle.
struct LoopDrift {
  double startTime = 0.0;       ///< instant at which |psi - psi(0)| = startHeadingChange + 2 pi k [s]
  double endTime = 0.0;         ///< the instant one loop (2 pi of heading change) later [s]
  double headingChange = 0.0;   ///< |psi - psi(0)| at startTime [rad]
  double dx = 0.0;              ///< earth X displacement of midship over the loop [m]
  double dy = 0.0;              ///< earth Y displacement [m]
  double distance = 0.0;        ///< sqrt(dx^2 + dy^2) [m]
  double earthDirection = 0.0;  ///< atan2(dy, dx): from earth X (the initial heading) towards Y [rad]
};

/// The loops of a maneuver's time series. Instants are where the heading change |psi(t) - psi(0)| (in the
/// direction of the turn, the sign of psi(end) - psi(0)) first reaches startHeadingChange + 2 pi k, k = 0, 1,
/// ...; each is located between two samples by cubic Hermite interpolation of psi with its rate r, and the
/// positions there by Hermite interpolation with the earth velocities (from u, v, psi). The default start of
/// 360 deg skips the first loop, which includes the approach transient (in calm water it does not close).
/// Empty when the heading changes by less than startHeadingChange + 360 deg.
std::vector<LoopDrift> driftPerLoop(const maneuvering::ManeuverTimeSeries& series,
                                    double startHeadingChange = 2.0 * kPi);

/// The direction of a loop's drift relative to the direction the waves travel towards [rad], in (-pi, pi]:
/// the angle from chi0 to the displacement, counter-clockwise seen from above (the sense of psi). 0 = drifted
/// down-wave, pi = up-wave, +pi/2 = to the left of the wave's travel direction.
double driftDirectionFromWaves(const LoopDrift& loop, const EarthWave& wave);

}  // namespace helmwave::coupling
