// Free-surface O-grid around a waterline: structure, extent, beach, orientation and the upwind operator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/free_surface_grid.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {
mesh::VertexMatrix circle(int count, double radius) {
  mesh::VertexMatrix points(count, 3);
  for (int i = 0; i < count; ++i) {
    const double angle = 2.0 * kPi * i / count;
    points.row(i) << radius * std::cos(angle), radius * std::sin(angle), 0.0;
  }
  return points;
}
/// Wigley-like waterline y = (B/2)(1 - (2x/L)^2), counter-clockwise.
mesh::VertexMatrix slenderWaterline(int perSide, double length, double beam) {
  mesh::VertexMatrix points(2 * perSide, 3);
  for (int i = 0; i < perSide; ++i) {
    const double x = length / 2 * std::cos(kPi * i / perSide);  // bow (x = L/2) to stern along the port side
    const double y = beam / 2 * (1.0 - 4.0 * x * x / (length * length));
    points.row(i) << x, y, 0.0;
    points.row(perSide + i) << -x, -y, 0.0;
  }
  return points;
}
}  // namespace

// The grid starts on the waterline, covers the requested extent, its panels lie on z = 0 with normals -z
// (into the fluid), tile the annulus without gaps (total area = pi (R^2 - a^2) of the polygonal annulus,
// 1e-9) and the beach is zero before its start and alpha ((s - s0)/lambda)^2 after it.
TEST(FreeSurfaceGrid, CircleStructureAreaAndBeach) {
  const double radius = 1.0;
  const double lambda = 6.0;
  FreeSurfaceGridOptions options;
  options.panelsAround = 40;
  options.domainWavelengths = 2.0;
  options.beachWavelengths = 1.0;
  options.beachStrength = 1.5;
  const FreeSurfaceGrid grid(circle(40, radius), lambda, lambda, options);
  EXPECT_EQ(grid.around(), 40);
  EXPECT_NEAR(grid.domainSize(), 12.0, 1e-9);
  EXPECT_NEAR(grid.beachStart(), 6.0, 1e-9);
  EXPECT_LE(grid.maximumRadialSpacing(), lambda / options.panelsPerWavelength + 1e-12);
  const auto& mesh = grid.mesh();
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    EXPECT_NEAR(mesh.normals()(p, 2), -1.0, 1e-12);
    EXPECT_NEAR(mesh.centroids()(p, 2), 0.0, 1e-15);
  }
  // Polygon areas: regular 40-gons of circumradius a and a + D.
  const auto polygonArea = [](double r) { return 0.5 * 40 * r * r * std::sin(2.0 * kPi / 40); };
  EXPECT_NEAR(mesh.totalArea(), polygonArea(radius + grid.domainSize()) - polygonArea(radius), 1e-9);
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    const double s = grid.distanceFromWaterline()(p);
    const double expected = s < 6.0 ? 0.0 : 1.5 * std::pow((s - 6.0) / lambda, 2);
    EXPECT_NEAR(grid.beachProfile()(p), expected, 1e-12);
  }
}

// At rest the automatic beach is at least kRestMinimumBeachLengths ship lengths wide: in waves shorter than
// half the ship it widens, and the domain grows so that the beach still starts 1.5 wave lengths out. A given
// beach width, and the moving frame's automatic one, get no such minimum.
TEST(FreeSurfaceGrid, AutomaticBeachAtRestIsAtLeastThreeQuartersOfTheShip) {
  const mesh::VertexMatrix waterline = slenderWaterline(30, 3.0, 0.3);  // extent 3 m
  const double lambda = 0.6;                                            // the ship is 5 wave lengths long
  FreeSurfaceGridOptions options;
  options.panelsAround = 60;
  const FreeSurfaceGrid automatic(waterline, lambda, lambda, options);
  EXPECT_NEAR(automatic.beachWidth(), kRestMinimumBeachLengths * 3.0, 1e-9);
  EXPECT_NEAR(automatic.beachStart(), (kRestDomainWavelengths - kRestBeachWavelengths) * lambda, 1e-9);
  EXPECT_NEAR(automatic.domainSize(), 0.9 + 2.25, 1e-9);
  const double outermost = automatic.beachProfile().maxCoeff();
  EXPECT_GT(outermost, kRestBeachStrength * std::pow(2.0, 2));  // deeper than a 1.5-wave-length beach reaches
  EXPECT_LE(outermost, kRestBeachStrength * std::pow(2.25 / lambda, 2) + 1e-12);

  FreeSurfaceGridOptions given = options;
  given.beachWavelengths = kRestBeachWavelengths;
  const FreeSurfaceGrid asGiven(waterline, lambda, lambda, given);
  EXPECT_NEAR(asGiven.beachWidth(), kRestBeachWavelengths * lambda, 1e-9);
  EXPECT_NEAR(asGiven.domainSize(), 3.0, 1e-9);  // one ship length

  const FreeSurfaceGridOptions moving = withAutomaticGridValues(options, GridDefaults::MovingFrame);
  EXPECT_EQ(moving.minimumBeachLengths, 0.0);
  EXPECT_EQ(withAutomaticGridValues(options, GridDefaults::Rest).minimumBeachLengths,
            kRestMinimumBeachLengths);
  EXPECT_EQ(withAutomaticGridValues(given, GridDefaults::Rest).minimumBeachLengths, 0.0);

  // In waves longer than twice the beach's bound (1.5 wave lengths >= 0.75 ship lengths) nothing changes.
  const FreeSurfaceGrid longWave(waterline, 2.0, 2.0, options);
  EXPECT_NEAR(longWave.beachWidth(), kRestBeachWavelengths * 2.0, 1e-9);
  EXPECT_NEAR(longWave.domainSize(), kRestDomainWavelengths * 2.0, 1e-9);

  FreeSurfaceGridOptions negative = given;
  negative.minimumBeachLengths = -1.0;
  EXPECT_THROW(FreeSurfaceGrid(waterline, lambda, lambda, negative), InputError);
}

// A slender (ship-like) waterline is fitted too: ring 0 reproduces the waterline points, rays do not cross.
TEST(FreeSurfaceGrid, SlenderWaterlineIsFitted) {
  const mesh::VertexMatrix waterline = slenderWaterline(30, 3.0, 0.3);
  FreeSurfaceGridOptions options;
  options.panelsAround = 60;
  const FreeSurfaceGrid grid(waterline, 2.0, 2.0, options);
  EXPECT_EQ(grid.around(), 60);
  for (int i = 0; i < grid.around(); ++i) {
    EXPECT_NEAR(grid.mesh().vertices().row(i).head<2>().norm(), waterline.row(i).head<2>().norm(), 1e-12);
  }
  for (Eigen::Index p = 0; p < grid.panelCount(); ++p)
    EXPECT_GT(grid.mesh().areas()(p), 0.0);
  EXPECT_GE(grid.domainSize(), 3.0 - 1e-12);  // at least one ship length (default minimumDomainLengths = 1)
}

namespace {
/// Smallest panel side [m] of the grid's rings from `firstRing` on (ring 0 shares the hull's waterline
/// segments and is left out).
double smallestSideFrom(const FreeSurfaceGrid& grid, int firstRing) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int k = firstRing; k < grid.radial(); ++k) {
    for (int i = 0; i < grid.around(); ++i) {
      const Eigen::Index p = grid.index(i, k);
      for (int c = 0; c < 4; ++c)
        smallest = std::min(smallest, (grid.mesh().corner(p, (c + 1) % 4) - grid.mesh().corner(p, c)).norm());
    }
  }
  return smallest;
}

/// Panel corners where the boundary turns left or not at all: panels run clockwise seen from above (normal
/// -z), so at every corner of a convex panel the boundary turns to the right (0 for an unfolded grid).
int concaveCorners(const FreeSurfaceGrid& grid) {
  int concave = 0;
  for (Eigen::Index p = 0; p < grid.panelCount(); ++p) {
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector3d first = grid.mesh().corner(p, (corner + 1) % 4) - grid.mesh().corner(p, corner);
      const Eigen::Vector3d second =
          grid.mesh().corner(p, (corner + 2) % 4) - grid.mesh().corner(p, (corner + 1) % 4);
      if (first.x() * second.y() - first.y() * second.x() >= 0.0)
        ++concave;
    }
  }
  return concave;
}

/// Largest distance [m] from a vertex's mirror image about y = 0 to the nearest vertex of its ring (0 for a
/// mirror-symmetric grid).
double mirrorAsymmetry(const FreeSurfaceGrid& grid) {
  const auto& vertices = grid.mesh().vertices();
  double worst = 0.0;
  for (int k = 0; k <= grid.radial(); ++k) {
    for (int i = 0; i < grid.around(); ++i) {
      const Eigen::Vector2d mirror(vertices(k * grid.around() + i, 0), -vertices(k * grid.around() + i, 1));
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = 0; j < grid.around(); ++j)
        nearest =
            std::min(nearest, (vertices.row(k * grid.around() + j).head<2>().transpose() - mirror).norm());
      worst = std::max(worst, nearest);
    }
  }
  return worst;
}
}  // namespace

// The S-175's waterline (2000-panel hull, lambda 175 m, the forward-speed grid values): with the vertices
// of each ring placed where their rays from the centroid cross it, the nearly parallel rays through the
// waterline vertices near the stem leave strips 0.19 m wide ahead of it out to the edge, which set the time
// step's stability limit (measured: 0.187 m; the DtN map's largest eigenvalue 13.3 1/m). By arc length
// (the default) every panel side beyond ring 0 is at least 0.8 m (measured 1.04 m; the waterline segments
// are 0.2-2.9 m), ring 0 is the waterline itself, every panel has positive area, and the grid is
// mirror-symmetric about y = 0 like the hull (1e-9 m).
TEST(FreeSurfaceGrid, ArcLengthRingsLeaveNoStripsAheadOfTheStem) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 2000;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("s175"), meshOptions);
  const mesh::VertexMatrix waterline = meshWaterline(hull.wetted.mesh);
  const FreeSurfaceGridOptions options = withAutomaticGridValues({}, GridDefaults::MovingFrame);
  FreeSurfaceGridOptions rayOptions = options;
  rayOptions.arcLengthRings = false;
  const FreeSurfaceGrid byArc(waterline, 175.0, 175.0, options);
  const FreeSurfaceGrid byRay(waterline, 175.0, 175.0, rayOptions);
  ASSERT_EQ(byArc.panelCount(), byRay.panelCount());
  EXPECT_LT(smallestSideFrom(byRay, 1), 0.3) << "the ray grid no longer shows the strips this guards against";
  EXPECT_GT(smallestSideFrom(byArc, 1), 0.8);
  const auto& vertices = byArc.mesh().vertices();
  for (int i = 0; i < byArc.around(); ++i)
    EXPECT_EQ(vertices.row(i), byRay.mesh().vertices().row(i));
  for (Eigen::Index p = 0; p < byArc.panelCount(); ++p)
    EXPECT_GT(byArc.mesh().areas()(p), 0.0) << "panel " << p;
  EXPECT_LT(mirrorAsymmetry(byArc), 1e-9);
}

// Every panel of the arc-length grid is a convex quadrilateral (what the source panels need) and the grid is
// mirror-symmetric, on the built-in hulls at several panel counts and grid settings. Guards a rounding trap:
// on the 866-panel S-175 the -y anchor ray passes exactly through a waterline vertex, and an arc length
// measured from the anchor's own arc position wrapped around the perimeter for that vertex, which put it on
// the port side of ring 1 (a self-intersecting panel that the source-panel constructor refused).
TEST(FreeSurfaceGrid, ArcLengthRingsGiveConvexSymmetricPanelsOnTheBuiltInHulls) {
  struct Case {
    const char* hull;
    int panels;
    double lambda;
    double panelsPerWavelength;
  };
  for (const Case& c :
       {Case{"s175", 800, 243.8, 6.0}, Case{"s175", 300, 175.0, 8.0}, Case{"s175", 2000, 100.0, 8.0},
        Case{"wigley", 400, 3.0, 8.0}, Case{"wigley", 1000, 4.5, 12.0},
        Case{"spheroid:a=5,b=1", 600, 20.0, 12.0}, Case{"box:L=10,B=4,T=2", 600, 20.0, 12.0}}) {
    mesh::HullMeshOptions meshOptions;
    meshOptions.targetPanels = c.panels;
    const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse(c.hull), meshOptions);
    FreeSurfaceGridOptions options;
    options.panelsPerWavelength = c.panelsPerWavelength;
    options.domainWavelengths = 1.5;
    options.beachWavelengths = 0.75;
    const FreeSurfaceGrid grid(meshWaterline(hull.wetted.mesh), c.lambda, c.lambda, options);
    EXPECT_EQ(concaveCorners(grid), 0) << c.hull << " " << c.panels;
    EXPECT_LT(mirrorAsymmetry(grid), 1e-6 * c.lambda) << c.hull << " " << c.panels;
  }
}

// On a circle with equal segments the arc-length rings are the ray rings (1e-9 m).
TEST(FreeSurfaceGrid, ArcLengthRingsOnACircleAreTheRayRings) {
  FreeSurfaceGridOptions options;
  options.panelsAround = 40;
  FreeSurfaceGridOptions rayOptions = options;
  rayOptions.arcLengthRings = false;
  const FreeSurfaceGrid byArc(circle(40, 1.0), 6.0, 6.0, options);
  const FreeSurfaceGrid byRay(circle(40, 1.0), 6.0, 6.0, rayOptions);
  ASSERT_EQ(byArc.mesh().vertices().rows(), byRay.mesh().vertices().rows());
  EXPECT_LT((byArc.mesh().vertices() - byRay.mesh().vertices()).cwiseAbs().maxCoeff(), 1e-9);
}

// W.grad f of a linear field f = 2x - 3y is W.(2, -3): the upwind stencils use tangents built from the same
// stencils, so the operator is exact for linear fields on any (stretched) grid; checked to 1e-9 for both
// signs of W on all rings but the first and last, where the flow may enter the grid and the radial derivative
// is set to zero.
TEST(FreeSurfaceGrid, ConvectiveOperatorOnLinearField) {
  FreeSurfaceGridOptions options;
  options.panelsAround = 64;
  options.growthRatio = 1.05;
  const FreeSurfaceGrid grid(circle(64, 1.0), 4.0, 4.0, options);
  Eigen::VectorXd field(grid.panelCount());
  for (Eigen::Index p = 0; p < grid.panelCount(); ++p) {
    field(p) = 2.0 * grid.mesh().centroids()(p, 0) - 3.0 * grid.mesh().centroids()(p, 1);
  }
  for (const double wx : {-1.5, 1.5}) {
    const Eigen::VectorXd derivative = grid.convectiveOperator(wx, 0.5) * field;
    const double expected = wx * 2.0 + 0.5 * -3.0;
    for (int k = 1; k < grid.radial() - 1; ++k) {
      for (int i = 0; i < grid.around(); ++i) {
        EXPECT_NEAR(derivative(grid.index(i, k)), expected, 1e-9) << i << " " << k;
      }
    }
  }
}

// Beside a slender hull the rays fan out and the grid cells are strongly skewed. The upwind operator must
// stay exact for linear fields and monotone there (non-negative diagonal, non-positive neighbours: an upwind,
// not a downwind, difference), for flow along the hull in both directions and obliquely. The first version
// chose the stencil direction from central tangents and had diagonals down to -2.6 U/m beside a Wigley hull;
// the free surface then diverged at Fn 0.3 whatever the time step.
TEST(FreeSurfaceGrid, ConvectiveOperatorIsUpwindAndExactOnSkewedGrid) {
  const mesh::VertexMatrix waterline = slenderWaterline(30, 3.0, 0.3);
  const FreeSurfaceGrid grid(waterline, 1.34, 1.34);
  Eigen::VectorXd field(grid.panelCount());
  for (Eigen::Index p = 0; p < grid.panelCount(); ++p)
    field(p) = 2.0 * grid.mesh().centroids()(p, 0) - 3.0 * grid.mesh().centroids()(p, 1);
  for (const Eigen::Vector2d& w :
       {Eigen::Vector2d(-1.6, 0.0), Eigen::Vector2d(1.6, 0.0), Eigen::Vector2d(-1.0, 0.7)}) {
    const Eigen::SparseMatrix<double> operatorMatrix = grid.convectiveOperator(w.x(), w.y());
    int negativeDiagonals = 0, positiveNeighbours = 0;
    for (int column = 0; column < operatorMatrix.outerSize(); ++column) {
      for (Eigen::SparseMatrix<double>::InnerIterator entry(operatorMatrix, column); entry; ++entry) {
        if (entry.row() == entry.col() && entry.value() < -1e-9)
          ++negativeDiagonals;
        if (entry.row() != entry.col() && entry.value() > 1e-9)
          ++positiveNeighbours;
      }
    }
    EXPECT_EQ(negativeDiagonals, 0) << w.transpose();
    EXPECT_EQ(positiveNeighbours, 0) << w.transpose();
    const Eigen::VectorXd derivative = operatorMatrix * field;
    const double expected = w.x() * 2.0 + w.y() * -3.0;
    int exact = 0;
    for (int k = 1; k < grid.radial() - 1; ++k) {
      for (int i = 0; i < grid.around(); ++i) {
        if (std::abs(derivative(grid.index(i, k)) - expected) < 1e-9)
          ++exact;
      }
    }
    // Exact everywhere inside (the first and last rings may be inflow boundaries).
    EXPECT_EQ(exact, grid.around() * (grid.radial() - 2)) << w.transpose();
  }
}

TEST(FreeSurfaceGrid, RejectsBadInput) {
  EXPECT_THROW(FreeSurfaceGrid(circle(2, 1.0), 1.0, 1.0), MeshError);
  EXPECT_THROW(FreeSurfaceGrid(circle(20, 1.0), -1.0, 1.0), InputError);
  FreeSurfaceGridOptions options;
  options.growthRatio = 0.5;
  EXPECT_THROW(FreeSurfaceGrid(circle(20, 1.0), 1.0, 1.0, options), InputError);
}

// The waterline taken from the wetted mesh's own boundary on z = 0 is one closed loop of the hemisphere's
// waterline vertices (all at radius 1, z = 0), as many as the hull mesh's waterline polyline.
TEST(FreeSurfaceGrid, MeshWaterlineIsTheHullBoundaryLoop) {
  mesh::HullMeshOptions options;
  options.targetPanels = 324;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1"), options);
  const mesh::VertexMatrix loop = meshWaterline(hull.wetted.mesh);
  ASSERT_EQ(loop.rows(), hull.wetted.waterlines.front().rows());
  for (Eigen::Index i = 0; i < loop.rows(); ++i) {
    EXPECT_NEAR(loop.row(i).head<2>().norm(), 1.0, 1e-9);
    EXPECT_EQ(loop(i, 2), 0.0);
  }
}

// waterlinePanelHeight is the height of the hull row meeting z = 0: on the 324-panel hemisphere (9 wet rows)
// the top row spans z = -cos(theta_8) .. 0 exactly, theta_8 = 80 degrees on the uniform mesh and
// 90 sin(80 degrees) on the waterline-graded one (hemisphere:grading=1); a submerged body (no panel edge on
// z = 0) is refused, and so is a grading outside [0, 1].
TEST(FreeSurfaceGrid, WaterlinePanelHeightIsTheTopHullRow) {
  mesh::HullMeshOptions options;
  options.targetPanels = 324;
  const auto uniform = mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1,grading=0"), options);
  EXPECT_NEAR(waterlinePanelHeight(uniform.wetted.mesh), std::cos(8.0 * kPi / 18.0), 1e-12);
  const auto graded = mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1,grading=1"), options);
  const double theta8 = 0.5 * kPi * std::sin(8.0 * kPi / 18.0);
  EXPECT_NEAR(waterlinePanelHeight(graded.wetted.mesh), std::cos(theta8), 1e-12);
  EXPECT_THROW(mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1,grading=2"), options), InputError);
  mesh::VertexMatrix corners(4, 3);
  corners << 0, 0, -1, 1, 0, -1, 1, 1, -1, 0, 1, -1;
  const mesh::PanelMesh submerged(corners, {mesh::Panel::quad(0, 1, 2, 3)});
  EXPECT_THROW(waterlinePanelHeight(submerged), MeshError);
}

namespace {
/// A tanker-like waterline (246 m by 46 m, counter-clockwise from the bow): a round bow, parallel sides and
/// a run converging on a flat transom, the sides in 1 m segments and the 16 m transom in six 2.7 m ones.
mesh::VertexMatrix unevenTankerWaterline() {
  std::vector<Eigen::Vector2d> points;
  const auto straight = [&points](const Eigen::Vector2d& from, const Eigen::Vector2d& to, int parts) {
    for (int s = 0; s < parts; ++s)
      points.push_back(from + (to - from) * (static_cast<double>(s) / parts));
  };
  for (int s = 0; s < 12; ++s) {  // bow quarter circle, port side
    const double angle = 0.5 * kPi * s / 12;
    points.emplace_back(102.0 + 23.0 * std::cos(angle), 23.0 * std::sin(angle));
  }
  straight({102.0, 23.0}, {-100.0, 23.0}, 202);
  straight({-100.0, 23.0}, {-125.0, 8.0}, 29);
  straight({-125.0, 8.0}, {-125.0, -8.0}, 6);
  straight({-125.0, -8.0}, {-100.0, -23.0}, 29);
  straight({-100.0, -23.0}, {102.0, -23.0}, 202);
  for (int s = 0; s < 12; ++s) {
    const double angle = -0.5 * kPi + 0.5 * kPi * s / 12;
    points.emplace_back(102.0 + 23.0 * std::cos(angle), 23.0 * std::sin(angle));
  }
  mesh::VertexMatrix waterline(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    waterline.row(static_cast<Eigen::Index>(i)) << points[i].x(), points[i].y(), 0.0;
  return waterline;
}
}  // namespace

// Uneven waterline segments (fine sides beside a coarse transom, as on the MSS tanker refined with --panels
// or with --fs-first-spacing hull-row): the ring vertices move from the waterline's spacing to even spacing
// gradually, so that no panel folds at the transom corners (before: two self-intersecting panels at the
// corners, "non-convex or self-intersecting quadrilateral panel" from the solver), and along the straight
// side a vertex drifts along the rings by less than twice the distance it goes out: at most half of it from
// the blend, the rest from the rings' growth around the corners that the arc-length placement shares out
// (up to pi/2 for the quarter turn of an anchor span). Measured 1.48 for both first spacings; the fast blend
// gave 8.8 and folded panels.
TEST(FreeSurfaceGrid, UnevenWaterlineSegmentsGiveUnfoldedPanels) {
  for (const double firstSpacing : {0.0, 0.4}) {
    FreeSurfaceGridOptions options;
    options.firstSpacing = firstSpacing;
    options.domainWavelengths = 1.0;
    options.beachWavelengths = 0.5;
    const FreeSurfaceGrid grid(unevenTankerWaterline(), 200.0, 200.0, options);
    EXPECT_EQ(concaveCorners(grid), 0) << "first spacing " << firstSpacing;
    // Drift along the port side's straight part (x in [-80, 80], y = 23): tangential over normal step.
    const auto& vertices = grid.mesh().vertices();
    double worstDrift = 0.0;
    for (int i = 0; i < grid.around(); ++i) {
      const Eigen::Vector2d start = vertices.row(grid.index(i, 0)).head<2>().transpose();
      if (std::abs(start.x()) > 80.0 || std::abs(start.y() - 23.0) > 1e-9)
        continue;
      for (int k = 1; k <= 3; ++k) {
        const Eigen::Vector2d step =
            (vertices.row(grid.index(i, k)) - vertices.row(grid.index(i, k - 1))).head<2>().transpose();
        worstDrift = std::max(worstDrift, std::abs(step.x()) / std::abs(step.y()));
      }
    }
    EXPECT_LT(worstDrift, 2.0) << "first spacing " << firstSpacing;
  }
}

// The automatic beach strength at rest keeps alpha W^3 (the edge's round-trip reflection) on beaches narrower
// than the default 1.5 wave lengths, and the default on wider ones; the moving frame keeps its 1.
TEST(FreeSurfaceGrid, AutomaticBeachStrengthGrowsOnAShortBeachAtRest) {
  EXPECT_DOUBLE_EQ(automaticBeachStrength(GridDefaults::Rest, kRestBeachWavelengths), kRestBeachStrength);
  EXPECT_DOUBLE_EQ(automaticBeachStrength(GridDefaults::Rest, 3.0), kRestBeachStrength);
  EXPECT_NEAR(automaticBeachStrength(GridDefaults::Rest, 0.75), 1.6, 1e-12);
  EXPECT_NEAR(automaticBeachStrength(GridDefaults::Rest, 1.0), 0.675, 1e-12);
  for (const double width : {0.5, 0.75, 1.0, 1.25}) {
    const double alpha = automaticBeachStrength(GridDefaults::Rest, width);
    EXPECT_NEAR(alpha * width * width * width,
                kRestBeachStrength * kRestBeachWavelengths * kRestBeachWavelengths * kRestBeachWavelengths,
                1e-12);
  }
  EXPECT_DOUBLE_EQ(automaticBeachStrength(GridDefaults::MovingFrame, 0.75), kMovingBeachStrength);
  EXPECT_DOUBLE_EQ(automaticBeachStrength(GridDefaults::Broadband, 0.75), kMovingBeachStrength);
  // withAutomaticGridValues takes the strength after the width, and keeps a given strength.
  FreeSurfaceGridOptions options;
  options.beachWavelengths = 0.75;
  EXPECT_NEAR(withAutomaticGridValues(options, GridDefaults::Rest).beachStrength, 1.6, 1e-12);
  options.beachStrength = 0.3;
  EXPECT_DOUBLE_EQ(withAutomaticGridValues(options, GridDefaults::Rest).beachStrength, 0.3);
  EXPECT_DOUBLE_EQ(withAutomaticGridValues(FreeSurfaceGridOptions{}, GridDefaults::Rest).beachStrength,
                   kRestBeachStrength);
}
