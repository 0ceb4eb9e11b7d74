// Built-in hull meshes: closed and consistently oriented, exact waterline edge, counter-clockwise
// waterlines, panel counts near the target, and clear errors for bad specs.
#include <gtest/gtest.h>

#include <limits>
#include <map>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/mesh/mesh_building.hpp"
#include "tests/mesh/waterline_area.hpp"

using helmwave::InputError;
using helmwave::ParameterSpec;
using helmwave::mesh::BuiltinHull;
using helmwave::mesh::HullMeshOptions;
using helmwave::mesh::makeBuiltinHull;
using helmwave::mesh::PanelMesh;
using helmwave::mesh::test_support::signedArea;

namespace {

BuiltinHull build(const std::string& spec, std::optional<int> panels = std::nullopt,
                  std::optional<double> draft = std::nullopt, double trim = 0.0) {
  HullMeshOptions options;
  options.targetPanels = panels;
  options.draft = draft;
  options.trimDegrees = trim;
  return makeBuiltinHull(ParameterSpec::parse(spec), options);
}

/// Every edge is shared by exactly two panels that traverse it in opposite directions.
void expectClosedAndConsistent(const PanelMesh& mesh, const std::string& name) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& panel : mesh.panels()) {
    for (int c = 0; c < panel.cornerCount(); ++c) {
      ++directed[{panel.vertices[static_cast<std::size_t>(c)],
                  panel.vertices[static_cast<std::size_t>((c + 1) % panel.cornerCount())]}];
    }
  }
  int problems = 0;
  for (const auto& [edge, uses] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (uses != 1 || reverse == directed.end() || reverse->second != 1) {
      ++problems;
    }
  }
  EXPECT_EQ(problems, 0) << name << ": edges not shared by exactly two opposite panels";
}

}  // namespace

TEST(BuiltinHulls, ClosedHullsAreWatertightAndOriented) {
  for (const std::string spec : {"sphere:r=1", "hemisphere:r=1", "spheroid:a=5,b=1", "cylinder:r=1,draft=2",
                                 "box:L=10,B=4,T=2", "wigley", "wigley:L=3,B=0.3,T=0.1875,alpha=1"}) {
    const BuiltinHull hull = build(spec);
    expectClosedAndConsistent(hull.closedHull, spec);
    // Outward: the enclosed volume (divergence theorem, sum of n_x x dA) is positive.
    double volume = 0.0;
    for (Eigen::Index p = 0; p < hull.closedHull.panelCount(); ++p) {
      volume +=
          hull.closedHull.normals()(p, 0) * hull.closedHull.centroids()(p, 0) * hull.closedHull.areas()(p);
    }
    EXPECT_GT(volume, 0.0) << spec;
  }
}

TEST(BuiltinHulls, WettedSurfaceHasExactCounterClockwiseWaterline) {
  for (const std::string spec :
       {"hemisphere:r=1", "spheroid:a=5,b=1", "cylinder:r=1,draft=2", "box:L=10,B=4,T=2", "wigley"}) {
    const BuiltinHull hull = build(spec);
    EXPECT_LE(hull.wetted.mesh.bounds().second.z(), 0.0) << spec;
    ASSERT_EQ(hull.wetted.waterlines.size(), 1u) << spec;
    const auto& loop = hull.wetted.waterlines.front();
    EXPECT_EQ(loop.col(2).cwiseAbs().maxCoeff(), 0.0) << spec;  // exactly on z = 0
    EXPECT_GT(signedArea(loop), 0.0) << spec << ": waterline must run counter-clockwise seen from above";
    // The wetted surface is open only along the waterline.
    for (const auto& [a, b] : helmwave::mesh::boundaryEdges(hull.wetted.mesh)) {
      EXPECT_EQ(hull.wetted.mesh.vertices()(a, 2), 0.0) << spec;
      EXPECT_EQ(hull.wetted.mesh.vertices()(b, 2), 0.0) << spec;
    }
  }
}

TEST(BuiltinHulls, SubmergedSphereHasNoWaterline) {
  const BuiltinHull sphere = build("sphere:r=2", 800);
  EXPECT_TRUE(sphere.wetted.waterlines.empty());
  EXPECT_EQ(sphere.wetted.mesh.panelCount(), sphere.closedHull.panelCount());
  EXPECT_NEAR(sphere.wetted.mesh.bounds().first.z(), -2.0, 1e-12);
  EXPECT_NEAR(sphere.wetted.mesh.bounds().second.z(), 2.0, 1e-12);
}

TEST(BuiltinHulls, PanelCountFollowsTarget) {
  // Within 25 % of the requested wetted panel count for each shape.
  for (const std::string spec : {"sphere:r=1", "hemisphere:r=1", "spheroid:a=5,b=1", "cylinder:r=1,draft=2",
                                 "box:L=10,B=4,T=2", "wigley"}) {
    for (int target : {300, 3000}) {
      const auto count = static_cast<double>(build(spec, target).wetted.mesh.panelCount());
      EXPECT_NEAR(count / target, 1.0, 0.25) << spec << " target " << target;
    }
  }
}

TEST(BuiltinHulls, DraftAndTrimMoveTheWaterline) {
  // A box floated at 3 m of its 4 m depth: keel at -3 m; trimmed 1 deg bow down: bow deeper than stern.
  const BuiltinHull deep = build("box:L=10,B=4,T=2", 600, 3.0);
  EXPECT_NEAR(deep.wetted.mesh.bounds().first.z(), -3.0, 1e-12);
  const BuiltinHull trimmed = build("box:L=10,B=4,T=2", 600, 2.0, 1.0);
  const double bowKeel = -2.0 - 5.0 * std::tan(helmwave::degreesToRadians(1.0));
  EXPECT_NEAR(trimmed.wetted.mesh.bounds().first.z(), bowKeel, 1e-3);
  ASSERT_EQ(trimmed.wetted.waterlines.size(), 1u);
  EXPECT_GT(signedArea(trimmed.wetted.waterlines.front()), 0.0);
}

TEST(BuiltinHulls, BadSpecsGiveClearErrors) {
  auto message = [](const std::string& spec, std::optional<int> panels = std::nullopt,
                    std::optional<double> draft = std::nullopt) {
    try {
      build(spec, panels, draft);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("boat").find("unknown hull 'boat'"), std::string::npos);
  EXPECT_NE(message("sphere:raduis=1").find("raduis"), std::string::npos);
  EXPECT_NE(message("sphere:r=-1").find("r"), std::string::npos);
  EXPECT_NE(message("box:L=abc").find("abc"), std::string::npos);
  EXPECT_NE(message("box:L=10,B=4,T=2", -5).find("panel count -5"), std::string::npos);
  EXPECT_NE(message("cylinder:r=1,draft=2", std::nullopt, 5.0).find("draft"), std::string::npos);
  EXPECT_NE(message("spheroid:a=1,b=2").find("a >= b"), std::string::npos);
  EXPECT_NE(message("cylinder:r=1,draft=4,grading=1.5").find("grading"), std::string::npos);
}

// cylinder grading: the default (1) is the mesh without the key; grading=1 keeps the panel count of grading
// 0.5 and makes the top wet row (the hull side of the hull/free-surface junction) much thinner: pi^2 / (4
// n^2) of the draught for n rows, 0.022 m on the 800-panel r = 1, draft 4 cylinder (docs/drift.md).
TEST(BuiltinHulls, CylinderGradingThinsTheWaterlineRow) {
  const auto topRowHeight = [](const PanelMesh& wetted) {
    double lowestTop = 0.0;
    for (Eigen::Index p = 0; p < wetted.panelCount(); ++p) {
      double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
      for (int c = 0; c < wetted.panels()[static_cast<std::size_t>(p)].cornerCount(); ++c) {
        top = std::max(top, wetted.corner(p, c).z());
        bottom = std::min(bottom, wetted.corner(p, c).z());
      }
      if (std::abs(top) < 1e-12)
        lowestTop = std::min(lowestTop, bottom);
    }
    return -lowestTop;
  };
  const BuiltinHull plain = build("cylinder:r=1,draft=4", 800);
  const BuiltinHull half = build("cylinder:r=1,draft=4,grading=0.5", 800);
  const BuiltinHull graded = build("cylinder:r=1,draft=4,grading=1", 800);
  // The default is grading 1 (mesh::kCylinderDefaultGrading).
  EXPECT_EQ(plain.wetted.mesh.panelCount(), graded.wetted.mesh.panelCount());
  EXPECT_DOUBLE_EQ(topRowHeight(plain.wetted.mesh), topRowHeight(graded.wetted.mesh));
  EXPECT_EQ(graded.wetted.mesh.panelCount(), half.wetted.mesh.panelCount());
  EXPECT_NEAR(topRowHeight(graded.wetted.mesh), 0.0224, 0.001);
  EXPECT_GT(topRowHeight(half.wetted.mesh), 4.0 * topRowHeight(graded.wetted.mesh));
  EXPECT_NEAR(graded.wetted.mesh.areas().sum(), half.wetted.mesh.areas().sum(),
              1e-9 * half.wetted.mesh.areas().sum());
}

TEST(BuiltinHulls, S175ClosedAndClippable) {
  // The S-175 closed hull (deck at 11 m, transom, FP face) is watertight and outward at every draught.
  for (double draft : {3.0, 8.5, 9.5, 11.0}) {
    const BuiltinHull hull = build("s175", 2000, draft);
    expectClosedAndConsistent(hull.closedHull, "s175 draft " + std::to_string(draft));
    EXPECT_NEAR(hull.wetted.mesh.bounds().first.z(), -draft, 1e-9);
    ASSERT_EQ(hull.wetted.waterlines.size(), 1u);
    EXPECT_GT(signedArea(hull.wetted.waterlines.front()), 0.0);
  }
  // Trimmed: the clipper cuts the closed hull; still one closed, counter-clockwise waterline.
  const BuiltinHull trimmed = build("s175", 2000, 9.5, 1.0);
  ASSERT_EQ(trimmed.wetted.waterlines.size(), 1u);
  EXPECT_GT(signedArea(trimmed.wetted.waterlines.front()), 0.0);
}

// The S-175 wetted surface is mirror-symmetric about y = 0 (every panel's vertex set has a mirror panel), at
// the design draught and a shallow one, for two panel counts: the ship is, and a drift table's C_YW(chi) =
// -C_YW(360 - chi) needs it. The end faces used to be zipped from starboard to port where two rows have
// different division counts (the bow face below the waterline), which left three panels without a mirror.
TEST(BuiltinHulls, S175WettedSurfaceIsMirrorSymmetric) {
  for (const int panels : {800, 2000}) {
    for (const double draft : {6.0, 9.5}) {
      const BuiltinHull hull = build("s175", panels, draft);
      const PanelMesh& mesh = hull.wetted.mesh;
      // Panel centroids from the distinct corners (a triangle's repeated corner counted once).
      std::vector<Eigen::Vector3d> centroids;
      for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
        const int corners = mesh.panels()[static_cast<std::size_t>(p)].cornerCount();
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int c = 0; c < corners; ++c)
          sum += mesh.corner(p, c);
        centroids.push_back(sum / corners);
      }
      int unmatched = 0;
      for (const Eigen::Vector3d& centroid : centroids) {
        const Eigen::Vector3d mirrored(centroid.x(), -centroid.y(), centroid.z());
        double nearest = 1e300;
        for (const Eigen::Vector3d& other : centroids)
          nearest = std::min(nearest, (other - mirrored).norm());
        unmatched += nearest > 1e-9 * hull.length ? 1 : 0;
      }
      EXPECT_EQ(unmatched, 0) << panels << " panels, draft " << draft;
    }
  }
}

// The S-175's waterline has no near-coincident vertices at the FP face or the transom: the free-surface grid
// starts on this waterline (core/seakeeping/free_surface_grid.cpp), so its shortest segment is the grid's
// smallest spacing and sets the seakeeping time step. The FP face is 2 x 0.105 m wide on the waterline at the
// design draught (ShipX offsets, station 24); cut into the deck's 4 divisions it gave 0.0525 m segments.
// Required: the shortest segment is at least the whole FP face width (0.21 m) at 9.5 m, at least 0.2 m at the
// other draughts, and the end faces are no longer divided when they are narrower than the side segments next
// to them (at 2000 panels the 1.70 m transom waterline is cut in 2 instead of 4). The watertightness test
// above still applies.
TEST(BuiltinHulls, S175WaterlineHasNoTinySegmentsAtTheEnds) {
  for (const int panels : {500, 2000}) {
    for (const double draft : {3.0, 8.5, 9.5}) {
      const BuiltinHull hull = build("s175", panels, draft);
      ASSERT_EQ(hull.wetted.waterlines.size(), 1u);
      const auto& waterline = hull.wetted.waterlines.front();
      double shortest = std::numeric_limits<double>::infinity();
      for (Eigen::Index i = 0; i < waterline.rows(); ++i)
        shortest = std::min(shortest, (waterline.row((i + 1) % waterline.rows()) - waterline.row(i)).norm());
      const std::string name = "s175 " + std::to_string(panels) + " panels, draft " + std::to_string(draft);
      EXPECT_GE(shortest, draft == 9.5 ? 0.21 - 1e-6 : 0.2) << name;
      if (draft == 9.5) {
        // The FP face (x = 87.5 m) contributes exactly its two corner points to the waterline.
        int onFace = 0;
        for (Eigen::Index i = 0; i < waterline.rows(); ++i)
          onFace += std::abs(waterline(i, 0) - 87.5) < 1e-6 ? 1 : 0;
        EXPECT_EQ(onFace, 2) << name;
      }
    }
  }
}

TEST(BuiltinHulls, S175RejectsBadDraftAndParameters) {
  auto message = [](const std::string& spec, std::optional<double> draft) {
    try {
      build(spec, 1000, draft);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("s175", 11.5).find("draft 11.5"), std::string::npos);
  EXPECT_NE(message("s175", 0.2).find("draft 0.2"), std::string::npos);
  EXPECT_NE(message("s175:smooth=2", std::nullopt).find("smooth=2"), std::string::npos);
  EXPECT_NE(message("s175:L=100", std::nullopt).find("'L'"), std::string::npos);
}
