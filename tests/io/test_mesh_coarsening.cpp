/// Tests of `--panels N` below a mesh file's panel count (issue 15, "Hulls as users have them"): the wetted
/// surface is coarsened by edge collapse (core/io/mesh_coarsening.hpp) with its waterline kept. The issue's
/// acceptance: the panel count within 10 % of the request, volume and waterplane area within 0.1 % of the
/// file's. The reference is the uncoarsened mesh loaded the same way (the MSS tanker: 4750 wetted panels,
/// one waterline of 246 edges), and for the reference box its exact polyhedron (V = 1 m^3, waterplane 2 m^2).
#include <gtest/gtest.h>

#include <map>

#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/hull_loader.hpp"
#include "core/mesh/mesh_checks.hpp"
#include "core/mesh/seams.hpp"
#include "tests/io/io_test_support.hpp"

namespace helmwave::io {
namespace {

using testing::expectErrorMentioning;
using testing::meshData;

std::string tankerFile() {
  return (std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "reference" / "tanker-wamit" / "tanker.gdf")
      .string();
}

LoadedHull loadWithPanels(const std::string& file, int panels) {
  HullLoadOptions options;
  options.targetPanels = panels;
  return loadHull(file, options);
}

bool hasNote(const LoadedHull& hull, const std::string& fragment) {
  for (const std::string& note : hull.notes) {
    if (note.find(fragment) != std::string::npos) {
      return true;
    }
  }
  return false;
}

/// The open edges of the coarsened mesh are exactly the waterline: every one has both ends on z = 0
/// (exactly), none is a seam or a hole, and they form closed loops (two waterline edges at every waterline
/// vertex).
void expectOnlyAClosedWaterlineIsOpen(const mesh::PanelMesh& surface) {
  const mesh::EdgeTopology topology = mesh::analyzeEdges(surface);
  EXPECT_TRUE(topology.nonManifoldEdges.empty());
  const mesh::OpenEdgeClasses open = mesh::classifyOpenEdges(surface, topology);
  EXPECT_TRUE(open.seams.empty()) << open.seams.size() << " open edges below the waterline (seams)";
  EXPECT_TRUE(open.holes.empty()) << open.holes.size() << " open edges below the waterline (holes)";
  std::map<int, int> waterlineEdgesAt;
  for (const auto& [from, to] : topology.boundaryEdges) {
    EXPECT_EQ(surface.vertices()(from, 2), 0.0);
    EXPECT_EQ(surface.vertices()(to, 2), 0.0);
    ++waterlineEdgesAt[from];
    ++waterlineEdgesAt[to];
  }
  for (const auto& [vertex, count] : waterlineEdgesAt) {
    EXPECT_EQ(count, 2) << "waterline vertex " << vertex;
  }
}

void expectTankerCoarsenedTo(int panels) {
  SCOPED_TRACE("--panels " + std::to_string(panels));
  const LoadedHull file = loadHull(tankerFile(), testing::fileRowsKept());
  const LoadedHull coarse = loadWithPanels(tankerFile(), panels);
  ASSERT_EQ(file.wetted.mesh.panelCount(), 4750);
  EXPECT_NEAR(static_cast<double>(coarse.wetted.mesh.panelCount()) / panels, 1.0, 0.1);
  EXPECT_TRUE(hasNote(
      coarse, "coarsened from 4750 to " + std::to_string(coarse.wetted.mesh.panelCount()) + " panels"));
  EXPECT_TRUE(hasNote(coarse, "volume ")) << "the note gives the volume change";
  EXPECT_FALSE(hasNote(coarse, "waterline strip")) << "no strip, and no offer of one, on a coarsened surface";

  const hydrostatics::Hydrostatics before = hydrostatics::computeHydrostatics(file.wetted);
  const hydrostatics::Hydrostatics after = hydrostatics::computeHydrostatics(coarse.wetted);
  EXPECT_NEAR(after.volume / before.volume - 1.0, 0.0, 1e-3);
  EXPECT_NEAR(after.waterplaneArea / before.waterplaneArea - 1.0, 0.0, 1e-3);
  // The independent divergence-theorem integral agrees (io_test_support.hpp).
  EXPECT_NEAR(testing::volumeIntegrals(coarse.wetted.mesh).volume / before.volume - 1.0, 0.0, 1e-3);

  expectOnlyAClosedWaterlineIsOpen(coarse.wetted.mesh);
  // The waterline is the file's: the same loop of 246 points, on z = 0.
  ASSERT_EQ(coarse.wetted.waterlines.size(), 1u);
  ASSERT_EQ(file.wetted.waterlines.size(), 1u);
  const mesh::VertexMatrix& loop = coarse.wetted.waterlines.front();
  const mesh::VertexMatrix& original = file.wetted.waterlines.front();
  ASSERT_EQ(loop.rows(), original.rows());
  EXPECT_EQ(loop.col(2).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(testing::signedPlanArea(loop), testing::signedPlanArea(original));
  for (Eigen::Index i = 0; i < loop.rows(); ++i) {
    EXPECT_LT((original.rowwise() - loop.row(i)).rowwise().norm().minCoeff(), 1e-12)
        << "waterline point " << i;
  }
  // Normals still point out of the body: a positive volume (checked above) and every panel a triangle.
  for (const mesh::Panel& panel : coarse.wetted.mesh.panels()) {
    EXPECT_TRUE(panel.isTriangle());
  }
}

TEST(MeshCoarsening, TankerTo2000PanelsKeepsVolumeWaterplaneAndWaterline) {
  expectTankerCoarsenedTo(2000);
}

TEST(MeshCoarsening, TankerTo1000PanelsKeepsVolumeWaterplaneAndWaterline) {
  expectTankerCoarsenedTo(1000);
}

TEST(MeshCoarsening, RefineRequestOnTheTankerStillRefinesBySplitting) {
  const LoadedHull fine = loadWithPanels(tankerFile(), 6000);
  EXPECT_EQ(fine.wetted.mesh.panelCount(), 6000);
  EXPECT_TRUE(hasNote(fine, "refined by splitting the largest"));
  EXPECT_FALSE(hasNote(fine, "coarsened"));
  // Splitting leaves quadrilaterals quadrilaterals.
  int quads = 0;
  for (const mesh::Panel& panel : fine.wetted.mesh.panels()) {
    quads += panel.isTriangle() ? 0 : 1;
  }
  EXPECT_GT(quads, 5000);
}

TEST(MeshCoarsening, SeamsOfAPatchBuiltBoxAreClosedAndItsCornersKept) {
  // The box of make_seam_files.py with T-junctions on every seam (GDF half hull, 62 wetted panels) and as a
  // CAD STL with its own grid per face (80): coarsened, the polyhedron stays the box (the collapses on flat
  // faces keep it exactly; the corners are kept by the guards: normal turn, bounding box, volume budget).
  for (const auto& [file, panels] :
       {std::pair{"seams/box_tjunctions.gdf", 30}, std::pair{"seams/cad_box.stl", 40}}) {
    SCOPED_TRACE(file);
    const LoadedHull hull = loadWithPanels(meshData(file).string(), panels);
    EXPECT_NEAR(static_cast<double>(hull.wetted.mesh.panelCount()) / panels, 1.0, 0.1);
    EXPECT_TRUE(hasNote(hull, "coarsened from"));
    const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
    EXPECT_NEAR(h.volume, 1.0, 1e-5);
    EXPECT_NEAR(h.waterplaneArea, 2.0, 1e-5);
    EXPECT_NEAR(h.bmt, 1.0 / 6.0, 1e-5);
    expectOnlyAClosedWaterlineIsOpen(hull.wetted.mesh);
  }
  EXPECT_TRUE(
      hasNote(loadWithPanels(meshData("seams/box_tjunctions.gdf").string(), 30), "seam edges closed first"));
}

TEST(MeshCoarsening, RequestTheWaterlineCannotMeetIsRefusedNamingTheCount) {
  expectErrorMentioning<InputError>(
      [] { loadWithPanels(tankerFile(), 300); },
      {"--panels 300", "tanker.gdf", "cannot be coarsened below", "246 waterline edges", "ask for --panels"});
  expectErrorMentioning<InputError>([] { loadWithPanels(meshData("box.obj").string(), 0); },
                                    {"--panels must be a positive panel count (got 0)"});
}

TEST(MeshCoarsening, RequestOfTheFilesOwnCountKeepsItsPanels) {
  const LoadedHull kept = loadWithPanels(meshData("box.obj").string(), 5);
  EXPECT_EQ(kept.wetted.mesh.panelCount(), 5);
  EXPECT_TRUE(hasNote(kept, "is the file's count of wetted panels: kept"));
}

}  // namespace
}  // namespace helmwave::io
