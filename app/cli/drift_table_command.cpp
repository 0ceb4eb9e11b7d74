/// helmwave-cli drift-table: mean second-order wave loads C_XW, C_YW, C_NW over speed, relative heading and
/// wave length (docs/drift.md, docs/coupling.md), one time-domain wave run per row, written as a drift table
/// that `maneuver --drift-table` reads.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "app/cli/seakeeping_body.hpp"
#include "app/cli/time_domain_cli.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/coupling/drift_table.hpp"
#include "core/coupling/drift_table_builder.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/waves/dispersion.hpp"

namespace helmwave::cli {
namespace {

struct DriftTableOptions {
  HullOptions hull;
  std::string speeds;
  std::string froudes;
  std::string headings = "0:180:30";
  std::string waveLengths;
  std::string waveLengthRatios;
  double amplitude = 0.0;
  /// Drift angles beta = atan2(-v, u) [deg] and yaw rates r [rad/s] of the slow state (0: straight course).
  std::string driftAngles = "0";
  std::string yawRates = "0";
  /// Maneuvering tables: heave, roll, pitch free (surge, sway, yaw are the maneuvering model's), roll damped
  /// at 5 % of critical (potential flow alone leaves the roll resonance undamped).
  FloatingBodyOptions body{"heave,roll,pitch", "", 0.05};
  double rho = kSeaWaterDensity;
  /// The solver's defaults with the drift-table ramp (coupling::kDriftTableRampPeriods).
  seakeeping::TimeDomainOptions numerics = [] {
    seakeeping::TimeDomainOptions defaults = timeDomainCliDefaults();
    defaults.rampPeriods = coupling::kDriftTableRampPeriods;
    return defaults;
  }();
  std::string out;
  bool resume = false;
  bool noMirror = false;
  bool separateRuns = false;
};

void runDriftTableCommand(const DriftTableOptions& options) {
  requirePositiveDensity(options.rho);
  if (options.speeds.empty() == options.froudes.empty())
    throw InputError("give exactly one of --speeds LIST or --froude LIST");
  if (options.waveLengths.empty() == options.waveLengthRatios.empty())
    throw InputError("give exactly one of --wave-lengths LIST or --wave-length-ratios LIST");
  if (!(options.amplitude > 0.0))
    throw InputError("--amplitude must be a positive wave amplitude in m");
  const std::filesystem::path out(options.out);
  if (std::filesystem::exists(out) && !options.resume)
    throw FileError("--out: " + out.string() + " exists; give --resume to continue it, or remove it");

  const io::LoadedHull hull = options.hull.load();
  const double length = hull.length > 0.0 ? hull.length : 1.0;
  const double beam = hull.beam > 0.0 ? hull.beam : length;
  const seakeeping::SeakeepingBody body = makeFloatingBody(hull, options.hull, options.body, options.rho);
  const seakeeping::MotionModes modes = parseModes(options.body.dofs);

  std::vector<double> speeds = parseNumberList(options.speeds.empty() ? options.froudes : options.speeds,
                                               options.speeds.empty() ? "--froude" : "--speeds");
  if (!options.froudes.empty())
    for (double& speed : speeds)
      speed *= std::sqrt(kGravity * length);
  const std::vector<double> headings = parseNumberList(options.headings, "--headings");
  std::vector<double> lengths =
      parseNumberList(options.waveLengths.empty() ? options.waveLengthRatios : options.waveLengths,
                      options.waveLengths.empty() ? "--wave-length-ratios" : "--wave-lengths");
  if (!options.waveLengthRatios.empty())
    for (double& value : lengths)
      value *= length;
  for (double value : lengths)
    if (!(value > 0.0))
      throw InputError("the wave lengths must be positive");

  const std::vector<double> driftAngles = parseNumberList(options.driftAngles, "--drift-angles");
  const std::vector<double> yawRates = parseNumberList(options.yawRates, "--yaw-rates");
  for (const double beta : driftAngles)
    if (std::abs(beta) >= 90.0)
      throw InputError("--drift-angles: |beta| must be below 90 deg");
  coupling::DriftTableGrid grid;
  grid.speeds = speeds;
  grid.headingsDeg = headings;
  grid.waveLengths = lengths;
  grid.driftAnglesDeg = driftAngles;
  grid.yawRates = yawRates;
  const bool maneuvering = grid.maneuvering();
  if (maneuvering)
    std::cerr << "helmwave-cli: warning: --drift-angles/--yaw-rates: "
              << coupling::kManeuveringDriftLoadsWarning << "\n";
  coupling::DriftTableRunSettings settings;
  settings.modes = modes;
  settings.numerics = options.numerics;
  settings.numerics.rho = options.rho;
  settings.amplitude = options.amplitude;
  settings.length = length;
  settings.beam = beam;
  settings.mirrorHeadings = !options.noMirror;
  settings.shareSetUps = !options.separateRuns;
  if (std::find(speeds.begin(), speeds.end(), 0.0) != speeds.end()) {
    seakeeping::TimeDomainOptions atRest = settings.numerics;
    atRest.speed = 0.0;
    warnIfShortBeachAtRest(atRest);
  }
  coupling::DriftTable table;
  if (options.resume && std::filesystem::exists(out)) {
    table = coupling::readDriftTable(out);
    if (std::abs(table.metadata.length - length) > 1e-6 * length ||
        std::abs(table.metadata.beam - beam) > 1e-6 * beam || table.metadata.density != options.rho) {
      throw InputError("--resume: " + out.string() + " was made for another hull (L, B) or density");
    }
    std::cerr << "drift-table: resuming " << out.string() << " with " << table.rows.size()
              << " rows already computed\n";
  } else {
    table =
        coupling::emptyDriftTable(options.hull.spec, body, settings, maneuvering, "helmwave-cli drift-table");
  }

  std::unique_ptr<TerminalProgress> progress;
  coupling::DriftTableFillEvents events;
  events.rowStarting = [&](const coupling::DriftTableRowRequest& row, std::size_t position,
                           std::size_t total) {
    std::cerr << "drift-table: row " << position << "/" << total << ": U " << row.speed << " m/s, heading "
              << row.headingDeg << " deg, wave length " << row.waveLength << " m";
    if (maneuvering)
      std::cerr << ", drift angle " << row.driftAngleDeg << " deg, yaw rate " << row.yawRate << " rad/s";
    std::cerr << "\n";
  };
  events.rowsSharingSetUp = [](std::size_t rows) {
    std::cerr << "drift-table: the next " << rows
              << " rows share one set-up and are computed together (one multi-right-hand-side solve per "
                 "step; --separate-runs gives each its own)\n";
  };
  events.rowsComputed = [](const seakeeping::DiscretisationReport& run, std::size_t rows) {
    const double surfacePanels = static_cast<double>(run.freeSurfacePanels);
    std::ostringstream line;
    line << std::setprecision(3) << "drift-table:   " << run.hullPanels << " hull + " << run.freeSurfacePanels
         << " free-surface panels, set-up " << run.setupSeconds << " s"
         << (rows > 1 ? " for " + std::to_string(rows) + " rows" : std::string()) << ", " << run.steps
         << " steps, " << 1e3 * run.stepSeconds << " ms a step" << (rows > 1 ? " per row" : "")
         << " (its product's 2 F^2 flops at "
         << 2.0 * surfacePanels * surfacePanels / std::max(run.stepSeconds, 1e-12) / 1e9 << " GFLOP/s)\n";
    std::cerr << line.str();
  };
  events.rowMirrored = [&](const coupling::DriftTableRowRequest& row,
                           const coupling::DriftTableRowRequest& mirror, std::size_t position,
                           std::size_t total) {
    std::cerr << "drift-table: row " << position << "/" << total << ": heading " << row.headingDeg << " deg, "
              << (mirror.headingDeg == 0.0 && row.headingDeg != 0.0 ? "the same heading as "
                                                                    : "the mirror image of ")
              << "heading " << mirror.headingDeg << " deg (--no-mirror computes it)\n";
  };
  events.rowProgress = [&]() -> ProgressSink* {
    progress = std::make_unique<TerminalProgress>();
    return progress.get();
  };
  events.rowAdded = [&](const coupling::DriftTable& current, const coupling::DriftTableRow& row) {
    progress.reset();
    warnIfUnsettled(row.settled, settings.numerics.periods, "the wave response");
    coupling::writeDriftTable(current, out);  // after every row: an interrupted sweep keeps what it finished
    std::ostringstream line;
    line << std::setprecision(5) << "drift-table:   C_XW " << row.cxw << ", C_YW " << row.cyw << ", C_NW "
         << row.cnw << (row.settled ? "" : " (not settled)") << "\n";
    std::cerr << line.str();
  };
  coupling::fillDriftTable(table, body, settings, grid, events);
  if (const std::size_t sharp = coupling::rowsWithSharpEdgeShare(table); sharp > 0)
    std::cerr << "helmwave-cli: warning: " << drift::sharpEdgeCountWarning(sharp, table.rows.size(), "rows")
              << "\n";
  std::cout << "drift table " << out.string() << ": " << table.rows.size() << " rows\n";
}

void registerDriftTableCommand(CLI::App& application) {
  auto options = std::make_shared<DriftTableOptions>();
  CLI::App* command = application.add_subcommand(
      "drift-table",
      "Mean second-order wave loads over speed, relative wave heading and wave length (one time-domain wave "
      "run per row, near field; docs/drift.md), written as the drift table `maneuver --drift-table` reads "
      "(docs/coupling.md). The file is rewritten after every row, so an interrupted sweep keeps the finished "
      "rows; --resume continues it. Headings over 0-180 only are mirrored by the reader.");
  HullOptionChoice hullChoice;
  hullChoice.kgUse = " (default: on the waterline)";
  addHullOptions(command, options->hull, hullChoice);
  auto* speeds =
      command->add_option("--speeds", options->speeds, "ship speeds U [m/s]: LIST or START:STOP:STEP");
  auto* froudes = command->add_option("--froude", options->froudes,
                                      "Froude numbers U / sqrt(g L): LIST or START:STOP:STEP");
  speeds->excludes(froudes);
  command
      ->add_option("--headings", options->headings,
                   "relative wave headings [deg] (180 = head seas, 90 = waves from starboard): LIST or "
                   "START:STOP:STEP")
      ->capture_default_str();
  auto* lengths = command->add_option("--wave-lengths", options->waveLengths,
                                      "wave lengths [m]: LIST or START:STOP:STEP");
  auto* ratios = command->add_option("--wave-length-ratios", options->waveLengthRatios,
                                     "wave lengths as lambda / L: LIST or START:STOP:STEP");
  lengths->excludes(ratios);
  command->add_option("--amplitude", options->amplitude, "wave amplitude of the runs [m]")->required();
  command
      ->add_option("--drift-angles", options->driftAngles,
                   "drift angles beta = atan2(-v, u) of the slow state [deg] (v to port; a starboard turn "
                   "has beta < 0): LIST or START:STOP:STEP; symmetric about 0 for a 0-180 deg table")
      ->capture_default_str();
  command
      ->add_option("--yaw-rates", options->yawRates,
                   "yaw rates r of the slow state [rad/s] (counter-clockwise; a starboard turn has r < 0): "
                   "LIST or START:STOP:STEP; symmetric about 0 for a 0-180 deg table")
      ->capture_default_str();
  addFloatingBodyOptions(command, options->body);
  addWaterDensityOption(command, options->rho);
  addTimeDomainNumericsOptions(command, options->numerics, "simulated encounter periods per row");
  command->add_option("--out", options->out, "drift table CSV to write")->required();
  command->add_flag("--resume", options->resume, "continue an existing table: rows already in it are kept");
  command->add_flag(
      "--no-mirror", options->noMirror,
      "compute every heading; by default a row at a heading over 180 deg is the mirror image of "
      "the one at 360 - heading (drift angle and yaw rate reversed, C_YW and C_NW negated) when "
      "the hull and its loading are mirror-symmetric, which halves a 0-360 deg table");
  command->add_flag(
      "--separate-runs", options->separateRuns,
      "give every row its own set-up and solves; by default the rows that can share one (the same speed, "
      "wave length, drift angle and yaw rate, and the same encounter frequency: at zero speed every heading "
      "of a wave length) are computed together, with one assembly and factorisation and one "
      "multi-right-hand-side solve per time step for all of them (the same rows to the solve's rounding, "
      "faster)");
  command->callback([options]() { runDriftTableCommand(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(drift_table, registerDriftTableCommand);

}  // namespace helmwave::cli
