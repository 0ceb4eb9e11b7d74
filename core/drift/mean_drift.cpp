#include "core/drift/mean_drift.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/drift/surface_fit.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/source_field.hpp"

namespace helmwave::drift {
namespace {

using Complex = std::complex<double>;
using Vector3cd = Eigen::Matrix<Complex, 3, 1>;

/// Complex amplitude Q of a quantity q(t) = Re{Q e^{i omega t}} known as a function of time:
/// q(0) = Re Q and q(T/4) = -Im Q.
template <typename Function>
Complex complexAmplitude(const Function& quantity, double omega) {
  return {quantity(0.0), -quantity(0.5 * kPi / omega)};
}

Vector3cd incidentVelocity(const waves::RegularWave& wave, const Eigen::Vector3d& point, double omega) {
  const Eigen::Vector3d atZero = wave.velocity(point, 0.0);
  const Eigen::Vector3d atQuarter = wave.velocity(point, 0.5 * kPi / omega);
  return atZero.cast<Complex>() - Complex(0.0, 1.0) * atQuarter.cast<Complex>();
}

/// Mean of the product of two harmonic quantities given by their complex amplitudes.
double meanProduct(Complex a, Complex b) {
  return 0.5 * std::real(a * std::conj(b));
}

/// Generalized normal (n, (x - reference) x n).
Vector6d generalized(const Eigen::Vector3d& normal, const Eigen::Vector3d& point,
                     const Eigen::Vector3d& reference) {
  Vector6d result;
  result.head<3>() = normal;
  result.tail<3>() = (point - reference).cross(normal);
  return result;
}

/// First-order displacement X = xi_T + theta x (x - reference) of a body point.
Vector3cd displacement(const Eigen::Matrix<Complex, 6, 1>& motion, const Eigen::Vector3d& point,
                       const Eigen::Vector3d& reference) {
  const Vector3cd translation = motion.head<3>();
  const Vector3cd rotation = motion.tail<3>();
  const Eigen::Vector3d arm = point - reference;
  // Written out: Eigen's cross() of complex vectors returns the conjugate of the product (a sesquilinear
  // convention), which reverses the phase of the rotational part of X.
  return translation + Vector3cd(rotation(1) * arm(2) - rotation(2) * arm(1),
                                 rotation(2) * arm(0) - rotation(0) * arm(2),
                                 rotation(0) * arm(1) - rotation(1) * arm(0));
}

/// The closed waterline of the wetted mesh, counter-clockwise seen from above.
mesh::VertexMatrix orientedWaterline(const seakeeping::SeakeepingBody& body) {
  mesh::VertexMatrix loop = seakeeping::meshWaterline(body.wetted.mesh);
  if (loop.rows() < 3 && !body.wetted.waterlines.empty())
    loop = body.wetted.waterlines.front();
  if (loop.rows() < 3)
    throw InputError("drift: the hull has no closed waterline (the waterline term needs one)");
  double area = 0.0;
  for (Eigen::Index i = 0; i < loop.rows(); ++i) {
    const Eigen::Index j = (i + 1) % loop.rows();
    area += loop(i, 0) * loop(j, 1) - loop(j, 0) * loop(i, 1);
  }
  if (area < 0.0)
    loop = loop.colwise().reverse().eval();
  return loop;
}

/// Gauss-Legendre nodes and weights on (0, 1).
void gaussLegendreUnit(int count, std::vector<double>& nodes, std::vector<double>& weights) {
  nodes.assign(static_cast<std::size_t>(count), 0.0);
  weights.assign(static_cast<std::size_t>(count), 0.0);
  for (int i = 0; i < count; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (count + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int n = 2; n <= count; ++n) {
        const double p2 = ((2.0 * n - 1.0) * x * p1 - (n - 1.0) * p0) / n;
        p0 = p1;
        p1 = p2;
      }
      derivative = count * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-15)
        break;
    }
    nodes[static_cast<std::size_t>(i)] = 0.5 * (1.0 - x);
    weights[static_cast<std::size_t>(i)] = 1.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

struct WaterlineSegments {
  Eigen::MatrixX3d midpoints;
  Eigen::VectorXd lengths;
  Eigen::MatrixX3d normals;  ///< unit horizontal outward normals
};

WaterlineSegments waterlineSegments(const mesh::VertexMatrix& loop) {
  WaterlineSegments segments;
  const Eigen::Index count = loop.rows();
  segments.midpoints.resize(count, 3);
  segments.lengths.resize(count);
  segments.normals.resize(count, 3);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::Vector3d a = loop.row(i).transpose();
    const Eigen::Vector3d b = loop.row((i + 1) % count).transpose();
    const Eigen::Vector3d along = b - a;
    const double length = std::hypot(along.x(), along.y());
    segments.midpoints.row(i) = (0.5 * (a + b)).transpose();
    segments.midpoints(i, 2) = 0.0;
    segments.lengths(i) = length;
    // Counter-clockwise loop: the outward normal is the direction of travel turned clockwise.
    segments.normals.row(i) = length > 0.0 ? Eigen::RowVector3d(along.y() / length, -along.x() / length, 0.0)
                                           : Eigen::RowVector3d::Zero();
  }
  return segments;
}

/// A first-ring value carried to the waterline segment's midpoint: the first ring's own value, or the line
/// through the first two rings' values at their centroids' horizontal distances from the midpoint
/// (WaterlineElevation). The first ring's value where the grid has no second ring (second empty).
Complex ringValueAtWaterline(const mesh::PanelMesh& surface, int around, int segment, const Complex& first,
                             const std::optional<Complex>& second, bool extrapolate) {
  if (!extrapolate || !second)
    return first;
  const Eigen::Index outer = around + segment;
  const Eigen::Vector3d middle = 0.5 * (surface.corner(segment, 0) + surface.corner(segment, 1));
  const double firstDistance = (surface.centroids().row(segment).transpose() - middle).head<2>().norm();
  const double secondDistance = (surface.centroids().row(outer).transpose() - middle).head<2>().norm();
  return first - firstDistance * (*second - first) / (secondDistance - firstDistance);
}

/// The waterline as the inner edges of the free-surface grid's first ring (counter-clockwise), with the
/// disturbance elevation there from the first two rings.
WaterlineSegments gridWaterline(const mesh::PanelMesh& surface, int around, const Eigen::VectorXcd& elevation,
                                bool extrapolate, Eigen::VectorXcd& waterlineElevation) {
  WaterlineSegments segments;
  segments.midpoints.resize(around, 3);
  segments.lengths.resize(around);
  segments.normals.resize(around, 3);
  waterlineElevation.resize(around);
  for (int i = 0; i < around; ++i) {
    const Eigen::Vector3d a = surface.corner(i, 0), b = surface.corner(i, 1);
    const Eigen::Vector3d along = b - a;
    const double length = along.head<2>().norm();
    segments.midpoints.row(i) = (0.5 * (a + b)).transpose();
    segments.lengths(i) = length;
    segments.normals.row(i) = Eigen::RowVector3d(along.y() / length, -along.x() / length, 0.0);
    const Eigen::Index outer = around + i;
    waterlineElevation(i) = ringValueAtWaterline(
        surface, around, i, elevation(i),
        outer < surface.panelCount() ? std::optional<Complex>(elevation(outer)) : std::nullopt, extrapolate);
  }
  return segments;
}

/// The far-field drift from the total potential on a control cylinder (zero speed).
FarFieldDrift farFieldDrift(const seakeeping::SourceField& field, const Eigen::VectorXcd& strengths,
                            const waves::RegularWave& wave, const Eigen::Vector2d& centre, double radius,
                            const Eigen::Vector3d& reference, double rho, double omega) {
  const double k = wave.waveNumber();
  const int around = std::max(96, static_cast<int>(std::ceil(16.0 * k * radius)));
  constexpr int kDepthPoints = 16;
  std::vector<double> nodes, weights;
  gaussLegendreUnit(kDepthPoints, nodes, weights);
  // Points: the waterline circle first (z = 0), then the depth nodes, z = ln(s) / (2 k): e^{2 k z} = s makes
  // the quadratic integrand of the propagating wave smooth in s (dz = ds / (2 k s)).
  Eigen::MatrixX3d points((1 + kDepthPoints) * around, 3);
  for (int level = 0; level <= kDepthPoints; ++level) {
    const double z = level == 0 ? 0.0 : std::log(nodes[static_cast<std::size_t>(level - 1)]) / (2.0 * k);
    for (int a = 0; a < around; ++a) {
      const double angle = 2.0 * kPi * a / around;
      points.row(level * around + a) =
          Eigen::RowVector3d(centre.x() + radius * std::cos(angle), centre.y() + radius * std::sin(angle), z);
    }
  }
  Eigen::MatrixXcd potential;
  std::array<Eigen::MatrixXcd, 3> velocity;
  field.evaluate(points, strengths, potential, velocity);
  FarFieldDrift result;
  result.radius = radius;
  result.centre = centre;
  const double arc = 2.0 * kPi * radius / around;
  double forceX = 0.0, forceY = 0.0, momentOrigin = 0.0;
  for (int level = 0; level <= kDepthPoints; ++level) {
    for (int a = 0; a < around; ++a) {
      const Eigen::Index p = level * around + a;
      const Eigen::Vector3d x = points.row(p).transpose();
      const double angle = 2.0 * kPi * a / around;
      const Eigen::Vector3d normal(std::cos(angle), std::sin(angle), 0.0);
      const double armNormal = x.x() * normal.y() - x.y() * normal.x();  // (x x n)_z
      const Vector3cd incident = incidentVelocity(wave, x, omega);
      Vector3cd gradient;
      for (int c = 0; c < 3; ++c)
        gradient(c) = incident(c) + velocity[static_cast<std::size_t>(c)](p, 0);
      if (level == 0) {
        // Waterline of the control surface: zeta = -(1/g) d phi/dt.
        const Complex incidentPotential =
            complexAmplitude([&](double t) { return wave.potential(x, t); }, omega);
        const Complex zeta = -Complex(0.0, omega / kGravity) * (incidentPotential + potential(p, 0));
        const double wedge = -0.5 * rho * kGravity * meanProduct(zeta, zeta) * arc;
        forceX += wedge * normal.x();
        forceY += wedge * normal.y();
        momentOrigin += wedge * armNormal;
        continue;
      }
      const double weight = arc * weights[static_cast<std::size_t>(level - 1)] /
                            (2.0 * k * nodes[static_cast<std::size_t>(level - 1)]);
      const Complex normalVelocity =
          gradient(0) * normal.x() + gradient(1) * normal.y() + gradient(2) * normal.z();
      double squared = 0.0;
      for (int c = 0; c < 3; ++c)
        squared += meanProduct(gradient(c), gradient(c));
      const double pressurePart = 0.5 * rho * squared;
      forceX += weight * (pressurePart * normal.x() - rho * meanProduct(gradient.x(), normalVelocity));
      forceY += weight * (pressurePart * normal.y() - rho * meanProduct(gradient.y(), normalVelocity));
      const Complex angularVelocity = x.x() * gradient.y() - x.y() * gradient.x();
      momentOrigin +=
          weight * (pressurePart * armNormal - rho * meanProduct(angularVelocity, normalVelocity));
    }
  }
  result.forceX = forceX;
  result.forceY = forceY;
  // About the reference point: M_ref = M_origin - (reference x F)_z.
  result.momentZ = momentOrigin - (reference.x() * forceY - reference.y() * forceX);
  return result;
}

}  // namespace

const std::array<std::string, 4>& nearFieldTermNames() {
  static const std::array<std::string, 4> names{{"waterline", "velocity_squared", "motion", "rotation"}};
  return names;
}

std::string sharpEdgeWarningReason() {
  std::ostringstream text;
  text
      << "sharp-edge share >= " << kSharpEdgeShareWarning
      << ": the steady flow is singular at sharp hull edges; docs/drift.md, \"Sharp edges at forward speed\"";
  return text.str();
}

std::string sharpEdgeCountWarning(std::size_t flagged, std::size_t total, const std::string& what) {
  return std::to_string(flagged) + " of " + std::to_string(total) + " " + what +
         " are not converged with the hull mesh (" + sharpEdgeWarningReason() + ")";
}

IncidentDriftTerms incidentDriftTerms(const waves::RegularWave& wave, const Eigen::MatrixX3d& hullPoints,
                                      const Eigen::MatrixX3d& relativeVelocity,
                                      const Eigen::MatrixX3d& waterlinePoints, double time) {
  IncidentDriftTerms terms;
  const double step = 1e-4 * wave.waveLength();
  terms.velocity.resize(hullPoints.rows(), 3);
  terms.convectedVelocity = Eigen::MatrixX3d::Zero(hullPoints.rows(), 3);
  for (Eigen::Index p = 0; p < hullPoints.rows(); ++p) {
    const Eigen::Vector3d x = hullPoints.row(p).transpose();
    terms.velocity.row(p) = wave.velocity(x, time).transpose();
    const Eigen::Vector3d w = relativeVelocity.row(p).transpose();
    const double speed = w.norm();
    if (speed > 0.0) {
      // Central differences of the analytic field along W.
      const Eigen::Vector3d direction = w / speed;
      terms.convectedVelocity.row(p) =
          (speed * (wave.velocity(x + step * direction, time) - wave.velocity(x - step * direction, time)) /
           (2.0 * step))
              .transpose();
    }
  }
  terms.waterlineElevation.resize(waterlinePoints.rows());
  for (Eigen::Index s = 0; s < waterlinePoints.rows(); ++s)
    terms.waterlineElevation(s) = wave.elevation(waterlinePoints(s, 0), waterlinePoints(s, 1), time);
  return terms;
}

IncidentDriftAmplitudes incidentDriftAmplitudes(const waves::RegularWave& wave, double omegaE,
                                                const Eigen::MatrixX3d& hullPoints,
                                                const Eigen::MatrixX3d& relativeVelocity,
                                                const Eigen::MatrixX3d& waterlinePoints) {
  const IncidentDriftTerms atZero =
      incidentDriftTerms(wave, hullPoints, relativeVelocity, waterlinePoints, 0.0);
  const IncidentDriftTerms atQuarter =
      incidentDriftTerms(wave, hullPoints, relativeVelocity, waterlinePoints, 0.5 * kPi / omegaE);
  const Complex i(0.0, 1.0);
  IncidentDriftAmplitudes amplitudes;
  amplitudes.velocity = atZero.velocity.cast<Complex>() - i * atQuarter.velocity.cast<Complex>();
  amplitudes.convectedVelocity =
      atZero.convectedVelocity.cast<Complex>() - i * atQuarter.convectedVelocity.cast<Complex>();
  amplitudes.waterlineElevation =
      atZero.waterlineElevation.cast<Complex>() - i * atQuarter.waterlineElevation.cast<Complex>();
  return amplitudes;
}

double yawMomentAboutOrigin(const Vector6d& loads, const Eigen::Vector3d& reference) {
  return loads(5) + reference.x() * loads(1) - reference.y() * loads(0);
}

DriftCoefficients driftCoefficients(double forceX, double forceY, double momentZ, double rho,
                                    double amplitude, double beam, double length) {
  const double forceScale = rho * kGravity * amplitude * amplitude * beam * beam / length;
  const double momentScale = rho * kGravity * amplitude * amplitude * beam * beam;
  return {forceX / forceScale, forceY / forceScale, momentZ / momentScale};
}

MeanDriftLoads computeMeanDrift(const seakeeping::SeakeepingBody& body, const seakeeping::WaveResult& result,
                                const waves::RegularWaveParameters& waveParameters,
                                const MeanDriftOptions& options) {
  const seakeeping::FirstOrderFields& fields = result.firstOrder;
  const mesh::PanelMesh& hull = body.wetted.mesh;
  const mesh::PanelMesh& surface = result.freeSurfaceMesh;
  const Eigen::Index nH = hull.panelCount();
  if (fields.sourceStrengths.size() != nH + surface.panelCount() || fields.sourceStrengths.size() == 0)
    throw InputError("drift: the wave run carries no first-order fields for this hull");
  const double speed = waveParameters.speed;
  const double sway = waveParameters.sway;
  const double yawRate = options.yawRate;
  const bool forwardSpeed = speed != 0.0 || sway != 0.0 || yawRate != 0.0;
  if (forwardSpeed && !fields.doubleBody)
    throw InputError(
        "drift: mean drift loads at forward speed need the double-body linearisation (its steady flow is "
        "tangent to the hull, docs/drift.md); this run used the uniform stream");
  if (forwardSpeed && options.waterlineElevation == WaterlineElevation::SourcePotential)
    throw InputError("drift: the source-potential waterline elevation holds at zero speed only");
  const waves::RegularWave wave(waveParameters);
  const double omega = fields.omegaE;
  const double rho = options.rho;
  const Eigen::Vector3d& reference = body.reference;
  const seakeeping::SourceField field(hull, surface);
  const HullNeighbourhood neighbourhood = hullNeighbourhood(hull);

  // Evaluation points: hull collocation points, then the waterline segment midpoints.
  Eigen::VectorXcd gridElevation;
  const bool fromGrid = options.waterlineElevation != WaterlineElevation::SourcePotential;
  if (fromGrid && fields.freeSurfaceAround <= 0)
    throw InputError("drift: the wave run carries no free-surface grid layout");
  const bool extrapolate = options.waterlineElevation == WaterlineElevation::FreeSurfaceExtrapolated;
  const WaterlineSegments waterline =
      fromGrid ? gridWaterline(surface, fields.freeSurfaceAround, fields.freeSurfaceElevation, extrapolate,
                               gridElevation)
               : waterlineSegments(orientedWaterline(body));
  // The same per period of the window (columns 1..periods of the evaluation below).
  std::vector<Eigen::VectorXcd> gridElevationPeriods;
  if (fromGrid) {
    for (Eigen::Index p = 0; p < fields.waterlineRingElevationPeriods.cols(); ++p) {
      Eigen::VectorXcd rings = Eigen::VectorXcd::Zero(surface.panelCount());
      rings.head(fields.waterlineRingElevationPeriods.rows()) = fields.waterlineRingElevationPeriods.col(p);
      Eigen::VectorXcd atWaterline;
      gridWaterline(surface, fields.freeSurfaceAround, rings, extrapolate, atWaterline);
      gridElevationPeriods.push_back(atWaterline);
    }
  }
  const Eigen::Index nW = waterline.midpoints.rows();
  // At forward speed the potential at the waterline is the free surface's own (its Dirichlet data at the
  // first two rings' centroids), carried to the waterline like the elevation: the source potential at the
  // hull/free-surface junction itself converges slowly with the hull panels (docs/drift.md).
  const bool ringPotential = forwardSpeed && fromGrid;
  const int around = fields.freeSurfaceAround;
  const Eigen::Index ringRows =
      ringPotential ? std::min<Eigen::Index>(2 * around, surface.panelCount()) : Eigen::Index{0};
  Eigen::MatrixX3d points(nH + nW + ringRows, 3);
  points.topRows(nH) = field.hullCollocationPoints();
  points.middleRows(nH, nW) = waterline.midpoints;
  points.bottomRows(ringRows) = surface.centroids().topRows(ringRows);
  const Eigen::Index periods = fields.sourceStrengthPeriods.cols();
  Eigen::MatrixXcd strengths(field.panelCount(), 1 + periods);
  strengths.col(0) = fields.sourceStrengths;
  strengths.rightCols(periods) = fields.sourceStrengthPeriods;
  Eigen::MatrixXcd potential;
  std::array<Eigen::MatrixXcd, 3> velocity;
  // One period that is the whole window (the direct coupling's refits): its column equals the window's, so
  // it is evaluated once.
  const bool periodIsTheWindow =
      periods == 1 && fields.sourceStrengthPeriods.col(0) == fields.sourceStrengths;
  const Eigen::MatrixXcd distinct = periodIsTheWindow ? Eigen::MatrixXcd(strengths.leftCols(1)) : strengths;
  if (options.fieldCache != nullptr) {
    if (!options.fieldCache->matches(points, field.panelCount()))
      *options.fieldCache = seakeeping::SourceFieldOperator(hull, surface, points);
    options.fieldCache->evaluate(distinct, potential, velocity);
  } else {
    field.evaluate(points, distinct, potential, velocity);
  }
  if (periodIsTheWindow) {
    potential = potential.replicate(1, 2).eval();
    for (Eigen::MatrixXcd& component : velocity)
      component = component.replicate(1, 2).eval();
  }

  // Disturbance elevation zeta_D and potential at the waterline points, per column (window, then the
  // periods): zeta_D from the grid, or -(i omega / g) phi of the source distribution (zero speed). The
  // potential: at zero speed phi = (i g / omega) zeta_D; at forward speed, where zeta = -(i omega_e phi +
  // W.grad phi) / g, the free surface's own potential on the first two rings; the source potential with
  // WaterlineElevation::SourcePotential.
  Eigen::MatrixXcd waterlineElevation(nW, strengths.cols());
  Eigen::MatrixXcd waterlinePotential(nW, strengths.cols());
  for (Eigen::Index column = 0; column < strengths.cols(); ++column) {
    for (Eigen::Index s = 0; s < nW; ++s) {
      waterlineElevation(s, column) = !fromGrid ? -Complex(0.0, omega / kGravity) * potential(nH + s, column)
                                      : column == 0
                                          ? gridElevation(s)
                                          : gridElevationPeriods[static_cast<std::size_t>(column - 1)](s);
      if (!fromGrid) {
        waterlinePotential(s, column) = potential(nH + s, column);
      } else if (ringPotential) {
        const Eigen::Index outer = around + s;
        waterlinePotential(s, column) = ringValueAtWaterline(
            surface, around, static_cast<int>(s), potential(nH + nW + s, column),
            outer < ringRows ? std::optional<Complex>(potential(nH + nW + outer, column)) : std::nullopt,
            extrapolate);
      } else {
        waterlinePotential(s, column) = Complex(0.0, kGravity / omega) * waterlineElevation(s, column);
      }
    }
  }
  if (options.hullVelocity == HullVelocity::SurfaceFit) {
    // The waterline points lying on each hull panel's edges join that panel's fit.
    std::vector<std::vector<ExtraPoint>> extra(static_cast<std::size_t>(nH));
    const double size = (hull.vertices().colwise().maxCoeff() - hull.vertices().colwise().minCoeff()).norm();
    const double onEdge = 1e-6 * size;
    for (Eigen::Index p = 0; p < nH; ++p) {
      const int corners = hull.panels()[static_cast<std::size_t>(p)].cornerCount();
      for (int c = 0; c < corners; ++c) {
        const Eigen::Vector3d a = hull.corner(p, c), b = hull.corner(p, (c + 1) % corners);
        if (std::abs(a.z()) > onEdge || std::abs(b.z()) > onEdge)
          continue;
        const Eigen::Vector3d along = b - a;
        const double length = along.norm();
        for (Eigen::Index s = 0; s < nW; ++s) {
          const Eigen::Vector3d m = waterline.midpoints.row(s).transpose();
          const double t = (m - a).dot(along) / (length * length);
          if (t < 0.0 || t > 1.0 || (a + t * along - m).norm() > onEdge)
            continue;
          extra[static_cast<std::size_t>(p)].push_back({m, waterlinePotential.row(s)});
        }
      }
    }
    Eigen::MatrixXcd normalDerivative = Eigen::MatrixXcd::Zero(nH, strengths.cols());
    for (int c = 0; c < 3; ++c)
      normalDerivative += hull.normals().col(c).cast<Complex>().asDiagonal() *
                          velocity[static_cast<std::size_t>(c)].topRows(nH);
    const std::array<Eigen::MatrixXcd, 3> fitted = surfaceFitGradient(
        hull, neighbourhood, points.topRows(nH), potential.topRows(nH), normalDerivative, extra);
    for (int c = 0; c < 3; ++c)
      velocity[static_cast<std::size_t>(c)].topRows(nH) = fitted[static_cast<std::size_t>(c)];
  }

  // Incident wave at the points (independent of the period): the caller's fitted amplitudes, or the analytic
  // wave's, q(0) - i q(T/4) of the same instantaneous terms (incidentDriftTerms).
  const bool fittedIncident = options.incidentVelocity.rows() == nH &&
                              options.incidentConvectedVelocity.rows() == nH &&
                              options.incidentWaterlineElevation.size() == nW;
  Eigen::MatrixX3cd incidentGradientAmplitude = options.incidentVelocity;
  Eigen::MatrixX3cd incidentConvectedAmplitude = options.incidentConvectedVelocity;
  Eigen::VectorXcd incidentElevation = options.incidentWaterlineElevation;
  if (!fittedIncident) {
    const Eigen::MatrixX3d steady = fields.hullRelativeVelocity.rows() == nH && forwardSpeed
                                        ? Eigen::MatrixX3d(fields.hullRelativeVelocity)
                                        : Eigen::MatrixX3d::Zero(nH, 3);
    IncidentDriftAmplitudes analytic =
        incidentDriftAmplitudes(wave, omega, points.topRows(nH), steady, waterline.midpoints);
    incidentGradientAmplitude = std::move(analytic.velocity);
    incidentConvectedAmplitude = std::move(analytic.convectedVelocity);
    incidentElevation = std::move(analytic.waterlineElevation);
  }
  const Eigen::MatrixXd normals = seakeeping::generalizedNormals(hull, reference);

  // Forward speed (double body): the first-order pressure is -rho (d phi/dt + W.grad phi), so the motion term
  // needs grad(W.grad phi) = H_B grad phi + (W.grad) grad phi, H_B = grad grad Phi_B (W = grad Phi_B - U e_x
  // is tangent to the hull, so W.grad is a surface derivative).
  std::vector<Eigen::Matrix3d> basicHessian;
  std::array<std::array<Eigen::MatrixXcd, 3>, 3> disturbanceGradientJacobian;  // [c][i]: d(grad_c phi_D)/dx_i
  const std::vector<std::vector<ExtraPoint>> noExtra(static_cast<std::size_t>(nH));
  if (forwardSpeed) {
    Eigen::MatrixX3d basicVelocity = options.basicFlowVelocity;
    Eigen::MatrixX3d basicNormalDerivative = options.basicFlowNormalDerivative;
    if (basicVelocity.rows() != nH || basicNormalDerivative.rows() != nH) {
      basic_flow::BasicFlowOptions flowOptions;
      // The solver's basic flow (time_domain_engine.cpp): non-lifting on a straight course.
      flowOptions.trailingWake = sway != 0.0 || yawRate != 0.0;
      flowOptions.antisymmetricModes = false;
      const basic_flow::BasicFlow flow(hull, flowOptions);
      const basic_flow::Motion motion{speed, sway, yawRate};
      basicVelocity = flow.surfaceVelocity(motion);
      basicNormalDerivative = flow.normalDerivativeOfVelocity(motion);
    }
    // Each component of grad Phi_B fitted over the surface, with its normal derivative (H n)_c: the rows of
    // H.
    const std::array<Eigen::MatrixXcd, 3> rows =
        surfaceFitGradient(hull, neighbourhood, points.topRows(nH), basicVelocity.cast<Complex>(),
                           basicNormalDerivative.cast<Complex>(), noExtra);
    basicHessian.assign(static_cast<std::size_t>(nH), Eigen::Matrix3d::Zero());
    for (Eigen::Index p = 0; p < nH; ++p) {
      Eigen::Matrix3d hessian;
      for (int c = 0; c < 3; ++c)
        for (int i = 0; i < 3; ++i)
          hessian(c, i) = rows[static_cast<std::size_t>(i)](p, c).real();
      basicHessian[static_cast<std::size_t>(p)] = 0.5 * (hessian + hessian.transpose());
    }
    // Tangential Jacobian of each component of grad phi_D (normal derivative unknown: only W.grad is used).
    const Eigen::MatrixXcd zero = Eigen::MatrixXcd::Zero(nH, strengths.cols());
    for (int c = 0; c < 3; ++c)
      disturbanceGradientJacobian[static_cast<std::size_t>(c)] =
          surfaceFitGradient(hull, neighbourhood, points.topRows(nH),
                             velocity[static_cast<std::size_t>(c)].topRows(nH), zero, noExtra);
  }

  // The steady flow's part of the motion term on the panels at a sharp edge, for the window
  // (sharpEdgeMotion).
  Vector6d sharpEdgeMotion = Vector6d::Zero();
  const auto evaluate = [&](Eigen::Index column, const Eigen::Matrix<Complex, 6, 1>& motion,
                            const Eigen::Matrix<Complex, 6, 1>& hydrodynamicForce) {
    NearFieldTerms terms;
    for (Eigen::Index p = 0; p < nH; ++p) {
      const Eigen::Vector3d x = points.row(p).transpose();
      Vector3cd gradient = incidentGradientAmplitude.row(p).transpose();
      for (int c = 0; c < 3; ++c)
        gradient(c) += velocity[static_cast<std::size_t>(c)](p, column);
      double squared = 0.0;
      for (int c = 0; c < 3; ++c)
        squared += meanProduct(gradient(c), gradient(c));
      const Vector3cd moved = displacement(motion, x, reference);
      // <X . grad(d phi/dt + W.grad phi)> with d phi/dt = i omega phi (W = 0 at zero speed).
      Vector3cd pressureGradient = Complex(0.0, omega) * gradient;
      if (forwardSpeed) {
        const Eigen::Vector3d steady = fields.hullRelativeVelocity.row(p).transpose();
        pressureGradient += basicHessian[static_cast<std::size_t>(p)].cast<Complex>() * gradient;
        // W = grad Phi_B - V(x) with V = (u - r y, v + r x, 0): grad W = H_B - grad V adds
        // -(grad V)^T grad phi = (-r phi_y, r phi_x, 0).
        if (yawRate != 0.0) {
          pressureGradient(0) -= yawRate * gradient(1);
          pressureGradient(1) += yawRate * gradient(0);
        }
        // (W.grad) grad phi: the incident part from incidentDriftTerms, the disturbance part from the surface
        // fit.
        pressureGradient += incidentConvectedAmplitude.row(p).transpose();
        for (int c = 0; c < 3; ++c) {
          Complex convected = 0.0;
          for (int i = 0; i < 3; ++i)
            convected +=
                steady(i) *
                disturbanceGradientJacobian[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)](p,
                                                                                                      column);
          pressureGradient(c) += convected;
        }
      }
      double motionGradient = 0.0;
      for (int c = 0; c < 3; ++c)
        motionGradient += meanProduct(moved(c), pressureGradient(c));
      const Vector6d weighted = normals.row(p).transpose() * hull.areas()(p);
      terms.velocitySquared += 0.5 * rho * squared * weighted;
      terms.motion += rho * motionGradient * weighted;
      if (forwardSpeed && column == 0 && neighbourhood.atSharpEdge[static_cast<std::size_t>(p)] != 0) {
        double steadyPart = motionGradient;
        for (int c = 0; c < 3; ++c)
          steadyPart -= meanProduct(moved(c), Complex(0.0, omega) * gradient(c));
        sharpEdgeMotion += rho * steadyPart * weighted;
      }
    }
    for (Eigen::Index s = 0; s < nW; ++s) {
      const Eigen::Vector3d x = waterline.midpoints.row(s).transpose();
      // zeta = -(1/g) d phi/dt on the free surface (zero speed), relative to the hull's vertical motion.
      const Complex relative =
          incidentElevation(s) + waterlineElevation(s, column) - displacement(motion, x, reference)(2);
      const Vector6d normal = generalized(waterline.normals.row(s).transpose(), x, reference);
      terms.waterline +=
          -0.5 * rho * kGravity * meanProduct(relative, relative) * waterline.lengths(s) * normal;
    }
    // Rotation of the first-order fluid force and moment (hydrodynamic minus the restoring change):
    // <theta x F1>. For the free modes F1 = M xi'' (Pinkster's form); restrained modes keep the force the
    // restraint carries, so the fluid force itself is used.
    const Eigen::Matrix<Complex, 6, 1> fluidForce =
        hydrodynamicForce - body.restoring.cast<Complex>() * motion;
    const Vector3cd rotation = motion.tail<3>();
    for (int c = 0; c < 3; ++c) {
      const Vector3cd force = fluidForce.head<3>();
      const Vector3cd moment = fluidForce.tail<3>();
      const int a = (c + 1) % 3, b = (c + 2) % 3;
      terms.rotation(c) = meanProduct(rotation(a), force(b)) - meanProduct(rotation(b), force(a));
      terms.rotation(3 + c) = meanProduct(rotation(a), moment(b)) - meanProduct(rotation(b), moment(a));
    }
    return terms;
  };

  Eigen::Matrix<Complex, 6, 1> windowMotion, windowForce;
  for (int j = 0; j < 6; ++j) {
    windowMotion(j) = fields.motions(j);
    windowForce(j) = result.force[static_cast<std::size_t>(j)] * waveParameters.amplitude;
  }
  MeanDriftLoads loads;
  loads.nearField = evaluate(0, windowMotion, windowForce);
  loads.sharpEdgeSteadyFlowMotion = sharpEdgeMotion;
  loads.waterlinePoints = waterline.midpoints;
  loads.waterlineIncidentElevation = incidentElevation;
  loads.waterlineDisturbanceElevation = waterlineElevation.col(0);
  loads.waterlineVerticalDisplacement.resize(nW);
  for (Eigen::Index s = 0; s < nW; ++s)
    loads.waterlineVerticalDisplacement(s) =
        displacement(windowMotion, waterline.midpoints.row(s).transpose(), reference)(2);
  const Vector6d total = loads.nearField.total();
  const double length = std::max(body.length, 1e-12);
  const Eigen::Vector3d horizontal(total(0), total(1), total(5) / length);
  const double size = horizontal.cwiseAbs().maxCoeff();
  for (Eigen::Index p = 0; p < periods; ++p) {
    const Eigen::Matrix<Complex, 6, 1> motion = fields.motionPeriods.col(p);
    const Eigen::Matrix<Complex, 6, 1> force = fields.forcePeriods.col(p);
    const Vector6d value = evaluate(1 + p, motion, force).total();
    const Eigen::Vector3d periodHorizontal(value(0), value(1), value(5) / length);
    if (size > 0.0)
      loads.periodSpread =
          std::max(loads.periodSpread, (periodHorizontal - horizontal).cwiseAbs().maxCoeff() / size);
  }
  if (size > 0.0) {
    const Eigen::Vector3d sharp(sharpEdgeMotion(0), sharpEdgeMotion(1), sharpEdgeMotion(5) / length);
    loads.sharpEdgeShare = sharp.cwiseAbs().maxCoeff() / size;
  }

  if (options.farField && !forwardSpeed) {
    // Control cylinder between the body and the beach (the beach damps the waves, so momentum is not
    // conserved inside it).
    const mesh::VertexMatrix loop = orientedWaterline(body);
    const Eigen::Vector2d centre = loop.leftCols<2>().colwise().mean().transpose();
    double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < loop.rows(); ++i) {
      const double distance = (loop.row(i).head<2>().transpose() - centre).norm();
      largest = std::max(largest, distance);
      smallest = std::min(smallest, distance);
    }
    const double outer = smallest + result.discretisation.beachStart;
    double radius = options.controlRadius;
    if (radius == 0.0 && outer > 1.1 * largest)
      radius = std::min(1.5 * largest, 0.5 * (largest + outer));
    if (radius > 0.0)
      loads.farField =
          farFieldDrift(field, fields.sourceStrengths, wave, centre, radius, reference, rho, omega);
  }
  return loads;
}

}  // namespace helmwave::drift
