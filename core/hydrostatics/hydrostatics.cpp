#include "core/hydrostatics/hydrostatics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/common/errors.hpp"
#include "core/mesh/mesh_building.hpp"
#include "core/mesh/seams.hpp"

namespace helmwave::hydrostatics {
namespace {

std::string formatPoint(const Eigen::Vector3d& point) {
  std::ostringstream text;
  text << "(" << point.x() << ", " << point.y() << ", " << point.z() << ")";
  return text.str();
}

/// Accumulated integrals over the wetted triangles.
struct Integrals {
  double volume = 0.0;
  Eigen::Vector3d firstMoment = Eigen::Vector3d::Zero();  // int x dV
  // Waterplane integrals (= - int f n_z dS): 1, x, y, x^2, y^2, x y.
  double area = 0.0, ax = 0.0, ay = 0.0, axx = 0.0, ayy = 0.0, axy = 0.0;

  void addTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   double weight) {
    const double tetra = weight * a.dot(b.cross(c)) / 6.0;  // signed volume of (origin, a, b, c)
    volume += tetra;
    firstMoment += tetra * (a + b + c) / 4.0;
    const double projected = -0.5 * weight * (b - a).cross(c - a).z();  // - n_z dA of the triangle
    const Eigen::Vector3d mab = 0.5 * (a + b);
    const Eigen::Vector3d mbc = 0.5 * (b + c);
    const Eigen::Vector3d mca = 0.5 * (c + a);
    area += projected;
    ax += projected * (a.x() + b.x() + c.x()) / 3.0;
    ay += projected * (a.y() + b.y() + c.y()) / 3.0;
    // Midpoint rule: exact for quadratics on a triangle.
    auto quadratic = [&](auto f) { return projected * (f(mab) + f(mbc) + f(mca)) / 3.0; };
    axx += quadratic([](const Eigen::Vector3d& p) { return p.x() * p.x(); });
    ayy += quadratic([](const Eigen::Vector3d& p) { return p.y() * p.y(); });
    axy += quadratic([](const Eigen::Vector3d& p) { return p.x() * p.y(); });
  }
};

}  // namespace

Hydrostatics computeHydrostatics(const mesh::WettedSurface& wetted, const HydrostaticOptions& options) {
  return computeHydrostatics(wetted.mesh, options);
}

Hydrostatics computeHydrostatics(const mesh::PanelMesh& surface, const HydrostaticOptions& options) {
  if (surface.empty()) {
    throw MeshError("hydrostatics: the wetted surface is empty (is the hull above the waterline?)");
  }
  if (!(options.density > 0.0) || !std::isfinite(options.density)) {
    throw InputError("water density must be a positive number of kg/m^3 (got " +
                     std::to_string(options.density) + ")");
  }
  if (!(options.gravity > 0.0) || !std::isfinite(options.gravity)) {
    throw InputError("gravity must be positive (got " + std::to_string(options.gravity) + ")");
  }
  const auto [low, high] = surface.bounds();
  const double size = std::max((high - low).norm(), 1e-300);
  // The surface must be closed (a submerged body) or closed by the waterplane: every open edge on z = 0,
  // except non-conforming seams (open edges matched by others, core/mesh/seams.hpp).
  const double onWater = 1e-7 * size;
  const mesh::EdgeTopology topology = mesh::analyzeEdges(surface);
  const mesh::OpenEdgeClasses openEdges =
      mesh::classifyOpenEdges(surface, topology, mesh::kSeamGapRelative * size, onWater);
  if (!openEdges.holes.empty()) {
    const auto& [from, to] = topology.boundaryEdges[static_cast<std::size_t>(openEdges.holes.front())];
    const Eigen::Vector3d a = surface.vertices().row(from).transpose();
    const Eigen::Vector3d b = surface.vertices().row(to).transpose();
    throw MeshError("hydrostatics: the wetted surface is open below the waterline (open edge from " +
                    formatPoint(a) + " to " + formatPoint(b) + " m)");
  }
  if (!openEdges.waterline.empty() && high.z() > onWater) {
    throw MeshError("hydrostatics: the wetted surface reaches above the waterline (z = " +
                    std::to_string(high.z()) + " m); clip it at z = 0 first");
  }

  Integrals sums;
  for (Eigen::Index p = 0; p < surface.panelCount(); ++p) {
    const mesh::Panel& panel = surface.panels()[static_cast<std::size_t>(p)];
    if (panel.isTriangle()) {
      sums.addTriangle(surface.corner(p, 0), surface.corner(p, 1), surface.corner(p, 2), 1.0);
    } else {
      // A non-planar quad: the mean of its two triangulations (symmetric, no preferred diagonal).
      const Eigen::Vector3d a = surface.corner(p, 0), b = surface.corner(p, 1);
      const Eigen::Vector3d c = surface.corner(p, 2), d = surface.corner(p, 3);
      sums.addTriangle(a, b, c, 0.5);
      sums.addTriangle(a, c, d, 0.5);
      sums.addTriangle(a, b, d, 0.5);
      sums.addTriangle(b, c, d, 0.5);
    }
  }
  if (!(sums.volume > 1e-12 * size * size * size)) {
    throw MeshError("hydrostatics: the wetted surface encloses no positive volume (" +
                    std::to_string(sums.volume) + " m^3); are the normals pointing into the body?");
  }

  Hydrostatics result;
  result.volume = sums.volume;
  result.displacementMass = options.density * sums.volume;
  result.centerOfBuoyancy = sums.firstMoment / sums.volume;
  result.draft = options.draft.value_or(-low.z());
  result.kb = result.centerOfBuoyancy.z() + result.draft;
  // Tiny negative areas from round-off on a submerged body count as zero.
  const double area = sums.area > 1e-12 * size * size ? sums.area : 0.0;
  result.waterplaneArea = area;
  if (area > 0.0) {
    result.centerOfFlotation = Eigen::Vector2d(sums.ax / area, sums.ay / area);
    const double xf = result.centerOfFlotation.x();
    const double yf = result.centerOfFlotation.y();
    result.longitudinalInertia = sums.axx - area * xf * xf;
    result.transverseInertia = sums.ayy - area * yf * yf;
    result.productInertia = sums.axy - area * xf * yf;
    result.bmt = result.transverseInertia / result.volume;
    result.bml = result.longitudinalInertia / result.volume;
  }
  std::optional<Eigen::Vector3d> centreOfGravity;
  if (options.kg) {
    if (!std::isfinite(*options.kg)) {
      throw InputError("KG must be a finite number of metres");
    }
    const double zg = *options.kg - result.draft;
    const double zb = result.centerOfBuoyancy.z();
    result.zg = zg;
    result.gmt = zb + result.bmt - zg;
    result.gml = zb + result.bml - zg;
    // Free floating at equilibrium: G above B (x_G = x_B, y_G = y_B).
    centreOfGravity = Eigen::Vector3d(result.centerOfBuoyancy.x(), result.centerOfBuoyancy.y(), zg);
  }
  result.restoringMatrix =
      restoringMatrix(result, Eigen::Vector3d::Zero(), centreOfGravity, options.density, options.gravity);
  return result;
}

Eigen::Matrix<double, 6, 6> restoringMatrix(const Hydrostatics& hydrostatics,
                                            const Eigen::Vector3d& reference,
                                            const std::optional<Eigen::Vector3d>& centreOfGravity,
                                            double density, double gravity) {
  const double rhoG = density * gravity;
  const double area = hydrostatics.waterplaneArea;
  const double volume = hydrostatics.volume;
  // Waterplane integrals about the reference point (parallel-axis theorem from the centre of flotation).
  const double xf = hydrostatics.centerOfFlotation.x() - reference.x();
  const double yf = hydrostatics.centerOfFlotation.y() - reference.y();
  const double ax = area * xf;
  const double ay = area * yf;
  const double axx = hydrostatics.longitudinalInertia + area * xf * xf;
  const double ayy = hydrostatics.transverseInertia + area * yf * yf;
  const double axy = hydrostatics.productInertia + area * xf * yf;
  const Eigen::Vector3d b = hydrostatics.centerOfBuoyancy - reference;
  Eigen::Matrix<double, 6, 6> c = Eigen::Matrix<double, 6, 6>::Zero();
  c(2, 2) = rhoG * area;
  c(2, 3) = c(3, 2) = rhoG * ay;
  c(2, 4) = c(4, 2) = -rhoG * ax;
  c(3, 3) = rhoG * (ayy + volume * b.z());
  c(3, 4) = c(4, 3) = -rhoG * axy;
  c(4, 4) = rhoG * (axx + volume * b.z());
  c(3, 5) = -rhoG * volume * b.x();
  c(4, 5) = -rhoG * volume * b.y();
  if (centreOfGravity) {
    const Eigen::Vector3d g = *centreOfGravity - reference;
    const double weight = density * volume * gravity;  // free floating: m = rho V
    c(3, 3) -= weight * g.z();
    c(4, 4) -= weight * g.z();
    c(3, 5) += weight * g.x();
    c(4, 5) += weight * g.y();
  }
  return c;
}

Eigen::Vector3d waterplaneFromWaterlines(const std::vector<mesh::VertexMatrix>& waterlines) {
  Eigen::Vector3d sums = Eigen::Vector3d::Zero();  // area, int x dA, int y dA
  for (const mesh::VertexMatrix& loop : waterlines) {
    const Eigen::Index n = loop.rows();
    for (Eigen::Index k = 0; k < n; ++k) {
      const double x0 = loop(k, 0);
      const double y0 = loop(k, 1);
      const double x1 = loop((k + 1) % n, 0);
      const double y1 = loop((k + 1) % n, 1);
      const double cross = x0 * y1 - x1 * y0;
      sums(0) += 0.5 * cross;
      sums(1) += cross * (x0 + x1) / 6.0;
      sums(2) += cross * (y0 + y1) / 6.0;
    }
  }
  return sums;
}

double waterlineLength(const std::vector<mesh::VertexMatrix>& waterlines) {
  double length = 0.0;
  for (const mesh::VertexMatrix& loop : waterlines) {
    const Eigen::Index n = loop.rows();
    for (Eigen::Index k = 0; k < n; ++k) {
      length += (loop.row((k + 1) % n) - loop.row(k)).norm();
    }
  }
  return length;
}

}  // namespace helmwave::hydrostatics
