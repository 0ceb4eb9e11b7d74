// mesh::refineToPanelCount and the seam classification on shapes with exact answers: a unit cube (flat
// faces, so splitting keeps every area, normal and the enclosed volume exactly) and a cube with one face
// split into hanging nodes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/common/errors.hpp"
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

// A box of depth 1 open at the waterline (z = 0), its sides in two rows of 0.5 m and leaning 16.7 deg in x
// (x += 0.3 z): only the top row's side panels are cut, at exactly the requested depth on every rising edge.
TEST(Refinement, TheWaterlineRowGetsATopStripOfTheRequestedDepth) {
  const PanelMesh rows = helmwave::mesh::splitSidePanels(unitCube(), 2);
  std::vector<Panel> wettedPanels;
  for (Eigen::Index p = 0; p < rows.panelCount(); ++p) {
    if (rows.normals()(p, 2) < 0.5) {  // drop the lid: the wetted surface ends on the waterline
      wettedPanels.push_back(rows.panels()[static_cast<std::size_t>(p)]);
    }
  }
  Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
  shear(0, 2) = 0.3;
  const PanelMesh box =
      PanelMesh(rows.vertices(), wettedPanels).transformed(shear, Eigen::Vector3d(-0.3, 0.0, -1.0));
  ASSERT_EQ(box.panelCount(), 9);
  const double area = box.totalArea();
  const PanelMesh cut = helmwave::mesh::splitWaterlineRow(box, 0.1);
  ASSERT_EQ(cut.panelCount(), 9 + 4) << "the four top-row side panels, each in two";
  EXPECT_NEAR(cut.totalArea(), area, 1e-12);
  // New vertices only at z = -0.1, one per rising edge of the top row (4 corners of the box), shared by the
  // two faces beside it: the cut box stays conforming, open only along the whole waterline edges.
  EXPECT_EQ(cut.vertexCount(), box.vertexCount() + 4);
  for (Eigen::Index v = box.vertexCount(); v < cut.vertexCount(); ++v) {
    EXPECT_NEAR(cut.vertices()(v, 2), -0.1, 1e-15);
  }
  const auto topology = helmwave::mesh::analyzeEdges(cut);
  EXPECT_EQ(topology.boundaryEdges.size(), 4u);
  for (const auto& edge : topology.boundaryEdges) {
    EXPECT_EQ(cut.vertices()(edge[0], 2), 0.0);
    EXPECT_EQ(cut.vertices()(edge[1], 2), 0.0);
  }
  // Orientation kept: every panel's normal is the normal of the box face it lies on.
  int strips = 0;
  for (Eigen::Index p = 0; p < cut.panelCount(); ++p) {
    bool matched = false;
    for (Eigen::Index q = 0; q < box.panelCount(); ++q) {
      matched = matched || cut.normals().row(p).dot(box.normals().row(q)) > 1.0 - 1e-12;
    }
    EXPECT_TRUE(matched) << "panel " << p;
    const auto& panel = cut.panels()[static_cast<std::size_t>(p)];
    double bottom = 0.0;
    for (int c = 0; c < panel.cornerCount(); ++c) {
      bottom = std::min(bottom, cut.vertices()(panel.vertices[static_cast<std::size_t>(c)], 2));
    }
    strips += std::abs(bottom + 0.1) < 1e-15 ? 1 : 0;
  }
  EXPECT_EQ(strips, 4);
  // A triangle on the waterline: a quadrilateral strip on top, the apex below.
  VertexMatrix corners(3, 3);
  corners << 0.0, 0.0, 0.0, 0.5, 0.0, -1.0, 1.0, 0.0, 0.0;
  const PanelMesh triangle(corners, {Panel::triangle(0, 1, 2)});
  const PanelMesh cutTriangle = helmwave::mesh::splitWaterlineRow(triangle, 0.25);
  ASSERT_EQ(cutTriangle.panelCount(), 2);
  EXPECT_FALSE(cutTriangle.panels()[0].isTriangle());
  EXPECT_TRUE(cutTriangle.panels()[1].isTriangle());
  EXPECT_NEAR(cutTriangle.areas()(0), 0.25 * (1.0 + 0.75) / 2.0, 1e-15);
  EXPECT_NEAR(cutTriangle.totalArea(), triangle.totalArea(), 1e-15);
  EXPECT_NEAR(cutTriangle.normals().row(0).dot(triangle.normals().row(0)), 1.0, 1e-15);
  EXPECT_NEAR(cutTriangle.normals().row(1).dot(triangle.normals().row(0)), 1.0, 1e-15);
  // A depth that the top row does not exceed cuts nothing; a depth that is not positive is refused.
  EXPECT_EQ(helmwave::mesh::splitWaterlineRow(box, 0.5).panelCount(), 9);
  EXPECT_EQ(helmwave::mesh::splitWaterlineRow(box, 0.7).panelCount(), 9);
  // With a cut-below depth: the top row (0.5 deep) is cut only when it reaches below it.
  EXPECT_EQ(helmwave::mesh::splitWaterlineRow(box, 0.1, 0.4).panelCount(), 9 + 4);
  EXPECT_EQ(helmwave::mesh::splitWaterlineRow(box, 0.1, 0.6).panelCount(), 9);
  EXPECT_THROW(helmwave::mesh::splitWaterlineRow(box, 0.1, 0.05), helmwave::InputError);
  EXPECT_THROW(helmwave::mesh::splitWaterlineRow(box, 0.0), helmwave::InputError);
  EXPECT_THROW(helmwave::mesh::splitWaterlineRow(box, std::nan("")), helmwave::InputError);
}
