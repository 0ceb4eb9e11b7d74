#pragma once
/// @file table_coupling.hpp
/// @brief Table coupling of the mean second-order wave loads into the MMG maneuver (method.md section 6,
/// the cheaper mode): at every Runge-Kutta stage X_W, Y_W, N_W are interpolated from a drift table at the
/// current slow state and the earth-fixed wave. Plugs into maneuvering::ManeuverSettings::externalLoads.
/// See docs/coupling.md.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/coupling/drift_table.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/maneuvering/mmg_frame.hpp"

namespace helmwave::coupling {

/// The ship dimensions that turn coefficients into loads.
struct LoadScales {
  double length = 0.0;   ///< L [m]
  double beam = 0.0;     ///< B [m]
  double density = 0.0;  ///< rho [kg/m^3] of the water the ship sails in
};

/// Mean wave loads from a drift table. The table lookup point of a slow state (Helmwave frames):
/// - chi = chi0 - psi (relative heading of the earth-fixed wave, docs/conventions.md);
/// - U = sqrt(u^2 + v^2), the speed of midship through the water (with beta it gives the velocity exactly);
/// - beta = atan2(-v, u) (driftAngle(); positive when midship moves to starboard of the heading);
/// - r, the yaw rate (counter-clockwise from above);
/// - lambda, the wave length of the wave (fixed during a maneuver).
/// Loads: X_W = rho g zeta_a^2 (B^2/L) C_XW, Y_W = rho g zeta_a^2 (B^2/L) C_YW, N_W = rho g zeta_a^2 B^2
/// C_NW, with g = kGravity and rho, L, B of the ship (LoadScales). Out-of-range lookups are clamped with a
/// one-time warning (DriftTableInterpolator). One instance per run (the warning state is not thread-safe).
class TableWaveLoads {
 public:
  /// Throws InputError when the table's L or B differs from the ship's by more than 0.5 % (a table of
  /// another ship or scale).
  TableWaveLoads(DriftTableInterpolator table, EarthWave wave, LoadScales scales);

  /// The loads at a slow state (Helmwave body frame: X forward, Y to port, N about z up).
  maneuvering::BodyFrameLoads operator()(const maneuvering::BodyFrameState& state) const;

  /// The lookup point of a state (exposed for tests and diagnostics).
  DriftTableQuery query(const maneuvering::BodyFrameState& state) const;

  /// Receives the interpolator's one-time out-of-range warnings.
  void setWarningSink(std::function<void(const std::string&)> sink) {
    table_.setWarningSink(std::move(sink));
  }
  const std::vector<std::string>& warnings() const { return table_.warnings(); }
  const DriftTableInterpolator& table() const { return table_; }
  const EarthWave& wave() const { return wave_; }

 private:
  DriftTableInterpolator table_;
  EarthWave wave_;
  LoadScales scales_;
  double forceScale_ = 0.0;   ///< rho g zeta_a^2 B^2 / L [N]
  double momentScale_ = 0.0;  ///< rho g zeta_a^2 B^2 [N m]
};

/// An ExternalLoadFunction that calls loads (which must outlive the maneuver).
maneuvering::ExternalLoadFunction externalLoadFunction(const TableWaveLoads& loads);

}  // namespace helmwave::coupling
