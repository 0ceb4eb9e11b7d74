/// helmwave-cli basic-flow: the steady double-body basic flow of a hull (method.md section 3): added mass,
/// surface speed, pressure, lateral force and yaw moment in drift / yaw with the trailing vortex sheet,
/// m-terms; `--unbounded` solves a closed body in unbounded fluid (docs/basic-flow.md).
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "core/basic_flow/basic_flow.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/io/hull_loader.hpp"
#include "core/io/mesh_writers.hpp"

namespace helmwave::cli {
namespace {

struct BasicFlowCommandOptions {
  HullOptions hull;
  bool unbounded = false;
  bool noWake = false;
  double speed = 1.0;
  std::optional<double> driftDegrees;
  std::optional<double> yawRate;
  double rho = kSeaWaterDensity;
  std::string out;
  bool json = false;
};

void runBasicFlow(const BasicFlowCommandOptions& options) {
  if (!(options.speed > 0.0) || !std::isfinite(options.speed)) {
    throw InputError("--speed must be a positive speed in m/s (got " + std::to_string(options.speed) + ")");
  }
  requirePositiveDensity(options.rho);
  if (options.driftDegrees && !(std::abs(*options.driftDegrees) < 90.0)) {
    throw InputError("--drift must be between -90 and 90 degrees (got " +
                     std::to_string(*options.driftDegrees) + ")");
  }
  const io::LoadedHull hull = options.hull.load();
  mesh::PanelMesh surface;
  if (options.unbounded) {
    if (hull.closedHull.empty()) {
      throw MeshError(
          "'" + options.hull.spec +
          "' holds only a wetted surface; --unbounded needs a closed body (a closed mesh file or a "
          "built-in hull)");
    }
    surface = hull.closedHull;
  } else {
    surface = hull.wetted.mesh;
  }
  basic_flow::BasicFlowOptions settings;
  settings.unbounded = options.unbounded;
  settings.trailingWake = !options.noWake;
  TerminalProgress progress;
  const auto start = std::chrono::steady_clock::now();
  const basic_flow::BasicFlow flow(surface, settings, &progress);
  const double solveSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const double speed = options.speed;
  const basic_flow::Motion surge{speed, 0.0, 0.0};
  const double maxSpeed = flow.relativeVelocity(surge).rowwise().norm().maxCoeff() / speed;
  const bool maneuvering = options.driftDegrees.has_value() || options.yawRate.has_value();
  const double beta = degreesToRadians(options.driftDegrees.value_or(0.0));
  // Drift angle beta: u = U cos(beta), v = U sin(beta) (v to port, body frame).
  const basic_flow::Motion motion =
      maneuvering
          ? basic_flow::Motion{speed * std::cos(beta), speed * std::sin(beta), options.yawRate.value_or(0.0)}
          : surge;
  const auto loads = flow.pressureLoads(motion, options.rho);
  const Eigen::MatrixXd addedMass = flow.addedMass(options.rho);

  if (!options.out.empty()) {
    io::PanelFields fields;
    fields.vectors["relative_velocity_m_per_s"] = flow.relativeVelocity(motion);
    fields.vectors["basic_flow_velocity_m_per_s"] = flow.surfaceVelocity(motion);
    fields.scalars["Cp"] = flow.pressureCoefficient(motion);
    fields.scalars["pressure_Pa"] = flow.pressure(motion, options.rho);
    const basic_flow::MatrixX6d terms = flow.mTerms(motion);
    fields.vectors["m_terms_1_3_per_s"] = terms.leftCols<3>();
    fields.vectors["m_terms_4_6"] = terms.rightCols<3>();
    io::writeMesh(options.out, surface, fields);
  }

  if (options.json) {
    nlohmann::json out;
    out["hull"] = hull.description;
    out["unbounded"] = options.unbounded;
    out["density_kg_per_m3"] = options.rho;
    out["speed_m_per_s"] = speed;
    out["added_mass"] = matrixToJson(addedMass);
    out["max_surface_speed_over_U"] = maxSpeed;
    if (maneuvering) {
      out["drift_deg"] = options.driftDegrees.value_or(0.0);
      out["yaw_rate_rad_per_s"] = options.yawRate.value_or(0.0);
      out["lateral_force_N"] = loads(1);
      out["yaw_moment_Nm"] = loads(5);
      out["lateral_force_kutta_joukowski_N"] = flow.kuttaJoukowskiLateralForce(motion, options.rho);
    }
    out["trailing_edge_segments"] = flow.trailingEdge().strips.size();
    out["panels"] = flow.panelCount();
    out["solve_seconds"] = solveSeconds;
    printJson(out);
    return;
  }
  printHullHeading(hull);
  std::cout << "  "
            << (options.unbounded ? "closed body in unbounded fluid" : "double body (hull + image in z = 0)")
            << ", " << flow.panelCount() << " panels, solved in " << std::setprecision(3) << solveSeconds
            << " s\n";
  if (flow.hasWake()) {
    std::cout << "  trailing vortex sheet from " << flow.trailingEdge().strips.size() << " stern segments\n";
  } else if (!options.unbounded && !options.noWake) {
    std::cout
        << "  note: no stern trailing edge found on the centreplane (y = 0) of the mesh: no lift in drift "
           "or yaw\n";
  }
  std::cout << "  added mass [kg, kg m, kg m^2] (body frame"
            << (options.unbounded ? "" : "; of the double body, the hull's own is half") << "):\n";
  for (int i = 0; i < 6; ++i) {
    std::cout << "   ";
    for (int j = 0; j < 6; ++j) {
      std::cout << ' ' << std::setw(12) << std::setprecision(5) << addedMass(i, j);
    }
    std::cout << '\n';
  }
  std::cout << "  max surface speed / U (surge): " << std::setprecision(6) << maxSpeed << "\n";
  if (maneuvering) {
    std::cout << "  drift " << options.driftDegrees.value_or(0.0) << " deg, yaw rate "
              << options.yawRate.value_or(0.0) << " rad/s: lateral force " << loads(1) << " N, yaw moment "
              << loads(5) << " N m\n";
  }
  if (!options.out.empty()) {
    std::cout << "  wrote " << options.out << "\n";
  }
}

void registerBasicFlowCommand(CLI::App& application) {
  auto options = std::make_shared<BasicFlowCommandOptions>();
  CLI::App* command = application.add_subcommand(
      "basic-flow",
      "Steady double-body basic flow (hull + image in z = 0, trailing vortex sheet with Kutta condition):\n"
      "added mass, surface speed, pressure, lateral force and yaw moment, m-terms (docs/basic-flow.md)");
  addHullOptions(command, options->hull);
  command->add_flag("--unbounded", options->unbounded,
                    "closed body in unbounded fluid (no image, no wake): sphere / spheroid checks");
  command->add_flag("--no-wake", options->noWake, "double body without the trailing vortex sheet");
  command->add_option("--speed", options->speed, "forward speed U [m/s]")->capture_default_str();
  command->add_option("--drift", options->driftDegrees,
                      "drift angle beta [deg]: u = U cos(beta), v = U sin(beta) (v to port)");
  command->add_option("--yaw-rate", options->yawRate, "yaw rate r [rad/s], positive turning to port");
  addWaterDensityOption(command, options->rho);
  command->add_option(
      "--out", options->out,
      "write the panels with relative velocity, Cp, pressure and m-terms (.vtp for ParaView)");
  command->add_flag("--json", options->json,
                    "print one JSON object: added_mass (6x6), max_surface_speed_over_U, lateral_force_N and "
                    "yaw_moment_Nm (with --drift or --yaw-rate), panels, solve_seconds");
  command->callback([options]() { runBasicFlow(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(basic_flow, registerBasicFlowCommand);

}  // namespace helmwave::cli
