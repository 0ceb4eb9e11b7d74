// Clipping a closed hull at the waterline: exact results on boxes (flat panels), shared cut vertices,
// closed counter-clockwise waterlines, and the limiting cases (all below, all above, lid in the waterplane).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/mesh/clipping.hpp"
#include "core/mesh/mesh_building.hpp"
#include "tests/mesh/waterline_area.hpp"

using helmwave::ParameterSpec;
using helmwave::mesh::clipAtWaterline;
using helmwave::mesh::HullMeshOptions;
using helmwave::mesh::PanelMesh;
using helmwave::mesh::WettedSurface;
using helmwave::mesh::test_support::signedArea;

namespace {

PanelMesh closedHull(const std::string& spec, int panels) {
  HullMeshOptions options;
  options.targetPanels = panels;
  return helmwave::mesh::makeBuiltinHull(ParameterSpec::parse(spec), options).closedHull;
}

/// Volume below z = 0 closed by the waterplane: sum of n_x x_c A (exact for flat panels; the waterplane
/// has n_x = 0).
double enclosedVolume(const PanelMesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    volume += mesh.normals()(p, 0) * mesh.centroids()(p, 0) * mesh.areas()(p);
  }
  return volume;
}

}  // namespace

TEST(Clipping, TrimmedBoxKeepsItsVolumeExactly) {
  // A box 10 x 4 m floating at 2 m of its 4 m depth, trimmed 3 deg about midship on the waterline: the wedge
  // that emerges aft equals the one immersed forward (waterline stays clear of deck and keel corners), so the
  // volume stays L B T = 80 m^3; the waterplane is the rectangle L / cos(trim) by B.
  const PanelMesh box = closedHull("box:L=10,B=4,T=2", 400);
  const double trim = 3.0;
  const WettedSurface wetted = clipAtWaterline(helmwave::mesh::positionHull(box, 0.0, trim));
  EXPECT_NEAR(enclosedVolume(wetted.mesh), 80.0, 1e-9);
  ASSERT_EQ(wetted.waterlines.size(), 1u);
  EXPECT_NEAR(signedArea(wetted.waterlines.front()), 40.0 / std::cos(helmwave::degreesToRadians(trim)), 1e-9);
  EXPECT_LE(wetted.mesh.bounds().second.z(), 0.0);
  // Every open edge lies on the waterline: cut vertices are shared by neighbouring panels.
  for (const auto& [a, b] : helmwave::mesh::boundaryEdges(wetted.mesh)) {
    EXPECT_EQ(wetted.mesh.vertices()(a, 2), 0.0);
    EXPECT_EQ(wetted.mesh.vertices()(b, 2), 0.0);
  }
}

TEST(Clipping, RaisedBoxAtAnyHeightCutsPanels) {
  // The same box raised by 0.37 m (no vertex row at the new waterline): every side panel row crossing it is
  // cut; the immersed volume is L B (T - 0.37).
  const PanelMesh box = closedHull("box:L=10,B=4,T=2", 400);
  const WettedSurface wetted = clipAtWaterline(helmwave::mesh::positionHull(box, 0.37, 0.0));
  EXPECT_NEAR(enclosedVolume(wetted.mesh), 40.0 * (2.0 - 0.37), 1e-9);
  ASSERT_EQ(wetted.waterlines.size(), 1u);
  EXPECT_NEAR(signedArea(wetted.waterlines.front()), 40.0, 1e-9);
}

TEST(Clipping, FloatAtDraftPutsTheKeelAtMinusDraft) {
  const PanelMesh box = closedHull("box:L=10,B=4,T=2", 200);
  const PanelMesh floated = helmwave::mesh::floatAtDraft(
      box.transformed(Eigen::Matrix3d::Identity(), Eigen::Vector3d(3.0, -1.0, 7.5)), 1.25, 0.0);
  EXPECT_NEAR(floated.bounds().first.z(), -1.25, 1e-12);
  EXPECT_THROW(helmwave::mesh::floatAtDraft(box, -1.0, 0.0), helmwave::InputError);
  EXPECT_THROW(helmwave::mesh::positionHull(box, 0.0, 60.0), helmwave::InputError);
}

TEST(Clipping, OffsetSphereGivesOneCircularWaterline) {
  // Sphere r = 1 centred 0.3 m below the waterline: the waterline is a circle of radius sqrt(1 - 0.09)
  // (vertices on the sphere's chords: within 1 % of it at 2000 panels), counter-clockwise.
  const PanelMesh sphere = closedHull("sphere:r=1", 2000);
  const WettedSurface wetted = clipAtWaterline(helmwave::mesh::positionHull(sphere, -0.3, 0.0));
  ASSERT_EQ(wetted.waterlines.size(), 1u);
  const auto& loop = wetted.waterlines.front();
  EXPECT_GT(signedArea(loop), 0.0);
  for (Eigen::Index k = 0; k < loop.rows(); ++k) {
    EXPECT_NEAR(loop.row(k).head<2>().norm(), std::sqrt(0.91), 0.01 * std::sqrt(0.91));
    EXPECT_EQ(loop(k, 2), 0.0);
  }
}

TEST(Clipping, LimitingCases) {
  const PanelMesh sphere = closedHull("sphere:r=1", 500);
  const WettedSurface below = clipAtWaterline(helmwave::mesh::positionHull(sphere, -2.0, 0.0));
  EXPECT_EQ(below.mesh.panelCount(), sphere.panelCount());
  EXPECT_TRUE(below.waterlines.empty());
  const WettedSurface above = clipAtWaterline(helmwave::mesh::positionHull(sphere, 2.0, 0.0));
  EXPECT_TRUE(above.mesh.empty());
  EXPECT_TRUE(clipAtWaterline(PanelMesh()).mesh.empty());
  // The hemisphere's deck lies exactly in the waterplane: it is dropped, the bowl is kept.
  HullMeshOptions options;
  options.targetPanels = 400;
  const auto hemisphere = helmwave::mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1"), options);
  for (Eigen::Index p = 0; p < hemisphere.wetted.mesh.panelCount(); ++p) {
    EXPECT_LT(hemisphere.wetted.mesh.normals()(p, 2), 0.999);
  }
  EXPECT_EQ(hemisphere.wetted.waterlines.size(), 1u);
}
