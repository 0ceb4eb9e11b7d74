/// helmwave-cli drift-table: mean second-order wave loads C_XW, C_YW, C_NW over speed, relative heading and
/// wave length (docs/drift.md, docs/coupling.md), one time-domain wave run per row, written as a drift table
/// that `maneuver --drift-table` reads.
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
  seakeeping::TimeDomainOptions numerics = timeDomainCliDefaults();
  std::string out;
  bool resume = false;
};

/// "a,b,c" or an inclusive range "start:stop:step"; every value finite.
std::vector<double> parseList(const std::string& text, const std::string& flag) {
  const auto fail = [&]() -> std::vector<double> {
    throw InputError(flag + ": expected a comma list of numbers or START:STOP:STEP, got '" + text + "'");
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    std::stringstream stream(text);
    std::string field;
    std::vector<double> parts;
    while (std::getline(stream, field, ':')) {
      const auto value = parseFiniteDouble(field);
      if (!value)
        return fail();
      parts.push_back(*value);
    }
    if (parts.size() != 3 || !(parts[2] > 0.0) || parts[1] < parts[0])
      return fail();
    const int count = static_cast<int>(std::floor((parts[1] - parts[0]) / parts[2] + 1e-9)) + 1;
    for (int i = 0; i < count; ++i)
      values.push_back(parts[0] + i * parts[2]);
    return values;
  }
  std::stringstream stream(text);
  std::string field;
  while (std::getline(stream, field, ',')) {
    const auto value = parseFiniteDouble(field);
    if (!value)
      return fail();
    values.push_back(*value);
  }
  if (values.empty())
    return fail();
  return values;
}

bool sameRow(const coupling::DriftTableRow& row, double speed, double heading, double waveLength,
             double driftAngle, double yawRate) {
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  return close(row.speed, speed) && close(row.headingDeg, heading) && close(row.waveLength, waveLength) &&
         close(row.driftAngleDeg, driftAngle) && std::abs(row.yawRate - yawRate) <= 1e-12;
}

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

  std::vector<double> speeds = parseList(options.speeds.empty() ? options.froudes : options.speeds,
                                         options.speeds.empty() ? "--froude" : "--speeds");
  if (!options.froudes.empty())
    for (double& speed : speeds)
      speed *= std::sqrt(kGravity * length);
  const std::vector<double> headings = parseList(options.headings, "--headings");
  std::vector<double> lengths =
      parseList(options.waveLengths.empty() ? options.waveLengthRatios : options.waveLengths,
                options.waveLengths.empty() ? "--wave-length-ratios" : "--wave-lengths");
  if (!options.waveLengthRatios.empty())
    for (double& value : lengths)
      value *= length;
  for (double value : lengths)
    if (!(value > 0.0))
      throw InputError("the wave lengths must be positive");

  const std::vector<double> driftAngles = parseList(options.driftAngles, "--drift-angles");
  const std::vector<double> yawRates = parseList(options.yawRates, "--yaw-rates");
  for (const double beta : driftAngles)
    if (std::abs(beta) >= 90.0)
      throw InputError("--drift-angles: |beta| must be below 90 deg");
  const bool maneuvering =
      driftAngles.size() > 1 || driftAngles.front() != 0.0 || yawRates.size() > 1 || yawRates.front() != 0.0;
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
    table.metadata.hull = options.hull.spec;
    table.metadata.length = length;
    table.metadata.beam = beam;
    table.metadata.density = options.rho;
    table.metadata.gravity = kGravity;
    table.metadata.other = {
        {"created_by", "helmwave-cli drift-table"},
        {"dofs", options.body.dofs},
        {"hull_panels", std::to_string(body.wetted.mesh.panelCount())},
        {"near_field", "Pinkster; forward speed: double body, not yet validated (docs/drift.md)"},
        {"yaw_moment_about", "midship on the waterline (x = 0, the MMG origin)"}};
    table.hasDriftAngle = maneuvering;
    table.hasYawRate = maneuvering;
    table.extraColumns = {"C_XW_waterline", "C_XW_velocity_squared", "C_XW_motion", "C_XW_rotation"};
  }

  const std::size_t total =
      speeds.size() * lengths.size() * headings.size() * driftAngles.size() * yawRates.size();
  std::size_t done = 0;
  for (const double speed : speeds) {
    for (const double waveLength : lengths) {
      for (const double driftAngle : driftAngles) {
        for (const double yawRate : yawRates) {
          for (const double heading : headings) {
            ++done;
            bool present = false;
            for (const auto& row : table.rows)
              present = present || sameRow(row, speed, heading, waveLength, driftAngle, yawRate);
            if (present)
              continue;
            // The slow state of the row: midship moves at U with the drift angle beta = atan2(-v, u).
            const double beta = degreesToRadians(driftAngle);
            const double u = speed * std::cos(beta);
            const double v = -speed * std::sin(beta);
            waves::RegularWaveParameters wave;
            wave.amplitude = options.amplitude;
            wave.omega = waves::frequencyFromWaveLength(waveLength);
            wave.heading = degreesToRadians(heading);
            wave.speed = u;
            wave.sway = v;
            seakeeping::TimeDomainOptions settings = options.numerics;
            settings.rho = options.rho;
            settings.speed = u;
            settings.sway = v;
            settings.yawRate = yawRate;
            std::cerr << "drift-table: row " << done << "/" << total << ": U " << speed << " m/s, heading "
                      << heading << " deg, wave length " << waveLength << " m";
            if (maneuvering)
              std::cerr << ", drift angle " << driftAngle << " deg, yaw rate " << yawRate << " rad/s";
            std::cerr << "\n";
            TerminalProgress progress;
            const seakeeping::WaveResult result = seakeeping::runWave(body, wave, modes, settings, &progress);
            warnIfUnsettled(result.settled, settings.periods, "the wave response");
            drift::MeanDriftOptions driftOptions;
            driftOptions.rho = options.rho;
            driftOptions.yawRate = yawRate;
            const drift::MeanDriftLoads loads = drift::computeMeanDrift(body, result, wave, driftOptions);
            const seakeeping::Vector6d totalLoads = loads.nearField.total();
            // The yaw moment about midship on the waterline, the MMG model's origin (the run's moments are
            // about the centre of gravity).
            const drift::DriftCoefficients c = drift::driftCoefficients(
                totalLoads(0), totalLoads(1), drift::yawMomentAboutOrigin(totalLoads, body.reference),
                options.rho, options.amplitude, beam, length);
            coupling::DriftTableRow row;
            row.speed = speed;
            row.headingDeg = heading;
            row.waveLength = waveLength;
            row.driftAngleDeg = driftAngle;
            row.yawRate = yawRate;
            row.omega = wave.omega;
            row.omegaE = result.omegaE;
            row.amplitude = options.amplitude;
            row.cxw = c.surge;
            row.cyw = c.sway;
            row.cnw = c.yaw;
            row.settled = result.settled;
            row.periodSpread = loads.periodSpread;
            const double forceScale =
                options.rho * kGravity * options.amplitude * options.amplitude * beam * beam / length;
            row.extras = {loads.nearField.waterline(0) / forceScale,
                          loads.nearField.velocitySquared(0) / forceScale,
                          loads.nearField.motion(0) / forceScale, loads.nearField.rotation(0) / forceScale};
            row.extras.resize(table.extraColumns.size(), 0.0);
            table.rows.push_back(row);
            coupling::writeDriftTable(table,
                                      out);  // after every row: an interrupted sweep keeps what it finished
            std::ostringstream line;
            line << std::setprecision(5) << "drift-table:   C_XW " << c.surge << ", C_YW " << c.sway
                 << ", C_NW " << c.yaw << (result.settled ? "" : " (not settled)") << "\n";
            std::cerr << line.str();
          }
        }
      }
    }
  }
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
  command->callback([options]() { runDriftTableCommand(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(drift_table, registerDriftTableCommand);

}  // namespace helmwave::cli
