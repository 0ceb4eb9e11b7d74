// mesh::refineToPanelCount and the seam classification on shapes with exact answers: a unit cube (flat
// faces, so splitting keeps every area, normal and the enclosed volume exactly) and a cube with one face
// split into hanging nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/mesh_checks.hpp"
#include "core/mesh/panel_mesh.hpp"
#include "core/mesh/refinement.hpp"
#include "core/mesh/seams.hpp"
#include "tests/mesh/unit_cube.hpp"

using helmwave::mesh::Panel;
using helmwave::mesh::PanelMesh;
using helmwave::mesh::VertexMatrix;

using helmwave::mesh::testing::unitCube;

TEST(Refinement, ReachesTheRequestedCountAndKeepsTheSurface) {
  const PanelMesh cube = unitCube();
  for (const Eigen::Index target : {7, 13, 100, 601}) {
    SCOPED_TRACE(target);
    const PanelMesh fine = helmwave::mesh::refineToPanelCount(cube, target);
    ASSERT_EQ(fine.panelCount(), target);
    EXPECT_NEAR(fine.totalArea(), 6.0, 1e-12);
    EXPECT_NEAR(helmwave::mesh::enclosedVolume(
                    fine.transformed(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -0.5))),
                1.0, 1e-12);
    // Largest first: no panel is more than twice the smallest (areas halve at each split).
    EXPECT_LE(fine.areas().maxCoeff(), 2.0 * fine.areas().minCoeff() + 1e-12);
    // Every new vertex lies on the cube's surface, and every normal is a face normal (out of the body).
    for (Eigen::Index p = 0; p < fine.panelCount(); ++p) {
      const Eigen::Vector3d outward = fine.centroids().row(p).transpose() - Eigen::Vector3d(0.5, 0.5, 0.5);
      EXPECT_NEAR(fine.normals().row(p).dot(outward), 0.5, 1e-12);
    }
    // Split edges are shared once both neighbours are split: what stays open are hanging nodes (seams with
    // no gap), never holes.
    const auto topology = helmwave::mesh::analyzeEdges(fine);
    const auto classes = helmwave::mesh::classifyOpenEdges(fine, topology, 1e-9, 0.0, false);
    EXPECT_TRUE(classes.holes.empty());
    EXPECT_TRUE(classes.waterline.empty());
    EXPECT_EQ(classes.seams.size(), topology.boundaryEdges.size());
    EXPECT_EQ(classes.largestSeamGap, 0.0);
  }
  EXPECT_EQ(helmwave::mesh::refineToPanelCount(cube, 3).panelCount(), 6) << "never coarsened";
}

TEST(Refinement, AMissingFaceIsAHoleNotASeam) {
  const PanelMesh cube = helmwave::mesh::refineToPanelCount(unitCube(), 60);
  std::vector<Panel> panels;
  for (Eigen::Index p = 0; p < cube.panelCount(); ++p) {
    if (cube.normals()(p, 0) < 0.5) {  // drop the face x = 1
      panels.push_back(cube.panels()[static_cast<std::size_t>(p)]);
    }
  }
  const PanelMesh open(cube.vertices(), panels);
  const auto topology = helmwave::mesh::analyzeEdges(open);
  const auto classes = helmwave::mesh::classifyOpenEdges(open, topology, 1e-3, 0.0, false);
  EXPECT_FALSE(classes.holes.empty());
  for (int e : classes.holes) {
    const auto& edge = topology.boundaryEdges[static_cast<std::size_t>(e)];
    EXPECT_NEAR(open.vertices()(edge[0], 0), 1.0, 1e-12) << "only the rim of the missing face is a hole";
    EXPECT_NEAR(open.vertices()(edge[1], 0), 1.0, 1e-12);
  }
}

TEST(Refinement, SidePanelsAreCutIntoStripsInDepth) {
  const PanelMesh cube = unitCube();
  for (const int strips : {1, 2, 5}) {
    SCOPED_TRACE(strips);
    const PanelMesh cut = helmwave::mesh::splitSidePanels(cube, strips);
    // The four vertical faces are cut, the top and the bottom are kept.
    ASSERT_EQ(cut.panelCount(), 2 + 4 * strips);
    EXPECT_NEAR(cut.totalArea(), 6.0, 1e-12);
    EXPECT_NEAR(helmwave::mesh::enclosedVolume(
                    cut.transformed(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -0.5))),
                1.0, 1e-12);
    for (Eigen::Index p = 0; p < cut.panelCount(); ++p) {
      const Eigen::Vector3d outward = cut.centroids().row(p).transpose() - Eigen::Vector3d(0.5, 0.5, 0.5);
      const Eigen::Vector3d normal = cut.normals().row(p).transpose();
      // Orientation kept: each normal is its face's outward normal.
      EXPECT_NEAR(normal.dot(outward), 0.5, 1e-12);
      if (std::abs(normal.z()) < 0.5) {
        EXPECT_NEAR(cut.areas()(p), 1.0 / strips, 1e-12) << "equal strips";
      }
    }
    // Every vertex sits at a fraction k / strips of the height; the faces beside each vertical edge share
    // its division points, so the cut cube is still closed and conforming.
    for (Eigen::Index v = 0; v < cut.vertexCount(); ++v) {
      const double level = cut.vertices()(v, 2) * strips;
      EXPECT_NEAR(level, std::round(level), 1e-12);
    }
    EXPECT_TRUE(helmwave::mesh::analyzeEdges(cut).boundaryEdges.empty());
  }
}
