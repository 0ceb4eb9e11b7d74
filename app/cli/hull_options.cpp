#include "app/cli/hull_options.hpp"

#include <iostream>

#include "core/common/errors.hpp"
#include "core/mesh/builtin_hulls.hpp"

namespace helmwave::cli {

io::HullLoadOptions HullOptions::loadOptions() const {
  io::HullLoadOptions load;
  load.targetPanels = panels;
  load.draft = draft;
  load.trimDegrees = trimDegrees;
  load.scale = scale;
  return load;
}

io::LoadedHull HullOptions::load() const {
  return io::loadHull(spec, loadOptions());
}

void addHullOptions(CLI::App* command, HullOptions& hull, const HullOptionChoice& choice) {
  command->add_option("--hull", hull.spec, "hull SPEC: built-in name[:key=value,...] or mesh file (below)")
      ->required();
  command->add_option("--panels", hull.panels, "target wetted panel count (built-in hulls)");
  command->add_option("--draft", hull.draft,
                      "draught [m], keel to waterline (built-ins: default design draught; mesh files: lowest "
                      "point moved to -draft; without it the file's z = 0 is the waterline)");
  if (choice.trimAndScale) {
    command
        ->add_option("--trim", hull.trimDegrees,
                     "trim [deg], positive bow down, about midship on the waterline")
        ->capture_default_str();
    command->add_option("--scale", hull.scale, "mesh files: factor on the coordinates (0.001 for mm)")
        ->capture_default_str();
  }
  if (!choice.kgUse.empty()) {
    command->add_option("--kg", hull.kg, "centre of gravity above the keel [m]" + choice.kgUse);
  }
  command->footer(mesh::builtinHullSpecHelp());
}

void addWaterDensityOption(CLI::App* command, double& rho) {
  command->add_option("--rho", rho, "water density [kg/m^3]")->capture_default_str();
}

void requirePositiveDensity(double rho) {
  if (!(rho > 0.0)) {
    throw InputError("--rho must be a positive density in kg/m^3 (got " + std::to_string(rho) + ")");
  }
}

double floatingDraft(const io::LoadedHull& hull) {
  return hull.draft > 0.0 ? hull.draft : -hull.wetted.mesh.bounds().first.z();
}

void printHullHeading(const io::LoadedHull& hull) {
  std::cout << hull.description << "\n";
  for (const std::string& note : hull.notes) {
    std::cout << "  note: " << note << "\n";
  }
}

}  // namespace helmwave::cli
