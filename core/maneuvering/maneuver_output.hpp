#pragma once
/// @file maneuver_output.hpp
/// @brief Writing a ManeuverResult: time-series CSV and JSON summary (SI units, Helmwave frame), atomically.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/maneuvering/maneuver_result.hpp"

namespace helmwave::maneuvering {

/// The CSV header: t, x, y, psi, u, v, r, delta, n, X_W, Y_W, N_W with units in the column names.
extern const char* const kManeuverCsvHeader;
/// The columns appended in waves (when the series has them): chi [deg] and omega_e [rad/s].
extern const char* const kManeuverCsvWaveColumns;

/// Writes the time series as CSV (header kManeuverCsvHeader, plus kManeuverCsvWaveColumns in waves; one row
/// per sample, full precision).
void writeManeuverCsv(const ManeuverResult& result, std::ostream& stream);

/// The JSON summary: lpp_m, advance_m, transfer_m, tactical_diameter_m, steady_turning_diameter_m,
/// steady_speed_ratio, overshoot_1_deg, overshoot_2_deg, rps, ship_status, ship_data_verified, ... (null
/// where the event was not reached).
nlohmann::json maneuverSummaryJson(const ManeuverResult& result);

/// True when the ship file's status says "verified" (anything else, e.g. "UNVERIFIED: ...", is not).
bool shipDataVerified(const ManeuverResult& result);

/// Writes DIR/maneuver_timeseries.csv and DIR/maneuver_summary.json atomically (DIR is created when missing).
/// Throws FileError naming the file on failure.
void writeManeuverOutputs(const ManeuverResult& result, const std::filesystem::path& directory);
/// The same with a given summary (maneuverSummaryJson(result) plus the caller's keys, e.g. the waves).
void writeManeuverOutputs(const ManeuverResult& result, const std::filesystem::path& directory,
                          const nlohmann::json& summary);

}  // namespace helmwave::maneuvering
