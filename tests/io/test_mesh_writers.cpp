/// Round trips of the mesh writers (core/io/mesh_writers): a mesh written to .gdf, .stl and .vtp and read
/// back is the same surface (same vertices to the file's precision, same panel areas and normals), per-panel
/// fields survive in .vtp, the format follows the extension, and a failed write leaves no file behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/io/hull_loader.hpp"
#include "core/io/mesh_readers.hpp"
#include "core/io/mesh_writers.hpp"
#include "core/mesh/mesh_checks.hpp"
#include "tests/io/io_test_support.hpp"

namespace helmwave::io {
namespace {

using testing::meshData;

/// A small irregular surface: the NEMOH box with its vertices moved by irrational amounts so that a
/// round trip that lost digits would show.
mesh::PanelMesh irregularSurface() {
  const mesh::PanelMesh box = readMeshFile(meshData("box.dat")).mesh;
  mesh::VertexMatrix vertices = box.vertices();
  for (Eigen::Index v = 0; v < vertices.rows(); ++v) {
    vertices(v, 0) += 0.01 * std::sin(1.7 * static_cast<double>(v));
    vertices(v, 1) *= 1.0 + 1.0 / 3.0;
  }
  return mesh::PanelMesh(vertices, box.panels());
}

void expectSameSurface(const mesh::PanelMesh& written, const mesh::PanelMesh& read, double tolerance) {
  EXPECT_NEAR(read.totalArea(), written.totalArea(), tolerance * written.totalArea());
  const testing::VolumeIntegrals a = testing::volumeIntegrals(written);
  const testing::VolumeIntegrals b = testing::volumeIntegrals(read);
  EXPECT_NEAR(b.volume, a.volume, tolerance * std::abs(a.volume));
  EXPECT_LT((b.centre - a.centre).norm(), tolerance);
}

TEST(MeshWriters, GdfRoundTripKeepsPanelsExactly) {
  testing::ScratchDirectory scratch("gdf");
  const mesh::PanelMesh surface = irregularSurface();
  writeMesh(scratch.file("surface.gdf"), surface);
  const MeshFileContents back = readMeshFile(scratch.file("surface.gdf"));
  ASSERT_EQ(back.mesh.panelCount(), surface.panelCount());
  // 17 significant digits: the doubles come back bit for bit, panel by panel in the same order.
  EXPECT_EQ(back.mesh.vertexCount(), surface.vertexCount());
  for (Eigen::Index p = 0; p < surface.panelCount(); ++p) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(back.mesh.corner(p, c), surface.corner(p, c));
    }
  }
  EXPECT_EQ(mesh::orientPanels(back.mesh).flippedPanels, 0);
}

TEST(MeshWriters, GdfTriangleRepeatsItsLastVertexAndReadsBackAsTriangle) {
  testing::ScratchDirectory scratch("gdf_triangle");
  mesh::VertexMatrix vertices(3, 3);
  vertices << 0, 0, -1, 1, 0, -1, 0, 1, -1;
  writeGdf(scratch.file("t.gdf"), mesh::PanelMesh(vertices, {mesh::Panel::triangle(0, 1, 2)}));
  const MeshFileContents back = readMeshFile(scratch.file("t.gdf"));
  ASSERT_EQ(back.mesh.panelCount(), 1);
  EXPECT_TRUE(back.mesh.panels().front().isTriangle());
  EXPECT_DOUBLE_EQ(back.mesh.totalArea(), 0.5);
}

TEST(MeshWriters, StlRoundTripSplitsQuadsAndKeepsOrientation) {
  testing::ScratchDirectory scratch("stl");
  const mesh::PanelMesh surface = irregularSurface();
  writeMesh(scratch.file("surface.stl"), surface);
  // Binary STL: 80-byte header, count, 50 bytes per triangle; every panel here is a quad -> 2 triangles.
  EXPECT_EQ(std::filesystem::file_size(scratch.file("surface.stl")), 84u + 50u * 2u * 12u);
  const MeshFileContents back = readMeshFile(scratch.file("surface.stl"));
  EXPECT_EQ(back.mesh.panelCount(), 2 * surface.panelCount());
  EXPECT_EQ(back.mesh.vertexCount(), surface.vertexCount());
  // Single precision in STL: relative error ~ 1e-7. The quads are not planar after the perturbation, so the
  // split changes the area slightly: tolerance 1e-4 relative (the change is ~ 1e-5 here).
  expectSameSurface(surface, back.mesh, 1e-4);
  EXPECT_EQ(mesh::orientPanels(back.mesh).flippedPanels, 0) << "triangles must keep the panel's vertex order";
}

TEST(MeshWriters, VtpRoundTripKeepsMeshAndFields) {
  testing::ScratchDirectory scratch("vtp");
  const mesh::PanelMesh surface = irregularSurface();
  PanelFields fields;
  fields.scalars["pressure_Pa"] = Eigen::VectorXd::LinSpaced(surface.panelCount(), -1.0 / 3.0, 1e5);
  fields.vectors["velocity_m_per_s"] = surface.centroids() * 2.0;
  writeMesh(scratch.file("surface.vtp"), surface, fields);
  PanelFields back;
  const MeshFileContents read = readVtp(scratch.file("surface.vtp"), &back);
  ASSERT_EQ(read.mesh.panelCount(), surface.panelCount());
  for (Eigen::Index p = 0; p < surface.panelCount(); ++p) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(read.mesh.corner(p, c), surface.corner(p, c));
    }
  }
  ASSERT_EQ(back.scalars.count("pressure_Pa"), 1u);
  EXPECT_EQ(back.scalars["pressure_Pa"], fields.scalars["pressure_Pa"]);
  EXPECT_EQ(back.vectors["velocity_m_per_s"], fields.vectors["velocity_m_per_s"]);
  EXPECT_EQ(back.scalars["panel_area"], surface.areas());
  EXPECT_EQ(back.vectors["panel_normal"], surface.normals());
}

TEST(MeshWriters, VtpIsWellFormedPolyData) {
  testing::ScratchDirectory scratch("vtp_text");
  mesh::VertexMatrix vertices(4, 3);
  vertices << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  writeVtp(scratch.file("q.vtp"),
           mesh::PanelMesh(vertices, {mesh::Panel::triangle(0, 1, 2), mesh::Panel::triangle(0, 2, 3)}));
  std::ifstream in(scratch.file("q.vtp"));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0), 0u);
  EXPECT_NE(text.find("NumberOfPoints=\"4\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfPolys=\"2\""), std::string::npos);
  EXPECT_NE(text.find("          3 6\n"), std::string::npos) << "offsets of two triangles";
  EXPECT_NE(text.find("</VTKFile>\n"), std::string::npos);
}

TEST(MeshWriters, UnknownExtensionAndBadFieldsAreInputErrors) {
  testing::ScratchDirectory scratch("errors");
  const mesh::PanelMesh surface = irregularSurface();
  testing::expectErrorMentioning<InputError>(
      [&] { writeMesh(scratch.file("surface.obj"), surface); },
      {"surface.obj", "unknown mesh format '.obj'", ".vtp, .stl or .gdf"});
  PanelFields fields;
  fields.scalars["short"] = Eigen::VectorXd::Zero(3);
  testing::expectErrorMentioning<InputError>([&] { writeMesh(scratch.file("surface.vtp"), surface, fields); },
                                             {"scalar field 'short' has 3 values for 12 panels"});
  EXPECT_FALSE(std::filesystem::exists(scratch.file("surface.vtp")));
  testing::expectErrorMentioning<FileError>(
      [&] { writeMesh(scratch.file("missing_dir/surface.gdf"), surface); },
      {"missing_dir", "does not exist"});
}

TEST(MeshWriters, ExtensionIsCaseInsensitive) {
  testing::ScratchDirectory scratch("case");
  writeMesh(scratch.file("SURFACE.GDF"), irregularSurface());
  EXPECT_EQ(readMeshFile(scratch.file("SURFACE.GDF")).mesh.panelCount(), 12);
}

}  // namespace
}  // namespace helmwave::io

namespace helmwave::io {
namespace {

TEST(MeshWriters, BuiltinHullExportedAndReimportedFloatsTheSame) {
  // Wigley III (L = 3, B = 0.3, T = 0.1875 m): its closed hull written to .gdf, .vtp and .stl, read back
  // and clipped at z = 0 again must give the built-in's own wetted surface. GDF and VTP keep 17 digits:
  // tolerance 1e-12 relative on volume and area. STL is single precision (relative rounding 6e-8) and splits
  // each quad into two triangles: the volume stays within 1e-6, but the area of a non-planar quad (taken as
  // flat, half the diagonal cross product) is less than that of its two triangles, so the wetted area grows
  // (measured +1.0e-4 relative for the default Wigley mesh): area tolerance 3e-4 for STL.
  testing::ScratchDirectory scratch("wigley");
  const LoadedHull builtin = loadHull("wigley:L=3,B=0.3,T=0.1875", {});
  ASSERT_FALSE(builtin.closedHull.empty());
  const double reference = testing::volumeIntegrals(builtin.wetted.mesh).volume;
  const double referenceArea = builtin.wetted.mesh.totalArea();
  struct Case {
    std::string extension;
    double volumeTolerance;
    double areaTolerance;
  };
  for (const Case& format :
       {Case{".gdf", 1e-12, 1e-12}, Case{".vtp", 1e-12, 1e-12}, Case{".stl", 1e-6, 3e-4}}) {
    SCOPED_TRACE(format.extension);
    const auto path = scratch.file("wigley" + format.extension);
    writeMesh(path, builtin.closedHull);
    const LoadedHull back = loadHull(path.string(), testing::fileRowsKept());
    EXPECT_NEAR(testing::volumeIntegrals(back.wetted.mesh).volume, reference,
                format.volumeTolerance * reference);
    EXPECT_NEAR(back.wetted.mesh.totalArea(), referenceArea, format.areaTolerance * referenceArea);
    EXPECT_FALSE(std::any_of(back.notes.begin(), back.notes.end(), [](const std::string& note) {
      return note.find("flipped") != std::string::npos;
    })) << "the export keeps the outward orientation";
  }
}

}  // namespace
}  // namespace helmwave::io
