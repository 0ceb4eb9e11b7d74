// Panel geometry (area, normal, centroid) on shapes with exact answers.
#include <gtest/gtest.h>

#include "core/common/errors.hpp"
#include "core/mesh/panel_mesh.hpp"
#include "tests/mesh/unit_cube.hpp"

using helmwave::mesh::Panel;
using helmwave::mesh::PanelMesh;
using helmwave::mesh::VertexMatrix;

using helmwave::mesh::testing::unitCube;

TEST(PanelMesh, CubeAreasNormalsCentroids) {
  const PanelMesh cube = unitCube();
  ASSERT_EQ(cube.panelCount(), 6);
  EXPECT_NEAR(cube.totalArea(), 6.0, 1e-14);
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  for (Eigen::Index p = 0; p < cube.panelCount(); ++p) {
    EXPECT_NEAR(cube.areas()(p), 1.0, 1e-14);
    // Outward: the normal points from the cube centre to the face centroid.
    const Eigen::Vector3d outward = (cube.centroids().row(p).transpose() - centre) * 2.0;
    EXPECT_NEAR((cube.normals().row(p).transpose() - outward).norm(), 0.0, 1e-14) << "panel " << p;
  }
}

TEST(PanelMesh, TriangleAndFlip) {
  VertexMatrix v(3, 3);
  v << 0, 0, 0, 2, 0, 0, 0, 3, 0;
  const PanelMesh mesh(v, {Panel::triangle(0, 1, 2)});
  EXPECT_NEAR(mesh.areas()(0), 3.0, 1e-14);
  EXPECT_NEAR(mesh.normals()(0, 2), 1.0, 1e-14);
  EXPECT_NEAR(mesh.centroids()(0, 0), 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(mesh.withFlippedNormals().normals()(0, 2), -1.0, 1e-14);
}

TEST(PanelMesh, MirrorKeepsNormalsOutward) {
  const PanelMesh cube = unitCube().transformed(Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -1));
  const PanelMesh image = cube.mirroredInZ();
  const Eigen::Vector3d centre(0.5, 0.5, 0.5);
  for (Eigen::Index p = 0; p < image.panelCount(); ++p) {
    const Eigen::Vector3d outward = (image.centroids().row(p).transpose() - centre) * 2.0;
    EXPECT_NEAR((image.normals().row(p).transpose() - outward).norm(), 0.0, 1e-14);
  }
}

TEST(PanelMesh, MergeVerticesCollapsesDuplicates) {
  const PanelMesh cube = unitCube();
  // Split into separate per-face vertices, then merge back.
  VertexMatrix v(24, 3);
  std::vector<Panel> panels;
  for (Eigen::Index p = 0; p < 6; ++p) {
    for (int c = 0; c < 4; ++c)
      v.row(4 * p + c) = cube.corner(p, c).transpose();
    const int b = static_cast<int>(4 * p);
    panels.push_back(Panel::quad(b, b + 1, b + 2, b + 3));
  }
  const PanelMesh merged = PanelMesh(v, panels).withMergedVertices(1e-9);
  EXPECT_EQ(merged.vertexCount(), 8);
  EXPECT_EQ(merged.panelCount(), 6);
  EXPECT_NEAR(merged.totalArea(), 6.0, 1e-14);
}

TEST(PanelMesh, RejectsBadIndicesAndNonFinite) {
  VertexMatrix v(3, 3);
  v << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  EXPECT_THROW(PanelMesh(v, {Panel::triangle(0, 1, 3)}), helmwave::MeshError);
  v(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PanelMesh(v, {Panel::triangle(0, 1, 2)}), helmwave::MeshError);
}
