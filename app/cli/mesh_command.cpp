/// helmwave-cli mesh: builds or imports a hull, floats it, clips it at the waterline and reports the
/// wetted mesh (panel and vertex counts, wetted area, waterline length, quality); optionally writes it.
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/cli_support.hpp"
#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/hull_loader.hpp"
#include "core/io/mesh_writers.hpp"
#include "core/mesh/quality.hpp"

namespace helmwave::cli {
namespace {

struct MeshOptions {
  HullOptions hull;
  std::optional<std::string> out;
  bool closed = false;
  bool json = false;
};

void runMesh(const MeshOptions& options) {
  const io::LoadedHull hull = options.hull.load();
  const mesh::PanelMesh& wetted = hull.wetted.mesh;
  const mesh::MeshQuality quality = mesh::meshQuality(wetted);
  const double waterline = hydrostatics::waterlineLength(hull.wetted.waterlines);
  if (options.out) {
    if (options.closed && hull.closedHull.empty()) {
      throw InputError("--closed: '" + options.hull.spec +
                       "' has no closed hull (the file holds a wetted surface only)");
    }
    io::writeMesh(*options.out, options.closed ? hull.closedHull : wetted);
  }
  if (options.json) {
    nlohmann::json out;
    out["hull"] = hull.description;
    out["panels"] = wetted.panelCount();
    out["vertices"] = wetted.vertexCount();
    out["triangles"] = quality.triangles;
    out["wetted_area_m2"] = wetted.totalArea();
    out["waterline_length_m"] = waterline;
    out["waterlines"] = hull.wetted.waterlines.size();
    out["max_aspect_ratio"] = quality.maxAspectRatio;
    out["min_panel_area_m2"] = quality.minPanelArea;
    out["max_panel_area_m2"] = quality.maxPanelArea;
    out["closed_hull_panels"] = hull.closedHull.panelCount();
    if (options.out) {
      out["written"] = *options.out;
    }
    out["notes"] = hull.notes;
    printJson(out);
    return;
  }
  printHullHeading(hull);
  auto row = [](const std::string& name, double value, const std::string& unit) {
    std::cout << "  " << std::left << std::setw(26) << name << std::right << std::setw(14)
              << std::setprecision(7) << value << ' ' << unit << '\n';
  };
  row("wetted panels", static_cast<double>(wetted.panelCount()), "");
  row("  of which triangles", static_cast<double>(quality.triangles), "");
  row("vertices", static_cast<double>(wetted.vertexCount()), "");
  row("wetted area", wetted.totalArea(), "m^2");
  row("waterline length", waterline, "m");
  row("waterlines", static_cast<double>(hull.wetted.waterlines.size()), "");
  row("largest aspect ratio", quality.maxAspectRatio, "");
  row("smallest panel area", quality.minPanelArea, "m^2");
  row("largest panel area", quality.maxPanelArea, "m^2");
  row("closed hull panels", static_cast<double>(hull.closedHull.panelCount()), "");
  if (options.out) {
    std::cout << "  written to " << *options.out << (options.closed ? " (closed hull)" : " (wetted surface)")
              << "\n";
  }
}

void registerMeshCommand(CLI::App& application) {
  auto options = std::make_shared<MeshOptions>();
  CLI::App* command = application.add_subcommand(
      "mesh",
      "Build or import a hull, float and clip it at the waterline; report (and write) the wetted mesh");
  HullOptionChoice hullChoice;
  hullChoice.trimAndScale = true;
  addHullOptions(command, options->hull, hullChoice);
  command->add_option("--out", options->out,
                      "write the wetted mesh to FILE.vtp (ParaView), .stl or .gdf (WAMIT)");
  command->add_flag("--closed", options->closed,
                    "with --out: write the closed hull instead of the wetted surface");
  command->add_flag("--json", options->json,
                    "print one JSON object: panels, vertices, wetted_area_m2, waterline_length_m, "
                    "max_aspect_ratio, min_panel_area_m2 (and more)");
  command->callback([options]() { runMesh(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(mesh, registerMeshCommand);

}  // namespace helmwave::cli
