/// helmwave-cli radiation: added mass and damping of one mode by forced oscillation in the time-domain
/// Rankine panel solver (docs/seakeeping.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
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
#include "app/cli/time_domain_cli.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/io/hull_loader.hpp"
#include "core/io/wamit_numeric.hpp"
#include "core/scenario/ship_wave_problem.hpp"
#include "core/seakeeping/frequency_response.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::cli {
namespace {

struct RadiationOptions {
  HullOptions hull;
  std::string dof = "heave";
  double omega = 0.0;
  std::string omegaRange;
  std::string outDirectory;
  std::string format = "csv";
  seakeeping::RadiationCurveOptions curve;
  /// Which numerical flags were given (the curve mode has its own free-surface defaults; --periods sets the
  /// record length exactly).
  GivenNumericFlags given;
  double speed = 0.0;
  double amplitude = 0.0;
  double rho = kSeaWaterDensity;
  seakeeping::TimeDomainOptions numerics = timeDomainCliDefaults();
  bool json = false;
};

seakeeping::SeakeepingBody radiationBody(const io::LoadedHull& hull, const RadiationOptions& options) {
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length > 0.0 ? hull.length : 1.0;
  // Rotations about the centre of gravity when --kg is given, else about the origin (midship, waterline).
  if (options.hull.kg) {
    body.reference = seakeeping::floatingCentreOfGravity(hull.wetted.mesh, *options.hull.kg,
                                                         scenario::floatingDraft(hull));
  }
  return body;
}

/// --omega-range: one broadband run per forced mode, curves over the band (docs/radiation-curves.md).
void runRadiationCurveCommand(const RadiationOptions& options) {
  seakeeping::RadiationCurveOptions band = options.curve;
  {
    const seakeeping::RadiationCurveOptions range = parseOmegaRange(options.omegaRange);
    band.omegaMin = range.omegaMin;
    band.omegaMax = range.omegaMax;
    band.count = range.count;
  }
  if (options.format != "csv" && options.format != "wamit")
    throw InputError("--format must be csv or wamit, got '" + options.format + "'");
  if (options.format == "wamit" && options.outDirectory.empty())
    throw InputError("--format wamit writes files: give --out DIR");
  std::vector<int> modes;
  if (options.dof == "all") {
    for (int j = 0; j < 6; ++j)
      modes.push_back(j);
  } else {
    std::stringstream list(options.dof);
    std::string name;
    while (std::getline(list, name, ',')) {
      const int mode = seakeeping::modeIndex(name);
      if (std::find(modes.begin(), modes.end(), mode) != modes.end())
        throw InputError("--dof '" + options.dof + "' names " + name + " twice");
      modes.push_back(mode);
    }
  }
  const bool several = modes.size() > 1;
  const io::LoadedHull hull = options.hull.load();
  warnImplausibleLoading(hull, options.hull.kg);
  const seakeeping::SeakeepingBody body = radiationBody(hull, options);
  seakeeping::TimeDomainOptions settings = options.numerics;
  settings.rho = options.rho;
  settings.speed = options.speed;
  applyCurveDefaults(settings, options.given);
  printEstimateOnStderr(settings);
  const double amplitude = options.amplitude > 0.0 ? options.amplitude : 0.01 * body.length;
  TerminalProgress progress;
  std::vector<double> amplitudes;
  for (int mode : modes)
    amplitudes.push_back(mode >= 3 && options.amplitude <= 0.0 ? 0.01 : amplitude);
  const std::vector<seakeeping::RadiationCurveResult> results =
      seakeeping::runRadiationCurves(body, modes, band, amplitudes, settings, &progress);
  for (const seakeeping::RadiationCurveResult& result : results) {
    const int mode = result.mode;
    if (result.growthDetectedAt > 0.0) {
      warnRecordCutAtGrowth(seakeeping::modeNames()[static_cast<std::size_t>(mode)] + " pulse", "pulse",
                            result.growthDetectedAt, result.times.empty() ? 0.0 : result.times.back(),
                            result.tailRatio);
    } else if (!result.settled) {
      std::cerr
          << "warning: the " << seakeeping::modeNames()[static_cast<std::size_t>(mode)]
          << " pulse response had not decayed when the record ended (tail " << result.tailRatio
          << " of its peak after " << result.times.back()
          << " s); the lowest frequencies are approximate: raise --periods (the record cap in periods of "
             "MIN)\n";
    }
  }
  double usableMin = 0.0, usableMax = 1e300;
  for (const auto& result : results) {
    usableMin = std::max(usableMin, result.usable.min);
    usableMax = std::min(usableMax, result.usable.max);
  }
  if (usableMin > band.omegaMin * (1.0 + 1e-9) || usableMax < band.omegaMax * (1.0 - 1e-9)) {
    std::cerr << "warning: usable range " << usableMin << " to " << usableMax << " rad/s of the requested "
              << band.omegaMin << " to " << band.omegaMax << " (limits: " << results.front().usable.minLimit
              << ", " << results.front().usable.maxLimit << ")\n";
  }
  const bool all = several;
  const std::size_t count = results.front().omegas.size();
  // Matrices per frequency (columns of the forced modes).
  std::vector<Eigen::Matrix<double, 6, 6>> addedMass(count, Eigen::Matrix<double, 6, 6>::Zero());
  std::vector<Eigen::Matrix<double, 6, 6>> damping(count, Eigen::Matrix<double, 6, 6>::Zero());
  Eigen::Matrix<double, 6, 6> infinite = Eigen::Matrix<double, 6, 6>::Zero();
  for (std::size_t r = 0; r < results.size(); ++r) {
    const int j = results[r].mode;
    infinite.col(j) = results[r].infiniteFrequencyAddedMass;
    for (std::size_t k = 0; k < count; ++k) {
      addedMass[k].col(j) = results[r].addedMass[k];
      damping[k].col(j) = results[r].damping[k];
    }
  }
  nlohmann::json out;
  out["hull"] = hull.description;
  out["dof"] = options.dof;
  out["rho_kg_m3"] = options.rho;
  out["speed_m_s"] = options.speed;
  out["omega_range"] = {band.omegaMin, band.omegaMax, band.count};
  out["usable_range"] = {usableMin, usableMax};
  out["usable_range_limits"] = {results.front().usable.minLimit, results.front().usable.maxLimit};
  out["reference_point_m"] = {body.reference.x(), body.reference.y(), body.reference.z()};
  nlohmann::json curve = nlohmann::json::array();
  for (std::size_t k = 0; k < count; ++k) {
    nlohmann::json point;
    point["omega"] = results.front().omegas[k];
    point["omega_e"] = results.front().omegas[k];
    if (all) {
      point["added_mass"] = matrixToJson(addedMass[k]);
      point["damping"] = matrixToJson(damping[k]);
    } else {
      const int j = results.front().mode;
      point["added_mass"] = addedMass[k](j, j);
      point["damping"] = damping[k](j, j);
      point["added_mass_column"] = vectorToJson(addedMass[k].col(j));
      point["damping_column"] = vectorToJson(damping[k].col(j));
    }
    point["usable"] = seakeeping::UsableRange{usableMin, usableMax}.contains(results.front().omegas[k]);
    curve.push_back(point);
  }
  out["curve"] = curve;
  if (all)
    out["infinite_frequency_added_mass"] = matrixToJson(infinite);
  else
    out["infinite_frequency_added_mass_column"] = vectorToJson(infinite.col(results.front().mode));
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& result : results) {
    nlohmann::json run;
    run["dof"] = seakeeping::modeNames()[static_cast<std::size_t>(result.mode)];
    run["settled"] = result.settled;
    run["tail_ratio"] = result.tailRatio;
    run["growth_detected_at_s"] = result.growthDetectedAt;
    run["record_s"] = result.times.back();
    run["pulse_width_s"] = result.pulseWidth;
    addDiscretisationToJson(result.discretisation, run);
    runs.push_back(run);
  }
  out["runs"] = runs;
  out["settled"] = std::all_of(results.begin(), results.end(), [](const auto& r) { return r.settled; });

  if (!options.outDirectory.empty()) {
    const std::filesystem::path directory(options.outDirectory);
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
      throw FileError(directory.string() + ": cannot create the output directory (" + error.message() + ")");
    writeFileAtomically(directory / "radiation-curve.csv", [&](std::ostream& stream) {
      stream << "omega_rad_s,i,j,added_mass,damping,usable\n" << std::setprecision(10);
      for (std::size_t k = 0; k < count; ++k) {
        for (const auto& result : results) {
          for (int i = 0; i < 6; ++i) {
            stream << result.omegas[k] << "," << i + 1 << "," << result.mode + 1 << ","
                   << addedMass[k](i, result.mode) << "," << damping[k](i, result.mode) << ","
                   << (curve[k]["usable"].get<bool>() ? 1 : 0) << "\n";
          }
        }
      }
    });
    for (const auto& result : results) {
      const std::string name = seakeeping::modeNames()[static_cast<std::size_t>(result.mode)];
      writeForceRecordCsv(directory / ("pulse-record-" + name + ".csv"), "xi", result.times, result.motion,
                          result.forces);
    }
    writeFileAtomically(directory / "radiation-curve.json",
                        [&](std::ostream& stream) { stream << out.dump(2) << "\n"; });
    // Retardation functions K_ij(t) from the damping over the usable band (Cummins: F = -A_inf xi'' -
    // int K(t - tau) xi'(tau) dtau).
    std::vector<double> usableOmegas;
    std::vector<std::size_t> usableIndex;
    for (std::size_t k = 0; k < count; ++k) {
      if (curve[k]["usable"].get<bool>()) {
        usableOmegas.push_back(results.front().omegas[k]);
        usableIndex.push_back(k);
      }
    }
    const double kernelLength = 2.0 * results.front().times.back();
    const double kernelStep = kPi / (8.0 * band.omegaMax);
    std::vector<double> kernelTimes;
    for (double t = 0.0; t <= kernelLength; t += kernelStep)
      kernelTimes.push_back(t);
    writeFileAtomically(directory / "retardation.csv", [&](std::ostream& stream) {
      stream << "# retardation functions K_ij(t) = (2/pi) int B_ij(omega) cos(omega t) domega over the "
                "usable band "
             << usableMin << "-" << usableMax << " rad/s (B linear to 0 at omega = 0, zero above); SI\n"
             << "t_s,i,j,K\n"
             << std::setprecision(10);
      for (const auto& result : results) {
        for (int i = 0; i < 6; ++i) {
          std::vector<double> values;
          for (std::size_t k : usableIndex)
            values.push_back(damping[k](i, result.mode));
          const std::vector<double> kernel =
              seakeeping::retardationFunction(usableOmegas, values, kernelTimes);
          for (std::size_t m = 0; m < kernelTimes.size(); ++m)
            stream << kernelTimes[m] << "," << i + 1 << "," << result.mode + 1 << "," << kernel[m] << "\n";
        }
      }
    });
    if (options.format == "wamit") {
      std::vector<io::WamitRadiationPeriod> periods;
      io::WamitRadiationPeriod limit;
      limit.period = 0.0;  // infinite frequency
      for (const auto& result : results) {
        limit.addedMass.col(result.mode) = infinite.col(result.mode);
        limit.present.col(result.mode).setConstant(true);
      }
      periods.push_back(limit);
      // WAMIT lists periods in its input order; Helmwave from the longest period (lowest frequency) on.
      for (std::size_t k : usableIndex) {
        io::WamitRadiationPeriod entry;
        entry.period = 2.0 * kPi / results.front().omegas[k];
        entry.addedMass = addedMass[k];
        entry.damping = damping[k];
        for (const auto& result : results)
          entry.present.col(result.mode).setConstant(true);
        periods.push_back(entry);
      }
      writeFileAtomically(directory / "helmwave.1", [&](std::ostream& stream) {
        io::writeWamitRadiation(stream, periods, options.rho);
      });
    }
  }
  if (options.json) {
    printJson(out);
    return;
  }
  std::cout << hull.description << "\n"
            << "  broadband forced " << options.dof << ", omega_e " << band.omegaMin << " to "
            << band.omegaMax << " rad/s (" << band.count << " frequencies), usable " << usableMin << " to "
            << usableMax << " rad/s; U = " << options.speed << " m/s, rho = " << options.rho << " kg/m^3\n";
  for (const auto& result : results) {
    const auto& d = result.discretisation;
    std::cout << "  " << seakeeping::modeNames()[static_cast<std::size_t>(result.mode)] << ": panels hull "
              << d.hullPanels << ", free surface " << d.freeSurfacePanels << "; dt " << d.timeStep << " s, "
              << d.steps << " steps (record " << result.times.back() << " s"
              << (result.settled ? ", decayed" : ", NOT decayed") << "); set-up " << d.setupSeconds << " s, "
              << d.stepSeconds * 1e3 << " ms per step\n";
  }
  std::cout << "  " << std::left << std::setw(14) << "omega [rad/s]" << std::right;
  for (const auto& result : results) {
    const std::string name = seakeeping::modeNames()[static_cast<std::size_t>(result.mode)];
    std::cout << std::setw(15) << ("A_" + name) << std::setw(15) << ("B_" + name);
  }
  std::cout << "\n";
  for (std::size_t k = 0; k < count; ++k) {
    std::cout << "  " << std::left << std::setw(14) << std::setprecision(6) << results.front().omegas[k]
              << std::right;
    for (const auto& result : results) {
      std::cout << std::setw(15) << addedMass[k](result.mode, result.mode) << std::setw(15)
                << damping[k](result.mode, result.mode);
    }
    std::cout << (curve[k]["usable"].get<bool>() ? "" : "   (outside the usable range)") << "\n";
  }
}

void runRadiationCommand(const RadiationOptions& options) {
  requirePositiveDensity(options.rho);
  if (!options.omegaRange.empty()) {
    if (options.omega > 0.0)
      throw InputError("give either --omega or --omega-range, not both");
    runRadiationCurveCommand(options);
    return;
  }
  if (options.dof == "all" || options.dof.find(',') != std::string::npos)
    throw InputError("--dof all or a list of modes needs --omega-range (one broadband run for all of them)");
  if (!options.outDirectory.empty())
    throw InputError("--out needs --omega-range (the single-frequency result is printed, not written)");
  if (!(options.omega > 0.0))
    throw InputError("--omega must be a positive frequency in rad/s (or give --omega-range MIN:MAX:N)");
  const int mode = seakeeping::modeIndex(options.dof);
  const io::LoadedHull hull = options.hull.load();
  warnImplausibleLoading(hull, options.hull.kg);
  const seakeeping::SeakeepingBody body = radiationBody(hull, options);
  seakeeping::TimeDomainOptions settings = options.numerics;
  settings.rho = options.rho;
  settings.speed = options.speed;
  prepareSingleFrequencyRun(settings, options.given);
  // Default amplitude: small against the body (linear theory is amplitude-independent anyway).
  const double amplitude = options.amplitude > 0.0 ? options.amplitude : 0.01 * body.length;
  TerminalProgress progress;
  const seakeeping::RadiationResult result =
      seakeeping::runRadiation(body, mode, options.omega, amplitude, settings, &progress);
  const auto& d = result.discretisation;
  warnIfUnsettled(result.settled, result.periodsSimulated, "the radiation force");
  if (!options.json) {
    std::cout << hull.description << "\n"
              << "  forced " << options.dof << " at omega_e = " << options.omega
              << " rad/s, U = " << options.speed << " m/s (" << d.linearisation << "), rho = " << options.rho
              << " kg/m^3\n"
              << "  panels: hull " << d.hullPanels << ", free surface " << d.freeSurfacePanels << "; dt "
              << d.timeStep << " s (stable <= " << d.stableTimeStep << " s); set-up " << d.setupSeconds
              << " s, " << d.stepSeconds * 1e3 << " ms per step\n"
              << "  fit over " << result.periodsUsed << " periods from t = " << result.steadyStartTime << " s"
              << (result.settled ? "" : " (WARNING: the transient had not settled; results approximate)")
              << "\n";
    std::cout << "  " << std::left << std::setw(8) << "mode" << std::right << std::setw(16) << "added mass"
              << std::setw(16) << "damping"
              << "\n";
    for (int i = 0; i < 6; ++i) {
      std::cout << "  " << std::left << std::setw(8) << seakeeping::modeNames()[static_cast<std::size_t>(i)]
                << std::right << std::setw(16) << std::setprecision(6) << result.addedMass(i) << std::setw(16)
                << result.damping(i) << "\n";
    }
    std::cout << "  (row i = force on mode i due to " << options.dof << "; SI units)\n";
    return;
  }
  nlohmann::json out;
  out["hull"] = hull.description;
  out["dof"] = options.dof;
  out["added_mass"] = result.addedMass(mode);
  out["damping"] = result.damping(mode);
  out["added_mass_column"] = vectorToJson(result.addedMass);
  out["damping_column"] = vectorToJson(result.damping);
  out["rho_kg_m3"] = options.rho;
  out["omega_e"] = options.omega;
  out["speed_m_s"] = options.speed;
  out["periods_used"] = result.periodsUsed;
  out["periods_simulated"] = result.periodsSimulated;
  out["settled"] = result.settled;
  addDiscretisationToJson(d, out);
  out["reference_point_m"] = {body.reference.x(), body.reference.y(), body.reference.z()};
  printJson(out);
}

void registerRadiationCommand(CLI::App& application) {
  auto options = std::make_shared<RadiationOptions>();
  CLI::App* command = application.add_subcommand(
      "radiation",
      "Added mass and damping of one mode by forced oscillation (time-domain Rankine panel method). "
      "Rotations\n"
      "are about the centre of gravity with --kg, else about midship on the waterline. SI units.");
  HullOptionChoice hullChoice;
  hullChoice.kgUse = " (rotation centre)";
  addHullOptions(command, options->hull, hullChoice);
  command
      ->add_option(
          "--dof", options->dof,
          "mode: surge|sway|heave|roll|pitch|yaw; with --omega-range also a list (heave,pitch) or all, "
          "forced side by side in one run (one matrix factorisation)")
      ->check([](const std::string& text) {
        std::stringstream list(text);
        std::string name;
        const std::vector<std::string> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
        if (text == "all")
          return std::string();
        while (std::getline(list, name, ',')) {
          if (std::find(names.begin(), names.end(), name) == names.end())
            return "unknown mode '" + name + "' (surge|sway|heave|roll|pitch|yaw|all)";
        }
        return std::string();
      })
      ->capture_default_str();
  command->add_option("--omega", options->omega,
                      "frequency of the forced oscillation [rad/s] (the encounter frequency when U > 0)");
  command->add_option(
      "--omega-range", options->omegaRange,
      "MIN:MAX:N: whole curves from one broadband (pulse) run, N equally spaced frequencies [rad/s]; the "
      "grid resolves MAX and absorbs MIN; --periods caps the record in periods of MIN; curve "
      "defaults unless given: --fs-domain 2 --fs-beach 1 --fs-first-spacing hull-row "
      "(docs/radiation-curves.md)");
  command->add_option(
      "--out", options->outDirectory,
      "with --omega-range: write radiation-curve.csv, radiation-curve.json, retardation.csv (K_ij(t)) "
      "and pulse-record-MODE.csv (time series) into this directory");
  command
      ->add_option("--format", options->format,
                   "with --out: csv (default) or wamit (also helmwave.1, WAMIT .1 layout, ULEN = 1)")
      ->check(CLI::IsMember({"csv", "wamit"}));
  command
      ->add_option("--curve-fine-zone", options->curve.fineZoneWavelengths,
                   "with --omega-range: distance from the waterline, in wave lengths of MAX, over which the "
                   "free-surface panels keep the size that resolves MAX")
      ->capture_default_str();
  command
      ->add_option("--curve-pulse-width", options->curve.pulseWidthFactor,
                   "with --omega-range: width sigma of the Gaussian wave-packet pulse times half the band "
                   "(MAX - MIN) / 2 [-]")
      ->capture_default_str();
  command
      ->add_option(
          "--curve-tail-tolerance", options->curve.tailTolerance,
          "with --omega-range: the record ends when the forced mode's force stays below this fraction "
          "of its peak for half a period of MIN")
      ->capture_default_str();
  command->add_option("--speed", options->speed, "forward speed U [m/s]")->capture_default_str();
  command->add_option("--amplitude", options->amplitude, "oscillation amplitude [m or rad] (default 0.01 L)");
  addWaterDensityOption(command, options->rho);
  addTimeDomainNumericsOptions(command, options->numerics,
                               "simulated periods (not given: 14, and a record that has not settled, its "
                               "damping part included, is extended 4 periods at a time up to 40; with "
                               "--omega-range the record cap in periods of MIN)");
  command->add_flag(
      "--json", options->json,
      "print one JSON object: added_mass, damping (SI), rho_kg_m3, omega_e, periods_used, "
      "periods_simulated, settled, ..., "
      "estimated_memory_bytes, estimated_seconds (the estimate printed on stderr before assembly)");
  command->callback([options, command]() {
    options->given = givenNumericFlags(command);
    runRadiationCommand(*options);
  });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(radiation, registerRadiationCommand);

}  // namespace helmwave::cli
