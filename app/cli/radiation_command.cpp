/// helmwave-cli radiation: added mass and damping of one mode by forced oscillation in the time-domain
/// Rankine panel solver (docs/seakeeping.md).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "app/cli/time_domain_cli.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/io/hull_loader.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::cli {
namespace {

struct RadiationOptions {
  HullOptions hull;
  std::string dof = "heave";
  double omega = 0.0;
  double speed = 0.0;
  double amplitude = 0.0;
  double rho = kSeaWaterDensity;
  seakeeping::TimeDomainOptions numerics = timeDomainCliDefaults();
  bool json = false;
};

void runRadiationCommand(const RadiationOptions& options) {
  requirePositiveDensity(options.rho);
  if (!(options.omega > 0.0))
    throw InputError("--omega must be a positive frequency in rad/s");
  const int mode = seakeeping::modeIndex(options.dof);
  const io::LoadedHull hull = options.hull.load();
  warnImplausibleLoading(hull, options.hull.kg);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length > 0.0 ? hull.length : 1.0;
  // Rotations about the centre of gravity when --kg is given, else about the origin (midship, waterline).
  if (options.hull.kg) {
    body.reference =
        seakeeping::floatingCentreOfGravity(hull.wetted.mesh, *options.hull.kg, floatingDraft(hull));
  }
  seakeeping::TimeDomainOptions settings = options.numerics;
  settings.rho = options.rho;
  settings.speed = options.speed;
  printEstimateOnStderr(settings);
  // Default amplitude: small against the body (linear theory is amplitude-independent anyway).
  const double amplitude = options.amplitude > 0.0 ? options.amplitude : 0.01 * body.length;
  TerminalProgress progress;
  const seakeeping::RadiationResult result =
      seakeeping::runRadiation(body, mode, options.omega, amplitude, settings, &progress);
  const auto& d = result.discretisation;
  warnIfUnsettled(result.settled, settings.periods, "the radiation force");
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
  out["settled"] = result.settled;
  out["linearisation"] = d.linearisation;
  out["convective_force"] = d.convectiveForce;
  out["hull_panels"] = d.hullPanels;
  out["free_surface_panels"] = d.freeSurfacePanels;
  out["time_step_s"] = d.timeStep;
  addEstimateToJson(d, out);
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
  command->add_option("--dof", options->dof, "mode: surge|sway|heave|roll|pitch|yaw")
      ->check(CLI::IsMember({"surge", "sway", "heave", "roll", "pitch", "yaw"}))
      ->capture_default_str();
  command
      ->add_option("--omega", options->omega,
                   "frequency of the forced oscillation [rad/s] (the encounter frequency when U > 0)")
      ->required();
  command->add_option("--speed", options->speed, "forward speed U [m/s]")->capture_default_str();
  command->add_option("--amplitude", options->amplitude, "oscillation amplitude [m or rad] (default 0.01 L)");
  addWaterDensityOption(command, options->rho);
  addTimeDomainNumericsOptions(command, options->numerics, "simulated periods");
  command->add_flag(
      "--json", options->json,
      "print one JSON object: added_mass, damping (SI), rho_kg_m3, omega_e, periods_used, ..., "
      "estimated_memory_bytes, estimated_seconds (the estimate printed on stderr before assembly)");
  command->callback([options]() { runRadiationCommand(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(radiation, registerRadiationCommand);

}  // namespace helmwave::cli
