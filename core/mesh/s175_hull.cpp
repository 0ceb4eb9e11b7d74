// The S-175 container ship from ShipX's offsets (resources/hulls/s175/), faired along waterlines
// (offset_surface.hpp), meshed for a given draught with a vertex row exactly on the waterline, closed by a
// transom at the aftmost section, a flat bow face at the FP section (ShipX's hull ends there) and a deck at
// z = 11 m above base. Method and validation: docs/hydrostatics.md.
#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/common/resources.hpp"
#include "core/mesh/hull_shapes.hpp"
#include "core/mesh/mesh_building.hpp"
#include "core/mesh/offset_surface.hpp"

namespace helmwave::mesh::detail {
namespace {

constexpr double kS175Length = 175.0;
constexpr double kS175Beam = 25.4;
constexpr double kS175DesignDraft = 9.5;
constexpr double kS175DeckHeight = 11.0;
constexpr double kS175MinimumDraft = 1.0;

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// The interpolated surface, built once per process (per section interpolation) from the resource file.
const OffsetSurface& s175Surface(Interpolation withinSections) {
  static std::mutex mutex;
  static std::unique_ptr<OffsetSurface> linear;
  static std::unique_ptr<OffsetSurface> smooth;
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<OffsetSurface>& surface = withinSections == Interpolation::Linear ? linear : smooth;
  if (!surface) {
    surface = std::make_unique<OffsetSurface>(readOffsetTable(resourcePath("hulls/s175/s175_offsets.csv")),
                                              withinSections);
  }
  return *surface;
}

/// x where the keel height crosses the waterline draft going forward from the aft end (the aft end of the
/// wetted surface when the stern counter is dry).
double wetAftEnd(const OffsetSurface& surface, double draft) {
  double dry = surface.aftEnd();
  if (surface.keelHeight(dry) < draft) {
    return dry;  // immersed transom
  }
  double wet = dry;
  while (wet < surface.foreEnd() && surface.keelHeight(wet) >= draft) {
    wet += 0.25;
  }
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double middle = 0.5 * (dry + wet);
    (surface.keelHeight(middle) >= draft ? dry : wet) = middle;
  }
  return wet;
}

/// Arc lengths along curve (0 to sEnd) for the given fractions of a metric that blends arc length with the
/// turning angle of the curve: rows gather where the section turns (bilge, bulb) as well as spread evenly.
/// The turning angle is measured on a coarse resampling (40 equal steps), which spreads the corners of a
/// polygonal section over a step so that rows vary smoothly from one station to the next; turns within a
/// step of either end are not counted.
std::vector<double> adaptedArcPositions(const SectionCurve& curve, double sEnd,
                                        const std::vector<double>& fractions, double turningWeight) {
  const int steps = 40;
  std::vector<double> arc(steps + 1);
  std::vector<Eigen::Vector2d> points(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    arc[static_cast<std::size_t>(k)] = sEnd * k / steps;
    points[static_cast<std::size_t>(k)] = curve.at(arc[static_cast<std::size_t>(k)]);
  }
  std::vector<double> turning(steps + 1, 0.0);
  for (int k = 1; k <= steps; ++k) {
    double angle = 0.0;
    // Turns within a step of the ends (keel point, waterline) are left out: a row is there already, and a
    // section corner at the waterline would otherwise pile rows into slivers.
    if (k > 1 && k < steps - 1) {
      const Eigen::Vector2d a = points[static_cast<std::size_t>(k)] - points[static_cast<std::size_t>(k - 1)];
      const Eigen::Vector2d b = points[static_cast<std::size_t>(k + 1)] - points[static_cast<std::size_t>(k)];
      if (a.norm() > 0.0 && b.norm() > 0.0) {
        angle = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
      }
    }
    // Half the turn at each end of the step, so that the metric grows over the step around a corner.
    turning[static_cast<std::size_t>(k)] += 0.5 * angle;
    if (k < steps) {
      turning[static_cast<std::size_t>(k + 1)] += 0.5 * angle;
    }
  }
  for (int k = 1; k <= steps; ++k) {
    turning[static_cast<std::size_t>(k)] += turning[static_cast<std::size_t>(k - 1)];
  }
  const double totalTurning = turning.back();
  const double weight = totalTurning > 1e-6 && sEnd > 0.0 ? turningWeight : 0.0;
  std::vector<double> metric(arc.size());
  for (std::size_t k = 0; k < arc.size(); ++k) {
    metric[k] = (1.0 - weight) * (sEnd > 0.0 ? arc[k] / sEnd : 0.0) +
                (weight > 0.0 ? weight * turning[k] / totalTurning : 0.0);
  }
  metric[metric.size() - 1] = 1.0;
  std::vector<double> positions;
  for (double fraction : fractions) {
    const auto upper = std::lower_bound(metric.begin(), metric.end(), fraction);
    if (upper == metric.begin()) {
      positions.push_back(0.0);
    } else if (upper == metric.end()) {
      positions.push_back(sEnd);
    } else {
      const std::size_t i = static_cast<std::size_t>(upper - metric.begin());
      const double span = metric[i] - metric[i - 1];
      const double t = span > 0.0 ? (fraction - metric[i - 1]) / span : 0.0;
      positions.push_back(arc[i - 1] + t * (arc[i] - arc[i - 1]));
    }
  }
  return positions;
}

/// The flat end face (transom or bow face) between the starboard and port end columns (keel to deck, the
/// same points as the hull patches' end columns). Every row is divided across into topDivisions segments (the
/// deck lid's count, with which the top row shares an edge) except the waterline row below the deck, which is
/// divided into about its width / target segments (at least 1); the rows next to it are joined to it by
/// triangles. With a fixed count the narrow waterline of the bow face (0.21 m wide at the FP at the design
/// draught) was cut into 0.05 m segments, the smallest spacing of the free-surface grid that starts on the
/// waterline and thereby the limit of its time step (docs/seakeeping-s175.md). The rows below the waterline
/// keep their divisions: the double-body basic flow at the flat bow face is sensitive to them (coarsening
/// them changed the 20 kn heave by 3 %, the waterline row alone by 0.01 % at the same time step).
PanelMesh graduatedEndFace(const std::vector<Eigen::Vector3d>& starboardColumn,
                           const std::vector<Eigen::Vector3d>& portColumn, int topDivisions, double target,
                           std::size_t waterlineRow) {
  const std::size_t rows = starboardColumn.size();
  std::vector<int> divisions(rows);
  std::vector<int> firstVertex(rows);
  int vertexCount = 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const double width = (portColumn[i] - starboardColumn[i]).norm();
    divisions[i] = i != waterlineRow || i + 1 == rows
                       ? topDivisions
                       : std::clamp(static_cast<int>(std::lround(width / target)), 1, topDivisions);
    firstVertex[i] = vertexCount;
    vertexCount += divisions[i] + 1;
  }
  VertexMatrix vertices(vertexCount, 3);
  for (std::size_t i = 0; i < rows; ++i) {
    for (int j = 0; j <= divisions[i]; ++j) {
      const double t = static_cast<double>(j) / divisions[i];
      const Eigen::Vector3d point = j == 0 ? starboardColumn[i]
                                    : j == divisions[i]
                                        ? portColumn[i]
                                        : ((1.0 - t) * starboardColumn[i] + t * portColumn[i]).eval();
      vertices.row(firstVertex[i] + j) = point.transpose();
    }
  }
  std::vector<Panel> panels;
  for (std::size_t i = 0; i + 1 < rows; ++i) {
    const int below = firstVertex[i];
    const int above = firstVertex[i + 1];
    const int m = divisions[i];
    const int n = divisions[i + 1];
    if (m == n) {
      for (int j = 0; j < m; ++j)
        panels.push_back(Panel::quad(below + j, above + j, above + j + 1, below + j + 1));
      continue;
    }
    // Zip the two rows together by the fractions across of their segments' midpoints, one triangle per
    // step of either row, the segment whose midpoint comes first stepping first. Merging by midpoints is
    // mirror-symmetric (fraction f -> 1 - f reverses the order); two midpoints at the same fraction (the
    // segments straddling the centre plane) make one quadrilateral, which a triangle could not split
    // symmetrically. A zip by the segments' ends from starboard made the face asymmetric, and with it every
    // oblique-sea result: C_YW(150 deg) and -C_YW(210 deg) differed by 1.2 % (docs/drift.md).
    int a = 0;
    int b = 0;
    while (a < m || b < n) {
      // Compare (b + 1/2) / n with (a + 1/2) / m in integers: (2 b + 1) m against (2 a + 1) n.
      const long long aboveMidpoint = static_cast<long long>(2 * b + 1) * m;
      const long long belowMidpoint = static_cast<long long>(2 * a + 1) * n;
      if (a < m && b < n && aboveMidpoint == belowMidpoint) {
        panels.push_back(Panel::quad(below + a, above + b, above + b + 1, below + a + 1));
        ++a;
        ++b;
      } else if (a == m || (b < n && aboveMidpoint < belowMidpoint)) {
        panels.push_back(Panel::triangle(below + a, above + b, above + b + 1));
        ++b;
      } else {
        panels.push_back(Panel::triangle(below + a, above + b, below + a + 1));
        ++a;
      }
    }
  }
  return PanelMesh(std::move(vertices), std::move(panels));
}

}  // namespace

ClosedShape makeS175(const ParameterSpec& spec, const HullMeshOptions& options) {
  spec.allowOnly({"smooth"});
  // smooth=0 (default): straight segments between the offset points of a section, as ShipX reads them;
  // smooth=1: monotone cubic sections (rounder bilges, about 0.35 % more displacement).
  const double smooth = spec.number("smooth", 0.0);
  if (smooth != 0.0 && smooth != 1.0) {
    throw InputError("invalid spec '" + spec.text() + "': smooth=" + number(smooth) +
                     " must be 0 (ShipX's polygonal sections, the default) or 1 (smooth sections)");
  }
  const Interpolation withinSections = smooth == 1.0 ? Interpolation::MonotoneCubic : Interpolation::Linear;
  ClosedShape shape;
  shape.length = kS175Length;
  shape.beam = kS175Beam;
  if (options.draft && *options.draft < kS175MinimumDraft) {
    throw InputError("hull 's175': draft " + number(*options.draft) + " m is below the smallest supported " +
                     number(kS175MinimumDraft) + " m");
  }
  shape.draft = resolveDraft(options, kS175DesignDraft, kS175DeckHeight, spec.text(), true);
  const int panels = targetPanelCount(options, 2000, spec.text());
  const double draft = shape.draft;
  shape.description = "S-175 container ship (ShipX offsets, " +
                      std::string(withinSections == Interpolation::Linear ? "polygonal" : "smooth") +
                      " sections), Lpp 175 m, draft " + number(draft) + " m";
  const OffsetSurface& surface = s175Surface(withinSections);

  // Resolution: wetted panels ~ 2 * stations * wetRows, panels 1.5 times longer than high at midship.
  const SectionCurve midship = surface.section(0.0);
  double girth = 0.0;
  for (std::size_t k = 1; k < midship.points.size(); ++k) {
    if (midship.points[k].y() <= draft) {
      girth = midship.arcLength[k];
    }
  }
  const double xAft = surface.aftEnd();
  const double xFore = surface.foreEnd();
  const double xWet = wetAftEnd(surface, draft);
  const double aspect = 1.5;
  const int wetRows =
      std::max(4, static_cast<int>(std::lround(std::sqrt(0.5 * panels * aspect * girth / (xFore - xWet)))));
  const int wetStations = std::max(8, static_cast<int>(std::lround(0.5 * panels / wetRows)));
  // Stations clustered toward bow and stern; a few uniform stations over a dry stern counter.
  std::vector<double> xs;
  const std::vector<double> wetXs = cosineNodes(wetStations, xWet, xFore, 0.6);
  if (xWet > xAft + 1e-6) {
    const double endSpacing = wetXs[1] - wetXs[0];
    const int dryStations =
        std::max(1, static_cast<int>(std::lround((xWet - xAft) / std::max(endSpacing, 0.5))));
    xs = uniformNodes(dryStations, xAft, xWet);
    xs.pop_back();
  }
  xs.insert(xs.end(), wetXs.begin(), wetXs.end());
  const double rowHeight = girth / wetRows;
  const int dryRows = kS175DeckHeight - draft > 1e-9
                          ? std::max(1, static_cast<int>(std::lround((kS175DeckHeight - draft) / rowHeight)))
                          : 0;
  // Rows clustered toward keel and waterline, and (below) toward where the section turns.
  const std::vector<double> wetFractions = cosineNodes(wetRows, 0.0, 1.0, 0.5);
  const std::vector<double> dryFractions = uniformNodes(std::max(dryRows, 1), 0.0, 1.0);

  GridPatch starboard(static_cast<int>(xs.size()), wetRows + dryRows + 1);
  for (int i = 0; i < starboard.rows; ++i) {
    const double x = xs[static_cast<std::size_t>(i)];
    const SectionCurve curve = surface.section(x);
    // Waterline crossing on the section (first point at or above the draught).
    std::size_t crossing = curve.points.size() - 1;
    for (std::size_t k = 0; k < curve.points.size(); ++k) {
      if (curve.points[k].y() >= draft) {
        crossing = k;
        break;
      }
    }
    const bool wet = crossing > 0 && curve.points.front().y() < draft;
    double sWater = 0.0;
    Eigen::Vector2d water = curve.points.front();
    if (wet) {
      const Eigen::Vector2d& below = curve.points[crossing - 1];
      const Eigen::Vector2d& above = curve.points[crossing];
      const double t =
          above.y() > below.y() ? std::clamp((draft - below.y()) / (above.y() - below.y()), 0.0, 1.0) : 1.0;
      water = below + t * (above - below);
      water.y() = draft;
      sWater =
          curve.arcLength[crossing - 1] + t * (curve.arcLength[crossing] - curve.arcLength[crossing - 1]);
    }
    const double sDeck = curve.arcLength.back();
    auto put = [&](int k, const Eigen::Vector2d& point, bool exactlyOnWater) {
      const double z = exactlyOnWater ? 0.0 : point.y() - draft;
      starboard.at(i, k) = Eigen::Vector3d(x, -point.x(), z);
    };
    const std::vector<double> rowArcs = adaptedArcPositions(curve, sWater, wetFractions, 0.4);
    for (int k = 0; k <= wetRows; ++k) {
      const double s = rowArcs[static_cast<std::size_t>(k)];
      put(k, k == wetRows ? water : curve.at(s), wet && k == wetRows);
    }
    for (int k = 1; k <= dryRows; ++k) {
      const double s = sWater + (sDeck - sWater) * dryFractions[static_cast<std::size_t>(k)];
      Eigen::Vector2d point = curve.at(s);
      if (k == dryRows) {
        point = curve.points.back();
        point.y() = kS175DeckHeight;
      }
      put(wetRows + k, point, false);
    }
  }
  const GridPatch port = starboard.mirroredInY();
  auto column = [](const GridPatch& patch, int i) {
    std::vector<Eigen::Vector3d> points;
    for (int k = 0; k < patch.cols; ++k) {
      points.push_back(patch.at(i, k));
    }
    return points;
  };
  std::vector<Eigen::Vector3d> deckStarboard;
  std::vector<Eigen::Vector3d> deckPort;
  for (int i = 0; i < starboard.rows; ++i) {
    deckStarboard.push_back(starboard.at(i, starboard.cols - 1));
    deckPort.push_back(port.at(i, port.cols - 1));
  }
  const int across = 4;  // divisions across the deck, transom and bow face (shared edges must match)
  const Eigen::Vector3d inside(0.0, 0.0, 0.5 * kS175DeckHeight - draft);
  const int last = starboard.rows - 1;
  // The end faces are divided across like the hull's waterline segment next to them (at least 0.5 m).
  auto sideSegment = [&](int end, int next) {
    return std::max(0.5, (starboard.at(end, wetRows) - starboard.at(next, wetRows)).norm());
  };
  shape.closedHull = assemblePatches(
      {orientedAwayFrom(starboard.toMesh(), inside), orientedAwayFrom(port.toMesh(), inside),
       orientedAwayFrom(ladderLid(deckStarboard, deckPort, across).toMesh(), inside),
       orientedAwayFrom(graduatedEndFace(column(starboard, 0), column(port, 0), across, sideSegment(0, 1),
                                         static_cast<std::size_t>(wetRows)),
                        inside),
       orientedAwayFrom(graduatedEndFace(column(starboard, last), column(port, last), across,
                                         sideSegment(last, last - 1), static_cast<std::size_t>(wetRows)),
                        inside)},
      1e-6);
  return shape;
}

}  // namespace helmwave::mesh::detail
