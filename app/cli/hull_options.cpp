#include "app/cli/hull_options.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/scenario/ship_wave_problem.hpp"

namespace helmwave::cli {

io::HullLoadOptions HullOptions::loadOptions() const {
  io::HullLoadOptions load;
  load.targetPanels = panels;
  load.draft = draft;
  load.trimDegrees = trimDegrees;
  load.scale = scale;
  load.sideStrips = sideStrips;
  load.waterlineRowDepth = waterlineRowDepth;
  return load;
}

io::LoadedHull HullOptions::load() const {
  return io::loadHull(spec, loadOptions());
}

void addHullOptions(CLI::App* command, HullOptions& hull, const HullOptionChoice& choice) {
  command->add_option("--hull", hull.spec, "hull SPEC: built-in name[:key=value,...] or mesh file (below)")
      ->required();
  command->add_option(
      "--panels", hull.panels,
      "target wetted panel count (built-in hulls: meshed for it; mesh files: above their count "
      "the largest panels are split to reach it, below it the wetted surface is coarsened to "
      "about N triangles by edge collapse with the waterline kept, refused unless the count "
      "comes within 10 % of N and volume and waterplane area within 0.1 %)");
  command
      ->add_option("--side-strips", hull.sideStrips,
                   "mesh files: cut every side panel (one leaning less than 30 deg from vertical) into K "
                   "strips in depth, surface and waterline kept; the sway and yaw damping converge with the "
                   "rows at the waterline (docs/mesh-import-wamit.md)")
      ->capture_default_str();
  const auto percent = [](double fraction) { return std::to_string(std::lround(100.0 * fraction)) + " %"; };
  command->add_option("--waterline-row-depth", hull.waterlineRowDepth,
                      "mesh files: cut every panel on the waterline that reaches deeper than D [m] into a "
                      "top strip of depth D and the rest (after --side-strips), surface and waterline kept; "
                      "the rows below stay as they are; 0 keeps the file's rows. Default without --panels: "
                      "a strip of " +
                          percent(io::kAutomaticWaterlineStripFraction) +
                          " of the draught on every waterline panel deeper than " +
                          percent(2.0 * io::kAutomaticWaterlineStripFraction) +
                          ", where the sway and yaw damping have converged (docs/mesh-import-wamit.md)");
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

namespace {

std::string metres(double value) {
  std::ostringstream text;
  text.precision(4);
  text << value << " m";
  return text.str();
}

}  // namespace

std::vector<std::string> warnImplausibleLoading(const io::LoadedHull& hull, const std::optional<double>& kg,
                                                const std::optional<Eigen::Vector3d>& radii) {
  std::vector<std::string> warnings;
  const auto [low, high] = hull.wetted.mesh.bounds();
  const double length = hull.length > 0.0 ? hull.length : high.x() - low.x();
  const double beam = hull.beam > 0.0 ? hull.beam : high.y() - low.y();
  const double draft = scenario::floatingDraft(hull);
  if (kg && *kg < 0.0) {
    warnings.push_back("--kg " + metres(*kg) + " is below the keel: KG is measured up from the keel (a z_G " +
                       "above the waterline, e.g. WAMIT's ZG, is KG = z_G + draught = z_G + " +
                       metres(draft) + ")");
  }
  if (kg && hull.wetted.waterlines.size() > 0) {
    hydrostatics::HydrostaticOptions settings;
    settings.kg = *kg;
    settings.draft = draft;
    const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted, settings);
    if (h.gmt && *h.gmt > beam) {
      warnings.push_back("GMt = " + metres(*h.gmt) + " with --kg " + metres(*kg) +
                         " is larger than the beam " + metres(beam) +
                         ": implausible for a ship (is KG measured from the keel?)");
    } else if (h.gmt && *h.gmt < 0.0) {
      warnings.push_back("GMt = " + metres(*h.gmt) + " with --kg " + metres(*kg) +
                         " is negative: the hull is unstable in roll at this loading");
    }
  }
  if (radii) {
    const std::array<double, 3> extent{{beam, length, length}};
    const std::array<const char*, 3> names{{"RXX", "RYY", "RZZ"}};
    const std::array<const char*, 3> against{{"beam", "length", "length"}};
    for (int i = 0; i < 3; ++i) {
      const double ratio = (*radii)(i) / extent[static_cast<std::size_t>(i)];
      if (!(ratio >= 0.1 && ratio <= 0.5)) {
        std::ostringstream text;
        text.precision(3);
        text << "radius of gyration " << names[static_cast<std::size_t>(i)] << " = " << (*radii)(i)
             << " m is " << ratio << " of the " << against[static_cast<std::size_t>(i)] << " ("
             << extent[static_cast<std::size_t>(i)]
             << " m), outside the usual 0.1-0.5 (ships: RXX about 0.35 B, RYY and RZZ about 0.25 L)";
        warnings.push_back(text.str());
      }
    }
  }
  for (const std::string& warning : warnings) {
    std::cerr << "helmwave-cli: warning: " << warning << std::endl;
  }
  return warnings;
}

void warnIfUnsettled(bool settled, int simulatedPeriods, const std::string& what) {
  if (!settled) {
    std::cerr
        << "helmwave-cli: warning: " << what << " did not settle within the " << simulatedPeriods
        << " simulated periods: the fit over the last ones is approximate. More periods are needed; try "
           "--periods "
        << 2 * simulatedPeriods
        << " (twice as many) and check that it then settles; with roll free, a longer start-up ramp "
           "(--ramp-periods 4, no extra cost) often lets it settle (docs/drift.md)"
        << std::endl;
  }
}

void printHullHeading(const io::LoadedHull& hull) {
  std::cout << hull.description << "\n";
  for (const std::string& note : hull.notes) {
    std::cout << "  note: " << note << "\n";
  }
}

}  // namespace helmwave::cli
