#pragma once
/// @file maneuver_result.hpp
/// @brief The result of a simulated maneuver: time series in Helmwave's earth frame and the standard indices.
/// Shared by the CLI (CSV/JSON), the figures (ui/render) and the GUI.

#include <optional>
#include <string>
#include <vector>

namespace helmwave::maneuvering {

/// Time series of a maneuver, one entry per output time. Earth frame O-XYZ (Z up, psi from X towards Y,
/// see docs/conventions.md); velocities in the body frame (x forward, y to PORT). A starboard turn therefore
/// has r < 0 and psi decreasing.
struct ManeuverTimeSeries {
  std::vector<double> time;            ///< t [s]
  std::vector<double> x;               ///< midship X position [m]
  std::vector<double> y;               ///< midship Y position [m]
  std::vector<double> psi;             ///< heading [rad]
  std::vector<double> u;               ///< surge velocity [m/s]
  std::vector<double> v;               ///< sway velocity at midship, to port [m/s]
  std::vector<double> r;               ///< yaw rate, counter-clockwise from above [rad/s]
  std::vector<double> rudderAngle;     ///< delta [rad], positive = rudder for a STARBOARD turn (MMG sign)
  std::vector<double> propellerRps;    ///< n [1/s]
  std::vector<double> waveSurgeForce;  ///< X_W mean wave surge force, body frame [N]
  std::vector<double> waveSwayForce;   ///< Y_W mean wave sway force, body frame, to port [N]
  std::vector<double> waveYawMoment;   ///< N_W mean wave yaw moment, about z up [N m]
  /// In waves only (empty in calm water; filled by core/coupling): relative wave heading chi = chi0 - psi in
  /// [0, 2 pi) [rad] and the encounter frequency at midship omega_e [rad/s] (core/coupling/earth_wave.hpp).
  std::vector<double> relativeWaveHeading;
  std::vector<double> encounterFrequency;

  std::size_t size() const { return time.size(); }
};

/// Standard maneuvering indices (IMO/ITTC). Absent when the maneuver did not reach the event.
struct ManeuverIndices {
  std::optional<double> advance;                ///< [m] at 90 deg heading change
  std::optional<double> transfer;               ///< [m] at 90 deg heading change (magnitude)
  std::optional<double> tacticalDiameter;       ///< [m] lateral offset at 180 deg heading change (magnitude)
  std::optional<double> steadyTurningDiameter;  ///< [m]
  std::optional<double> steadySpeedRatio;       ///< U_steady / U_approach [-]
  std::optional<double> firstOvershoot;         ///< zig-zag 1st overshoot angle [rad]
  std::optional<double> secondOvershoot;        ///< zig-zag 2nd overshoot angle [rad]
  std::vector<double> rudderReversalTimes;      ///< zig-zag: times of the rudder reversals [s]
};

/// A complete maneuver result.
struct ManeuverResult {
  std::string shipName;            ///< ship data file name ("kvlcc2_l7")
  std::string shipStatus;          ///< the ship file's "status": "verified: ..." or "UNVERIFIED: ..."
  std::string maneuverKind;        ///< "turning", "zigzag" or "schedule"
  std::string description;         ///< e.g. "35 deg starboard turning" or "10/10 zig-zag, first to starboard"
  double lpp = 0.0;                ///< length between perpendiculars [m]
  double beam = 0.0;               ///< beam [m]
  double approachSpeed = 0.0;      ///< U0 [m/s]
  double propellerRps = 0.0;       ///< n used [1/s]
  bool rpsSelfPropulsion = false;  ///< true when n was solved as the self-propulsion point at approachSpeed
  double timeStep = 0.0;           ///< RK4 integration step used [s]
  ManeuverTimeSeries series;
  ManeuverIndices indices;
};

}  // namespace helmwave::maneuvering
