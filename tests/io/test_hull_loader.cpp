/// Tests of loadHull (core/io/hull_loader) with mesh files: the same box in seven formats gives identical
/// hydrostatics, floating position (--draft, --trim, --scale) follows the documented rules, normals are
/// re-oriented with a note, and open or non-manifold meshes give MeshError naming the file.
///
/// Reference: the box x in [-1, 1], y in [-0.5, 0.5] floating at draught 0.5 m (tests/data/meshes/
/// make_box_files.py): V = 2 * 1 * 0.5 = 1 m^3, wetted area = 2 + 2 * (2 * 0.5) + 2 * (1 * 0.5) = 5 m^2,
/// B = (0, 0, -0.25) m, waterplane area 2 m^2, BMt = I_T / V = (2 * 1^3 / 12) / 1 = 1/6 m,
/// BMl = (1 * 2^3 / 12) / 1 = 2/3 m. Every value is exact for this polyhedron: tolerance 1e-12.
#include <gtest/gtest.h>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/hull_loader.hpp"
#include "core/mesh/mesh_checks.hpp"
#include "tests/io/io_test_support.hpp"

namespace helmwave::io {
namespace {

using testing::expectErrorMentioning;
using testing::meshData;

LoadedHull load(const std::string& name, const HullLoadOptions& options = {}) {
  return loadHull(meshData(name).string(), options);
}

bool hasNote(const LoadedHull& hull, const std::string& fragment) {
  for (const std::string& note : hull.notes) {
    if (note.find(fragment) != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(HullLoader, SameBoxFromEveryFormatGivesIdenticalHydrostatics) {
  const double tolerance = 1e-12;
  for (const std::string name : {"box.stl", "box_binary.stl", "box.obj", "box.ply", "box_binary_le.ply",
                                 "box_binary_be.ply", "box.off", "box.gdf", "box.dat"}) {
    SCOPED_TRACE(name);
    const LoadedHull hull = load(name);
    const mesh::PanelMesh& wetted = hull.wetted.mesh;
    // Independent divergence-theorem integrals (io_test_support.hpp).
    const testing::VolumeIntegrals integrals = testing::volumeIntegrals(wetted);
    EXPECT_NEAR(integrals.volume, 1.0, tolerance);
    EXPECT_LT((integrals.centre - Eigen::Vector3d(0.0, 0.0, -0.25)).norm(), tolerance);
    EXPECT_NEAR(wetted.totalArea(), 5.0, tolerance);
    // The project's hydrostatics module on the same surface.
    const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
    EXPECT_NEAR(h.volume, 1.0, tolerance);
    EXPECT_NEAR(h.displacementMass, kSeaWaterDensity, 1e3 * tolerance);
    EXPECT_LT((h.centerOfBuoyancy - Eigen::Vector3d(0.0, 0.0, -0.25)).norm(), tolerance);
    EXPECT_NEAR(h.waterplaneArea, 2.0, tolerance);
    EXPECT_NEAR(h.bmt, 1.0 / 6.0, tolerance);
    EXPECT_NEAR(h.bml, 2.0 / 3.0, tolerance);
    // One closed waterline, the 2 x 1 rectangle, counter-clockwise from above.
    ASSERT_EQ(hull.wetted.waterlines.size(), 1u);
    EXPECT_NEAR(testing::signedPlanArea(hull.wetted.waterlines.front()), 2.0, tolerance);
    EXPECT_NEAR(hydrostatics::waterlineLength(hull.wetted.waterlines), 6.0, tolerance);
    EXPECT_NEAR(hull.length, 2.0, tolerance);
    EXPECT_NEAR(hull.beam, 1.0, tolerance);
    EXPECT_NEAR(hull.draft, 0.5, tolerance);
    // Every wetted panel's normal points out of the box: its centroid moved along it leaves the box.
    for (Eigen::Index p = 0; p < wetted.panelCount(); ++p) {
      const Eigen::Vector3d outside = wetted.centroids().row(p) + 0.01 * wetted.normals().row(p);
      EXPECT_TRUE(std::abs(outside.x()) > 1.0 || std::abs(outside.y()) > 0.5 || outside.z() < -0.5)
          << "panel " << p;
    }
    EXPECT_FALSE(hasNote(hull, "flipped")) << "these files are already oriented outward";
    // A closed file keeps its closed hull; GDF and NEMOH hold only the wetted surface.
    const bool wettedOnly = name == "box.gdf" || name == "box.dat";
    EXPECT_EQ(hull.closedHull.empty(), wettedOnly);
  }
}

TEST(HullLoader, BuiltinBoxMatchesTheImportedBox) {
  // The same box from the "hulls" built-in: identical volume and waterplane (both exact).
  HullLoadOptions options;
  const LoadedHull builtin = loadHull("box:L=2,B=1,T=0.5", options);
  const hydrostatics::Hydrostatics a = hydrostatics::computeHydrostatics(builtin.wetted);
  const hydrostatics::Hydrostatics b = hydrostatics::computeHydrostatics(load("box.obj").wetted);
  EXPECT_NEAR(a.volume, b.volume, 1e-12);
  EXPECT_NEAR(a.waterplaneArea, b.waterplaneArea, 1e-12);
  EXPECT_NEAR(a.bmt, b.bmt, 1e-12);
}

TEST(HullLoader, DraftMovesTheLowestPointAndClipsAtTheWaterline) {
  HullLoadOptions options;
  options.draft = 0.3;
  const LoadedHull hull = load("box.obj", options);
  // Box moved up by 0.2: wetted part 2 x 1 x 0.3.
  EXPECT_NEAR(testing::volumeIntegrals(hull.wetted.mesh).volume, 0.6, 1e-12);
  EXPECT_NEAR(hull.draft, 0.3, 1e-12);
  EXPECT_NEAR(hull.wetted.mesh.bounds().first.z(), -0.3, 1e-12);
}

TEST(HullLoader, TrimIsBowDownAndKeepsTheVolume) {
  // Box at draught 0.5, trimmed 10 deg about the origin. The rotated box below z = 0 is, in box
  // coordinates, {z < x tan(theta)}: volume B * int_{-1}^{1} (x tan(theta) + 0.5) dx = 1 m^3 (the odd part
  // cancels, valid while tan(theta) < 0.5), and its x-moment B * int x (x tan + 0.5) dx = 2/3 tan(theta).
  HullLoadOptions options;
  options.draft = 0.5;
  options.trimDegrees = 10.0;
  const LoadedHull hull = load("box.stl", options);
  const testing::VolumeIntegrals integrals = testing::volumeIntegrals(hull.wetted.mesh);
  EXPECT_NEAR(integrals.volume, 1.0, 1e-12);
  const double theta = degreesToRadians(10.0);
  // Centre in box coordinates: (x_b, z_b) with x_b = (2/3) tan / 1; z_b = B int (z^2/2 from -0.5 to x tan)..
  // checked through the rotation: the box-frame x-moment is the rotated centre taken back.
  const Eigen::Vector3d centreInBox(
      std::cos(theta) * integrals.centre.x() - std::sin(theta) * integrals.centre.z(), 0.0,
      std::sin(theta) * integrals.centre.x() + std::cos(theta) * integrals.centre.z());
  EXPECT_NEAR(centreInBox.x(), 2.0 / 3.0 * std::tan(theta), 1e-12);
  // Bow down: the deepest point of the wetted surface is at the bow end (x > 0).
  Eigen::Index deepest = 0;
  hull.wetted.mesh.vertices().col(2).minCoeff(&deepest);
  EXPECT_GT(hull.wetted.mesh.vertices()(deepest, 0), 0.0);
}

TEST(HullLoader, ScaleMultipliesTheFileCoordinates) {
  HullLoadOptions options;
  options.scale = 2.0;
  // Box 4 x 2 x 2 centred on the waterline: wetted 4 x 2 x 1.
  EXPECT_NEAR(testing::volumeIntegrals(load("box.ply", options).wetted.mesh).volume, 8.0, 1e-12);
  options.scale = -1.0;
  expectErrorMentioning<InputError>([&] { load("box.ply", options); }, {"scale", "positive"});
}

TEST(HullLoader, InconsistentNormalsAreReorientedWithANote) {
  const LoadedHull partly = load("box_flipped.obj");
  EXPECT_TRUE(hasNote(partly, "normals of 3 of 6 panels flipped to point out of the body"));
  const LoadedHull inward = load("box_inward.off");
  EXPECT_TRUE(hasNote(inward, "normals of 6 of 6 panels flipped"));
  EXPECT_NEAR(hydrostatics::computeHydrostatics(partly.wetted).volume, 1.0, 1e-12);
  EXPECT_NEAR(hydrostatics::computeHydrostatics(inward.wetted).volume, 1.0, 1e-12);
}

TEST(HullLoader, OpenMeshAboveTheWaterlineNeedsAClosedHull) {
  expectErrorMentioning<MeshError>([] { load("box_open_top.obj"); },
                                   {"box_open_top.obj", "open (4 open edges", "a closed hull is needed"});
}

TEST(HullLoader, HalfHullWithoutSymmetryFlagIsOpenBelowTheWaterline) {
  expectErrorMentioning<MeshError>(
      [] { load("bad/half_without_symmetry.gdf"); },
      {"half_without_symmetry.gdf", "open edges below the waterline", "closed hull is needed", "ISX/ISY"});
}

TEST(HullLoader, NonManifoldMeshIsRefused) {
  expectErrorMentioning<MeshError>([] { load("bad/nonmanifold.obj"); },
                                   {"nonmanifold.obj", "shared by more than two panels (non-manifold)"});
}

TEST(HullLoader, UnknownNameWithoutExtensionIsAnInputError) {
  expectErrorMentioning<InputError>([] { loadHull("boxx:L=1", {}); }, {"unknown hull 'boxx:L=1'", "box"});
  expectErrorMentioning<FileError>([] { loadHull("/nonexistent/hull.stl", {}); },
                                   {"hull.stl", "no such file"});
}

TEST(HullLoader, OpenWettedSurfaceCannotBeRefloated) {
  HullLoadOptions options;
  options.draft = 0.5;  // its own draught: accepted
  EXPECT_NEAR(testing::volumeIntegrals(load("box.gdf", options).wetted.mesh).volume, 1.0, 1e-12);
  options.draft = 0.3;
  expectErrorMentioning<InputError>([&] { load("box.gdf", options); },
                                    {"box.gdf", "open wetted surface", "cannot be re-floated"});
  options.draft.reset();
  options.trimDegrees = 1.0;
  expectErrorMentioning<InputError>([&] { load("box.dat", options); }, {"box.dat", "cannot be re-floated"});
}

TEST(HullLoader, PanelsOptionRefinesAMeshFileKeepingItsHydrostatics) {
  HullLoadOptions options;
  options.targetPanels = 500;
  const LoadedHull hull = load("box.obj", options);
  EXPECT_TRUE(hasNote(hull, "refined by splitting the largest"));
  EXPECT_EQ(hull.wetted.mesh.panelCount(), 500);
  // Flat panels split on their edges: the polyhedron is unchanged.
  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
  EXPECT_NEAR(h.volume, 1.0, 1e-12);
  EXPECT_NEAR(h.waterplaneArea, 2.0, 1e-12);
  EXPECT_NEAR(h.bmt, 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(hull.wetted.mesh.totalArea(), 5.0, 1e-12);
}

}  // namespace
}  // namespace helmwave::io
