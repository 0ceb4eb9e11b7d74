/// Three public meshes of other hydrodynamics tools load as they are published (issue 15, "Hulls as users
/// have them"): NEMOH's verification cylinder (.dat), the WAMIT cylinder of WEC-Sim's BEMIO example (.gdf)
/// and the float of WEC-Sim's RM3 device (CAD .stl). Files and provenance:
/// resources/reference/public-meshes/.
///
/// Each is loaded through the public hull loader (loadHull); the test checks the panel counts, that the hull
/// is accepted (no refused defect, closed waterlines), and its volume and waterplane area against values
/// that do not come from Helmwave:
/// - the exact polyhedron of the shape the file describes (regular N-gon prisms and frustums: exact for the
///   panels, so the only difference is the files' printed digits: 7 decimals in Cylinder.dat and float.stl,
///   tolerance 1e-5; 5 decimals in cyl.gdf, whose radius is 0.35 m to 4e-6 m, tolerance 5e-5);
/// - WAMIT's own hydrostatics where the source publishes them: cyl.gdf is exactly the mesh WAMIT ran
///   (cyl.hst, cyl.out), tolerance 1e-5 (WAMIT prints 6 digits); the RM3 float was run by WAMIT on a
///   different, finer mesh of a slightly different ring (float.gdf: 72-gons, inner radius 3.0 m instead of
///   the STL's 3.0385 m, bottom 0.028 m higher), so the STL is 0.35 % above WAMIT's volume and 0.27 % below
///   its waterplane: tolerance 1 %.
/// A wrong reader fails these: a lost NEMOH mirror copy halves V; a GDF reader that took WAMIT's lid panels
/// on z = 0 as wetted would change the wetted panel count and the divergence volume; an STL floated at its
/// file's z = 0 instead of 0.72 m lower (WEC-Sim's origin is the centre of gravity) is 28 % short.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/io/hull_loader.hpp"
#include "core/io/mesh_readers.hpp"
#include "tests/io/io_test_support.hpp"

namespace helmwave::io {
namespace {

std::filesystem::path publicMesh(const std::string& name) {
  return std::filesystem::path(HELMWAVE_RESOURCE_DIR) / "reference" / "public-meshes" / name;
}

/// Area [m^2] of the regular n-gon with circumradius r.
double polygonArea(int n, double r) {
  return 0.5 * n * r * r * std::sin(2.0 * kPi / n);
}

/// Second moment of area [m^4] of the regular n-gon with circumradius r about any axis through its centre:
/// A r^2 (1 + 2 cos^2(pi / n)) / 12 (r^4 pi / 4 in the limit of a circle).
double polygonInertia(int n, double r) {
  const double c = std::cos(kPi / n);
  return polygonArea(n, r) * r * r * (1.0 + 2.0 * c * c) / 12.0;
}

/// Sum of the signed plan areas of the waterlines (outer loops counter-clockwise, holes clockwise) [m^2].
double waterlineArea(const LoadedHull& hull) {
  double area = 0.0;
  for (const mesh::VertexMatrix& loop : hull.wetted.waterlines) {
    area += testing::signedPlanArea(loop);
  }
  return area;
}

/// The numbers WAMIT prints after `label` on its line in a .out excerpt (e.g. "Volumes (VOLX,VOLY,VOLZ)").
std::vector<double> wamitOutValues(const std::filesystem::path& file, const std::string& label) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find(label) != std::string::npos) {
      std::istringstream numbers(line.substr(line.find(':') + 1));
      std::vector<double> values;
      double value = 0.0;
      while (numbers >> value) {
        values.push_back(value);
      }
      return values;
    }
  }
  return {};
}

/// Cbar(i, j) of a WAMIT .hst file (`I J Cbar` lines after one header line; C = Cbar rho g for ULEN = 1).
double wamitHst(const std::filesystem::path& file, int i, int j) {
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  int row = 0;
  int column = 0;
  double value = 0.0;
  while (in >> row >> column >> value) {
    if (row == i && column == j) {
      return value;
    }
  }
  return 0.0;
}

void expectRelative(double value, double reference, double tolerance, const std::string& what) {
  EXPECT_NEAR(value / reference - 1.0, 0.0, tolerance)
      << what << ": " << value << " against " << reference << " (tolerance " << tolerance << ")";
}

/// NEMOH's verification cylinder (LHEEA/Nemoh, Verification/Cylinder/Cylinder.dat): a half mesh (ISYM = 1)
/// of a 24-gon prism, circumradius 5 m, draught 10 m, whose bottom rim has hanging nodes at the chord
/// midpoints of the side panels (a non-conforming seam). V = 10 * 12 * 25 sin 15 deg = 776.457 m^3.
TEST(PublicMeshes, NemohVerificationCylinderIsItsTwentyFourGonPrism) {
  const std::filesystem::path file = publicMesh("Cylinder.dat");
  const MeshFileContents contents = readMeshFile(file);
  EXPECT_EQ(contents.format, "NEMOH");
  EXPECT_EQ(contents.mesh.panelCount(), 600) << "300 panels in the file and their mirror copies";

  const LoadedHull hull = loadHull(file.string(), testing::fileRowsKept());
  EXPECT_FALSE(hull.defects.refused());
  EXPECT_FALSE(hull.defects.seams.empty()) << "the bottom rim's hanging nodes are a seam";
  EXPECT_TRUE(hull.closedHull.empty()) << "the file is the wetted surface, open at z = 0";
  EXPECT_EQ(hull.wetted.mesh.panelCount(), 600);
  ASSERT_EQ(hull.wetted.waterlines.size(), 1u);

  constexpr int kSides = 24;
  constexpr double kRadius = 5.0;
  constexpr double kDraft = 10.0;
  constexpr double kTolerance = 1e-5;
  const double area = polygonArea(kSides, kRadius);
  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
  expectRelative(h.volume, area * kDraft, kTolerance, "volume");
  expectRelative(testing::volumeIntegrals(hull.wetted.mesh).volume, area * kDraft, kTolerance,
                 "divergence-theorem volume");
  expectRelative(h.waterplaneArea, area, kTolerance, "waterplane area");
  expectRelative(waterlineArea(hull), area, kTolerance, "area inside the waterline");
  expectRelative(h.centerOfBuoyancy.z(), -0.5 * kDraft, kTolerance, "z_B");
  expectRelative(h.transverseInertia, polygonInertia(kSides, kRadius), kTolerance, "I_T");
  EXPECT_NEAR(hull.draft, kDraft, 1e-6);
}

/// The WAMIT cylinder of WEC-Sim's BEMIO example (examples/BEMIO/WAMIT/Cylinder/cyl.gdf, a Rhino export):
/// 1008 panels on a 48-gon, circumradius 0.35 m, draught 0.63 m, and 336 panels on the interior free surface
/// z = 0 (WAMIT's lid for irregular-frequency removal, IRR = 1), so the file is closed and the loader cuts
/// it at z = 0, keeping exactly the 1008 body panels that WAMIT counts as the body. WAMIT's hydrostatics of
/// this file: cyl.out (VOLZ 0.241762 m^3, z_B -0.315 m) and cyl.hst (C33 / rho g 0.3837489 m^2).
TEST(PublicMeshes, WamitCylinderFromWecSimHasWamitsHydrostatics) {
  const std::filesystem::path file = publicMesh("cyl.gdf");
  const MeshFileContents contents = readMeshFile(file);
  EXPECT_EQ(contents.format, "WAMIT GDF");
  EXPECT_EQ(contents.mesh.panelCount(), 1344);

  const LoadedHull hull = loadHull(file.string(), testing::fileRowsKept());
  EXPECT_FALSE(hull.defects.refused());
  EXPECT_EQ(hull.closedHull.panelCount(), 1344) << "body and lid together are the closed hull";
  EXPECT_EQ(hull.wetted.mesh.panelCount(), 1008) << "WAMIT's 'Total panels: 1008' (the lid is not wetted)";
  ASSERT_EQ(hull.wetted.waterlines.size(), 1u);
  EXPECT_EQ(hull.wetted.waterlines.front().rows(), 48) << "WAMIT's 'Waterline panels: 48'";

  const std::vector<double> volumes =
      wamitOutValues(publicMesh("cyl.out-body-parameters.txt"), "VOLX,VOLY,VOLZ");
  const std::vector<double> buoyancy =
      wamitOutValues(publicMesh("cyl.out-body-parameters.txt"), "(Xb,Yb,Zb)");
  const double wamitWaterplane = wamitHst(publicMesh("cyl.hst"), 3, 3);
  ASSERT_EQ(volumes.size(), 3u) << "cyl.out excerpt not read";
  ASSERT_EQ(buoyancy.size(), 3u);
  ASSERT_GT(wamitWaterplane, 0.38) << "cyl.hst not read";

  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
  expectRelative(h.volume, volumes[2], 1e-5, "volume against WAMIT's VOLZ");
  expectRelative(h.waterplaneArea, wamitWaterplane, 1e-5, "waterplane area against WAMIT's C33 / rho g");
  expectRelative(h.centerOfBuoyancy.z(), buoyancy[2], 1e-5, "z_B against WAMIT's");

  constexpr int kSides = 48;
  constexpr double kRadius = 0.35;
  constexpr double kDraft = 0.63;
  constexpr double kTolerance = 5e-5;  // the file's 5 decimals: radius 0.35 m to 4e-6 m
  expectRelative(h.volume, polygonArea(kSides, kRadius) * kDraft, kTolerance, "volume against the 48-gon");
  expectRelative(testing::volumeIntegrals(hull.wetted.mesh).volume, polygonArea(kSides, kRadius) * kDraft,
                 kTolerance, "divergence-theorem volume against the 48-gon");
  expectRelative(h.waterplaneArea, polygonArea(kSides, kRadius), kTolerance, "waterplane against the 48-gon");
  expectRelative(waterlineArea(hull), polygonArea(kSides, kRadius), kTolerance, "area inside the waterline");
  expectRelative(h.transverseInertia, polygonInertia(kSides, kRadius), kTolerance, "I_T against the 48-gon");
}

/// The float of WEC-Sim's RM3 point absorber (examples/RM3/geometry/float.stl, 516 triangles, closed): a
/// ring with a hole for the spar, origin at its centre of gravity, which floats 0.72 m below the waterline
/// (WAMIT's ZBODY in rm3.out): so the waterline is the file's z = +0.72 m and the draught is the lowest
/// vertex's 2.307979 m plus 0.72 m. Its polyhedron, from the file's vertices: outer wall a 62-gon of
/// circumradius 9.99998 m from z = -1.278669 m up, a frustum from there down to a 62-gon of 5.0292 m at
/// z = -2.307979 m (the same angles), a flat bottom, and a 36-gon hole of 3.038475 m through it all.
TEST(PublicMeshes, WecSimRm3FloatStlIsItsPolyhedronAndNearWamitsFloat) {
  const std::filesystem::path file = publicMesh("float.stl");
  const MeshFileContents contents = readMeshFile(file);
  EXPECT_EQ(contents.format, "STL");
  EXPECT_EQ(contents.mesh.panelCount(), 516);

  constexpr double kLowestVertex = -2.307979;  // file z [m]
  constexpr double kWaterline = 0.72;          // file z [m]
  HullLoadOptions options = testing::fileRowsKept();
  options.draft = kWaterline - kLowestVertex;
  const LoadedHull hull = loadHull(file.string(), options);
  EXPECT_FALSE(hull.defects.refused());
  EXPECT_EQ(hull.closedHull.panelCount(), 516);
  EXPECT_EQ(hull.wetted.mesh.panelCount(), 418) << "the deck's 98 triangles lie above the waterline";
  ASSERT_EQ(hull.wetted.waterlines.size(), 2u) << "outside and inside the ring";

  // The polyhedron, in file coordinates (z_w the waterline).
  constexpr double kOuterRadius = 9.99998;
  constexpr double kBottomRadius = 5.0292;
  constexpr double kHoleRadius = 3.038475;
  constexpr double kKnuckle = -1.278669;
  const double outer = polygonArea(62, kOuterRadius);
  const double bottom = polygonArea(62, kBottomRadius);
  const double hole = polygonArea(36, kHoleRadius);
  const double frustumHeight = kKnuckle - kLowestVertex;
  const double volume = outer * (kWaterline - kKnuckle) +
                        frustumHeight / 3.0 * (outer + bottom + std::sqrt(outer * bottom)) -
                        hole * (kWaterline - kLowestVertex);
  const double waterplane = outer - hole;

  const hydrostatics::Hydrostatics h = hydrostatics::computeHydrostatics(hull.wetted);
  constexpr double kTolerance = 1e-5;
  expectRelative(h.volume, volume, kTolerance, "volume against the polyhedron");
  expectRelative(testing::volumeIntegrals(hull.wetted.mesh).volume, volume, kTolerance,
                 "divergence-theorem volume against the polyhedron");
  expectRelative(h.waterplaneArea, waterplane, kTolerance, "waterplane against the polygons");
  expectRelative(waterlineArea(hull), waterplane, kTolerance, "area inside the waterlines");
  expectRelative(h.transverseInertia, polygonInertia(62, kOuterRadius) - polygonInertia(36, kHoleRadius),
                 kTolerance, "I_T against the polygons");

  // WAMIT's hydrostatics of its own, finer mesh of the float (body 1 of rm3.out and rm3.hst).
  const std::vector<double> volumes =
      wamitOutValues(publicMesh("rm3.out-body-parameters.txt"), "VOLX,VOLY,VOLZ");
  const double wamitWaterplane = wamitHst(publicMesh("rm3.hst"), 3, 3);
  ASSERT_EQ(volumes.size(), 3u) << "rm3.out excerpt not read";
  ASSERT_GT(wamitWaterplane, 280.0) << "rm3.hst not read";
  expectRelative(h.volume, volumes[2], 0.01, "volume against WAMIT's float.gdf");
  expectRelative(h.waterplaneArea, wamitWaterplane, 0.01, "waterplane against WAMIT's float.gdf");
}

}  // namespace
}  // namespace helmwave::io
