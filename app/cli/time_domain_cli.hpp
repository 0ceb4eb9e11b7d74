#pragma once
/// @file time_domain_cli.hpp
/// @brief The free-surface and time-stepping options shared by the time-domain commands (radiation,
/// seakeeping), declared once so both commands document and default them the same way.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::cli {

/// The core's time-domain options with the CLI's defaults: steps per period 0 = chosen automatically from
/// the stability limit.
seakeeping::TimeDomainOptions timeDomainCliDefaults();

/// Adds --fs-panels-per-wavelength, --fs-domain, --fs-beach, --steps-per-period and --periods, bound to
/// numerics. periodsHelp describes --periods for this command.
void addTimeDomainNumericsOptions(CLI::App* command, seakeeping::TimeDomainOptions& numerics,
                                  const std::string& periodsHelp);

/// Makes the run print its memory and time estimate on stderr (one line "estimate: ...") before the influence
/// matrix is assembled, whatever --json says (stdout stays one JSON object).
void printEstimateOnStderr(seakeeping::TimeDomainOptions& numerics);

/// Warns on stderr when a single-frequency run at zero speed (settings.speed 0, no slow state) is given a
/// beach narrower than seakeeping::kShortestRestBeachWavelengths: such a beach ripples with its position at
/// any strength.
void warnIfShortBeachAtRest(const seakeeping::TimeDomainOptions& settings);

/// MIN:MAX:N of --omega-range [rad/s, rad/s, -]: 0 < MIN < MAX, N >= 2; InputError naming the text
/// otherwise. The result carries only omegaMin, omegaMax and count.
seakeeping::RadiationCurveOptions parseOmegaRange(const std::string& text);

/// Which of the numerical flags with defaults of their own the command line gave: the free-surface flags with
/// their --omega-range defaults, and --periods.
struct GivenNumericFlags {
  bool domain = false;
  bool beach = false;
  bool firstSpacing = false;
  bool periods = false;
};
/// Reads them from a parsed command (call in its callback).
GivenNumericFlags givenNumericFlags(const CLI::App* command);

/// Longest single-frequency record when --periods is not given [periods].
inline constexpr int kAutomaticPeriodLimit = 40;
/// Without --periods a single-frequency record that has not settled is extended up to kAutomaticPeriodLimit
/// periods (TimeDomainOptions::periodLimit); with it, the record is exactly that long.
void applyPeriodLimitDefault(seakeeping::TimeDomainOptions& settings, const GivenNumericFlags& given);

/// The set-up of a single-frequency run's settings before it starts: applyPeriodLimitDefault, then
/// warnIfShortBeachAtRest and printEstimateOnStderr.
void prepareSingleFrequencyRun(seakeeping::TimeDomainOptions& settings, const GivenNumericFlags& given);

/// The --omega-range defaults for the flags not given (docs/radiation-curves.md): the record ends before
/// waves come back from far away, so a domain of 2 and a beach of 1 wave length of MIN suffice, and the grid
/// starts at the hull's waterline row (first-order junction error, docs/seakeeping-hemisphere.md). The
/// automatic resolution of broadband runs stays 12 panels per wave length at any speed (the engine's rule,
/// withAutomaticGridValues).
void applyCurveDefaults(seakeeping::TimeDomainOptions& settings, const GivenNumericFlags& given);

/// The discretisation's --json keys: hull_panels, free_surface_panels, time_step_s, free_surface_grid
/// {panels_per_wavelength, domain_wavelengths, beach_wavelengths, beach_strength, domain_size_m}, steps,
/// setup_seconds, seconds_per_step, linearisation, convective_force and the estimate's (addEstimateToJson).
void addDiscretisationToJson(const seakeeping::DiscretisationReport& report, nlohmann::json& json);

/// The estimate's --json keys: estimated_memory_bytes [bytes] and estimated_seconds [s].
void addEstimateToJson(const seakeeping::DiscretisationReport& report, nlohmann::json& json);

/// The stderr warning for a broadband record that the growth guard cut (DecayMonitor): `what` names the
/// record ("heave pulse", "wave-packet"), `excitation` what had passed ("pulse", "packet"); times [s].
void warnRecordCutAtGrowth(const std::string& what, const std::string& excitation, double detectedAt,
                           double cutAt, double tailRatio);

/// Writes a time record as CSV (atomically): t_s, one named column (the forced motion, or the incident
/// elevation at the origin), then F_surge ... F_yaw [N, N m] per step.
void writeForceRecordCsv(const std::filesystem::path& path, const std::string& columnName,
                         const std::vector<double>& times, const std::vector<double>& column,
                         const std::vector<seakeeping::Vector6d>& forces);

}  // namespace helmwave::cli
