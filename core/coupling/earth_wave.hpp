#pragma once
/// @file earth_wave.hpp
/// @brief The earth-fixed regular wave of a maneuver in waves, as the slow maneuvering motion sees it: the
/// relative heading chi = chi0 - psi, the encounter frequency at midship, the drift angle, and the checks of
/// the wave input (breaking limit, linear range). Frames and signs: docs/conventions.md.

#include <optional>
#include <string>

#include "core/maneuvering/maneuver_result.hpp"
#include "core/maneuvering/mmg_frame.hpp"

namespace helmwave::coupling {

/// H/lambda above which a regular wave breaks (Michell 1893: H/lambda = 0.142 ~ 1/7 in deep water); such
/// waves are refused.
inline constexpr double kBreakingSteepness = 1.0 / 7.0;
/// k zeta_a above which the wave is beyond the linear range the drift loads assume (accepted with a
/// warning). At k zeta_a = 0.1 (H/lambda = 1/31.4) the second-order Stokes harmonic is 5 % of the first
/// (k zeta_a / 2), the size of the error budget of the mean loads; the S-175 cases of the paper (zeta_a =
/// 0.01 L, lambda/L 0.7-1.2) stay below it (k zeta_a 0.052-0.090).
inline constexpr double kLinearRangeWaveSlope = 0.1;

/// A regular deep-water wave fixed in the earth frame. direction = chi0: the direction the wave travels
/// towards, measured like psi (from earth X towards Y); earth X is the ship's initial heading, so chi0 is
/// also the relative heading at the start (pi = head seas at the start).
struct EarthWave {
  double amplitude = 0.0;   ///< zeta_a [m]
  double omega = 0.0;       ///< wave frequency [rad/s]
  double waveNumber = 0.0;  ///< k = omega^2 / g [rad/m]
  double waveLength = 0.0;  ///< lambda = 2 pi / k [m]
  double direction = 0.0;   ///< chi0 [rad]
};

/// The wave of amplitude [m] (>= 0), frequency omega [rad/s] (> 0) and direction chi0 [rad] (finite).
/// Throws InputError naming `where` (a flag or scenario field) for a bad value and for a wave steeper than
/// the breaking limit (H/lambda > 1/7).
EarthWave makeEarthWave(double amplitude, double omega, double direction, const std::string& where = "wave");

/// Wave steepness H/lambda = 2 zeta_a / lambda [-].
double steepness(const EarthWave& wave);

/// A one-line warning when the wave is beyond the linear range (k zeta_a > kLinearRangeWaveSlope), else
/// nothing.
std::optional<std::string> linearRangeWarning(const EarthWave& wave);

/// Relative heading chi = chi0 - psi wrapped to [0, 2 pi) [rad] for the heading psi [rad].
double relativeHeading(const EarthWave& wave, double psi);

/// Encounter frequency at midship [rad/s]: the rate of the incident-wave phase seen at the moving midship
/// point, omega_e = omega - k (u cos chi + v sin chi) (body frame, v to port). For v = 0 it is the usual
/// omega - k U cos chi (docs/conventions.md); negative when the ship overtakes the wave.
double encounterFrequency(const EarthWave& wave, const maneuvering::BodyFrameState& state);

/// Drift angle beta = atan2(-v, u) [rad] with v the sway to PORT (Helmwave body frame): positive when the
/// midship point moves to starboard of the heading. (The MMG literature's beta = atan(-v_m/u) with v_m to
/// starboard has the opposite sign.)
double driftAngle(const maneuvering::BodyFrameState& state);

/// Fills series.relativeWaveHeading and series.encounterFrequency (one per sample) from psi, u, v.
void fillWaveColumns(const EarthWave& wave, maneuvering::ManeuverTimeSeries& series);

}  // namespace helmwave::coupling
