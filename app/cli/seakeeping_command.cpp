/// helmwave-cli seakeeping: motion RAOs of a hull in a regular wave at zero or forward speed (time-domain
/// Rankine panel method, docs/seakeeping.md).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "app/cli/time_domain_cli.hpp"
#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/io/hull_loader.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/dispersion.hpp"

namespace helmwave::cli {
namespace {

struct SeakeepingOptions {
  HullOptions hull;
  std::optional<double> speed;
  std::optional<double> froude;
  double headingDegrees = 180.0;
  std::optional<double> waveLength;
  std::optional<double> omega;
  double amplitude = 0.0;
  std::string dofs = "heave,pitch";
  std::string radii;
  double rho = kSeaWaterDensity;
  double rollDamping = 0.0;
  seakeeping::TimeDomainOptions numerics = timeDomainCliDefaults();
  std::string out;
  bool json = false;
};

seakeeping::MotionModes parseModes(const std::string& text) {
  seakeeping::MotionModes modes;
  if (text == "none")
    return modes;
  if (text == "all") {
    modes.free.fill(true);
    return modes;
  }
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (name.empty())
      continue;
    try {
      modes.free[static_cast<std::size_t>(seakeeping::modeIndex(name))] = true;
    } catch (const InputError&) {
      throw InputError("--dofs: unknown mode '" + name +
                       "' (use surge,sway,heave,roll,pitch,yaw, all or none)");
    }
  }
  return modes;
}

Eigen::Vector3d parseRadii(const std::string& text, double length, double beam) {
  if (text.empty())
    return Eigen::Vector3d(0.35 * beam, 0.25 * length, 0.25 * length);
  std::stringstream stream(text);
  std::string field;
  Eigen::Vector3d radii;
  int count = 0;
  while (std::getline(stream, field, ',')) {
    const auto value = parseFiniteDouble(field);
    if (count >= 3 || !value || !(*value > 0.0)) {
      throw InputError("--radii-of-gyration must be three positive lengths RXX,RYY,RZZ in m (got '" + text +
                       "')");
    }
    radii(count++) = *value;
  }
  if (count != 3)
    throw InputError("--radii-of-gyration must be three values RXX,RYY,RZZ (got '" + text + "')");
  return radii;
}

void writeOutputs(const std::filesystem::path& directory, const seakeeping::WaveResult& result,
                  const nlohmann::json& summary) {
  if (!std::filesystem::is_directory(directory)) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
      throw FileError("--out: cannot create directory " + directory.string() + ": " + error.message());
  }
  writeFileAtomically(directory / "result.json",
                      [&](std::ostream& stream) { stream << summary.dump(2) << "\n"; });
  writeFileAtomically(directory / "timeseries.csv", [&](std::ostream& stream) {
    stream << "# time series: t [s], incident elevation at the origin [m], motions xi1..xi6 (m, rad), "
              "hydrodynamic\n"
              "# force on the body F1..F6 (N, N m; incident + disturbance pressure, without restoring)\n";
    stream << "t,zeta_incident,surge,sway,heave,roll,pitch,yaw,F1,F2,F3,F4,F5,F6\n";
    stream << std::setprecision(10);
    for (std::size_t s = 0; s < result.times.size(); ++s) {
      stream << result.times[s] << ',' << result.incidentElevation[s];
      for (int j = 0; j < 6; ++j)
        stream << ',' << result.motions[s](j);
      for (int j = 0; j < 6; ++j)
        stream << ',' << result.forcesTime[s](j);
      stream << '\n';
    }
  });
  const auto writeField = [&](const std::string& name, const std::vector<Eigen::VectorXd>& values,
                              const std::string& what) {
    writeFileAtomically(directory / name, [&](std::ostream& stream) {
      stream << "# " << what
             << ", one row per saved time step of the last period: t [s], then one value per panel\n";
      stream << std::setprecision(8);
      for (std::size_t s = 0; s < values.size(); ++s) {
        stream << result.snapshotTimes[s];
        for (Eigen::Index p = 0; p < values[s].size(); ++p)
          stream << ',' << values[s](p);
        stream << '\n';
      }
    });
  };
  writeField("hull_pressure.csv", result.hullPressure,
             "dynamic hull pressure [Pa] per wetted panel (input order)");
  writeField("free_surface_elevation.csv", result.freeSurfaceElevation,
             "total wave elevation [m] per free-surface panel (free_surface_panels.csv)");
  writeFileAtomically(directory / "free_surface_panels.csv", [&](std::ostream& stream) {
    stream << "# free-surface grid panels: centroid x,y [m], area [m^2]; corners x0,y0..x3,y3 [m]\n";
    stream << "x,y,area,x0,y0,x1,y1,x2,y2,x3,y3\n" << std::setprecision(10);
    const auto& mesh = result.freeSurfaceMesh;
    for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
      stream << mesh.centroids()(p, 0) << ',' << mesh.centroids()(p, 1) << ',' << mesh.areas()(p);
      for (int c = 0; c < 4; ++c)
        stream << ',' << mesh.corner(p, c).x() << ',' << mesh.corner(p, c).y();
      stream << '\n';
    }
  });
}

void runSeakeepingCommand(const SeakeepingOptions& options) {
  requirePositiveDensity(options.rho);
  if (options.speed && options.froude)
    throw InputError("give either --speed or --froude, not both");
  if (options.waveLength.has_value() == options.omega.has_value()) {
    throw InputError("give exactly one of --wave-length M or --omega W");
  }
  if (!(options.amplitude > 0.0))
    throw InputError("--amplitude must be a positive wave amplitude in m");
  if (options.rollDamping < 0.0 || options.rollDamping >= 1.0) {
    throw InputError("--roll-damping must be a fraction of critical in [0, 1)");
  }
  const io::LoadedHull hull = options.hull.load();
  const double length = hull.length > 0.0 ? hull.length : 1.0;
  const double draft = floatingDraft(hull);
  const double speed =
      options.froude ? *options.froude * std::sqrt(kGravity * length) : options.speed.value_or(0.0);

  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = length;
  const double kg = options.hull.kg.value_or(draft);
  body.reference = seakeeping::floatingCentreOfGravity(hull.wetted.mesh, kg, draft);
  const double mass = options.rho * seakeeping::computeHydrostatics(hull.wetted.mesh).volume;
  const Eigen::Vector3d radii = parseRadii(options.radii, length, hull.beam > 0 ? hull.beam : length);
  warnImplausibleLoading(hull, options.hull.kg, radii);
  body.mass = seakeeping::rigidBodyMass(mass, radii);
  body.restoring =
      seakeeping::hydrostaticRestoring(hull.wetted.mesh, options.rho, body.reference, body.reference);
  body.rollDampingFraction = options.rollDamping;

  waves::RegularWaveParameters wave;
  wave.amplitude = options.amplitude;
  wave.omega = options.omega ? *options.omega : waves::frequencyFromWaveLength(*options.waveLength);
  wave.heading = degreesToRadians(options.headingDegrees);
  const seakeeping::MotionModes modes = parseModes(options.dofs);

  seakeeping::TimeDomainOptions settings = options.numerics;
  settings.rho = options.rho;
  settings.speed = speed;
  TerminalProgress progress;
  const seakeeping::WaveResult result = seakeeping::runWave(body, wave, modes, settings, &progress);
  warnIfUnsettled(result.settled, settings.periods, "the wave response");

  nlohmann::json summary;
  summary["hull"] = hull.description;
  summary["omega"] = wave.omega;
  summary["omega_e"] = result.omegaE;
  summary["wave_length_m"] = 2.0 * kPi / waves::waveNumber(wave.omega);
  summary["heading_deg"] = options.headingDegrees;
  summary["speed_m_s"] = speed;
  summary["froude_number"] = froudeNumber(speed, length);
  summary["amplitude_m"] = options.amplitude;
  summary["rho_kg_m3"] = options.rho;
  summary["linearisation"] = result.discretisation.linearisation;
  summary["convective_force"] = result.discretisation.convectiveForce;
  summary["periods_used"] = result.periodsUsed;
  summary["settled"] = result.settled;
  summary["center_of_gravity_m"] = {body.reference.x(), body.reference.y(), body.reference.z()};
  nlohmann::json rao = nlohmann::json::object();
  nlohmann::json force = nlohmann::json::object();
  for (int j = 0; j < 6; ++j) {
    const std::string& name = seakeeping::modeNames()[static_cast<std::size_t>(j)];
    const std::complex<double> f = result.force[static_cast<std::size_t>(j)];
    force[name] = {{"amplitude", std::abs(f)}, {"phase_deg", radiansToDegrees(std::arg(f))}};
    if (!modes.free[static_cast<std::size_t>(j)])
      continue;
    const std::complex<double> x = result.rao[static_cast<std::size_t>(j)];
    rao[name] = {{"amplitude", std::abs(x)}, {"phase_deg", radiansToDegrees(std::arg(x))}};
  }
  summary["rao"] = rao;
  summary["force_per_amplitude"] = force;
  summary["hull_panels"] = result.discretisation.hullPanels;
  summary["free_surface_panels"] = result.discretisation.freeSurfacePanels;
  summary["time_step_s"] = result.discretisation.timeStep;
  if (!options.out.empty())
    writeOutputs(options.out, result, summary);
  if (options.json) {
    printJson(summary);
    return;
  }
  std::cout << hull.description << "\n  omega " << wave.omega << " rad/s, omega_e " << result.omegaE
            << " rad/s, heading " << options.headingDegrees << " deg, U " << speed << " m/s (Fn "
            << froudeNumber(speed, length) << ", " << result.discretisation.linearisation << ")\n"
            << "  fit over " << result.periodsUsed << " periods"
            << (result.settled ? "" : " (WARNING: transient not settled; results approximate)") << "\n";
  for (const auto& [name, value] : rao.items()) {
    std::cout << "  " << std::left << std::setw(8) << name << std::right << " amplitude " << std::setw(12)
              << value["amplitude"].get<double>() << (seakeeping::modeIndex(name) < 3 ? " m/m  " : " rad/m")
              << "  phase " << std::setw(8) << value["phase_deg"].get<double>() << " deg\n";
  }
}

void registerSeakeepingCommand(CLI::App& application) {
  auto options = std::make_shared<SeakeepingOptions>();
  CLI::App* command = application.add_subcommand(
      "seakeeping",
      "Motions of a hull in a regular wave (time-domain Rankine panel method; at forward speed linearised "
      "about the double-body flow by default, --free-surface).\n"
      "RAO phases are relative to the incident wave elevation at the origin (positive = lead).");
  HullOptionChoice hullChoice;
  hullChoice.kgUse = " (default: on the waterline)";
  addHullOptions(command, options->hull, hullChoice);
  auto* speed = command->add_option("--speed", options->speed, "forward speed U [m/s]");
  auto* froude = command->add_option("--froude", options->froude, "Froude number U / sqrt(g L)");
  speed->excludes(froude);
  command
      ->add_option("--heading", options->headingDegrees,
                   "wave heading relative to the ship [deg], 180 = head seas")
      ->capture_default_str();
  auto* length = command->add_option("--wave-length", options->waveLength, "wave length [m] (deep water)");
  auto* omega = command->add_option("--omega", options->omega, "wave frequency [rad/s]");
  length->excludes(omega);
  command->add_option("--amplitude", options->amplitude, "wave amplitude [m]")->required();
  command
      ->add_option("--dofs", options->dofs,
                   "free modes: comma list of surge,sway,heave,roll,pitch,yaw | all | none")
      ->capture_default_str();
  command->add_option("--radii-of-gyration", options->radii,
                      "RXX,RYY,RZZ [m] about the centre of gravity (default 0.35 B, 0.25 L, 0.25 L)");
  command->add_option("--roll-damping", options->rollDamping, "linear roll damping, fraction of critical")
      ->capture_default_str();
  addWaterDensityOption(command, options->rho);
  addTimeDomainNumericsOptions(command, options->numerics, "simulated encounter periods");
  command->add_option(
      "--out", options->out,
      "directory for result.json, timeseries.csv and the last-period fields (hull pressure, wave "
      "elevation)");
  command->add_flag("--json", options->json,
                    "print one JSON object: omega_e, rao {mode: {amplitude, phase_deg}}, ...");
  command->callback([options]() { runSeakeepingCommand(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(seakeeping, registerSeakeepingCommand);

}  // namespace helmwave::cli
