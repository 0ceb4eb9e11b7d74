/// helmwave-cli hydrostatics: volume, displacement, centres of buoyancy and flotation, metacentric radii
/// and heights, and the 6x6 restoring matrix of a hull's mean wetted surface (docs/hydrostatics.md).
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/hull_loader.hpp"

namespace helmwave::cli {
namespace {

struct HydrostaticsOptions {
  HullOptions hull;
  double rho = kSeaWaterDensity;
  bool json = false;
};

void printTable(const io::LoadedHull& hull, const hydrostatics::Hydrostatics& h, double rho) {
  auto row = [](const std::string& name, double value, const std::string& unit) {
    std::cout << "  " << std::left << std::setw(34) << name << std::right << std::setw(14)
              << std::setprecision(7) << value << ' ' << unit << '\n';
  };
  printHullHeading(hull);
  std::cout << "  wetted panels " << hull.wetted.mesh.panelCount() << ", water density " << rho
            << " kg/m^3\n";
  std::cout << "  (body frame: origin midship on the waterline, x forward, y to port, z up)\n";
  row("draft", h.draft, "m");
  row("volume", h.volume, "m^3");
  row("displacement", h.displacementMass / 1000.0, "t");
  row("centre of buoyancy x", h.centerOfBuoyancy.x(), "m");
  row("centre of buoyancy y", h.centerOfBuoyancy.y(), "m");
  row("centre of buoyancy z", h.centerOfBuoyancy.z(), "m");
  row("KB", h.kb, "m");
  row("waterplane area", h.waterplaneArea, "m^2");
  row("centre of flotation x", h.centerOfFlotation.x(), "m");
  row("BMt", h.bmt, "m");
  row("BMl", h.bml, "m");
  if (h.gmt) {
    row("KG", *h.zg + h.draft, "m");
    row("GMt", *h.gmt, "m");
    row("GMl", *h.gml, "m");
  }
  if (hull.length > 0.0 && hull.beam > 0.0 && h.draft > 0.0) {
    row("block coefficient Cb (V / L B T)", h.volume / (hull.length * hull.beam * h.draft), "");
    row("waterplane coefficient Cw", h.waterplaneArea / (hull.length * hull.beam), "");
  }
  std::cout << "  restoring matrix about the origin [N/m, N, N m/rad]"
            << (h.gmt ? "" : " (buoyancy part only: give --kg for the weight terms)") << ":\n";
  for (int i = 0; i < 6; ++i) {
    std::cout << "   ";
    for (int j = 0; j < 6; ++j) {
      std::cout << ' ' << std::setw(12) << std::setprecision(4) << h.restoringMatrix(i, j);
    }
    std::cout << '\n';
  }
}

void runHydrostatics(const HydrostaticsOptions& options) {
  requirePositiveDensity(options.rho);
  const io::LoadedHull hull = options.hull.load();
  hydrostatics::HydrostaticOptions settings;
  settings.density = options.rho;
  settings.kg = options.hull.kg;
  if (hull.draft > 0.0) {
    settings.draft = hull.draft;
  }
  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted, settings);
  warnImplausibleLoading(hull, options.hull.kg);
  if (!options.json) {
    printTable(hull, h, options.rho);
    return;
  }
  nlohmann::json out;
  out["hull"] = hull.description;
  out["density_kg_per_m3"] = options.rho;
  out["draft_m"] = h.draft;
  out["volume_m3"] = h.volume;
  out["displacement_kg"] = h.displacementMass;
  out["center_of_buoyancy_m"] = {h.centerOfBuoyancy.x(), h.centerOfBuoyancy.y(), h.centerOfBuoyancy.z()};
  out["kb_m"] = h.kb;
  out["waterplane_area_m2"] = h.waterplaneArea;
  out["center_of_flotation_x_m"] = h.centerOfFlotation.x();
  out["bmt_m"] = h.bmt;
  out["bml_m"] = h.bml;
  if (h.gmt) {
    out["kg_m"] = *options.hull.kg;
    out["gmt_m"] = *h.gmt;
    out["gml_m"] = *h.gml;
  }
  out["restoring_matrix"] = matrixToJson(h.restoringMatrix);
  out["wetted_panels"] = hull.wetted.mesh.panelCount();
  out["notes"] = hull.notes;
  printJson(out);
}

void registerHydrostaticsCommand(CLI::App& application) {
  auto options = std::make_shared<HydrostaticsOptions>();
  CLI::App* command = application.add_subcommand(
      "hydrostatics",
      "Hydrostatics of a hull's mean wetted surface: volume, displacement, centre of buoyancy, waterplane,\n"
      "BMt/BMl, GMt/GMl (with --kg) and the 6x6 restoring matrix about midship on the waterline (SI)");
  HullOptionChoice hullChoice;
  hullChoice.trimAndScale = true;
  hullChoice.kgUse = ": adds GMt, GMl and the weight terms";
  addHullOptions(command, options->hull, hullChoice);
  addWaterDensityOption(command, options->rho);
  command->add_flag(
      "--json", options->json,
      "print one JSON object: volume_m3, displacement_kg, center_of_buoyancy_m, waterplane_area_m2, "
      "center_of_flotation_x_m, bmt_m, bml_m, gmt_m and gml_m (with --kg), restoring_matrix");
  command->callback([options]() { runHydrostatics(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(hydrostatics, registerHydrostaticsCommand);

}  // namespace helmwave::cli
