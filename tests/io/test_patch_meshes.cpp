/// Tests of patch-built meshes as real tools write them (issue 15): near-coincident vertices are welded,
/// non-conforming seams (T-junctions, hanging nodes, small cracks) are accepted, patches are oriented
/// outward, the waterline is closed across cracks, and what cannot be used (a hole, a higher-order GDF) is
/// refused with a message naming it. `--panels` refines a mesh file keeping its surface
/// (coarsening: test_mesh_coarsening.cpp).
///
/// References: the box of tests/data/meshes/make_seam_files.py (x in [-1, 1], y in [-0.5, 0.5], draught
/// 0.5 m): V = 1 m^3, B = (0, 0, -0.25) m, waterplane 2 m^2, BMt = 1/6 m, BMl = 2/3 m, exact for the
/// polyhedron; the seam files differ from it only by the vertex round-off (4e-7 m, so 1e-5 relative
/// tolerances) or by a 2e-4 m crack along the bow patch (the hydrostatics integrate tetrahedra from the
/// origin, so the crack's slot of 2e-4 x 1 x 0.5 m, 1e-4 m^3, is missing: tolerance 2e-4). And WAMIT's
/// own hydrostatics of the MSS tanker mesh (resources/reference/tanker-wamit/, tanker.hst and the body
/// parameters of tanker.out), within the 0.5 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/hull_loader.hpp"
#include "core/mesh/mesh_checks.hpp"
#include "core/mesh/refinement.hpp"
#include "core/mesh/seams.hpp"
#include "tests/io/io_test_support.hpp"

namespace helmwave::io {
namespace {

using testing::expectErrorMentioning;
using testing::meshData;

std::filesystem::path tankerFile(const std::string& name) {
  return std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "reference" / "tanker-wamit" / name;
}

bool hasNote(const LoadedHull& hull, const std::string& fragment) {
  for (const std::string& note : hull.notes) {
    if (note.find(fragment) != std::string::npos) {
      return true;
    }
  }
  return false;
}

void expectBoxHydrostatics(const LoadedHull& hull, double tolerance) {
  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
  EXPECT_NEAR(h.volume, 1.0, tolerance);
  EXPECT_LT((h.centerOfBuoyancy - Eigen::Vector3d(0.0, 0.0, -0.25)).norm(), tolerance);
  EXPECT_NEAR(h.waterplaneArea, 2.0, tolerance);
  EXPECT_NEAR(h.bmt, 1.0 / 6.0, tolerance);
  EXPECT_NEAR(h.bml, 2.0 / 3.0, tolerance);
  // The independent divergence-theorem integrals agree (io_test_support.hpp).
  EXPECT_NEAR(testing::volumeIntegrals(hull.wetted.mesh).volume, 1.0, tolerance);
  ASSERT_EQ(hull.wetted.waterlines.size(), 1u);
  EXPECT_NEAR(testing::signedPlanArea(hull.wetted.waterlines.front()), 2.0, 1e-3);
}

TEST(PatchMeshes, TJunctionsAndRoundOffInAWamitFileAreAccepted) {
  const LoadedHull hull = loadHull(meshData("seams/box_tjunctions.gdf").string(), {});
  EXPECT_TRUE(hasNote(hull, "welded")) << "the 4e-7 m round-off must be welded and counted";
  EXPECT_TRUE(hasNote(hull, "non-conforming seams"));
  EXPECT_FALSE(hull.defects.seams.empty());
  EXPECT_FALSE(hull.defects.refused());
  expectBoxHydrostatics(hull, 1e-5);
  // The waterline of the mesh itself is one closed loop of open edges on z = 0 (what the free-surface grid
  // starts from): every vertex on it has exactly two waterline edges.
  const mesh::EdgeTopology topology = mesh::analyzeEdges(hull.wetted.mesh);
  std::map<int, int> degree;
  for (const auto& edge : topology.boundaryEdges) {
    if (hull.wetted.mesh.vertices()(edge[0], 2) == 0.0 && hull.wetted.mesh.vertices()(edge[1], 2) == 0.0) {
      ++degree[edge[0]];
      ++degree[edge[1]];
    }
  }
  for (const auto& [vertex, count] : degree) {
    EXPECT_EQ(count, 2) << "waterline vertex " << vertex;
  }
}

TEST(PatchMeshes, CracksInANemohFileAreSeamsAndTheWaterlineIsClosedAcrossThem) {
  const LoadedHull hull = loadHull(meshData("seams/box_cracks.dat").string(), {});
  EXPECT_TRUE(hasNote(hull, "cracks up to 0.0002 m"));
  EXPECT_TRUE(hasNote(hull, "waterline: 2 crack(s)"));
  expectBoxHydrostatics(hull, 2e-4);
}

TEST(PatchMeshes, CadStlWithOwnVerticesPerTriangleIsAClosedHull) {
  const LoadedHull hull = loadHull(meshData("seams/cad_box.stl").string(), {});
  EXPECT_FALSE(hull.closedHull.empty()) << "a closed hull of patches is cut at z = 0";
  EXPECT_TRUE(hasNote(hull, "non-conforming seams"));
  expectBoxHydrostatics(hull, 1e-7);
  // Re-floating works for a closed hull of patches: draught 0.3 m gives V = 2 * 1 * 0.3.
  HullLoadOptions options;
  options.draft = 0.3;
  const LoadedHull deeper = loadHull(meshData("seams/cad_box.stl").string(), options);
  EXPECT_NEAR(hydrostatics::computeHydrostatics(deeper.wetted).volume, 0.6, 1e-7);
}

TEST(PatchMeshes, AHoleIsRefusedNamingThePanelAndItsLine) {
  expectErrorMentioning<MeshError>([] { loadHull(meshData("seams/box_hole.gdf").string(), {}); },
                                   {"box_hole.gdf", "open edges below the waterline", "a hole, not a seam",
                                    "line ", "of the file", "ISX/ISY", "render --hull"});
  // inspectHull returns the surface with the hole's edges instead of throwing.
  const HullInspection inspection = inspectHull(meshData("seams/box_hole.gdf").string(), {});
  EXPECT_NE(inspection.problem.find("a hole, not a seam"), std::string::npos);
  // Around the missing bottom quad, on each half: the three bottom neighbours' edges and the two edges of
  // the side patch that faced it.
  EXPECT_EQ(inspection.defects.holes.size(), 10u);
  EXPECT_FALSE(inspection.surface.empty());
}

TEST(PatchMeshes, HigherOrderGdfIsNotSupportedWithAClearMessage) {
  expectErrorMentioning<FileError>(
      [] { loadHull(meshData("seams/higher_order.gdf").string(), {}); },
      {"higher_order.gdf, line 4", "higher-order GDF", "IGDEF = -11", "not supported", "low-order"});
}

TEST(PatchMeshes, PatchesWithReversedNormalsAreTurnedOutward) {
  const LoadedHull hull = loadHull(meshData("seams/box_tjunctions.gdf").string(), {});
  const mesh::PanelMesh& wetted = hull.wetted.mesh;
  // Reverse the port side patch (normal +y): it has no shared edge with the other patches, and its own
  // enclosed-volume integral is zero, so only the whole-body test can turn it back.
  std::vector<mesh::Panel> panels = wetted.panels();
  int reversed = 0;
  for (Eigen::Index p = 0; p < wetted.panelCount(); ++p) {
    if (wetted.normals()(p, 1) > 0.99) {
      std::swap(panels[static_cast<std::size_t>(p)].vertices[1],
                panels[static_cast<std::size_t>(p)].vertices[3]);
      ++reversed;
    }
  }
  ASSERT_GT(reversed, 0);
  const mesh::OrientationResult oriented = mesh::orientPanels(mesh::PanelMesh(wetted.vertices(), panels));
  EXPECT_EQ(oriented.flippedPanels, reversed);
  const Eigen::Vector3d centre(0.0, 0.0, -0.25);
  for (Eigen::Index p = 0; p < wetted.panelCount(); ++p) {
    EXPECT_GT(oriented.mesh.normals().row(p).dot(oriented.mesh.centroids().row(p) - centre.transpose()), 0.0)
        << "panel " << p << " points into the box";
  }
}

TEST(PatchMeshes, PanelsOptionRefinesAMeshFileToTheRequestedCount) {
  HullLoadOptions options;
  options.targetPanels = 500;
  const LoadedHull hull = loadHull(meshData("seams/box_tjunctions.gdf").string(), options);
  EXPECT_EQ(hull.wetted.mesh.panelCount(), 500);
  EXPECT_TRUE(hasNote(hull, "refined by splitting"));
  expectBoxHydrostatics(hull, 1e-5);
  // Below the file's count it is coarsened (tests/io/test_mesh_coarsening.cpp), as far as its corners and
  // waterline allow: box.obj's 5 wetted quads are 10 triangles, the fewest that keep the box.
  options.targetPanels = 3;
  expectErrorMentioning<InputError>([&] { loadHull(meshData("box.obj").string(), options); },
                                    {"--panels 3", "box.obj", "cannot be coarsened below 10 panels"});
}

/// WAMIT's hydrostatics of the tanker mesh: tanker.hst (C = Cbar rho g, ULEN = 1) and the volume and centre
/// of buoyancy from the body parameters of tanker.out.
struct WamitHydrostatics {
  double volume = 0.0;
  Eigen::Vector3d centreOfBuoyancy = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> restoring = Eigen::Matrix<double, 6, 6>::Zero();
};

WamitHydrostatics readWamitHydrostatics(double rhoG) {
  WamitHydrostatics wamit;
  std::ifstream hst(tankerFile("tanker.hst"));
  int i = 0;
  int j = 0;
  double value = 0.0;
  while (hst >> i >> j >> value) {
    wamit.restoring(i - 1, j - 1) = value * rhoG;
  }
  std::ifstream out(tankerFile("tanker.out-body-parameters.txt"));
  std::string line;
  while (std::getline(out, line)) {
    const auto colon = line.find(':');
    std::istringstream numbers(colon == std::string::npos ? "" : line.substr(colon + 1));
    if (line.find("Volumes (VOLX,VOLY,VOLZ)") != std::string::npos) {
      double volx = 0.0;
      double voly = 0.0;
      numbers >> volx >> voly >> wamit.volume;  // VOLZ: the z-divergence volume, as Helmwave's
    } else if (line.find("Center of Buoyancy") != std::string::npos) {
      numbers >> wamit.centreOfBuoyancy.x() >> wamit.centreOfBuoyancy.y() >> wamit.centreOfBuoyancy.z();
    }
  }
  return wamit;
}

TEST(PatchMeshes, WamitTankerLoadsUnmodifiedWithWamitsHydrostatics) {
  EXPECT_EQ(loadHull(tankerFile("tanker.gdf").string(), testing::fileRowsKept()).wetted.mesh.panelCount(),
            4750);
  // The defaults add the automatic waterline strip (0.2 m, 2 % of the draught) on the 246 waterline panels.
  const LoadedHull hull = loadHull(tankerFile("tanker.gdf").string(), {});
  EXPECT_EQ(hull.wetted.mesh.panelCount(), 4750 + 246);
  EXPECT_TRUE(hasNote(hull, "non-conforming seams"));
  EXPECT_TRUE(hasNote(hull, "waterline strip of 0.2 m (automatic"));
  ASSERT_EQ(hull.wetted.waterlines.size(), 1u);
  // WAMIT's run: rho 1025 kg/m^3, g 9.80665 m/s^2, centre of gravity 2.5 m above the waterline (tanker.frc),
  // draught 10 m: KG = 12.5 m.
  constexpr double rho = 1025.0;
  hydrostatics::HydrostaticOptions settings;
  settings.density = rho;
  settings.gravity = kGravity;
  settings.kg = 12.5;
  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted, settings);
  const WamitHydrostatics wamit = readWamitHydrostatics(rho * kGravity);
  ASSERT_GT(wamit.volume, 9e4) << "tanker.out excerpt not read";
  constexpr double kTolerance = 0.005;  // the acceptance: 0.5 %
  EXPECT_NEAR(h.volume / wamit.volume - 1.0, 0.0, kTolerance);
  EXPECT_NEAR(h.centerOfBuoyancy.x() / wamit.centreOfBuoyancy.x() - 1.0, 0.0, kTolerance);
  EXPECT_NEAR(h.centerOfBuoyancy.z() / wamit.centreOfBuoyancy.z() - 1.0, 0.0, kTolerance);
  EXPECT_NEAR(h.centerOfBuoyancy.y(), 0.0, 1e-9);
  // WAMIT's C35 = -rho g int x dA has the sign of Helmwave's (docs/conventions.md); C44 and C55 include the
  // weight term -m g z_G in both.
  for (const auto& [i, j] : {std::pair{2, 2}, std::pair{2, 4}, std::pair{3, 3}, std::pair{4, 4}}) {
    SCOPED_TRACE("C" + std::to_string(i + 1) + std::to_string(j + 1));
    EXPECT_NEAR(h.restoringMatrix(i, j) / wamit.restoring(i, j) - 1.0, 0.0, kTolerance);
  }
}

TEST(PatchMeshes, RefiningTheTankerKeepsVolumeAndWaterplaneWithinATenthOfAPercent) {
  HullLoadOptions options;
  options.targetPanels = 8000;
  const LoadedHull coarse = loadHull(tankerFile("tanker.gdf").string(), {});
  const LoadedHull fine = loadHull(tankerFile("tanker.gdf").string(), options);
  EXPECT_EQ(fine.wetted.mesh.panelCount(), 8000);
  const hydrostatics::Hydrostatics a = hydrostatics::computeHydrostatics(coarse.wetted);
  const hydrostatics::Hydrostatics b = hydrostatics::computeHydrostatics(fine.wetted);
  EXPECT_NEAR(b.volume / a.volume - 1.0, 0.0, 1e-3);
  EXPECT_NEAR(b.waterplaneArea / a.waterplaneArea - 1.0, 0.0, 1e-3);
  ASSERT_EQ(fine.wetted.waterlines.size(), 1u);
}

/// The panels on the waterline of a hull (top corner at z = 0; with sidesOnly those leaning less than 30 deg
/// from vertical only): how many, and how deep the deepest reaches [m].
struct TopRow {
  int count = 0;
  double deepest = 0.0;
};

TopRow topRowOf(const LoadedHull& hull, bool sidesOnly) {
  TopRow row;
  for (Eigen::Index p = 0; p < hull.wetted.mesh.panelCount(); ++p) {
    const auto& panel = hull.wetted.mesh.panels()[static_cast<std::size_t>(p)];
    double top = -1e9;
    double bottom = 1e9;
    for (int c = 0; c < panel.cornerCount(); ++c) {
      const double z = hull.wetted.mesh.vertices()(panel.vertices[static_cast<std::size_t>(c)], 2);
      top = std::max(top, z);
      bottom = std::min(bottom, z);
    }
    if (top > -1e-9 && (!sidesOnly || std::abs(hull.wetted.mesh.normals()(p, 2)) < 0.5)) {
      ++row.count;
      row.deepest = std::max(row.deepest, -bottom);
    }
  }
  return row;
}

/// A cut of the file's panels keeps its volume and waterplane exactly, its one waterline and its wetted area
/// (a warped quadrilateral's parts follow its bilinear surface: 2e-6 apart on the tanker).
void expectTheSameFloatingSurface(const LoadedHull& file, const LoadedHull& cut) {
  const hydrostatics::Hydrostatics a = hydrostatics::computeHydrostatics(file.wetted);
  const hydrostatics::Hydrostatics b = hydrostatics::computeHydrostatics(cut.wetted);
  EXPECT_NEAR(b.volume / a.volume - 1.0, 0.0, 1e-12);
  EXPECT_NEAR(b.waterplaneArea / a.waterplaneArea - 1.0, 0.0, 1e-12);
  EXPECT_EQ(cut.wetted.waterlines.size(), 1u);
  EXPECT_NEAR(cut.wetted.mesh.totalArea() / file.wetted.mesh.totalArea() - 1.0, 0.0, 1e-5);
}

TEST(PatchMeshes, SideStripsCutTheTankersSidesAndKeepItsHydrostaticsExactly) {
  HullLoadOptions options;
  options.sideStrips = 4;
  options.waterlineRowDepth = 0.0;
  const LoadedHull file = loadHull(tankerFile("tanker.gdf").string(), testing::fileRowsKept());
  const LoadedHull cut = loadHull(tankerFile("tanker.gdf").string(), options);
  // 2096 of the 4750 wetted panels are side panels (|n_z| < 0.5): each becomes 4.
  EXPECT_EQ(cut.wetted.mesh.panelCount(), 4750 + 3 * 2096);
  EXPECT_TRUE(hasNote(cut, "--side-strips 4"));
  expectTheSameFloatingSurface(file, cut);
  // The top row is a quarter as deep: no waterline panel reaches below a quarter of the file's deepest one.
  EXPECT_NEAR(topRowOf(cut, true).deepest, 0.25 * topRowOf(file, true).deepest, 1e-9);
  // The automatic strip (0.2 m on panels deeper than 0.4 m) then leaves the side strips (0.18 m) alone and
  // cuts the 60 sloping waterline panels that they do not split.
  options.waterlineRowDepth.reset();
  EXPECT_EQ(loadHull(tankerFile("tanker.gdf").string(), options).wetted.mesh.panelCount(),
            4750 + 3 * 2096 + 60);
  options.targetPanels = 1000;
  expectErrorMentioning<InputError>([&] { loadHull(tankerFile("tanker.gdf").string(), options); },
                                    {"--side-strips 4", "--panels 1000", "give one of them"});
}

TEST(PatchMeshes, AWaterlineStripCutsTheTankersTopRowAndKeepsItsHydrostaticsExactly) {
  HullLoadOptions options;
  options.waterlineRowDepth = 0.2;
  const LoadedHull file = loadHull(tankerFile("tanker.gdf").string(), testing::fileRowsKept());
  const LoadedHull cut = loadHull(tankerFile("tanker.gdf").string(), options);
  const auto [fileTopRow, fileDeepest] = topRowOf(file, false);
  const auto [cutTopRow, cutDeepest] = topRowOf(cut, false);
  // Every panel on the file's waterline is deeper than 0.2 m and is cut once: 186 side panels and 60 that
  // lean more than 30 deg (the flare at the bow and the stern).
  EXPECT_EQ(fileTopRow, 246);
  EXPECT_GT(fileDeepest, 0.7);
  EXPECT_EQ(cut.wetted.mesh.panelCount(), file.wetted.mesh.panelCount() + fileTopRow);
  EXPECT_EQ(cutTopRow, fileTopRow);
  EXPECT_NEAR(cutDeepest, 0.2, 1e-9);
  EXPECT_TRUE(hasNote(cut, "--waterline-row-depth 0.2"));
  expectTheSameFloatingSurface(file, cut);
  // With side strips first: the strips' top row is cut again (0.71 / 4 > 0.1).
  options.sideStrips = 4;
  options.waterlineRowDepth = 0.1;
  const LoadedHull both = loadHull(tankerFile("tanker.gdf").string(), options);
  EXPECT_NEAR(topRowOf(both, false).deepest, 0.1, 1e-9);
  options.waterlineRowDepth = -0.2;
  expectErrorMentioning<InputError>([&] { loadHull(tankerFile("tanker.gdf").string(), options); },
                                    {"--waterline-row-depth", "or 0 to keep the file's rows"});
  options.sideStrips = 1;
  options.waterlineRowDepth = 0.2;
  options.targetPanels = 1000;
  expectErrorMentioning<InputError>([&] { loadHull(tankerFile("tanker.gdf").string(), options); },
                                    {"--waterline-row-depth 0.2", "--panels 1000", "give one of them"});
  // The automatic strip is 2 % of the draught (the same cut as 0.2 m here), and not with --panels.
  const LoadedHull automatic = loadHull(tankerFile("tanker.gdf").string(), {});
  EXPECT_EQ(automatic.wetted.mesh.panelCount(), cut.wetted.mesh.panelCount());
  EXPECT_NEAR(topRowOf(automatic, false).deepest, 0.02 * 10.0, 1e-9);
  HullLoadOptions refined;
  refined.targetPanels = 8000;
  const LoadedHull chosen = loadHull(tankerFile("tanker.gdf").string(), refined);
  EXPECT_EQ(chosen.wetted.mesh.panelCount(), 8000);
  EXPECT_TRUE(hasNote(chosen, "no automatic waterline strip with --panels"));
  HullLoadOptions builtin;
  builtin.waterlineRowDepth = 0.2;
  expectErrorMentioning<InputError>([&] { loadHull("s175", builtin); },
                                    {"--waterline-row-depth", "mesh files"});
}

/// The MSS FPSO's and semi-submersible's low-order meshes (cybergalactic/MSS, HYDRO/vessels_wamit/, MIT
/// licence), when they are in ../shared/reference/mss-wamit/ or $HELMWAVE_MSS_WAMIT_DIR (they are not in this
/// repository).
/// WAMIT computed its hydrostatics from the exact higher-order geometry (fpso.out, semisub.out: ILOWHI = 1),
/// so the low-order panels differ by their discretisation: the semi-submersible's columns are polygons
/// (-0.5 % volume, -0.7 % waterplane); tolerance 1 %, which a lost mirror copy or patch fails.
TEST(PatchMeshes, MssFpsoAndSemisubmersibleLoadWhenPresent) {
  const char* override = std::getenv("HELMWAVE_MSS_WAMIT_DIR");
  const std::filesystem::path folder =
      override != nullptr ? std::filesystem::path(override)
                          : std::filesystem::path(HELMWAVE_SHARED_DIR) / "reference" / "mss-wamit";
  struct Case {
    const char* file;
    double volume;          // VOLZ [m^3]
    double waterplaneArea;  // C(3,3) / rho g [m^2]
  };
  int found = 0;
  for (const Case& c : {Case{"fpso_low.gdf", 97960.8, 8316.7}, Case{"semisub_low.gdf", 50713.9, 973.14}}) {
    if (!std::filesystem::exists(folder / c.file)) {
      continue;
    }
    ++found;
    SCOPED_TRACE(c.file);
    const LoadedHull hull = loadHull((folder / c.file).string(), {});
    const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
    EXPECT_NEAR(h.volume / c.volume - 1.0, 0.0, 0.01);
    EXPECT_NEAR(h.waterplaneArea / c.waterplaneArea - 1.0, 0.0, 0.01);
  }
  if (found == 0) {
    GTEST_SKIP() << "no MSS meshes in " << folder.string();
  }
}

}  // namespace
}  // namespace helmwave::io
