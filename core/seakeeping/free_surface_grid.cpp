#include "core/seakeeping/free_surface_grid.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::seakeeping {
namespace {

void requirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream message;
    message << "free-surface grid: " << name << " must be positive and finite, got " << value;
    throw InputError(message.str());
  }
}

/// Distance [m] from point to the closed polygon (x, y of its rows), and the nearest point of the polygon.
double distanceToPolygon(const Eigen::Vector2d& point, const std::vector<Eigen::Vector2d>& polygon,
                         Eigen::Vector2d* nearest = nullptr) {
  double bestSquared = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < polygon.size(); ++p) {
    const Eigen::Vector2d& a = polygon[p];
    const Eigen::Vector2d& b = polygon[(p + 1) % polygon.size()];
    const Eigen::Vector2d edge = b - a;
    const double lengthSquared = edge.squaredNorm();
    const double t = lengthSquared > 0.0 ? std::clamp((point - a).dot(edge) / lengthSquared, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d candidate = a + t * edge;
    const double squared = (candidate - point).squaredNorm();
    if (squared < bestSquared) {
      bestSquared = squared;
      if (nearest != nullptr)
        *nearest = candidate;
    }
  }
  return std::sqrt(bestSquared);
}

/// Radius rho along the ray centre + rho ray, beyond the waterline point at radius inner, at which the
/// distance to the waterline polygon is `distance` (the distance grows along the ray outside a star-shaped
/// polygon), at least minimum [m]. Newton steps on the distance (its derivative along the ray is the cosine
/// between the ray and the direction away from the nearest polygon point), kept inside a bracket that falls
/// back to bisection; converged to 1e-11 of the radius.
double offsetRadius(const Eigen::Vector2d& centre, const Eigen::Vector2d& ray, double inner, double outermost,
                    double distance, double minimum, const std::vector<Eigen::Vector2d>& polygon) {
  double low = inner;
  double high = outermost + distance;  // any point this far from the centre is at least `distance` away
  double radius = std::clamp(minimum, low, high);
  for (int iteration = 0; iteration < 200 && high - low > 1e-11 * high; ++iteration) {
    const Eigen::Vector2d point = centre + radius * ray;
    Eigen::Vector2d nearest = point;
    const double here = distanceToPolygon(point, polygon, &nearest);
    const double residual = here - distance;
    if (std::abs(residual) <= 1e-12 * (distance + high))
      return std::max(radius, minimum);
    if (residual < 0.0)
      low = radius;
    else
      high = radius;
    const double slope = here > 0.0 ? ray.dot(point - nearest) / here : 0.0;
    const double newton = slope > 1e-3 ? radius - residual / slope : low - 1.0;
    radius = newton > low && newton < high ? newton : 0.5 * (low + high);
  }
  return std::max(0.5 * (low + high), minimum);
}

/// The point where the ray centre + rho ray (rho > 0) crosses the segment a-b, or b when it misses (the ray
/// then passes next to b, within rounding).
Eigen::Vector2d rayThroughSegment(const Eigen::Vector2d& centre, const Eigen::Vector2d& ray,
                                  const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d edge = b - a;
  const double denominator = ray.x() * edge.y() - ray.y() * edge.x();
  if (std::abs(denominator) <= 1e-14 * edge.norm())
    return b;
  const Eigen::Vector2d offset = a - centre;
  // centre + rho ray = a + t edge; the cross product with ray gives t = -(ray x offset) / (ray x edge).
  const double t = -(ray.x() * offset.y() - ray.y() * offset.x()) / denominator;
  return a + std::clamp(t, 0.0, 1.0) * edge;
}

/// Cumulative arc length [m] along a closed polyline, from point 0 (one more entry than points: the last is
/// the perimeter).
std::vector<double> cumulativeArcLength(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> arc(points.size() + 1, 0.0);
  for (std::size_t p = 0; p < points.size(); ++p)
    arc[p + 1] = arc[p] + (points[(p + 1) % points.size()] - points[p]).norm();
  return arc;
}

/// The point at arc length `target` [m] of the closed polyline (points, arc from cumulativeArcLength); target
/// in [0, perimeter].
Eigen::Vector2d pointAtArcLength(const std::vector<Eigen::Vector2d>& points, const std::vector<double>& arc,
                                 double target) {
  const auto upper = std::upper_bound(arc.begin(), arc.end(), target);
  const std::size_t segment = std::min(
      points.size() - 1, static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, upper - arc.begin()) - 1));
  const double length = arc[segment + 1] - arc[segment];
  const double t = length > 0.0 ? std::clamp((target - arc[segment]) / length, 0.0, 1.0) : 0.0;
  return points[segment] + t * (points[(segment + 1) % points.size()] - points[segment]);
}

}  // namespace

mesh::VertexMatrix meshWaterline(const mesh::PanelMesh& wetted) {
  if (wetted.empty())
    return {};
  const auto [low, high] = wetted.bounds();
  const double size = (high - low).norm();
  const mesh::PanelMesh merged = wetted.withMergedVertices(1e-9 * size);
  const auto& vertices = merged.vertices();
  const double tolerance = 1e-9 * size;
  std::map<std::pair<int, int>, int> edgeUse;
  for (const mesh::Panel& panel : merged.panels()) {
    const int corners = panel.cornerCount();
    for (int c = 0; c < corners; ++c) {
      const int a = panel.vertices[static_cast<std::size_t>(c)];
      const int b = panel.vertices[static_cast<std::size_t>((c + 1) % corners)];
      if (a == b)
        continue;
      ++edgeUse[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::map<int, std::vector<int>> neighbours;
  for (const auto& [edge, count] : edgeUse) {
    if (count != 1)
      continue;
    if (std::abs(vertices(edge.first, 2)) > tolerance || std::abs(vertices(edge.second, 2)) > tolerance)
      continue;
    neighbours[edge.first].push_back(edge.second);
    neighbours[edge.second].push_back(edge.first);
  }
  std::vector<int> best;
  std::set<int> visited;
  for (const auto& [start, unused] : neighbours) {
    (void)unused;
    if (visited.count(start) != 0)
      continue;
    std::vector<int> loop{start};
    visited.insert(start);
    int previous = -1;
    int current = start;
    bool closed = false;
    while (true) {
      const auto& next = neighbours[current];
      if (next.size() != 2)
        break;
      const int candidate = next[0] != previous ? next[0] : next[1];
      if (candidate == start) {
        closed = true;
        break;
      }
      if (visited.count(candidate) != 0)
        break;
      visited.insert(candidate);
      loop.push_back(candidate);
      previous = current;
      current = candidate;
    }
    if (closed && loop.size() > best.size())
      best = loop;
  }
  mesh::VertexMatrix loopPoints(static_cast<Eigen::Index>(best.size()), 3);
  for (std::size_t i = 0; i < best.size(); ++i) {
    loopPoints.row(static_cast<Eigen::Index>(i)) << vertices(best[i], 0), vertices(best[i], 1), 0.0;
  }
  return loopPoints;
}

std::optional<double> findWaterlinePanelHeight(const mesh::PanelMesh& wetted) {
  if (wetted.empty())
    return std::nullopt;
  const auto [low, high] = wetted.bounds();
  const double tolerance = 1e-9 * (high - low).norm();
  double heightSum = 0.0;
  int count = 0;
  for (Eigen::Index p = 0; p < wetted.panelCount(); ++p) {
    const int corners = wetted.panels()[static_cast<std::size_t>(p)].cornerCount();
    double top = -std::numeric_limits<double>::infinity();
    double bottom = std::numeric_limits<double>::infinity();
    int onWaterline = 0;
    for (int c = 0; c < corners; ++c) {
      const double z = wetted.corner(p, c).z();
      top = std::max(top, z);
      bottom = std::min(bottom, z);
      onWaterline += std::abs(z) <= tolerance ? 1 : 0;
    }
    if (onWaterline >= 2 && top - bottom > tolerance) {
      heightSum += top - bottom;
      ++count;
    }
  }
  if (count == 0)
    return std::nullopt;
  return heightSum / count;
}

double waterlinePanelHeight(const mesh::PanelMesh& wetted) {
  if (wetted.empty())
    throw MeshError("waterline panel height: the wetted mesh has no panels");
  if (const std::optional<double> height = findWaterlinePanelHeight(wetted))
    return *height;
  throw MeshError("waterline panel height: no wetted panel has an edge on z = 0 (is the hull floating?)");
}

double automaticBeachStrength(GridDefaults kind, double beachWavelengths) {
  if (kind != GridDefaults::Rest)
    return kMovingBeachStrength;
  if (!(beachWavelengths > 0.0) || beachWavelengths >= kRestBeachWavelengths)
    return kRestBeachStrength;
  const double widthRatio = kRestBeachWavelengths / beachWavelengths;
  return kRestBeachStrength * widthRatio * widthRatio * widthRatio;
}

FreeSurfaceGridOptions withAutomaticGridValues(FreeSurfaceGridOptions options, GridDefaults kind) {
  const bool moving = kind == GridDefaults::MovingFrame;
  if (options.panelsPerWavelength == 0.0)
    options.panelsPerWavelength = moving ? kMovingPanelsPerWavelength : kRestPanelsPerWavelength;
  if (options.domainWavelengths == 0.0)
    options.domainWavelengths = moving ? kMovingDomainWavelengths : kRestDomainWavelengths;
  if (options.beachWavelengths == 0.0) {
    options.beachWavelengths = moving ? kMovingBeachWavelengths : kRestBeachWavelengths;
    if (kind == GridDefaults::Rest)
      options.minimumBeachLengths = std::max(options.minimumBeachLengths, kRestMinimumBeachLengths);
  }
  if (options.beachStrength == 0.0)
    options.beachStrength = automaticBeachStrength(kind, options.beachWavelengths);
  return options;
}

FreeSurfaceGrid::FreeSurfaceGrid(const mesh::VertexMatrix& waterline, double radiatedWaveLength,
                                 double resolvedWaveLength, const FreeSurfaceGridOptions& givenOptions) {
  const FreeSurfaceGridOptions options = withAutomaticGridValues(givenOptions, GridDefaults::Rest);
  requirePositive(radiatedWaveLength, "radiated wave length [m]");
  requirePositive(resolvedWaveLength, "resolved wave length [m]");
  requirePositive(options.panelsPerWavelength, "panels per wave length");
  requirePositive(options.domainWavelengths, "domain size [wave lengths]");
  requirePositive(options.beachWavelengths, "beach width [wave lengths]");
  if (!(options.minimumBeachLengths >= 0.0 && std::isfinite(options.minimumBeachLengths)))
    throw InputError("free-surface grid: the minimum beach width [ship lengths] must be >= 0");
  if (!(options.fineZoneDistance >= 0.0 && std::isfinite(options.fineZoneDistance)))
    throw InputError("free-surface grid: the fine-zone distance must be >= 0");
  if (!(options.growthRatio >= 1.0 && options.growthRatio < 2.0)) {
    throw InputError("free-surface grid: growth ratio must be in [1, 2)");
  }
  if (options.beachStrength < 0.0)
    throw InputError("free-surface grid: beach strength must be >= 0");
  const Eigen::Index waterlineCount = waterline.rows();
  if (waterlineCount < 3) {
    throw MeshError("free-surface grid: the waterline needs at least 3 points (is the hull floating?)");
  }

  // Waterline centroid and orientation (signed area, counter-clockwise positive).
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double signedArea = 0.0;
  double perimeter = 0.0;
  double extent = 0.0;
  for (Eigen::Index p = 0; p < waterlineCount; ++p) {
    const Eigen::Index q = (p + 1) % waterlineCount;
    signedArea += 0.5 * (waterline(p, 0) * waterline(q, 1) - waterline(q, 0) * waterline(p, 1));
    perimeter += (waterline.row(q).head<2>() - waterline.row(p).head<2>()).norm();
    centre += waterline.row(p).head<2>().transpose();
  }
  centre /= static_cast<double>(waterlineCount);
  for (Eigen::Index p = 0; p < waterlineCount; ++p) {
    for (Eigen::Index q = p + 1; q < waterlineCount; ++q) {
      extent = std::max(extent, (waterline.row(q).head<2>() - waterline.row(p).head<2>()).norm());
    }
  }
  if (!(std::abs(signedArea) > 0.0))
    throw MeshError("free-surface grid: the waterline encloses no area");
  const bool counterClockwise = signedArea > 0.0;

  // Ring 0: waterline vertices (counter-clockwise), each segment split into `split` parts.
  const int targetAround =
      options.panelsAround > 0 ? options.panelsAround : std::max<int>(32, static_cast<int>(waterlineCount));
  const int split = std::max(1, static_cast<int>(std::lround(static_cast<double>(targetAround) /
                                                             static_cast<double>(waterlineCount))));
  std::vector<Eigen::Vector2d> inner;
  for (Eigen::Index n = 0; n < waterlineCount; ++n) {
    const Eigen::Index p = counterClockwise ? n : waterlineCount - 1 - n;
    const Eigen::Index q =
        counterClockwise ? (n + 1) % waterlineCount : (2 * waterlineCount - 2 - n) % waterlineCount;
    const Eigen::Vector2d a = waterline.row(p).head<2>().transpose();
    const Eigen::Vector2d b = waterline.row(q).head<2>().transpose();
    for (int s = 0; s < split; ++s)
      inner.push_back(a + (b - a) * (static_cast<double>(s) / split));
  }
  around_ = static_cast<int>(inner.size());

  // Rays from the centroid; the waterline must be star-shaped about it (rays in increasing angle).
  std::vector<Eigen::Vector2d> rays(inner.size());
  for (std::size_t i = 0; i < inner.size(); ++i) {
    const Eigen::Vector2d d = inner[i] - centre;
    if (d.norm() <= 1e-9 * extent)
      throw MeshError("free-surface grid: a waterline point lies on its centroid");
    rays[i] = d.normalized();
  }
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const Eigen::Vector2d& a = rays[i];
    const Eigen::Vector2d& b = rays[(i + 1) % rays.size()];
    if (a.x() * b.y() - a.y() * b.x() <= 0.0) {
      std::ostringstream message;
      message << "free-surface grid: the waterline is not star-shaped about its centroid near point ("
              << inner[i].x() << ", " << inner[i].y()
              << ") m; the O-grid needs rays from the centroid to cross it once";
      throw MeshError(message.str());
    }
  }

  // Radial stations: s_0 = 0, spacing grows from the first spacing to the maximum, ends at the domain size.
  const double meanSegment = perimeter / static_cast<double>(around_);
  double firstSpacing = options.firstSpacing > 0.0 ? options.firstSpacing : meanSegment;
  if (options.firstSpacingAtMostSegment)
    firstSpacing = std::min(firstSpacing, meanSegment);
  maximumRadialSpacing_ = resolvedWaveLength / options.panelsPerWavelength;
  domainSize_ =
      std::max(options.domainWavelengths * radiatedWaveLength, options.minimumDomainLengths * extent);
  const double nominalBeachWidth = options.beachWavelengths * radiatedWaveLength;
  const double beachWidth = std::max(nominalBeachWidth, options.minimumBeachLengths * extent);
  if (beachWidth > nominalBeachWidth) {
    const double innerWavelengths = std::max(0.0, options.domainWavelengths - options.beachWavelengths);
    domainSize_ = std::max(domainSize_, innerWavelengths * radiatedWaveLength + beachWidth);
  }
  beachStart_ = std::max(0.0, domainSize_ - beachWidth);
  std::vector<double> stations{0.0};
  double spacing = std::min(firstSpacing, maximumRadialSpacing_);
  const double estimatedRings =
      options.fineZoneDistance > 0.0
          ? std::min(options.fineZoneDistance, domainSize_) / maximumRadialSpacing_ +
                domainSize_ * options.panelsPerWavelength / radiatedWaveLength + 200.0
          : domainSize_ / maximumRadialSpacing_ + 200.0;
  if (estimatedRings * around_ > 200000.0) {
    std::ostringstream message;
    message << "free-surface grid: about " << static_cast<long>(estimatedRings * around_)
            << " panels would be needed (domain " << domainSize_ << " m, largest panel "
            << maximumRadialSpacing_ << " m); reduce the panels per wave length or the domain size";
    throw InputError(message.str());
  }
  const double outerSpacing =
      options.fineZoneDistance > 0.0
          ? std::max(maximumRadialSpacing_, radiatedWaveLength / options.panelsPerWavelength)
          : maximumRadialSpacing_;
  while (stations.back() < domainSize_ - 0.5 * spacing) {
    stations.push_back(stations.back() + spacing);
    const double cap = stations.back() < options.fineZoneDistance ? maximumRadialSpacing_ : outerSpacing;
    spacing = std::min(spacing * options.growthRatio, cap);
  }
  stations.back() = std::max(stations.back(), domainSize_);
  const double stretch = domainSize_ / stations.back();
  for (double& s : stations)
    s *= stretch;
  domainSize_ = stations.back();
  radial_ = static_cast<int>(stations.size()) - 1;
  firstRadialSpacing_ = stations.size() > 1 ? stations[1] : domainSize_;

  // Vertices (i, k) -> k * around + i, panels (i, k) with normal -z. Offset rings: the radius along ray i
  // at which the distance to the waterline is s_k, and at least a quarter of the station step beyond the
  // previous ring (the rings stay ordered where the waterline is not convex).
  mesh::VertexMatrix vertices(static_cast<Eigen::Index>(around_) * (radial_ + 1), 3);
  double outermost = 0.0;
  for (const Eigen::Vector2d& point : inner)
    outermost = std::max(outermost, (point - centre).norm());
  // By arc length, rings 1.. are placed afterwards (placeRingVerticesByArcLength); here only ring 0.
  const bool byArcLength = options.offsetRings && options.arcLengthRings;
  const int lastRayRing = byArcLength ? 0 : radial_;
  for (int i = 0; i < around_; ++i) {
    const Eigen::Vector2d& ray = rays[static_cast<std::size_t>(i)];
    const double innerRadius = (inner[static_cast<std::size_t>(i)] - centre).norm();
    double radius = innerRadius;
    for (int k = 0; k <= lastRayRing; ++k) {
      const double station = stations[static_cast<std::size_t>(k)];
      if (k == 0) {
        radius = innerRadius;
      } else if (options.offsetRings) {
        const double step = station - stations[static_cast<std::size_t>(k - 1)];
        radius = offsetRadius(centre, ray, radius, outermost, station, radius + 0.25 * step, inner);
      } else {
        radius = innerRadius + station;
      }
      const Eigen::Vector2d point =
          k == 0 ? inner[static_cast<std::size_t>(i)] : Eigen::Vector2d(centre + radius * ray);
      vertices.row(static_cast<Eigen::Index>(k) * around_ + i) << point.x(), point.y(), 0.0;
    }
  }
  if (byArcLength)
    placeRingVerticesByArcLength(centre, rays, inner, stations, outermost, vertices);
  std::vector<mesh::Panel> panels;
  panels.reserve(static_cast<std::size_t>(around_) * static_cast<std::size_t>(radial_));
  distance_.resize(static_cast<Eigen::Index>(around_) * radial_);
  for (int k = 0; k < radial_; ++k) {
    for (int i = 0; i < around_; ++i) {
      const int next = (i + 1) % around_;
      // (i,k) -> (i+1,k) -> (i+1,k+1) -> (i,k+1): tangential x radial = -z.
      panels.push_back(mesh::Panel::quad(k * around_ + i, k * around_ + next, (k + 1) * around_ + next,
                                         (k + 1) * around_ + i));
      distance_(static_cast<Eigen::Index>(k) * around_ + i) =
          0.5 * (stations[static_cast<std::size_t>(k)] + stations[static_cast<std::size_t>(k + 1)]);
    }
  }
  mesh_ = mesh::PanelMesh(vertices, panels);

  beach_.resize(distance_.size());
  for (Eigen::Index p = 0; p < distance_.size(); ++p) {
    const double depthIntoBeach = std::max(0.0, distance_(p) - beachStart_) / radiatedWaveLength;
    beach_(p) = options.beachStrength * depthIntoBeach * depthIntoBeach;
  }

  minimumSpacing_ = std::numeric_limits<double>::infinity();
  for (Eigen::Index p = 0; p < mesh_.panelCount(); ++p) {
    for (int c = 0; c < 4; ++c) {
      minimumSpacing_ = std::min(minimumSpacing_, (mesh_.corner(p, (c + 1) % 4) - mesh_.corner(p, c)).norm());
    }
  }
}

void FreeSurfaceGrid::placeRingVerticesByArcLength(const Eigen::Vector2d& centre,
                                                   const std::vector<Eigen::Vector2d>& rays,
                                                   const std::vector<Eigen::Vector2d>& inner,
                                                   const std::vector<double>& stations, double outermost,
                                                   mesh::VertexMatrix& vertices) const {
  // Each ring is sampled densely, on the vertex rays, on the four anchor rays (+x, +y, -x, -y from the
  // centroid: a mirror-symmetric waterline gives a mirror-symmetric grid) and on sub-rays between them
  // (angle steps of at most 2 pi / kDenseRays), with the same offset-radius rule as the vertex rays; the
  // ring's vertices are then placed on that polyline by arc length between consecutive anchors.
  constexpr double kDenseRays = 2048.0;
  const std::size_t around = inner.size();
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  const Eigen::Vector2d anchorDirections[4] = {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1),
                                               Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, -1)};
  struct Anchor {
    std::size_t segment = 0;      // the waterline segment i (vertex i to i + 1) that the anchor ray crosses
    double t = 0.0;               // where on it, 0..1
    double vertexPosition = 0.0;  // fractional vertex index i + t
    double offset = 0.0;          // t times the segment's length [m]
    std::size_t sample = 0;       // dense sample index
  };
  std::vector<Anchor> anchors;
  const std::vector<double> innerArc = cumulativeArcLength(inner);
  std::vector<Eigen::Vector2d> denseRays;
  std::vector<Eigen::Vector2d> denseInner;
  for (std::size_t i = 0; i < around; ++i) {
    const Eigen::Vector2d& a = rays[i];
    const Eigen::Vector2d& b = rays[(i + 1) % around];
    const Eigen::Vector2d& pointA = inner[i];
    const Eigen::Vector2d& pointB = inner[(i + 1) % around];
    const double gap = std::atan2(cross(a, b), a.dot(b));  // > 0 (star-shaped)
    const int parts = std::max(1, static_cast<int>(std::ceil(gap * kDenseRays / (2.0 * kPi))));
    // Angles within the gap, from ray a: the sub-rays and the anchors that fall in [a, b).
    std::vector<std::pair<double, int>> angles;  // (angle from a, anchor number or -1)
    for (int part = 0; part < parts; ++part)
      angles.emplace_back(gap * static_cast<double>(part) / parts, -1);
    for (int n = 0; n < 4; ++n) {
      const Eigen::Vector2d& direction = anchorDirections[n];
      const double fromA = std::atan2(cross(a, direction), a.dot(direction));
      if (fromA >= 0.0 && fromA < gap)
        angles.emplace_back(fromA, n);
    }
    std::sort(angles.begin(), angles.end());
    const double angleA = std::atan2(a.y(), a.x());
    for (const auto& [angle, anchor] : angles) {
      const Eigen::Vector2d ray =
          angle == 0.0 ? a : Eigen::Vector2d(std::cos(angleA + angle), std::sin(angleA + angle));
      const Eigen::Vector2d point = angle == 0.0 ? pointA : rayThroughSegment(centre, ray, pointA, pointB);
      if (anchor >= 0) {
        const double segment = (pointB - pointA).norm();
        const double t = segment > 0.0 ? std::clamp((point - pointA).norm() / segment, 0.0, 1.0) : 0.0;
        anchors.push_back({i, t, static_cast<double>(i) + t, t * segment, denseRays.size()});
      }
      denseRays.push_back(ray);
      denseInner.push_back(point);
    }
  }
  // anchors are in increasing vertex position (the gaps are visited in order).

  // Which anchor span each vertex lies in and its two fractions of that span, the same on every ring: by the
  // waterline's own arc length, and even (by vertex count).
  const double waterlinePerimeter = innerArc.back();
  const double vertexCount = static_cast<double>(around);
  // Cyclic distance from `from` forward to `to` in [0, period).
  const auto forward = [](double from, double to, double period) {
    const double difference = std::fmod(to - from, period);
    return difference < 0.0 ? difference + period : difference;
  };
  // Waterline arc length [m] from the anchor `from` forward to vertex i (0 for the vertex it lies on), from
  // the vertices' arc lengths, so that rounding cannot wrap it around the perimeter.
  const auto arcFromAnchor = [&](const Anchor& from, std::size_t i) {
    const double toVertex =
        i == from.segment ? 0.0 : forward(innerArc[from.segment], innerArc[i], waterlinePerimeter);
    return toVertex - from.offset;
  };
  struct Placement {
    std::size_t span = 0;            // index of the anchor starting the span
    double waterlineFraction = 0.0;  // of the span's waterline arc length
    double evenFraction = 0.0;       // of the span's vertex count
    double shift = 0.0;              // waterline arc length [m] between the two positions
  };
  std::vector<Placement> placements(around);
  for (std::size_t n = 0; n < anchors.size(); ++n) {
    const Anchor& first = anchors[n];
    const Anchor& last = anchors[(n + 1) % anchors.size()];
    const double waterlineSpan = first.segment == last.segment && last.t > first.t
                                     ? last.offset - first.offset
                                     : arcFromAnchor(first, last.segment) + last.offset;
    const double vertexSpan = forward(first.vertexPosition, last.vertexPosition, vertexCount);
    for (std::size_t i = 0; i < around; ++i) {
      const double position = forward(first.vertexPosition, static_cast<double>(i), vertexCount);
      if (position < vertexSpan) {
        const double waterlineFraction = arcFromAnchor(first, i) / waterlineSpan;
        const double evenFraction = position / vertexSpan;
        placements[i] = {n, waterlineFraction, evenFraction,
                         waterlineSpan * std::abs(evenFraction - waterlineFraction)};
      }
    }
  }

  const std::size_t dense = denseRays.size();
  std::vector<double> radius(dense);
  for (std::size_t j = 0; j < dense; ++j)
    radius[j] = (denseInner[j] - centre).norm();
  std::vector<Eigen::Vector2d> ring(dense);
  for (std::size_t k = 1; k < stations.size(); ++k) {
    const double step = stations[k] - stations[k - 1];
    for (std::size_t j = 0; j < dense; ++j) {
      radius[j] = offsetRadius(centre, denseRays[j], radius[j], outermost, stations[k],
                               radius[j] + 0.25 * step, inner);
      ring[j] = centre + radius[j] * denseRays[j];
    }
    const std::vector<double> ringArc = cumulativeArcLength(ring);
    const double ringPerimeter = ringArc.back();
    // Each vertex moves from the waterline's spacing pattern to even spacing between the anchors (a short
    // waterline segment at a blunt stem tip would otherwise leave a strip of its width out to the outer
    // edge) within twice the first spacing, or kEvenBlend times its own shift if that is longer: the blend
    // then makes it drift along the rings by at most 1 / kEvenBlend of the distance it goes out. Faster, a
    // waterline with uneven segments (fine sides beside a coarse transom) folded the panels at its corners
    // (test FreeSurfaceGrid.UnevenWaterlineSegmentsGiveUnfoldedPanels).
    constexpr double kEvenBlend = 2.0;
    for (std::size_t i = 0; i < around; ++i) {
      const Placement& placement = placements[i];
      const double evenWeight =
          std::min(1.0, stations[k] / std::max(2.0 * stations[1], kEvenBlend * placement.shift));
      const double ringStart = ringArc[anchors[placement.span].sample];
      const double ringSpan =
          forward(ringStart, ringArc[anchors[(placement.span + 1) % anchors.size()].sample], ringPerimeter);
      const double fraction =
          (1.0 - evenWeight) * placement.waterlineFraction + evenWeight * placement.evenFraction;
      const Eigen::Vector2d point =
          pointAtArcLength(ring, ringArc, std::fmod(ringStart + fraction * ringSpan, ringPerimeter));
      vertices.row(static_cast<Eigen::Index>(k * around + i)) << point.x(), point.y(), 0.0;
    }
  }
}

Eigen::SparseMatrix<double> FreeSurfaceGrid::convectiveOperator(double wx, double wy) const {
  Eigen::MatrixX2d velocity(panelCount(), 2);
  velocity.col(0).setConstant(wx);
  velocity.col(1).setConstant(wy);
  return convectiveOperator(velocity);
}

Eigen::SparseMatrix<double> FreeSurfaceGrid::convectiveOperator(const Eigen::MatrixX2d& velocity) const {
  const Eigen::Index n = panelCount();
  if (velocity.rows() != n)
    throw InputError("free-surface grid: the convective velocity field needs one row per free-surface panel");
  if (radial_ < 2)
    throw MeshError("free-surface grid: the convective operator needs at least 2 radial rings");
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(n) * 3);
  const Eigen::MatrixX3d& c = mesh_.centroids();
  const auto centroid = [&](Eigen::Index p) -> Eigen::Vector2d { return c.row(p).head<2>().transpose(); };
  for (int k = 0; k < radial_; ++k) {
    for (int i = 0; i < around_; ++i) {
      const Eigen::Index row = index(i, k);
      const Eigen::Vector2d w = velocity.row(row).transpose();
      if (w.squaredNorm() == 0.0)
        continue;
      const Eigen::Vector2d here = centroid(row);
      // Upwind cone: find two neighbours a (along the ring) and b (along the ray) such that the upstream
      // direction -W lies between their offsets, -W = alpha (x_a - x_p) + beta (x_b - x_p) with alpha,
      // beta >= 0. Then (D f)_p = (alpha + beta) f_p - alpha f_a - beta f_b is exact for linear fields and
      // monotone (non-negative diagonal, non-positive neighbours), so the explicit update is stable for
      // dt (alpha + beta) <= 1. Choosing the stencil direction from a central decomposition instead, as an
      // earlier version did, gave negative diagonals (downwind differences) beside a slender hull where the
      // rays fan out, and the free surface diverged at forward speed.
      const Eigen::Index aroundNeighbours[2] = {index((i + 1) % around_, k),
                                                index((i + around_ - 1) % around_, k)};
      bool found = false;
      for (const Eigen::Index a : aroundNeighbours) {
        for (const int radialStep : {1, -1}) {
          const int kb = k + radialStep;
          if (kb < 0 || kb >= radial_)
            continue;
          const Eigen::Index b = index(i, kb);
          Eigen::Matrix2d basis;
          basis.col(0) = centroid(a) - here;
          basis.col(1) = centroid(b) - here;
          if (std::abs(basis.determinant()) <= 1e-14 * basis.squaredNorm())
            continue;
          const Eigen::Vector2d weights = basis.partialPivLu().solve(-w);
          if (weights(0) < -1e-12 * weights.cwiseAbs().sum() ||
              weights(1) < -1e-12 * weights.cwiseAbs().sum())
            continue;
          const double alpha = std::max(0.0, weights(0));
          const double beta = std::max(0.0, weights(1));
          entries.emplace_back(row, row, alpha + beta);
          entries.emplace_back(row, a, -alpha);
          entries.emplace_back(row, b, -beta);
          found = true;
          break;
        }
        if (found)
          break;
      }
      if (found)
        continue;
      // No upwind cone inside the grid: the flow enters here (from the hull at the stern, or from outside at
      // the outer edge). The derivative along the ray is taken as zero (the upstream value equals this
      // cell's) and the ring neighbour upstream carries the projection of W on the ring direction.
      Eigen::Index best = aroundNeighbours[0];
      double bestProjection = -1.0;
      for (const Eigen::Index a : aroundNeighbours) {
        const Eigen::Vector2d offset = centroid(a) - here;
        const double projection = (-w).dot(offset) / offset.squaredNorm();
        if (projection > bestProjection) {
          bestProjection = projection;
          best = a;
        }
      }
      if (bestProjection > 0.0) {
        entries.emplace_back(row, row, bestProjection);
        entries.emplace_back(row, best, -bestProjection);
      }
    }
  }
  Eigen::SparseMatrix<double> operatorMatrix(n, n);
  operatorMatrix.setFromTriplets(entries.begin(), entries.end());
  return operatorMatrix;
}

}  // namespace helmwave::seakeeping
