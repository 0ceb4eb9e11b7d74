// Analytic built-in hulls: sphere, hemisphere, prolate spheroid, vertical cylinder, box.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/mesh/hull_shapes.hpp"
#include "core/mesh/mesh_building.hpp"

namespace helmwave::mesh::detail {
namespace {

int atLeast(int minimum, double value) {
  return std::max(minimum, static_cast<int>(std::lround(value)));
}

/// Rounds up to a multiple of m (at least m).
int multipleOf(int m, double value) {
  return m * std::max(1, static_cast<int>(std::lround(value / m)));
}

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// Sphere of radius r centred at (0, 0, zc) from the south pole up to polar angle thetaTop (pi: whole
/// sphere); latitude rows uniform in the polar angle, `longitudes` meridians (even), triangles at the poles.
PanelMesh sphereSurface(double r, double zc, int latitudes, int longitudes, double thetaTop) {
  GridPatch patch(latitudes + 1, longitudes + 1);
  for (int i = 0; i <= latitudes; ++i) {
    const double theta = thetaTop * i / latitudes;
    for (int j = 0; j <= longitudes; ++j) {
      const double phi = 2.0 * kPi * j / longitudes;
      patch.at(i, j) = Eigen::Vector3d(r * std::sin(theta) * std::cos(phi),
                                       r * std::sin(theta) * std::sin(phi), zc - r * std::cos(theta));
    }
  }
  return orientedAwayFrom(patch.toMesh(), Eigen::Vector3d(0.0, 0.0, zc));
}

/// Flat disc of radius r at height z centred on the z axis: rings clustered toward the rim, triangles at
/// the centre. Oriented away from `inside`.
PanelMesh disc(double r, double z, int rings, int longitudes, const Eigen::Vector3d& inside) {
  const std::vector<double> radii = endClusteredNodes(rings, 0.0, r, 0.5);
  GridPatch patch(rings + 1, longitudes + 1);
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j <= longitudes; ++j) {
      const double phi = 2.0 * kPi * j / longitudes;
      const double rho = radii[static_cast<std::size_t>(i)];
      patch.at(i, j) = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z);
    }
  }
  return orientedAwayFrom(patch.toMesh(), inside);
}

/// z nodes from bottom to top with a node exactly at 0 (when bottom < 0 < top): the wet part clustered at
/// both ends (keel corner and waterline), the dry part uniform.
std::vector<double> verticalNodes(double bottom, double top, double spacing, double clustering) {
  std::vector<double> nodes;
  const double wetTop = std::min(top, 0.0);
  if (wetTop > bottom) {
    nodes = cosineNodes(atLeast(2, (wetTop - bottom) / spacing), bottom, wetTop, clustering);
  } else {
    nodes.push_back(bottom);
  }
  if (top > 0.0) {
    const double dryBottom = std::max(bottom, 0.0);
    const std::vector<double> dry = uniformNodes(atLeast(1, (top - dryBottom) / spacing), dryBottom, top);
    nodes.insert(nodes.end(), dry.begin() + 1, dry.end());
  }
  return nodes;
}

}  // namespace

ClosedShape makeSphere(const ParameterSpec& spec, const HullMeshOptions& options) {
  spec.allowOnly({"r"});
  const double r = spec.positiveNumber("r", 1.0);
  ClosedShape shape;
  shape.length = 2.0 * r;
  shape.beam = 2.0 * r;
  const int panels = targetPanelCount(options, 800, spec.text());
  double zc = 0.0;
  if (options.draft) {
    shape.draft = resolveDraft(options, r, 2.0 * r, spec.text());
    zc = r - shape.draft;
    shape.description = "sphere r=" + number(r) + " m floating at draft " + number(shape.draft) + " m";
  } else {
    shape.draft = r;  // centre on the origin, fully submerged: no waterline
    shape.submerged = true;
    shape.description = "sphere r=" + number(r) + " m, submerged, centre at the origin";
  }
  if (!options.draft) {
    const int latitudes = 2 * atLeast(2, std::sqrt(panels / 2.0) / 2.0);
    shape.closedHull = assemblePatches({sphereSurface(r, 0.0, latitudes, 2 * latitudes, kPi)}, 1e-9 * r);
    return shape;
  }
  // Floating: the wet cap (below z = 0) gets `panels` panels, the dry cap the same spacing.
  const double thetaWater = std::acos(std::clamp(zc / r, -1.0, 1.0));
  const int wetRows = atLeast(2, std::sqrt(panels * thetaWater / (2.0 * kPi)));
  const int longitudes = multipleOf(2, 2.0 * kPi * wetRows / thetaWater);
  const int dryRows = atLeast(2, wetRows * (kPi - thetaWater) / thetaWater);
  GridPatch patch(wetRows + dryRows + 1, longitudes + 1);
  for (int i = 0; i <= wetRows + dryRows; ++i) {
    const double theta =
        i <= wetRows ? thetaWater * i / wetRows : thetaWater + (kPi - thetaWater) * (i - wetRows) / dryRows;
    for (int j = 0; j <= longitudes; ++j) {
      const double phi = 2.0 * kPi * j / longitudes;
      patch.at(i, j) =
          Eigen::Vector3d(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                          i == wetRows ? 0.0 : zc - r * std::cos(theta));
    }
  }
  shape.closedHull = assemblePatches({orientedAwayFrom(patch.toMesh(), Eigen::Vector3d(0, 0, zc))}, 1e-9 * r);
  return shape;
}

ClosedShape makeHemisphere(const ParameterSpec& spec, const HullMeshOptions& options) {
  spec.allowOnly({"r", "grading"});
  const double r = spec.positiveNumber("r", 1.0);
  // Waterline grading of the wet rows: 0 = uniform in the polar angle, 1 = half-sine (see below).
  const double grading = spec.number("grading", kHemisphereDefaultGrading);
  if (!(grading >= 0.0 && grading <= 1.0)) {
    throw InputError("invalid spec '" + spec.text() +
                     "': grading must be in [0, 1] (0 uniform rows, 1 rows " +
                     "clustered toward the waterline), got " + number(grading));
  }
  ClosedShape shape;
  shape.length = 2.0 * r;
  shape.beam = 2.0 * r;
  shape.draft = resolveDraft(options, r, r, spec.text(), true);
  const int panels = targetPanelCount(options, kHemisphereDefaultPanels, spec.text());
  const double zc = r - shape.draft;  // height of the flat deck (the centre plane) above the waterline
  shape.description = "hemisphere r=" + number(r) + " m, draft " + number(shape.draft) + " m" +
                      (grading != kHemisphereDefaultGrading ? ", waterline grading " + number(grading) : "");
  const double thetaWater = std::acos(std::clamp(zc / r, -1.0, 1.0));
  const int wetRows = atLeast(2, std::sqrt(panels * thetaWater / (2.0 * kPi)));
  const int longitudes = multipleOf(4, 2.0 * kPi * wetRows / thetaWater);
  const int dryRows = zc > 1e-12 * r ? atLeast(1, wetRows * (0.5 * kPi - thetaWater) / thetaWater) : 0;
  GridPatch patch(wetRows + dryRows + 1, longitudes + 1);
  // grading = 1 clusters the wet rows toward the waterline: theta_i = thetaWater sin(pi i / (2 wetRows)), so
  // the keel row is pi/2 times and the waterline row about pi^2 / (8 wetRows) times the uniform row height
  // (grading g blends: theta = thetaWater ((1 - g) u + g sin(pi u / 2)), u = i / wetRows). Constant-strength
  // panels meeting the free-surface panels at the waterline carry an error of first order in the size of the
  // panels on both sides of that junction; on the uniform mesh it made the heave damping 14 % high at K a = 3
  // and the surge damping 6 % low at K a = 1 against Hulme (1982) (docs/seakeeping-hemisphere.md). Seakeeping
  // runs should start the free-surface grid with the same size (seakeeping::waterlinePanelHeight, the
  // zero-speed default). The default grading is 0.75, not 1: the flat waterline rows of grading 1 (aspect
  // ratio about 10) degrade the surface-differentiated m-terms of core/basic_flow (m1-3 RMS error 6.3 % on
  // the 1000-panel hemisphere, 1.2 % at grading 0.75 and 1200 panels, 0.9 % uniform; its test accepts 2 %),
  // and grading 0.75 at the default 1200 panels meets Hulme within 4 % at K a 0.2-3
  // (docs/seakeeping-hemisphere.md, "Defaults at zero speed").
  const auto wetAngle = [&](int i) {
    const double u = static_cast<double>(i) / wetRows;
    return thetaWater * ((1.0 - grading) * u + grading * std::sin(0.5 * kPi * u));
  };
  for (int i = 0; i <= wetRows + dryRows; ++i) {
    const double theta =
        i <= wetRows ? wetAngle(i) : thetaWater + (0.5 * kPi - thetaWater) * (i - wetRows) / dryRows;
    for (int j = 0; j <= longitudes; ++j) {
      const double phi = 2.0 * kPi * j / longitudes;
      double z = zc - r * std::cos(theta);
      if (i == wetRows) {
        z = 0.0;
      } else if (i == wetRows + dryRows) {
        z = zc;
      }
      patch.at(i, j) =
          Eigen::Vector3d(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), z);
    }
  }
  const Eigen::Vector3d inside(0.0, 0.0, zc - 0.5 * r);
  const int rings = atLeast(2, longitudes / (2.0 * kPi));
  shape.closedHull = assemblePatches(
      {orientedAwayFrom(patch.toMesh(), inside), disc(r, zc, rings, longitudes, inside)}, 1e-9 * r);
  return shape;
}

ClosedShape makeSpheroid(const ParameterSpec& spec, const HullMeshOptions& options) {
  spec.allowOnly({"a", "b"});
  const double a = spec.positiveNumber("a", 5.0);
  const double b = spec.positiveNumber("b", 1.0);
  if (b > a) {
    throw InputError("invalid spec '" + spec.text() + "': a prolate spheroid needs a >= b (a=" + number(a) +
                     ", b=" + number(b) + ")");
  }
  ClosedShape shape;
  shape.length = 2.0 * a;
  shape.beam = 2.0 * b;
  shape.draft = resolveDraft(options, b, 2.0 * b, spec.text());
  const int panels = targetPanelCount(options, 600, spec.text());
  shape.description =
      "prolate spheroid a=" + number(a) + " m, b=" + number(b) + " m, draft " + number(shape.draft) + " m";
  const double zc = b - shape.draft;
  // Half-girth rows: circumferential spacing comparable to the longitudinal spacing at midship.
  // Wetted panels = 2 sides * stations * halfRows; midship panels twice as long as wide:
  // a pi / stations = 2 b (pi / 2) / halfRows.
  const int halfRows = atLeast(3, std::sqrt(panels * b / (2.0 * a)));
  const int stations = atLeast(4, panels / (2.0 * halfRows));
  // Circumferential angle theta from the keel (-pi/2) over the side (0) to the top (+pi/2); the waterline
  // row is at z = zc + b sin(theta) = 0.
  const double thetaWater = std::asin(std::clamp(-zc / b, -1.0, 1.0));
  const double wetStart = -0.5 * kPi;
  const double wetHalf = thetaWater - wetStart;   // from keel (-pi/2) up to the waterline angle
  const double dryHalf = 0.5 * kPi - thetaWater;  // from the waterline to the top (+pi/2)
  const int wetRows = std::max(2, halfRows);
  const int dryRows = atLeast(2, halfRows * dryHalf / std::max(wetHalf, 1e-3));
  std::vector<double> angles;
  for (int k = 0; k <= wetRows; ++k) {
    angles.push_back(wetStart + wetHalf * k / wetRows);
  }
  for (int k = 1; k <= dryRows; ++k) {
    angles.push_back(thetaWater + dryHalf * k / dryRows);
  }
  const int rows = static_cast<int>(angles.size());
  GridPatch starboard(stations + 1, rows);
  for (int i = 0; i <= stations; ++i) {
    const double t = kPi * i / stations;  // uniform in t: cosine clustering of x toward the ends
    const double x = i == stations ? -a : a * std::cos(t);
    const double radius = (i == 0 || i == stations) ? 0.0 : b * std::sin(t);
    for (int k = 0; k < rows; ++k) {
      const double theta = angles[static_cast<std::size_t>(k)];
      // At the design draught (zc = 0) the row theta = 0 is exactly on z = 0; otherwise clipping cuts.
      const double z = zc + radius * std::sin(theta);
      starboard.at(i, k) = Eigen::Vector3d(x, -radius * std::cos(theta), radius > 0.0 ? z : zc);
    }
  }
  const Eigen::Vector3d inside(0.0, 0.0, zc);
  shape.closedHull = assemblePatches({orientedAwayFrom(starboard.toMesh(), inside),
                                      orientedAwayFrom(starboard.mirroredInY().toMesh(), inside)},
                                     1e-9 * a);
  return shape;
}

ClosedShape makeCylinder(const ParameterSpec& spec, const HullMeshOptions& options) {
  spec.allowOnly({"r", "draft", "grading"});
  const double r = spec.positiveNumber("r", 1.0);
  const double designDraft = spec.positiveNumber("draft", 2.0);
  // Cosine clustering weight of the wet rows toward the keel corner and the waterline: 0 uniform, 0.5, 1 full
  // cosine (the default; top row pi^2 / (4 n^2) of the draught for n rows: 0.022 m on an 800-panel r = 1,
  // draft 4 cylinder). With the free-surface grid starting at the same size (the zero-speed default) the
  // panels on both sides of the hull/free-surface junction shrink, whose error is first order in their size:
  // the drift at k a 2 goes from -6.1 % to +1.0 % (docs/drift.md). With grading 1 and the default 2400 panels
  // the fixed cylinder's drift is within 2.4 % (near field) and 3.7 % (far field) of MacCamy-Fuchs over
  // k a 0.5-3 (docs/drift.md, "The cylinder at the defaults").
  const double grading = spec.number("grading", kCylinderDefaultGrading);
  if (!(grading >= 0.0 && grading <= 1.0)) {
    throw InputError(
        "invalid spec '" + spec.text() +
        "': grading must be in [0, 1] (0 uniform rows, 1 full cosine clustering toward the keel " +
        "corner and the waterline), got " + number(grading));
  }
  const double height = 2.0 * designDraft;  // freeboard = design draught
  ClosedShape shape;
  shape.length = 2.0 * r;
  shape.beam = 2.0 * r;
  shape.draft = resolveDraft(options, designDraft, height, spec.text());
  const int panels = targetPanelCount(options, kCylinderDefaultPanels, spec.text());
  shape.description = "vertical cylinder r=" + number(r) + " m, draft " + number(shape.draft) +
                      " m, height " + number(height) + " m" +
                      (grading != kCylinderDefaultGrading ? ", waterline grading " + number(grading) : "");
  const double wetArea = 2.0 * kPi * r * shape.draft + kPi * r * r;
  const double spacing = std::sqrt(wetArea / panels);
  const int longitudes = multipleOf(4, 2.0 * kPi * r / spacing);
  const int rings = atLeast(2, r / spacing);
  const std::vector<double> z = verticalNodes(-shape.draft, height - shape.draft, spacing, grading);
  GridPatch side(static_cast<int>(z.size()), longitudes + 1);
  for (int i = 0; i < side.rows; ++i) {
    for (int j = 0; j <= longitudes; ++j) {
      const double phi = 2.0 * kPi * j / longitudes;
      side.at(i, j) = Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z[static_cast<std::size_t>(i)]);
    }
  }
  const Eigen::Vector3d inside(0.0, 0.0, 0.5 * height - shape.draft);
  shape.closedHull = assemblePatches(
      {orientedAwayFrom(side.toMesh(), inside), disc(r, -shape.draft, rings, longitudes, inside),
       disc(r, height - shape.draft, rings, longitudes, inside)},
      1e-9 * r);
  return shape;
}

ClosedShape makeBox(const ParameterSpec& spec, const HullMeshOptions& options) {
  spec.allowOnly({"L", "B", "T"});
  const double length = spec.positiveNumber("L", 10.0);
  const double beam = spec.positiveNumber("B", 4.0);
  const double designDraft = spec.positiveNumber("T", 2.0);
  const double height = 2.0 * designDraft;  // freeboard = design draught
  ClosedShape shape;
  shape.length = length;
  shape.beam = beam;
  shape.draft = resolveDraft(options, designDraft, height, spec.text());
  const int panels = targetPanelCount(options, 600, spec.text());
  shape.description = "box L=" + number(length) + " m, B=" + number(beam) + " m, draft " +
                      number(shape.draft) + " m, depth " + number(height) + " m";
  const double wetArea = length * beam + 2.0 * (length + beam) * shape.draft;
  const double spacing = std::sqrt(wetArea / panels);
  const std::vector<double> xs = cosineNodes(atLeast(2, length / spacing), -0.5 * length, 0.5 * length, 0.5);
  const std::vector<double> ys = cosineNodes(atLeast(2, beam / spacing), -0.5 * beam, 0.5 * beam, 0.5);
  const std::vector<double> zs = verticalNodes(-shape.draft, height - shape.draft, spacing, 0.5);
  const Eigen::Vector3d inside(0.0, 0.0, 0.5 * height - shape.draft);
  auto face = [&](const std::vector<double>& us, const std::vector<double>& vs, auto point) {
    GridPatch patch(static_cast<int>(us.size()), static_cast<int>(vs.size()));
    for (int i = 0; i < patch.rows; ++i) {
      for (int j = 0; j < patch.cols; ++j) {
        patch.at(i, j) = point(us[static_cast<std::size_t>(i)], vs[static_cast<std::size_t>(j)]);
      }
    }
    return orientedAwayFrom(patch.toMesh(), inside);
  };
  std::vector<PanelMesh> faces;
  for (double z : {zs.front(), zs.back()}) {
    faces.push_back(face(xs, ys, [z](double x, double y) { return Eigen::Vector3d(x, y, z); }));
  }
  for (double y : {ys.front(), ys.back()}) {
    faces.push_back(face(xs, zs, [y](double x, double z) { return Eigen::Vector3d(x, y, z); }));
  }
  for (double x : {xs.front(), xs.back()}) {
    faces.push_back(face(ys, zs, [x](double y, double z) { return Eigen::Vector3d(x, y, z); }));
  }
  shape.closedHull = assemblePatches(faces, 1e-9 * length);
  return shape;
}

}  // namespace helmwave::mesh::detail
