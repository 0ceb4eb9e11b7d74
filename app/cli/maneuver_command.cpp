/// helmwave-cli maneuver: MMG standard method turning, zig-zag and rudder-schedule maneuvers with the
/// standard indices, in calm water or in a regular wave (mean wave loads from a drift table,
/// docs/coupling.md). Flags override the scenario file; see docs/mmg.md and docs/scenario-format.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "app/cli/maneuver_frames.hpp"
#include "app/cli/seakeeping_body.hpp"
#include "app/cli/time_domain_cli.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/coupling/direct_coupling.hpp"
#include "core/coupling/drift_table.hpp"
#include "core/coupling/drift_table_builder.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/coupling/table_coupling.hpp"
#include "core/coupling/turning_drift.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/maneuvering/maneuver.hpp"
#include "core/maneuvering/maneuver_output.hpp"
#include "core/scenario/drift_table_cache.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/ship_wave_problem.hpp"
#include "core/scenario/wave_loads.hpp"
#ifdef HELMWAVE_HAVE_RENDER
#include "core/io/hull_loader.hpp"
#include "ui/render/maneuver_figures.hpp"
#endif

namespace helmwave::cli {
namespace {

struct ManeuverOptions {
  std::string scenarioFile;
  std::optional<std::string> ship;
  std::optional<std::string> maneuver;
  std::optional<double> rudderDeg;
  std::optional<std::string> zigzag;
  std::optional<std::string> side;
  std::optional<double> speed;
  std::optional<double> froude;
  std::optional<std::string> rps;
  std::optional<double> rudderRate;
  std::optional<double> duration;
  std::optional<double> timeStep;
  std::optional<std::string> schedule;
  std::optional<std::string> out;
  std::optional<std::string> figures;
  FrameFlags frames;
  std::optional<double> waveAmplitude;
  std::optional<double> waveLength;
  std::optional<double> waveLengthRatio;
  std::optional<double> waveOmega;
  std::optional<double> waveHeading;
  std::optional<std::string> coupling;
  std::optional<std::string> driftTable;
  /// --coupling direct: the wave problem's hull panels, free-surface and time-step numerics, warm-up.
  std::optional<int> panels;
  seakeeping::TimeDomainOptions numerics = timeDomainCliDefaults();
  double warmUpPeriods = coupling::DirectCouplingOptions{}.warmUpPeriods;
  std::string waveProblemState = "straight-course";
  /// The drift table made on demand (table coupling without --drift-table): speeds [m/s] (default: fractions
  /// scenario::kOnDemandSpeedFractions of the approach speed), relative headings [deg], slow states, cache
  /// directory.
  std::optional<std::string> tableSpeeds;
  std::string tableHeadings = "0:180:30";
  std::string tableSlowState = "straight";
  std::optional<std::string> cacheDir;
  /// Which flags the command line gave, by what they apply to: the wave problem's numerics (direct coupling
  /// and the table made on demand), direct coupling only, the table made on demand only. Refused where they
  /// would be ignored.
  std::vector<std::string> numericsFlagsGiven;
  std::vector<std::string> directFlagsGiven;
  std::vector<std::string> onDemandFlagsGiven;
  bool json = false;
};

/// The wave of a run in waves and its load model, table-coupled or direct (alive during the maneuver).
struct WaveRun {
  coupling::EarthWave wave;
  std::string mode;
  std::filesystem::path driftTable;
  std::unique_ptr<coupling::TableWaveLoads> loads;
  std::unique_ptr<coupling::DirectWaveLoads> direct;
  std::string directHull;
  double warmUpPeriods = 0.0;
  /// Table coupling: the table was made on demand (cached), its rows and the rows this run computed.
  bool tableOnDemand = false;
  std::size_t tableRows = 0;
  std::size_t tableRowsComputed = 0;
  std::vector<std::string> warnings;
};

void warn(std::vector<std::string>& warnings, const std::string& text) {
  std::cerr << "helmwave-cli: " << text << std::endl;
  warnings.push_back(text);
}

/// "FILE: " of the scenario file, or "" without one (messages about its fields).
std::string scenarioOrigin(const ManeuverOptions& options) {
  return options.scenarioFile.empty() ? std::string() : options.scenarioFile + ": ";
}

/// target = *flag when the flag was given.
template <typename Target, typename Flag>
void overrideWith(std::optional<Target>& target, const std::optional<Flag>& flag) {
  if (flag) {
    target = *flag;
  }
}

/// Loading sanity of the ship's wave-problem body (scenario::shipWaveProblemBody): KG, GMt and radii of
/// gyration, warned on stderr and kept in the run's warnings.
void warnShipLoading(const maneuvering::MmgShip& ship, const io::LoadedHull& hull,
                     std::vector<std::string>& warnings) {
  const maneuvering::SeakeepingLink& link = *ship.seakeeping;
  for (const std::string& text : warnImplausibleLoading(
           hull, link.kg, Eigen::Vector3d(link.rollRadius, link.pitchRadius, link.yawRadius)))
    warnings.push_back(text);
}

/// The wave-problem fields the command line gave (they override the scenario's coupling.wave_problem).
scenario::WaveProblemFields waveProblemFlags(const ManeuverOptions& options) {
  const auto given = [&options](const char* name) {
    return std::find(options.numericsFlagsGiven.begin(), options.numericsFlagsGiven.end(), name) !=
           options.numericsFlagsGiven.end();
  };
  scenario::WaveProblemFields fields;
  fields.panels = options.panels;
  if (given("--fs-panels-per-wavelength"))
    fields.fsPanelsPerWavelength = options.numerics.grid.panelsPerWavelength;
  if (given("--fs-domain"))
    fields.fsDomain = options.numerics.grid.domainWavelengths;
  if (given("--fs-beach"))
    fields.fsBeach = options.numerics.grid.beachWavelengths;
  if (given("--steps-per-period"))
    fields.stepsPerPeriod = options.numerics.stepsPerPeriod;
  return fields;
}

/// True when the command line gave the flag of the table made on demand.
bool onDemandFlagGiven(const ManeuverOptions& options, const char* name) {
  return std::find(options.onDemandFlagsGiven.begin(), options.onDemandFlagsGiven.end(), name) !=
         options.onDemandFlagsGiven.end();
}

/// The grid fields the command line gave (they override the scenario's coupling.table).
scenario::OnDemandTableFields onDemandTableFlags(const ManeuverOptions& options) {
  scenario::OnDemandTableFields fields;
  if (options.tableSpeeds)
    fields.speedsMS = parseNumberList(*options.tableSpeeds, "--table-speeds");
  if (onDemandFlagGiven(options, "--table-headings"))
    fields.headingsDeg = parseNumberList(options.tableHeadings, "--table-headings");
  if (onDemandFlagGiven(options, "--table-slow-state"))
    fields.slowState = options.tableSlowState;
  return fields;
}

/// The direct coupling: the ship's wave problem (scenario::shipWaveProblemBody), warmed up on the approach
/// course.
void prepareDirectCoupling(const ManeuverOptions& options, const maneuvering::MmgShip& ship,
                           double approachSpeed, const scenario::CouplingFields& couplingFields, WaveRun& run,
                           std::vector<std::string>& warnings) {
  if (couplingFields.driftTable)
    throw InputError(
        "--drift-table applies to --coupling table; --coupling direct computes the loads itself");
  if (!options.onDemandFlagsGiven.empty())
    throw InputError(options.onDemandFlagsGiven.front() +
                     " applies to the drift table made on demand (--coupling table without --drift-table)");
  if (!ship.seakeeping) {
    throw InputError("--coupling direct: ship '" + ship.name +
                     "' has no \"seakeeping\" section (hull and mass distribution) in its ship file; use "
                     "--coupling table --drift-table FILE");
  }
  if (!couplingFields.table.empty())
    throw InputError(scenarioOrigin(options) +
                     "coupling.table describes the drift table made on demand (table coupling), not "
                     "--coupling direct");
  run.warmUpPeriods = options.warmUpPeriods;
  if (run.wave.amplitude == 0.0)
    return;  // zero amplitude: exactly the calm-water maneuver, no wave problem to solve
  const scenario::ShipWaveBody body =
      scenario::shipWaveProblemBody(ship, couplingFields.waveProblem.panels, "--coupling direct");
  warnShipLoading(ship, body.hull, warnings);
  coupling::DirectCouplingOptions direct =
      scenario::shipDirectCouplingOptions(couplingFields.waveProblem, ship.density, options.warmUpPeriods,
                                          options.waveProblemState == "straight-course");
  printEstimateOnStderr(direct.numerics);
  TerminalProgress progress;
  run.direct =
      std::make_unique<coupling::DirectWaveLoads>(body.body, run.wave, approachSpeed, direct, &progress);
  run.directHull = ship.seakeeping->hull;
  warn(warnings,
       "warning: --coupling direct: the forward-speed drift loads are not yet validated "
       "(docs/drift.md); the maneuver's loads are the near-field mean over the last encounter period");
  if (!direct.straightCourseWaveProblem)
    warn(warnings,
         std::string("warning: --wave-problem-state full: ") + coupling::kManeuveringDriftLoadsWarning);
}

/// After the direct coupling's warm-up, what the maneuver will cost, measured rather than estimated: the
/// warm-up's steps and time per step, and the maneuver's steps from the seakeeping time step and the ship
/// time of the calm-water run of the same maneuver (the MMG model alone: a fraction of a second). The
/// estimate printed before the set-up is that of one wave run; it cannot know the maneuver's length.
void printDirectCouplingProjection(const coupling::DirectWaveLoads& direct,
                                   const scenario::ResolvedManeuver& resolved) {
  maneuvering::ManeuverSettings calm = resolved.settings;
  calm.externalLoads = nullptr;
  calm.onAcceptedStep = nullptr;
  const maneuvering::ManeuverResult calmRun =
      maneuvering::simulateManeuver(maneuvering::MmgModel(resolved.ship), calm, nullptr);
  const double shipTime = calmRun.series.time.empty() ? 0.0 : calmRun.series.time.back();
  const double steps = shipTime / direct.timeStep();
  const double seconds = steps * direct.secondsPerStep();
  std::ostringstream line;
  line << std::setprecision(3) << "helmwave-cli: direct coupling: warm-up done, " << direct.steps()
       << " seakeeping steps of " << direct.timeStep() << " s at " << 1e3 * direct.secondsPerStep()
       << " ms a step; the maneuver (about " << std::lround(shipTime)
       << " s of ship time in calm water) needs about " << std::llround(steps) << " more steps: about ";
  if (seconds < 120.0)
    line << std::lround(seconds) << " s";
  else
    line << std::lround(seconds / 60.0) << " min";
  std::cerr << line.str() << std::endl;
}

/// The drift table of a table-coupled run without a table file: made on demand from the ship's wave problem
/// (scenario::onDemandDriftTableInputs: the ship's wave problem and numerics) over speed and relative heading
/// (and drift angle and yaw rate with --table-slow-state maneuvering) at the run's wave length, and cached by
/// its inputs (core/scenario/drift_table_cache.hpp), so that a second run reads it at once.
std::filesystem::path onDemandDriftTable(const ManeuverOptions& options, const maneuvering::MmgShip& ship,
                                         double approachSpeed, const coupling::EarthWave& wave,
                                         const scenario::CouplingFields& couplingFields, WaveRun& run,
                                         std::vector<std::string>& warnings) {
  scenario::OnDemandGridLabels labels;
  if (options.tableSpeeds)
    labels.speeds = "--table-speeds";
  if (onDemandFlagGiven(options, "--table-headings"))
    labels.headings = "--table-headings '" + options.tableHeadings + "'";
  const scenario::OnDemandDriftTableInputs inputs = scenario::onDemandDriftTableInputs(
      ship, approachSpeed, wave.waveLength, couplingFields.waveProblem, couplingFields.table,
      "--coupling table without --drift-table", labels);
  warnShipLoading(ship, inputs.ship.hull, warnings);
  const coupling::DriftTableGrid& grid = inputs.grid;
  const seakeeping::SeakeepingBody& body = inputs.ship.body;
  if (grid.maneuvering())
    warn(warnings,
         std::string("warning: --table-slow-state maneuvering: ") + coupling::kManeuveringDriftLoadsWarning);

  const std::filesystem::path directory = scenario::driftTableCacheDirectory(
      options.cacheDir ? std::optional<std::filesystem::path>(*options.cacheDir) : std::nullopt);
  const std::size_t rows = grid.rows().size();

  const auto started = std::chrono::steady_clock::now();
  std::size_t computed = 0;
  std::unique_ptr<TerminalProgress> progress;
  coupling::DriftTableFillEvents events;
  events.rowStarting = [&](const coupling::DriftTableRowRequest& row, std::size_t position,
                           std::size_t total) {
    if (computed == 0)
      std::cerr << "helmwave-cli: making the drift table on demand (" << body.wetted.mesh.panelCount()
                << " hull panels, " << total << " rows over speed x heading"
                << (grid.maneuvering() ? " x drift angle x yaw rate" : "") << "), cached in "
                << directory.string() << "\n";
    std::cerr << "helmwave-cli: drift table row " << position << "/" << total << ": U " << row.speed
              << " m/s, heading " << row.headingDeg << " deg";
    if (grid.maneuvering())
      std::cerr << ", drift angle " << row.driftAngleDeg << " deg, yaw rate " << row.yawRate << " rad/s";
    std::cerr << "\n";
  };
  events.rowProgress = [&]() -> ProgressSink* {
    progress = std::make_unique<TerminalProgress>();
    return progress.get();
  };
  events.rowAdded = [&](const coupling::DriftTable& table, const coupling::DriftTableRow&) {
    progress.reset();
    ++computed;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const std::size_t left = rows - std::min(rows, table.rows.size());
    std::ostringstream line;
    line << std::setprecision(3) << "helmwave-cli: drift table: " << table.rows.size() << "/" << rows
         << " rows, " << elapsed / computed << " s a row";
    if (left > 0)
      line << ", about " << left * elapsed / computed / 60.0
           << " min left (Ctrl-C stops; the next run resumes)";
    std::cerr << line.str() << "\n";
  };
  const scenario::CachedDriftTable cached =
      scenario::cachedDriftTable(directory, inputs.hullSpec, body, inputs.settings, grid, events);
  if (cached.rowsComputed == 0)
    std::cerr << "helmwave-cli: drift table made on demand: reusing " << cached.file.string() << " ("
              << cached.rows << " rows)\n";
  run.tableOnDemand = true;
  run.tableRowsComputed = cached.rowsComputed;
  run.tableRows = cached.rows;
  return cached.file;
}

/// Applies the wave flags to the scenario's "waves" and "coupling" sections and, unless the result is calm
/// water, builds the wave and its load model. Flags that would be silently ignored are errors.
std::optional<WaveRun> prepareWaves(const ManeuverOptions& options, const scenario::Scenario& input,
                                    const maneuvering::MmgShip& ship, double approachSpeed,
                                    std::vector<std::string>& warnings) {
  scenario::WaveFields waves = scenario::readWaveFields(input);
  scenario::CouplingFields couplingFields = scenario::readCouplingFields(input);
  if (options.waveAmplitude) {
    waves.amplitudeM = *options.waveAmplitude;
    waves.calm = false;
  }
  struct LengthFlag {
    const std::optional<double>* value;
    scenario::WaveLengthKey key;
    const char* name;
  };
  const LengthFlag lengthFlags[] = {
      {&options.waveLength, scenario::WaveLengthKey::Wavelength, "--wave-length"},
      {&options.waveLengthRatio, scenario::WaveLengthKey::LambdaOverL, "--wave-length-ratio"},
      {&options.waveOmega, scenario::WaveLengthKey::Omega, "--wave-omega"}};
  for (const auto& flag : lengthFlags) {
    if (flag.value->has_value()) {
      if (!(**flag.value > 0.0) || !std::isfinite(**flag.value)) {
        std::ostringstream message;
        message << flag.name << " must be > 0, got " << **flag.value;
        throw InputError(message.str());
      }
      waves.lengthKey = flag.key;
      waves.lengthValue = **flag.value;
      waves.calm = false;
    }
  }
  overrideWith(waves.directionDeg, options.waveHeading);
  overrideWith(couplingFields.mode, options.coupling);
  overrideWith(couplingFields.driftTable, options.driftTable);
  couplingFields.waveProblem = couplingFields.waveProblem.overriddenBy(waveProblemFlags(options));
  couplingFields.table = couplingFields.table.overriddenBy(onDemandTableFlags(options));
  const bool waveGiven = waves.amplitudeM.has_value() || waves.lengthKey.has_value();
  if (waves.calm || !waveGiven) {
    for (const auto& [given, flag] : {std::pair{options.waveHeading.has_value(), "--wave-heading"},
                                      {options.coupling.has_value(), "--coupling"},
                                      {options.driftTable.has_value(), "--drift-table"}}) {
      if (given) {
        throw InputError(std::string(flag) +
                         " applies to a run in waves: give --wave-amplitude A and a wave "
                         "length (--wave-length, --wave-length-ratio or --wave-omega)" +
                         (waves.calm ? " (the scenario says \"calm\": true)" : ""));
      }
    }
    if (!options.directFlagsGiven.empty())
      throw InputError(options.directFlagsGiven.front() + " applies to --coupling direct in waves");
    if (!options.numericsFlagsGiven.empty())
      throw InputError(
          options.numericsFlagsGiven.front() +
          " applies to a run in waves (--coupling direct, or table coupling with the drift table "
          "made on demand)");
    if (!options.onDemandFlagsGiven.empty())
      throw InputError(options.onDemandFlagsGiven.front() +
                       " applies to a run in waves (table coupling with the drift table made on demand)");
    return std::nullopt;
  }
  WaveRun run;
  run.wave = *scenario::makeScenarioWave(waves, ship);  // a wave is given (checked above)
  if (const auto text = coupling::linearRangeWarning(run.wave)) {
    warn(warnings, *text);
  }
  run.mode = couplingFields.mode.value_or("table");
  if (run.mode == "direct") {
    prepareDirectCoupling(options, ship, approachSpeed, couplingFields, run, warnings);
    return run;
  }
  if (!options.directFlagsGiven.empty())
    throw InputError(options.directFlagsGiven.front() + " applies to --coupling direct only");
  if (couplingFields.driftTable) {
    for (const auto* given : {&options.numericsFlagsGiven, &options.onDemandFlagsGiven})
      if (!given->empty())
        throw InputError(given->front() +
                         " applies to --coupling direct and to the drift table made on demand (--coupling "
                         "table without --drift-table); the table file given has its own numerics");
    if (!couplingFields.waveProblem.empty() || !couplingFields.table.empty())
      throw InputError(scenarioOrigin(options) +
                       "coupling.wave_problem and coupling.table apply to the drift table made on demand; "
                       "--drift-table gives a table file with its own numerics");
  } else if (run.wave.amplitude == 0.0) {
    return run;  // zero amplitude: exactly the calm-water maneuver, no table to make
  } else {
    couplingFields.driftTable =
        onDemandDriftTable(options, ship, approachSpeed, run.wave, couplingFields, run, warnings).string();
  }
  // The table-coupled loads as the GUI builds them (core/scenario/wave_loads.hpp).
  scenario::TableWaveLoadModel table = scenario::makeTableWaveLoads(
      run.wave, couplingFields, ship, [&warnings](const std::string& text) { warn(warnings, text); });
  run.driftTable = table.driftTable;
  run.loads = std::move(table.loads);
  return run;
}

/// The load refits of a direct-coupled run: time, encounter frequency, relative heading, loads, the
/// first-order heave, roll and pitch amplitudes over the fitted period and the drift's sharp-edge share.
void writeDirectCouplingCsv(const coupling::DirectWaveLoads& direct, const std::filesystem::path& path) {
  std::ostringstream text;
  text << std::setprecision(10)
       << "time_s,omega_e_rad_s,chi_deg,X_W_N,Y_W_N,N_W_Nm,heave_amplitude_m,roll_amplitude_deg,"
          "pitch_amplitude_deg,sharp_edge_share\n";
  for (const coupling::DirectCouplingRecord& entry : direct.records()) {
    text << entry.time << ',' << entry.encounterFrequency << ',' << radiansToDegrees(entry.relativeHeading)
         << ',' << entry.loads.X << ',' << entry.loads.Y << ',' << entry.loads.N << ','
         << entry.heaveAmplitude << ',' << radiansToDegrees(entry.rollAmplitude) << ','
         << radiansToDegrees(entry.pitchAmplitude) << ',' << entry.sharpEdgeShare << '\n';
  }
  const std::string contents = text.str();
  writeFileAtomically(path, [&contents](std::ostream& out) { out << contents; });
}

nlohmann::json wavesJson(const WaveRun& run, double lpp) {
  const auto& w = run.wave;
  return {{"amplitude_m", w.amplitude},
          {"wave_length_m", w.waveLength},
          {"wave_length_over_lpp", w.waveLength / lpp},
          {"omega_rad_s", w.omega},
          {"period_s", 2.0 * kPi / w.omega},
          {"wave_number_rad_m", w.waveNumber},
          {"heading_deg", radiansToDegrees(w.direction)},
          {"steepness_H_over_lambda", coupling::steepness(w)},
          {"wave_slope_k_zeta_a", w.waveNumber * w.amplitude},
          {"beyond_linear_range", coupling::linearRangeWarning(w).has_value()}};
}

nlohmann::json couplingJson(const WaveRun& run) {
  if (run.mode == "direct" && !run.direct)
    return {{"mode", run.mode}, {"note", "zero wave amplitude: the calm-water maneuver"}};
  if (run.direct) {
    const coupling::DirectWaveLoads& direct = *run.direct;
    return {{"mode", run.mode},
            {"hull", run.directHull},
            {"hull_panels", direct.hullPanels()},
            {"free_surface_panels", direct.freeSurfacePanels()},
            {"time_step_s", direct.timeStep()},
            {"steps", direct.steps()},
            {"seconds_per_step", direct.secondsPerStep()},
            {"warm_up_periods", run.warmUpPeriods},
            {"load_updates", direct.records().size()},
            {"max_sharp_edge_share", coupling::largestSharpEdgeShare(direct.records())}};
  }
  if (!run.loads)
    return {{"mode", run.mode}, {"note", "zero wave amplitude: the calm-water maneuver"}};
  const auto& table = run.loads->table();
  return {{"mode", run.mode},
          {"drift_table", run.driftTable.string()},
          {"drift_table_made_on_demand", run.tableOnDemand},
          {"drift_table_rows", run.tableOnDemand ? nlohmann::json(run.tableRows) : nlohmann::json(nullptr)},
          {"drift_table_rows_computed", run.tableRowsComputed},
          {"table_hull", table.metadata().hull},
          {"heading_interpolation", table.mirrorFilled() ? "periodic linear, 0-180 deg mirror-filled"
                                                         : "periodic linear over 0-360 deg"},
          {"out_of_range", "clamped to the table's range with a one-time warning"},
          {"clamp_warnings", run.loads->warnings()}};
}

nlohmann::json driftJson(const std::vector<coupling::LoopDrift>& loops, const std::optional<WaveRun>& run,
                         double lpp) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& loop : loops) {
    list.push_back({{"start_time_s", loop.startTime},
                    {"end_time_s", loop.endTime},
                    {"heading_change_at_start_deg", radiansToDegrees(loop.headingChange)},
                    {"distance_m", loop.distance},
                    {"distance_L", loop.distance / lpp},
                    {"direction_deg", run ? nlohmann::json(radiansToDegrees(
                                                coupling::driftDirectionFromWaves(loop, run->wave)))
                                          : nlohmann::json(nullptr)},
                    {"earth_direction_deg", radiansToDegrees(loop.earthDirection)}});
  }
  return list;
}

void printHuman(const maneuvering::ManeuverResult& result, const std::optional<WaveRun>& run,
                const std::vector<coupling::LoopDrift>& loops) {
  const auto& i = result.indices;
  auto line = [](const char* name, const std::optional<double>& value, double factor, const char* unit) {
    std::cout << "  " << std::left << std::setw(26) << name;
    if (value) {
      std::cout << std::setprecision(6) << *value * factor << ' ' << unit << '\n';
    } else {
      std::cout << "not reached\n";
    }
  };
  std::cout << result.shipName << ": " << result.description << "\n  approach speed            "
            << result.approachSpeed << " m/s, propeller " << result.propellerRps << " 1/s"
            << (result.rpsSelfPropulsion ? " (self-propulsion point)" : "") << ", Lpp " << result.lpp
            << " m\n  ship data                 " << result.shipStatus << '\n';
  if (run) {
    const auto& w = run->wave;
    std::cout << "  waves                     zeta_a " << w.amplitude << " m, lambda " << w.waveLength
              << " m (lambda/L " << w.waveLength / result.lpp << "), omega " << w.omega << " rad/s, heading "
              << radiansToDegrees(w.direction) << " deg; " << run->mode << " coupling ("
              << (run->direct ? "hull " + run->directHull + ", " + std::to_string(run->direct->hullPanels()) +
                                    " hull + " + std::to_string(run->direct->freeSurfacePanels()) +
                                    " free-surface panels, " + std::to_string(run->direct->steps()) + " steps"
                              : run->driftTable.string())
              << ")\n";
  } else {
    std::cout << "  waves                     none (calm water)\n";
  }
  if (result.maneuverKind == "zigzag") {
    line("1st overshoot", i.firstOvershoot, 180.0 / kPi, "deg");
    line("2nd overshoot", i.secondOvershoot, 180.0 / kPi, "deg");
    std::cout << "  rudder reversals at       ";
    for (double t : i.rudderReversalTimes) {
      std::cout << t << " s  ";
    }
    std::cout << '\n';
  } else {
    const double perL = 1.0 / result.lpp;
    line("advance", i.advance, 1.0, "m");
    line("advance / Lpp", i.advance, perL, "");
    line("transfer", i.transfer, 1.0, "m");
    line("tactical diameter", i.tacticalDiameter, 1.0, "m");
    line("tactical diameter / Lpp", i.tacticalDiameter, perL, "");
    line("steady turning diameter", i.steadyTurningDiameter, 1.0, "m");
    line("steady speed ratio", i.steadySpeedRatio, 1.0, "");
    for (std::size_t k = 0; k < loops.size(); ++k) {
      const auto& loop = loops[k];
      std::cout << "  drift in loop " << k + 1 << "           " << std::setprecision(4)
                << loop.distance / result.lpp << " L towards ";
      if (run) {
        std::cout << radiansToDegrees(coupling::driftDirectionFromWaves(loop, run->wave))
                  << " deg from the wave direction";
      } else {
        std::cout << radiansToDegrees(loop.earthDirection) << " deg from the initial heading";
      }
      std::cout << " (t " << loop.startTime << "-" << loop.endTime << " s)\n" << std::setprecision(6);
    }
  }
}

#ifdef HELMWAVE_HAVE_RENDER
/// The ship's own hull (its ship file's "seakeeping" link, closed hull at the ship's draught, body frame)
/// for wavefield.png, or nothing (with a warning saying why the figure is not written).
std::optional<mesh::PanelMesh> figureHull(const maneuvering::MmgShip& ship,
                                          std::vector<std::string>& warnings,
                                          const std::string& figure = "wavefield.png") {
  if (!ship.seakeeping || ship.seakeeping->hull.empty()) {
    warn(warnings, "warning: " + figure + " not written: ship '" + ship.name +
                       "' links no hull mesh (no \"seakeeping\" section in its ship file)");
    return std::nullopt;
  }
  try {
    io::HullLoadOptions hullOptions;
    if (ship.draft > 0.0) {
      hullOptions.draft = ship.draft;
    }
    io::LoadedHull hull = io::loadHull(ship.seakeeping->hull, hullOptions);
    return hull.closedHull.empty() ? hull.wetted.mesh : hull.closedHull;
  } catch (const Error& error) {
    warn(warnings,
         "warning: " + figure + " not written: hull '" + ship.seakeeping->hull + "': " + error.what());
    return std::nullopt;
  }
}
#endif

void runManeuver(const ManeuverOptions& options) {
  scenario::Scenario input;
  if (!options.scenarioFile.empty()) {
    input = scenario::loadScenario(options.scenarioFile);
  }
  // Flags override the scenario file.
  if (options.ship) {
    input.ship = *options.ship;
  }
  if (options.maneuver) {
    input.maneuver = *options.maneuver;
  }
  if (options.rudderDeg) {
    input.rudderDeg = *options.rudderDeg;
  }
  if (options.zigzag) {
    input.zigzagDeg = scenario::parseZigZag(*options.zigzag, "--zigzag");
  }
  if (options.side) {
    input.side = *options.side;
  }
  if (options.speed) {
    input.speed = *options.speed;
    input.froude.reset();
  }
  if (options.froude) {
    input.froude = *options.froude;
    input.speed.reset();
  }
  if (options.rps) {
    if (*options.rps == "auto") {
      input.rps.reset();
    } else {
      try {
        std::size_t used = 0;
        const double value = std::stod(*options.rps, &used);
        if (used != options.rps->size()) {
          throw std::invalid_argument(*options.rps);
        }
        input.rps = value;
      } catch (const std::logic_error&) {
        throw InputError("--rps '" + *options.rps + "' must be a number [1/s] or 'auto'");
      }
    }
  }
  if (options.rudderRate) {
    input.rudderRateDegS = *options.rudderRate;
  }
  if (options.duration) {
    input.durationS = *options.duration;
  }
  if (options.timeStep) {
    input.timeStepS = *options.timeStep;
  }
  if (options.schedule) {
    input.scheduleFile = *options.schedule;
  }
  if (options.out) {
    input.outputDirectory = *options.out;
  }
#ifndef HELMWAVE_HAVE_RENDER
  if (options.figures) {
    throw InputError(
        "--figures: this helmwave-cli was built without the render library "
        "(configure with -DHELMWAVE_BUILD_RENDER=ON); use --out DIR for the CSV and JSON");
  }
#endif
  if (input.maneuver.value_or("") == "zigzag" && !input.zigzagDeg) {
    throw InputError("--maneuver zigzag needs --zigzag A/B (e.g. --zigzag 10/10)");
  }

  scenario::ResolvedManeuver resolved = scenario::resolveManeuver(input);
  std::vector<std::string> warnings;
  std::optional<WaveRun> run =
      prepareWaves(options, input, resolved.ship, resolved.settings.approachSpeed, warnings);
  if (run && run->direct) {
    printDirectCouplingProjection(*run->direct, resolved);
    resolved.settings.externalLoads = coupling::externalLoadFunction(*run->direct);
    resolved.settings.onAcceptedStep = coupling::acceptedStepFunction(*run->direct);
  } else if (run && run->loads) {
    resolved.settings.externalLoads = coupling::externalLoadFunction(*run->loads);
  }
  ManeuverFrames frames(options.frames, options.figures.has_value(), resolved.ship.lpp,
                        resolved.settings.approachSpeed, run ? run->direct.get() : nullptr);
  frames.attach(resolved.settings);
  if (resolved.ship.status.rfind("verified", 0) != 0) {
    warn(warnings, "warning: ship '" + resolved.ship.name + "': " + resolved.ship.status);
  }
  const maneuvering::MmgModel model(resolved.ship);
  TerminalProgress progress;
  maneuvering::ManeuverResult result = maneuvering::simulateManeuver(model, resolved.settings, &progress);
  if (run) {
    coupling::fillWaveColumns(run->wave, result.series);
  }
  const std::vector<coupling::LoopDrift> loops = coupling::driftPerLoop(result.series);
  if (run && run->direct) {
    const auto& records = run->direct->records();
    const std::size_t flagged = coupling::recordsWithSharpEdgeShare(records);
    if (flagged > 0)
      warn(warnings, "warning: " + drift::sharpEdgeCountWarning(flagged, records.size(),
                                                                "load updates of the direct coupling"));
  }

#ifdef HELMWAVE_HAVE_RENDER
  // The figures' inputs before the summary, so that their warnings are in it.
  render::ManeuverFigureOptions figureOptions;
  maneuvering::ManeuverResult calmWater;
  if (options.figures && run) {
    // In waves: the calm-water run of the same maneuver under the track (cheap: the MMG model alone), the
    // wave direction, the wave-load figure and the incident wave around the ship.
    figureOptions.waveDirection = run->wave.direction;
    figureOptions.waveAmplitude = run->wave.amplitude;
    maneuvering::ManeuverSettings calmSettings = resolved.settings;
    calmSettings.externalLoads = nullptr;
    calmSettings.onAcceptedStep = nullptr;  // the direct coupling's wave problem has run with the maneuver
    calmWater = maneuvering::simulateManeuver(model, calmSettings, nullptr);
    figureOptions.calmWater = &calmWater;
    figureOptions.wave =
        render::IncidentWave{run->wave.amplitude, run->wave.waveNumber, run->wave.omega, run->wave.direction};
    figureOptions.hull = figureHull(resolved.ship, warnings);
    frames.addTo(figureOptions, result);
  }
  if (frames.requested() && !figureOptions.hull)
    figureOptions.hull = figureHull(resolved.ship, warnings, "--frames");
#endif
  nlohmann::json summary = maneuvering::maneuverSummaryJson(result);
  summary["waves"] = run ? wavesJson(*run, result.lpp) : nlohmann::json(nullptr);
  summary["coupling"] = run ? couplingJson(*run) : nlohmann::json(nullptr);
  summary["drift_per_loop"] = driftJson(loops, run, result.lpp);
  summary["warnings"] = warnings;
  if (input.outputDirectory) {
    maneuvering::writeManeuverOutputs(result, *input.outputDirectory, summary);
    if (run && run->direct)
      writeDirectCouplingCsv(*run->direct, *input.outputDirectory / "direct_coupling.csv");
  }
#ifdef HELMWAVE_HAVE_RENDER
  if (options.figures) {
    render::writeManeuverFigures(result, *options.figures, figureOptions);
  }
  frames.write(result, run ? &run->wave : nullptr, figureOptions.hull, &progress);
#endif
  if (options.json) {
    if (input.outputDirectory) {
      summary["out_dir"] = input.outputDirectory->string();
    }
    printJson(summary);
  } else {
    printHuman(result, run, loops);
    if (input.outputDirectory) {
      std::cout << "  written: " << (*input.outputDirectory / "maneuver_timeseries.csv").string() << ", "
                << (*input.outputDirectory / "maneuver_summary.json").string() << '\n';
    }
  }
}

void registerManeuverCommand(CLI::App& application) {
  auto options = std::make_shared<ManeuverOptions>();
  CLI::App* command = application.add_subcommand(
      "maneuver",
      "MMG maneuver (turning, zig-zag or rudder schedule) in calm water or in a regular wave whose mean "
      "loads come from a drift table or from the time-domain panel method run inside the maneuver "
      "(--coupling direct; docs/coupling.md)");
  command->add_option("scenario", options->scenarioFile, "scenario JSON file (docs/scenario-format.md)");
  command->add_option("--ship", options->ship, "built-in ship (kvlcc2_l7, kvlcc2, s175) or ship file .json");
  command->add_option("--maneuver", options->maneuver, "turning | zigzag | schedule")
      ->check(CLI::IsMember({"turning", "zigzag", "schedule"}));
  command->add_option("--rudder", options->rudderDeg,
                      "turning rudder angle [deg] (default: the ship's limit)");
  command->add_option("--zigzag", options->zigzag, "zig-zag A/B [deg], e.g. 10/10");
  command->add_option("--side", options->side, "starboard | port (turning side, first zig-zag rudder)")
      ->check(CLI::IsMember({"starboard", "port"}));
  auto* speed = command->add_option("--speed", options->speed, "approach speed [m/s]");
  auto* froude = command->add_option("--froude", options->froude, "approach Froude number");
  speed->excludes(froude);
  command->add_option("--rps", options->rps, "propeller revolutions [1/s] or 'auto' (self-propulsion point)");
  command->add_option("--rudder-rate", options->rudderRate, "steering rate [deg/s] (default: ship file)");
  command->add_option("--duration", options->duration, "simulated time [s] (default: maneuver end)");
  command->add_option("--time-step", options->timeStep, "RK4 step [s] (default: 0.02 Lpp/U0)");
  command->add_option("--schedule", options->schedule,
                      "rudder schedule CSV (time_s,angle_deg) for --maneuver schedule");
  command->add_option("--out", options->out,
                      "write maneuver_timeseries.csv and maneuver_summary.json to DIR");
  command->add_option("--figures", options->figures,
                      "render trajectory.png and timeseries.png to DIR; in waves also waveloads.png and "
                      "wavefield.png (with --coupling direct the total wave, incident plus disturbance), "
                      "and the calm-water track in trajectory.png");
  addFrameFlags(*command, options->frames);
  command->add_option(
      "--wave-amplitude", options->waveAmplitude,
      "regular wave amplitude zeta_a [m] (>= 0; 0 gives the calm-water maneuver); refused "
      "above the breaking steepness H/lambda 1/7, warned beyond the linear range k zeta_a 0.1");
  auto* length = command->add_option("--wave-length", options->waveLength, "wave length lambda [m]");
  auto* ratio = command->add_option("--wave-length-ratio", options->waveLengthRatio,
                                    "wave length as lambda/L (L = Lpp of the ship)");
  auto* omega =
      command->add_option("--wave-omega", options->waveOmega, "wave frequency omega [rad/s] (deep water)");
  length->excludes(ratio)->excludes(omega);
  ratio->excludes(omega);
  command->add_option(
      "--wave-heading", options->waveHeading,
      "direction the wave travels towards, earth frame, relative to the initial heading [deg]: "
      "180 = head seas at the start, 90 = waves from starboard at the start (default 180)");
  command
      ->add_option("--coupling", options->coupling,
                   "how the wave loads enter: table (interpolated from --drift-table; default) | direct "
                   "(the time-domain panel method runs inside the maneuver; docs/coupling.md)")
      ->check(CLI::IsMember({"table", "direct"}));
  struct DirectFlag {
    CLI::Option* option;
    const char* name;
  };
  const DirectFlag directFlags[] = {
      {command->add_option("--panels", options->panels,
                           "wave problem (direct coupling, table made on demand): target wetted panels of "
                           "the ship's seakeeping hull"),
       "--panels"},
      {command->add_option("--fs-panels-per-wavelength", options->numerics.grid.panelsPerWavelength,
                           "wave problem (direct coupling, table made on demand): free-surface panels per "
                           "resolved wave length (default automatic: 8 in the moving frame)"),
       "--fs-panels-per-wavelength"},
      {command->add_option("--fs-domain", options->numerics.grid.domainWavelengths,
                           "wave problem (direct coupling, table made on demand): free-surface domain radius "
                           "[radiated wave lengths] (default automatic: 2)"),
       "--fs-domain"},
      {command->add_option("--fs-beach", options->numerics.grid.beachWavelengths,
                           "wave problem (direct coupling, table made on demand): damping beach width "
                           "[radiated wave lengths] (default automatic: 1)"),
       "--fs-beach"},
      {command->add_option("--steps-per-period", options->numerics.stepsPerPeriod,
                           "wave problem (direct coupling, table made on demand): time steps per initial "
                           "encounter period (0 = automatic)"),
       "--steps-per-period"},
      {command->add_option("--warm-up-periods", options->warmUpPeriods,
                           "--coupling direct: encounter periods on the approach course before t = 0"),
       "--warm-up-periods"},
      {command
           ->add_option(
               "--wave-problem-state", options->waveProblemState,
               "--coupling direct: straight-course (the default: only the speed and the relative "
               "heading, as the drift table made on demand) | full (u, v, r in the wave problem: the "
               "drift loads of a drifting, turning ship, not yet converged with the hull mesh, "
               "docs/coupling.md)")
           ->check(CLI::IsMember({"full", "straight-course"})),
       "--wave-problem-state"}};
  for (const DirectFlag& flag : directFlags)
    flag.option->capture_default_str();
  const DirectFlag onDemandFlags[] = {
      {command->add_option("--table-speeds", options->tableSpeeds,
                           "drift table made on demand: ship speeds U [m/s], LIST or START:STOP:STEP "
                           "(default 0.25, 0.5, 0.75 and 1 times the approach speed)"),
       "--table-speeds"},
      {command
           ->add_option("--table-headings", options->tableHeadings,
                        "drift table made on demand: relative wave headings [deg] over 0-180 (mirrored)")
           ->capture_default_str(),
       "--table-headings"},
      {command
           ->add_option("--table-slow-state", options->tableSlowState,
                        "drift table made on demand: straight (speed x heading) | maneuvering (also drift "
                        "angle -15, 0, 15 deg and yaw rate -r1, 0, r1 with r1 = 0.35 U0/L: 9 times the rows)")
           ->check(CLI::IsMember({"straight", "maneuvering"}))
           ->capture_default_str(),
       "--table-slow-state"},
      {command->add_option("--cache-dir", options->cacheDir,
                           "drift table made on demand: cache directory (default $HELMWAVE_CACHE_DIR/"
                           "drift-tables, else $XDG_CACHE_HOME/helmwave/drift-tables, else "
                           "~/.cache/helmwave/drift-tables)"),
       "--cache-dir"}};
  command->add_option(
      "--drift-table", options->driftTable,
      "drift table CSV (C_XW, C_YW, C_NW over speed, heading, wave length...; docs/coupling.md); without "
      "it, table coupling makes the table on demand from the ship file's seakeeping hull with the "
      "wave-problem "
      "numerics below and caches it by its inputs (a second run reads it at once)");
  command->add_flag("--json", options->json, "print the summary as one JSON object (SI units)");
  command->callback([options, directFlags, onDemandFlags]() {
    for (const DirectFlag& flag : directFlags) {
      if (flag.option->count() == 0)
        continue;
      const std::string name = flag.name;
      const bool directOnly = name == "--warm-up-periods" || name == "--wave-problem-state";
      (directOnly ? options->directFlagsGiven : options->numericsFlagsGiven).push_back(name);
    }
    for (const DirectFlag& flag : onDemandFlags)
      if (flag.option->count() > 0)
        options->onDemandFlagsGiven.push_back(flag.name);
    runManeuver(*options);
  });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(maneuver, registerManeuverCommand);

}  // namespace helmwave::cli
