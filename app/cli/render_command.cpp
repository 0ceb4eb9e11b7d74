/// helmwave-cli render: a PNG picture of a hull panel mesh, rendered headlessly (OSMesa, no X server and no
/// DISPLAY needed), optionally coloured by a per-panel field. See docs/rendering.md.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/command_registry.hpp"
#include "app/cli/hull_options.hpp"
#include "core/common/errors.hpp"
#ifdef HELMWAVE_HAVE_RENDER
#include <unistd.h>

#include "ui/render/hull_scene.hpp"
#include "ui/render/offscreen_window.hpp"
#include "ui/render/panel_fields.hpp"
#endif

namespace helmwave::cli {
namespace {

struct RenderOptions {
  HullOptions hull;
  std::string field = "none";
  std::string view = "iso";
  std::string size = "1600x1200";
  std::string surface = "wetted";
  std::optional<std::string> title;
  std::string out;
};

#ifdef HELMWAVE_HAVE_RENDER

/// Fails early (before loading and rendering) when the output cannot be written.
void checkOutputPath(const std::filesystem::path& out) {
  if (out.extension() != ".png" && out.extension() != ".PNG") {
    throw InputError("--out " + out.string() +
                     ": the picture is written as PNG; give a file name ending in .png");
  }
  const std::filesystem::path directory =
      out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) {
    throw FileError("cannot write " + out.string() + ": directory " + directory.string() + " does not exist");
  }
  if (::access(directory.c_str(), W_OK) != 0) {
    throw FileError("cannot write " + out.string() + ": directory " + directory.string() +
                    " is not writable");
  }
  if (std::filesystem::is_directory(out, error)) {
    throw FileError("cannot write " + out.string() + ": it is a directory");
  }
}

/// Draws the whole surface of a mesh file that the loader refuses, its defects (holes, non-manifold edges,
/// waterline gaps) as thick red lines, and says what is wrong on stderr; the picture is the result.
void renderDefects(const io::HullInspection& inspection, const RenderOptions& options, render::HullView view,
                   const render::ImageSize& size, const std::filesystem::path& out) {
  render::HullSceneOptions scene;
  scene.view = view;
  std::size_t marked = 0;
  for (const auto* segments :
       {&inspection.defects.holes, &inspection.defects.nonManifold, &inspection.defects.waterlineGaps}) {
    for (const io::MeshDefects::Segment& segment : *segments) {
      mesh::VertexMatrix line(2, 3);
      line.row(0) = segment[0].transpose();
      line.row(1) = segment[1].transpose();
      scene.markedLines.push_back(std::move(line));
      ++marked;
    }
  }
  scene.title = options.title ? *options.title
                              : std::filesystem::path(options.hull.spec).filename().string() + ": " +
                                    std::to_string(marked) + " defects marked in red";
  render::writeHullPng(inspection.surface, scene, size, out);
  std::cerr << "helmwave-cli: warning: " << inspection.problem << "\n";
  std::cout << "wrote " << out.string() << " (" << size.width << "x" << size.height << " px, "
            << inspection.surface.panelCount() << " panels as read, " << marked
            << " defective edges marked in red; the mesh cannot be used as it is)\n";
}

void runRender(const RenderOptions& options) {
  // Validate every flag before the (possibly slow) hull generation.
  const render::ImageSize size = render::parseImageSize(options.size);
  const render::HullView view = render::parseHullView(options.view);
  if (options.field != "none") {
    bool known = false;
    for (const auto& name : render::meshFieldNames()) {
      known = known || name == options.field;
    }
    if (!known) {
      std::string names = "none";
      for (const auto& name : render::meshFieldNames()) {
        names += ", " + name;
      }
      throw InputError("--field: unknown panel field '" + options.field + "': known fields are " + names);
    }
  }
  if (options.hull.panels && *options.hull.panels < 1) {
    throw InputError("--panels " + std::to_string(*options.hull.panels) + ": must be a positive panel count");
  }
  const std::filesystem::path out(options.out);
  checkOutputPath(out);

  std::optional<io::LoadedHull> loaded;
  try {
    loaded = options.hull.load();
  } catch (const MeshError&) {
    // A mesh file with defects that the loader refuses is drawn as it is, with the defects marked.
    const io::HullInspection inspection = io::inspectHull(options.hull.spec, options.hull.loadOptions());
    if (inspection.problem.empty()) {
      throw;
    }
    renderDefects(inspection, options, view, size, out);
    return;
  }
  const io::LoadedHull& hull = *loaded;
  const bool closed = options.surface == "closed";
  const mesh::PanelMesh& panels = closed ? hull.closedHull : hull.wetted.mesh;
  if (panels.empty()) {
    throw InputError("--surface " + options.surface + ": " + hull.description + " has no " + options.surface +
                     " surface (try --surface " + (closed ? "wetted" : "closed") + ")");
  }

  render::HullSceneOptions scene;
  scene.view = view;
  scene.waterlines = hull.wetted.waterlines;
  scene.title = options.title ? *options.title
                              : hull.description + ", " + std::to_string(panels.panelCount()) + " " +
                                    (closed ? "panels (closed hull)" : "wetted panels");
  if (options.field != "none") {
    scene.field = render::meshField(panels, options.field);
  }
  render::writeHullPng(panels, scene, size, out);
  std::cout << "wrote " << out.string() << " (" << size.width << "x" << size.height << " px, "
            << panels.panelCount() << " panels, " << options.view << " view"
            << (options.field != "none" ? ", field " + options.field : std::string()) << ")\n";
}

#else

void runRender(const RenderOptions&) {
  throw InputError(
      "render: this helmwave-cli was built without the render library (configure with "
      "-DHELMWAVE_BUILD_RENDER=ON)");
}

#endif

void registerRenderCommand(CLI::App& application) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = application.add_subcommand(
      "render", "Render a hull panel mesh to a PNG file, headless (no X server or DISPLAY needed)");
  addHullOptions(command, options->hull);
  command->add_option("--field", options->field,
                      "colour panels by: none, area, aspect_ratio (quality), depth, hydrostatic_pressure, "
                      "normal_x, normal_y, normal_z (default none)");
  command->add_option("--view", options->view, "iso | side | top | bow (default iso)");
  command->add_option("--size", options->size, "image size WIDTHxHEIGHT in pixels (default 1600x1200)");
  command->add_option("--surface", options->surface, "wetted | closed (default wetted)")
      ->check(CLI::IsMember({"wetted", "closed"}));
  command->add_option("--title", options->title, "title text (default: hull description and panel count)");
  command->add_option("--out", options->out, "output PNG file")->required();
  command->callback([options]() { runRender(*options); });
}

}  // namespace

HELMWAVE_REGISTER_COMMAND(render, registerRenderCommand);

}  // namespace helmwave::cli
