#pragma once
/// @file drift_table.hpp
/// @brief Drift tables: the mean second-order wave loads of a ship as non-dimensional coefficients C_XW,
/// C_YW, C_NW over speed, relative wave heading, wave length and (optionally) drift angle and yaw rate; the
/// CSV file format "helmwave-drift-table 1" (reader and writer) and its interpolation. Format, normalisation
/// and interpolation rules: docs/coupling.md.
///
/// Normalisation (docs/conventions.md): X_W = rho g zeta_a^2 (B^2/L) C_XW, Y_W = rho g zeta_a^2 (B^2/L) C_YW,
/// N_W = rho g zeta_a^2 B^2 C_NW, in Helmwave's body frame (x forward, y to PORT, N about z UP).

#include <array>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace helmwave::coupling {

/// The value of the "format" metadata key of the files this version reads and writes.
inline constexpr const char* kDriftTableFormat = "helmwave-drift-table 1";

/// The metadata of a drift table: the leading "# key: value" comment lines of the file.
struct DriftTableMetadata {
  std::string hull;      ///< hull spec the table was computed for ("s175")
  double length = 0.0;   ///< L used in the normalisation [m]
  double beam = 0.0;     ///< B used in the normalisation [m]
  double density = 0.0;  ///< rho used in the normalisation [kg/m^3]
  double gravity = 0.0;  ///< g used in the normalisation [m/s^2]
  /// Further "# key: value" lines, in file order (e.g. "panels", "time_step_s", "created_by").
  std::vector<std::pair<std::string, std::string>> other;
};

/// One row of a drift table (one grid point). Column names of the file in brackets.
struct DriftTableRow {
  double speed = 0.0;       ///< ship speed U [m/s] (speed_m_s)
  double headingDeg = 0.0;  ///< relative wave heading chi = chi0 - psi [deg], 180 = head seas (heading_deg)
  double waveLength = 0.0;  ///< lambda [m] (wave_length_m)
  double omega = 0.0;       ///< wave frequency [rad/s] (omega_rad_s)
  double omegaE = 0.0;      ///< encounter frequency [rad/s] (omega_e_rad_s)
  double driftAngleDeg = 0.0;  ///< beta = atan2(-v, u), v to port [deg] (drift_angle_deg; 0 when absent)
  double yawRate = 0.0;        ///< r, counter-clockwise from above [rad/s] (yaw_rate_rad_s; 0 when absent)
  double amplitude = 0.0;      ///< zeta_a of the computation [m] (amplitude_m)
  double cxw = 0.0;            ///< C_XW [-]
  double cyw = 0.0;            ///< C_YW [-]
  double cnw = 0.0;            ///< C_NW [-]
  bool settled = true;         ///< the computation reached a periodic state (settled, 0/1)
  double periodSpread = 0.0;   ///< spread of the mean over the averaged periods [-] (period_spread)
  std::vector<double> extras;  ///< values of DriftTable::extraColumns, in that order
};

/// A drift table as read from or written to a file.
struct DriftTable {
  DriftTableMetadata metadata;
  std::vector<std::string> comments;      ///< free comment lines (without the leading "# ")
  std::vector<std::string> extraColumns;  ///< names of columns beyond the standard ones (e.g. C_XW_waterline)
  bool hasDriftAngle = true;              ///< the file had a drift_angle_deg column
  bool hasYawRate = true;                 ///< the file had a yaw_rate_rad_s column
  std::vector<DriftTableRow> rows;
};

/// The standard column names, in the order the writer uses.
const std::vector<std::string>& driftTableColumns();

/// Reads a drift table file. Throws FileError "FILE:LINE: ..." naming the line, column and value at fault
/// (missing metadata or column, non-numeric or non-finite value, wrong field count, settled not 0/1).
DriftTable readDriftTable(const std::filesystem::path& file);
/// Parses drift-table text; `origin` names the source in messages (a file name or "<string>").
DriftTable parseDriftTable(const std::string& text, const std::string& origin);

/// Writes the table in the file format (metadata, comments, header, rows with 17 significant digits, so
/// that reading it back gives the same numbers). Always writes drift_angle_deg and yaw_rate_rad_s.
void writeDriftTable(const DriftTable& table, std::ostream& stream);
/// Writes the table to file atomically (complete file or none); FileError naming the file on failure.
void writeDriftTable(const DriftTable& table, const std::filesystem::path& file);

/// Where an interpolation query lies relative to the table (for the out-of-range policy).
struct DriftTableQuery {
  double speed = 0.0;       ///< U [m/s]
  double heading = 0.0;     ///< chi [rad], any value (wrapped)
  double waveLength = 0.0;  ///< lambda [m]
  double driftAngle = 0.0;  ///< beta [rad]
  double yawRate = 0.0;     ///< r [rad/s]
};

/// Interpolated coefficients.
struct DriftCoefficients {
  double cxw = 0.0;
  double cyw = 0.0;
  double cnw = 0.0;
};

/// Interpolation in a drift table whose rows form a full tensor grid over (speed, heading, wave length, drift
/// angle, yaw rate).
/// - Heading: periodic linear over 0-360 deg. A table tabulated over 0-180 deg only (both ends present) is
///   mirror-filled: C_XW(chi, beta, r) = C_XW(360 - chi, -beta, -r), C_YW and C_NW change sign (a ship
///   symmetric about its centre plane); its drift-angle and yaw-rate grids must then be symmetric about 0.
///   A full-circle table may list 360 deg as a copy of 0 deg.
/// - Speed, wave length, drift angle, yaw rate: linear (multilinear together). An axis with one value is
///   constant. Outside the tabulated range the value is CLAMPED to the nearest end and the caller is told
///   once per axis and side (see DriftTableInterpolator::setWarningSink); drift angle and yaw rate with one
///   value are "not tabulated" and silently constant.
class DriftTableInterpolator {
 public:
  /// Checks the grid; throws InputError naming the source, the axis and the missing or duplicate point.
  /// `origin` names the table in messages (its file name).
  DriftTableInterpolator(const DriftTable& table, std::string origin);

  /// Interpolated coefficients at the query (clamped where outside; warns once per axis and side).
  DriftCoefficients at(const DriftTableQuery& query) const;

  /// Receives the one-time out-of-range warnings (one line each). Default: none (they are still collected).
  void setWarningSink(std::function<void(const std::string&)> sink) { sink_ = std::move(sink); }
  /// The warnings given so far, in order.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// True when the table covers 0-180 deg only and the other half is mirror-filled.
  bool mirrorFilled() const { return mirror_; }
  const DriftTableMetadata& metadata() const { return metadata_; }
  /// Grid values of each axis (ascending): speed [m/s], heading [deg], wave length [m], drift angle [deg],
  /// yaw rate [rad/s].
  const std::vector<double>& axis(std::size_t index) const { return axes_[index]; }

 private:
  struct Bracket {
    std::size_t low = 0;
    std::size_t high = 0;
    double weight = 0.0;  ///< weight of `high`
  };
  Bracket bracket(std::size_t axis, double value) const;
  Bracket headingBracket(double headingDeg) const;
  void warnOnce(std::size_t axis, bool above, double value) const;
  std::size_t index(const std::array<std::size_t, 5>& i) const;

  std::string origin_;
  DriftTableMetadata metadata_;
  std::array<std::vector<double>, 5> axes_;  ///< speed, heading, wave length, drift angle, yaw rate
  std::vector<DriftCoefficients> values_;    ///< grid values in row-major order of axes_ (see index())
  bool mirror_ = false;
  std::function<void(const std::string&)> sink_;
  mutable std::array<std::array<bool, 2>, 5> warned_{};
  mutable std::vector<std::string> warnings_;
};

}  // namespace helmwave::coupling
