#include "core/maneuvering/maneuver_output.hpp"

#include <iomanip>
#include <system_error>

#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::maneuvering {

const char* const kManeuverCsvHeader =
    "t_s,x_m,y_m,psi_rad,u_m_s,v_m_s,r_rad_s,delta_rad,n_rps,X_W_N,Y_W_N,N_W_Nm";
const char* const kManeuverCsvWaveColumns = "chi_deg,omega_e_rad_s";

void writeManeuverCsv(const ManeuverResult& result, std::ostream& stream) {
  const auto& s = result.series;
  const bool waves =
      s.relativeWaveHeading.size() == s.size() && s.encounterFrequency.size() == s.size() && s.size() > 0;
  stream << kManeuverCsvHeader;
  if (waves) {
    stream << ',' << kManeuverCsvWaveColumns;
  }
  stream << '\n' << std::setprecision(10);
  for (std::size_t i = 0; i < s.size(); ++i) {
    stream << s.time[i] << ',' << s.x[i] << ',' << s.y[i] << ',' << s.psi[i] << ',' << s.u[i] << ',' << s.v[i]
           << ',' << s.r[i] << ',' << s.rudderAngle[i] << ',' << s.propellerRps[i] << ','
           << s.waveSurgeForce[i] << ',' << s.waveSwayForce[i] << ',' << s.waveYawMoment[i];
    if (waves) {
      stream << ',' << radiansToDegrees(s.relativeWaveHeading[i]) << ',' << s.encounterFrequency[i];
    }
    stream << '\n';
  }
}

bool shipDataVerified(const ManeuverResult& result) {
  return result.shipStatus.rfind("verified", 0) == 0;
}

nlohmann::json maneuverSummaryJson(const ManeuverResult& result) {
  auto optional = [](const std::optional<double>& value, double factor = 1.0) {
    return value ? nlohmann::json(*value * factor) : nlohmann::json(nullptr);
  };
  const auto& i = result.indices;
  nlohmann::json summary;
  summary["ship"] = result.shipName;
  summary["maneuver"] = result.maneuverKind;
  summary["description"] = result.description;
  summary["ship_status"] = result.shipStatus;
  summary["ship_data_verified"] = shipDataVerified(result);
  summary["lpp_m"] = result.lpp;
  summary["approach_speed_m_s"] = result.approachSpeed;
  summary["rps"] = result.propellerRps;
  summary["rps_self_propulsion"] = result.rpsSelfPropulsion;
  summary["time_step_s"] = result.timeStep;
  summary["duration_s"] = result.series.size() > 0 ? result.series.time.back() : 0.0;
  if (result.maneuverKind != "zigzag") {
    summary["advance_m"] = optional(i.advance);
    summary["transfer_m"] = optional(i.transfer);
    summary["tactical_diameter_m"] = optional(i.tacticalDiameter);
    summary["steady_turning_diameter_m"] = optional(i.steadyTurningDiameter);
    summary["steady_speed_ratio"] = optional(i.steadySpeedRatio);
  }
  if (result.maneuverKind == "zigzag") {
    summary["overshoot_1_deg"] = optional(i.firstOvershoot, 180.0 / kPi);
    summary["overshoot_2_deg"] = optional(i.secondOvershoot, 180.0 / kPi);
    summary["rudder_reversal_times_s"] = i.rudderReversalTimes;
  }
  return summary;
}

void writeManeuverOutputs(const ManeuverResult& result, const std::filesystem::path& directory) {
  writeManeuverOutputs(result, directory, maneuverSummaryJson(result));
}

void writeManeuverOutputs(const ManeuverResult& result, const std::filesystem::path& directory,
                          const nlohmann::json& summary) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    throw FileError(directory.string() + ": cannot create the output directory (" + error.message() + ")");
  }
  writeFileAtomically(directory / "maneuver_timeseries.csv",
                      [&](std::ostream& stream) { writeManeuverCsv(result, stream); });
  writeFileAtomically(directory / "maneuver_summary.json",
                      [&](std::ostream& stream) { stream << summary.dump(2) << '\n'; });
}

}  // namespace helmwave::maneuvering
