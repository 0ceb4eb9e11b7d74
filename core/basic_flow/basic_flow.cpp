#include "core/basic_flow/basic_flow.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/common/parallel_for.hpp"
#include "core/mesh/mesh_checks.hpp"

namespace helmwave::basic_flow {

namespace {

std::string pointText(const Eigen::Vector3d& p) {
  std::ostringstream text;
  text << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return text.str();
}

/// Modes even in z (surge, sway, yaw) and odd in z (heave, roll, pitch), 0-based.
constexpr std::array<int, 3> kEvenModes{{0, 1, 5}};
constexpr std::array<int, 3> kOddModes{{2, 3, 4}};

bool isEven(int mode) {
  return mode == 0 || mode == 1 || mode == 5;
}

}  // namespace

BasicFlow::BasicFlow(const mesh::PanelMesh& hull, const BasicFlowOptions& options, ProgressSink* progress)
    : options_(options) {
  if (hull.empty()) {
    throw MeshError(
        "the hull has no wetted panels: it lies entirely above the calm waterline z = 0 (check the draft) or "
        "the mesh is empty");
  }
  const auto bounds = hull.bounds();
  length_ = std::max(bounds.second.x() - bounds.first.x(), 1e-12);
  const double size = (bounds.second - bounds.first).norm();
  if (options_.unbounded) {
    mesh::requireClosed(hull, "basic flow in unbounded fluid (--unbounded)");
  } else {
    for (Eigen::Index v = 0; v < hull.vertexCount(); ++v) {
      if (hull.vertices()(v, 2) > 1e-6 * size) {
        throw MeshError("the double-body basic flow needs the mean wetted surface (z <= 0), but vertex " +
                        std::to_string(v) + " at " + pointText(hull.vertices().row(v).transpose()) +
                        " is above the calm waterline");
      }
    }
  }
  panels_ = bem::makeSourcePanels(hull);
  const Eigen::Index n = panelCount();
  centroids_ = bem::panelCentroids(panels_);
  normals_ = bem::panelNormals(panels_);
  generalizedNormals_.resize(n, 6);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d x = centroids_.row(i).transpose();
    const Eigen::Vector3d normal = normals_.row(i).transpose();
    generalizedNormals_.block<1, 3>(i, 0) = normal.transpose();
    generalizedNormals_.block<1, 3>(i, 3) = x.cross(normal).transpose();
  }
  if (!options_.unbounded) {
    images_.reserve(panels_.size());
    for (const auto& panel : panels_) {
      images_.push_back(bem::mirroredInZ(panel));
    }
  }
  for (const auto& panel : panels_) {
    quadratures_.push_back(bem::panelQuadrature(panel));
  }
  {
    std::vector<std::vector<int>> vertexPanels(static_cast<std::size_t>(hull.vertexCount()));
    onWaterline_.assign(static_cast<std::size_t>(n), 0);
    for (std::size_t p = 0; p < hull.panels().size(); ++p) {
      const mesh::Panel& panel = hull.panels()[p];
      for (int c = 0; c < panel.cornerCount(); ++c) {
        const int v = panel.vertices[static_cast<std::size_t>(c)];
        vertexPanels[static_cast<std::size_t>(v)].push_back(static_cast<int>(p));
        if (std::abs(hull.vertices()(v, 2)) < 1e-9 * size) {
          onWaterline_[p] = 1;
        }
      }
    }
    neighbours_.assign(static_cast<std::size_t>(n), {});
    for (std::size_t p = 0; p < hull.panels().size(); ++p) {
      const mesh::Panel& panel = hull.panels()[p];
      auto& list = neighbours_[p];
      for (int c = 0; c < panel.cornerCount(); ++c) {
        for (int q : vertexPanels[static_cast<std::size_t>(panel.vertices[static_cast<std::size_t>(c)])]) {
          if (q != static_cast<int>(p)) {
            list.push_back(q);
          }
        }
      }
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }
  for (const auto& image : images_) {
    imageQuadratures_.push_back(bem::panelQuadrature(image));
  }
  unitSigma_ = Eigen::MatrixXd::Zero(n, 6);
  unitPotential_ = Eigen::MatrixXd::Zero(n, 6);

  bem::AssemblyRequest request;
  request.options = options_.panelOptions;
  request.averagingFactor = options_.averagingFactor;
  request.image = options_.unbounded ? bem::ImagePlane::None : bem::ImagePlane::EvenInZ;
  {
    bem::InfluenceMatrices matrices = bem::assembleSelfInfluence(panels_, request, progress);
    throwIfCancelled(progress);
    if (progress != nullptr) {
      progress->report(0.5, "factoring influence matrix");
    }
    const bem::DenseLuSolver solver(std::move(matrices.normalDerivative));
    throwIfCancelled(progress);
    std::vector<int> modes;
    if (options_.unbounded) {
      modes = {0, 1, 2, 3, 4, 5};
    } else {
      modes.assign(kEvenModes.begin(), kEvenModes.end());
    }
    Eigen::MatrixXd rightHandSides(n, static_cast<Eigen::Index>(modes.size()));
    for (std::size_t k = 0; k < modes.size(); ++k) {
      rightHandSides.col(static_cast<Eigen::Index>(k)) = generalizedNormals_.col(modes[k]);
    }
    const Eigen::MatrixXd sigma = solver.solve(rightHandSides);
    const Eigen::MatrixXd potential = matrices.potential * sigma;
    for (std::size_t k = 0; k < modes.size(); ++k) {
      unitSigma_.col(modes[k]) = sigma.col(static_cast<Eigen::Index>(k));
      unitPotential_.col(modes[k]) = potential.col(static_cast<Eigen::Index>(k));
    }
    if (!options_.unbounded && options_.trailingWake) {
      findTrailingEdge(hull);
      if (hasWake()) {
        solveLiftingModes(solver);
      }
    }
  }
  if (!options_.unbounded && options_.antisymmetricModes) {
    request.image = bem::ImagePlane::OddInZ;
    bem::InfluenceMatrices matrices = bem::assembleSelfInfluence(panels_, request, progress);
    throwIfCancelled(progress);
    const bem::DenseLuSolver solver(std::move(matrices.normalDerivative));
    Eigen::MatrixXd rightHandSides(n, 3);
    for (std::size_t k = 0; k < kOddModes.size(); ++k) {
      rightHandSides.col(static_cast<Eigen::Index>(k)) = generalizedNormals_.col(kOddModes[k]);
    }
    const Eigen::MatrixXd sigma = solver.solve(rightHandSides);
    const Eigen::MatrixXd potential = matrices.potential * sigma;
    for (std::size_t k = 0; k < kOddModes.size(); ++k) {
      unitSigma_.col(kOddModes[k]) = sigma.col(static_cast<Eigen::Index>(k));
      unitPotential_.col(kOddModes[k]) = potential.col(static_cast<Eigen::Index>(k));
    }
  }
  if (!hasWake()) {
    liftingSigma_.resize(n, 2);
    liftingSigma_.col(0) = unitSigma_.col(1);
    liftingSigma_.col(1) = unitSigma_.col(5);
    liftingMu_.resize(0, 2);
  }
  if (progress != nullptr) {
    progress->report(1.0, "basic flow solved");
  }
}

void BasicFlow::findTrailingEdge(const mesh::PanelMesh& hull) {
  const auto bounds = hull.bounds();
  const double tolerance = 1e-6 * length_;
  const double middle = 0.5 * (bounds.first.x() + bounds.second.x());
  // Edges -> panels.
  std::map<std::pair<int, int>, std::vector<int>> edgePanels;
  std::vector<char> used(static_cast<std::size_t>(hull.vertexCount()), 0);
  for (std::size_t p = 0; p < hull.panels().size(); ++p) {
    const mesh::Panel& panel = hull.panels()[p];
    const int count = panel.cornerCount();
    for (int c = 0; c < count; ++c) {
      const int a = panel.vertices[static_cast<std::size_t>(c)];
      const int b = panel.vertices[static_cast<std::size_t>((c + 1) % count)];
      used[static_cast<std::size_t>(a)] = 1;
      if (a != b) {
        edgePanels[{std::min(a, b), std::max(a, b)}].push_back(static_cast<int>(p));
      }
    }
  }
  // Aftmost centreplane vertex of the aft half at each height.
  std::vector<int> candidates;
  for (Eigen::Index v = 0; v < hull.vertexCount(); ++v) {
    const auto point = hull.vertices().row(v);
    if (used[static_cast<std::size_t>(v)] && std::abs(point.y()) < tolerance && point.x() < middle) {
      candidates.push_back(static_cast<int>(v));
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [&](int a, int b) { return hull.vertices()(a, 2) < hull.vertices()(b, 2); });
  std::vector<int> levels;
  for (std::size_t k = 0; k < candidates.size();) {
    std::size_t end = k;
    int aftmost = candidates[k];
    while (end < candidates.size() &&
           hull.vertices()(candidates[end], 2) - hull.vertices()(candidates[k], 2) < tolerance) {
      if (hull.vertices()(candidates[end], 0) < hull.vertices()(aftmost, 0)) {
        aftmost = candidates[end];
      }
      ++end;
    }
    levels.push_back(aftmost);
    k = end;
  }
  // Bow profile: foremost centreplane vertex per height (fore half), for the chord of the bound sheet.
  std::vector<std::pair<double, double>> bowProfile;  // (z, x)
  {
    std::vector<int> fore;
    for (Eigen::Index v = 0; v < hull.vertexCount(); ++v) {
      const auto point = hull.vertices().row(v);
      if (used[static_cast<std::size_t>(v)] && std::abs(point.y()) < tolerance && point.x() >= middle) {
        fore.push_back(static_cast<int>(v));
      }
    }
    std::sort(fore.begin(), fore.end(),
              [&](int a, int b) { return hull.vertices()(a, 2) < hull.vertices()(b, 2); });
    for (int v : fore) {
      const double z = hull.vertices()(v, 2);
      const double x = hull.vertices()(v, 0);
      if (!bowProfile.empty() && z - bowProfile.back().first < tolerance) {
        bowProfile.back().second = std::max(bowProfile.back().second, x);
      } else {
        bowProfile.emplace_back(z, x);
      }
    }
  }
  auto bowAt = [&](double z) {
    if (bowProfile.empty()) {
      return bounds.second.x();
    }
    if (z <= bowProfile.front().first) {
      return bowProfile.front().second;
    }
    for (std::size_t i = 1; i < bowProfile.size(); ++i) {
      if (z <= bowProfile[i].first) {
        const double t = (z - bowProfile[i - 1].first) / (bowProfile[i].first - bowProfile[i - 1].first);
        return bowProfile[i - 1].second + t * (bowProfile[i].second - bowProfile[i - 1].second);
      }
    }
    return bowProfile.back().second;
  };
  const double wakeLength = options_.wakeLengthFactor * length_;
  std::vector<Eigen::Vector3d> points;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    const int a = levels[k];
    const int b = levels[k + 1];
    const auto found = edgePanels.find({std::min(a, b), std::max(a, b)});
    if (found == edgePanels.end() || found->second.size() != 2) {
      continue;
    }
    std::array<int, 2> pair{{found->second[0], found->second[1]}};
    const double y0 = centroids_(pair[0], 1);
    const double y1 = centroids_(pair[1], 1);
    if (!(y0 * y1 < 0.0)) {
      continue;
    }
    if (y0 < 0.0) {
      std::swap(pair[0], pair[1]);
    }
    const Eigen::Vector3d pa = hull.vertices().row(a).transpose();
    const Eigen::Vector3d pb = hull.vertices().row(b).transpose();
    Eigen::Vector3d cornerA = pa;
    Eigen::Vector3d cornerB = pb;
    cornerA.y() = 0.0;
    cornerB.y() = 0.0;
    const Eigen::Vector3d downstream(-wakeLength, 0.0, 0.0);
    // Order so the strip normal is +y: (A, A - L e_x, B - L e_x, B) with A below B.
    trailingEdge_.strips.push_back(bem::makeSourcePanel(
        cornerA, cornerB, Eigen::Vector3d(cornerB + downstream), Eigen::Vector3d(cornerA + downstream)));
    if (trailingEdge_.strips.back().normal.y() < 0.0) {
      trailingEdge_.strips.back() = bem::makeSourcePanel(cornerA, Eigen::Vector3d(cornerA + downstream),
                                                         Eigen::Vector3d(cornerB + downstream), cornerB);
    }
    trailingEdge_.kuttaPanels.push_back(pair);
    // Elements of this unknown: the wake strip (weight 1), the bound sheet inside the hull on y = 0 from the
    // bow profile to the trailing edge in chordwise pieces of weight m / M (linear growth of the dipole
    // strength from the bow, so the bound vorticity is spread along the chord), and all their images.
    std::vector<std::pair<bem::SourcePanel, double>> elements;
    elements.emplace_back(trailingEdge_.strips.back(), 1.0);
    const int pieces = options_.boundSheetPieces;
    const double bowA = bowAt(cornerA.z());
    const double bowB = bowAt(cornerB.z());
    for (int m = 0; m < pieces; ++m) {
      const double t0 = static_cast<double>(m) / pieces;
      const double t1 = static_cast<double>(m + 1) / pieces;
      // t = 0 at the bow, 1 at the trailing edge.
      auto at = [&](const Eigen::Vector3d& corner, double bow, double t) {
        return Eigen::Vector3d(bow + t * (corner.x() - bow), 0.0, corner.z());
      };
      const Eigen::Vector3d a0 = at(cornerA, bowA, t0), a1 = at(cornerA, bowA, t1);
      const Eigen::Vector3d b0 = at(cornerB, bowB, t0), b1 = at(cornerB, bowB, t1);
      if (!((a0 - a1).norm() > tolerance) || !((b0 - b1).norm() > tolerance)) {
        continue;
      }
      bem::SourcePanel piece = bem::makeSourcePanel(a1, b1, b0, a0);
      if (piece.normal.y() < 0.0) {
        piece = bem::makeSourcePanel(a0, b0, b1, a1);
      }
      elements.emplace_back(piece, t1);
    }
    const std::size_t real = elements.size();
    for (std::size_t e = 0; e < real; ++e) {
      elements.emplace_back(bem::mirroredInZ(elements[e].first), elements[e].second);
    }
    stripElements_.push_back(std::move(elements));
    if (points.empty() || (points.back() - cornerA).norm() > tolerance) {
      points.push_back(cornerA);
    }
    points.push_back(cornerB);
  }
  trailingEdge_.points = points;
}

Eigen::Vector3d BasicFlow::stripGradient(std::size_t k, const Eigen::Vector3d& x) const {
  // A point in the centreplane, the plane of the sheet (a free-surface panel centroid on y = 0 behind the
  // stern): the dipole panels' edges at z = 0 (a strip and its image) meet there, and their separately
  // singular velocities no longer cancel in floating point (the S-175's first free-surface ring gave
  // 2700 m/s per rad/s of yaw rate). The velocity is continuous across the sheet (its strength does not vary
  // along x), so the mean of the two sides a small distance away is its value there.
  if (std::abs(x.y()) < 1e-9 * length_) {
    const Eigen::Vector3d offset(0.0, 1e-4 * length_, 0.0);
    return 0.5 * (stripGradient(k, x + offset) + stripGradient(k, x - offset));
  }
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
  for (const auto& [panel, weight] : stripElements_[k]) {
    gradient += weight * bem::dipoleInfluence(panel, x).gradient;
  }
  return gradient;
}

Eigen::Vector3d BasicFlow::unitSourceGradient(std::size_t j, const Eigen::Vector3d& x,
                                              int targetPanel) const {
  const bool averaged = targetPanel >= 0 && options_.averagingFactor > 0.0;
  auto one = [&](const bem::SourcePanel& source, const bem::PanelQuadrature& quadrature) -> Eigen::Vector3d {
    if (averaged) {
      const auto& target = panels_[static_cast<std::size_t>(targetPanel)];
      const double reach = options_.averagingFactor * std::max(target.diameter, source.diameter);
      if ((x - source.centroid).squaredNorm() < reach * reach) {
        return bem::averagedGradient(target, quadrature);
      }
    }
    return bem::sourceInfluence(source, x, options_.panelOptions).gradient;
  };
  const auto& panel = panels_[j];
  Eigen::Vector3d gradient;
  if (static_cast<int>(j) == targetPanel) {
    // Self term: -2 pi n (fluid side); its tangential part averages to zero over the panel.
    gradient = averaged ? Eigen::Vector3d(-2.0 * kPi * panel.normal)
                        : bem::exactSourceInfluence(panel, panel.centroid).gradient;
  } else {
    gradient = one(panel, quadratures_[j]);
  }
  if (!images_.empty()) {
    gradient += one(images_[j], imageQuadratures_[j]);
  }
  return gradient;
}

Eigen::Matrix3Xd BasicFlow::gradientRows(const Eigen::Vector3d& point, int selfPanel) const {
  const Eigen::Index n = panelCount();
  const Eigen::Index strips = static_cast<Eigen::Index>(trailingEdge_.strips.size());
  Eigen::Matrix3Xd rows(3, n + strips);
  for (Eigen::Index j = 0; j < n; ++j) {
    rows.col(j) = unitSourceGradient(static_cast<std::size_t>(j), point, selfPanel);
  }
  for (Eigen::Index k = 0; k < strips; ++k) {
    rows.col(n + k) = stripGradient(static_cast<std::size_t>(k), point);
  }
  return rows;
}

void BasicFlow::solveLiftingModes(const bem::DenseLuSolver& evenSolver) {
  const Eigen::Index n = panelCount();
  const Eigen::Index strips = static_cast<Eigen::Index>(trailingEdge_.strips.size());
  // D: normal velocity at the collocation points induced by unit wake strips (with images).
  Eigen::MatrixXd wakeInfluence(n, strips);
  parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t row) {
    const Eigen::Index i = static_cast<Eigen::Index>(row);
    const Eigen::Vector3d x = centroids_.row(i).transpose();
    const Eigen::Vector3d normal = normals_.row(i).transpose();
    for (Eigen::Index k = 0; k < strips; ++k) {
      const Eigen::Vector3d gradient = stripGradient(static_cast<std::size_t>(k), x);
      wakeInfluence(i, k) = normal.dot(gradient);
    }
  });
  // Kutta rows (flow tangency behind the trailing edge): at the control point Q_k, half a trailing-edge
  // panel size downstream of the midpoint of segment k in the wake plane y = 0, the relative flow has no
  // component across the wake: d phi_m/dy (Q_k) = V_m,y (Q_k) (1 for sway, x_Q for yaw).
  Eigen::MatrixXd kuttaSigma(strips, n);
  Eigen::MatrixXd kuttaMu(strips, strips);
  Eigen::MatrixXd kuttaRightHandSides(strips, 2);
  trailingEdge_.kuttaPoints.resize(static_cast<std::size_t>(strips));
  for (Eigen::Index k = 0; k < strips; ++k) {
    const auto& pair = trailingEdge_.kuttaPanels[static_cast<std::size_t>(k)];
    const double size = 0.5 * (panels_[static_cast<std::size_t>(pair[0])].diameter +
                               panels_[static_cast<std::size_t>(pair[1])].diameter);
    const Eigen::Vector3d midpoint = 0.5 * (trailingEdge_.points[static_cast<std::size_t>(k)] +
                                            trailingEdge_.points[static_cast<std::size_t>(k + 1)]);
    trailingEdge_.kuttaPoints[static_cast<std::size_t>(k)] = midpoint - 0.5 * size * Eigen::Vector3d::UnitX();
  }
  parallelFor(0, static_cast<std::size_t>(strips), [&](std::size_t segment) {
    const Eigen::Index k = static_cast<Eigen::Index>(segment);
    const Eigen::Vector3d q = trailingEdge_.kuttaPoints[segment];
    const Eigen::Matrix3Xd rows = gradientRows(q, -1);
    kuttaSigma.row(k) = rows.row(1).head(n);
    kuttaMu.row(k) = rows.row(1).tail(strips);
    kuttaRightHandSides(k, 0) = 1.0;
    kuttaRightHandSides(k, 1) = q.x();
  });
  // Block elimination with the factored hull matrix: sigma = K^-1 (b - D mu).
  Eigen::MatrixXd rightHandSides(n, 2 + strips);
  rightHandSides.col(0) = generalizedNormals_.col(1);
  rightHandSides.col(1) = generalizedNormals_.col(5);
  rightHandSides.rightCols(strips) = wakeInfluence;
  const Eigen::MatrixXd solved = evenSolver.solve(rightHandSides);
  const Eigen::MatrixXd sigmaFree = solved.leftCols(2);
  const Eigen::MatrixXd sigmaPerMu = solved.rightCols(strips);
  const Eigen::MatrixXd reduced = kuttaMu - kuttaSigma * sigmaPerMu;
  const Eigen::MatrixXd reducedRight = kuttaRightHandSides - kuttaSigma * sigmaFree;
  const Eigen::FullPivLU<Eigen::MatrixXd> kutta(reduced);
  if (!kutta.isInvertible()) {
    throw SolverDivergenceError("the Kutta condition system is singular (" + std::to_string(strips) +
                                " trailing-edge segments): check the stern profile of the mesh");
  }
  liftingMu_ = kutta.solve(reducedRight);
  liftingSigma_ = sigmaFree - sigmaPerMu * liftingMu_;
}

Matrix6d BasicFlow::addedMass(double density) const {
  Matrix6d mass = Matrix6d::Zero();
  Eigen::VectorXd area(panelCount());
  for (Eigen::Index i = 0; i < panelCount(); ++i) {
    area(i) = panels_[static_cast<std::size_t>(i)].area;
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      double value = -density * (unitPotential_.col(i).cwiseProduct(generalizedNormals_.col(j))).dot(area);
      if (!options_.unbounded) {
        value = isEven(i) == isEven(j) ? 2.0 * value : 0.0;
      }
      mass(i, j) = value;
    }
  }
  return mass;
}

BasicFlow::Strengths BasicFlow::strengths(const Motion& motion) const {
  Strengths result;
  result.sigma =
      motion.u * unitSigma_.col(0) + motion.v * liftingSigma_.col(0) + motion.r * liftingSigma_.col(1);
  if (hasWake()) {
    result.mu = motion.v * liftingMu_.col(0) + motion.r * liftingMu_.col(1);
  } else {
    result.mu.resize(0);
  }
  return result;
}

Eigen::VectorXd BasicFlow::sourceStrengths(const Motion& motion) const {
  return strengths(motion).sigma;
}
Eigen::VectorXd BasicFlow::wakeStrengths(const Motion& motion) const {
  return strengths(motion).mu;
}
Eigen::VectorXd BasicFlow::wakeCirculation(const Motion& motion) const {
  return 4.0 * kPi * wakeStrengths(motion);
}

double BasicFlow::kuttaJoukowskiLateralForce(const Motion& motion, double density) const {
  const Eigen::VectorXd circulation = wakeCirculation(motion);
  double force = 0.0;
  for (Eigen::Index k = 0; k < circulation.size(); ++k) {
    const auto& strip = trailingEdge_.strips[static_cast<std::size_t>(k)];
    double zMin = 1e300;
    double zMax = -1e300;
    for (int c = 0; c < 4; ++c) {
      zMin = std::min(zMin, strip.corners[static_cast<std::size_t>(c)].z());
      zMax = std::max(zMax, strip.corners[static_cast<std::size_t>(c)].z());
    }
    force += circulation(k) * (zMax - zMin);
  }
  return density * motion.u * force;
}

Eigen::MatrixX3d BasicFlow::inducedGradient(const Eigen::MatrixX3d& points, const std::vector<int>& selfIndex,
                                            const Eigen::VectorXd& sigma, const Eigen::VectorXd& mu) const {
  Eigen::MatrixX3d result(points.rows(), 3);
  const Eigen::Index n = panelCount();
  parallelFor(0, static_cast<std::size_t>(points.rows()), [&](std::size_t row) {
    const Eigen::Index i = static_cast<Eigen::Index>(row);
    const Eigen::Vector3d x = points.row(i).transpose();
    const int self = row < selfIndex.size() ? selfIndex[row] : -1;
    Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
    for (Eigen::Index j = 0; j < n; ++j) {
      gradient += sigma(j) * unitSourceGradient(static_cast<std::size_t>(j), x, self);
    }
    for (Eigen::Index k = 0; k < mu.size(); ++k) {
      gradient += mu(k) * stripGradient(static_cast<std::size_t>(k), x);
    }
    result.row(i) = gradient.transpose();
  });
  return result;
}

Eigen::MatrixX3d BasicFlow::surfaceVelocity(const Motion& motion) const {
  const Strengths s = strengths(motion);
  std::vector<int> self(static_cast<std::size_t>(panelCount()));
  for (std::size_t i = 0; i < self.size(); ++i) {
    self[i] = static_cast<int>(i);
  }
  Eigen::MatrixX3d velocity = inducedGradient(centroids_, self, s.sigma, s.mu);
  // Normal component from the boundary condition (the rows near a panel are panel-averaged, so the
  // centroid value differs from V.n by the discretisation error); tangential part from the sources.
  for (Eigen::Index i = 0; i < panelCount(); ++i) {
    const Eigen::Vector3d normal = normals_.row(i).transpose();
    const Eigen::Vector3d g = velocity.row(i).transpose();
    const double normalVelocity = motion.bodyVelocity(centroids_.row(i).transpose()).dot(normal);
    velocity.row(i) = (g - g.dot(normal) * normal + normalVelocity * normal).transpose();
  }
  return velocity;
}

Eigen::MatrixX3d BasicFlow::relativeVelocity(const Motion& motion) const {
  Eigen::MatrixX3d velocity = surfaceVelocity(motion);
  for (Eigen::Index i = 0; i < panelCount(); ++i) {
    velocity.row(i) -= motion.bodyVelocity(centroids_.row(i).transpose()).transpose();
  }
  return velocity;
}

Eigen::VectorXd BasicFlow::pressure(const Motion& motion, double density) const {
  const Eigen::MatrixX3d relative = relativeVelocity(motion);
  Eigen::VectorXd result(panelCount());
  for (Eigen::Index i = 0; i < panelCount(); ++i) {
    const double body = motion.bodyVelocity(centroids_.row(i).transpose()).squaredNorm();
    result(i) = 0.5 * density * (body - relative.row(i).squaredNorm());
  }
  return result;
}

Eigen::VectorXd BasicFlow::pressureCoefficient(const Motion& motion) const {
  const double speedSquared = motion.u * motion.u + motion.v * motion.v;
  if (!(speedSquared > 0.0)) {
    throw InputError("the pressure coefficient needs a non-zero speed sqrt(u^2 + v^2)");
  }
  const Eigen::MatrixX3d relative = relativeVelocity(motion);
  return (Eigen::VectorXd::Ones(panelCount()) - relative.rowwise().squaredNorm() / speedSquared).eval();
}

Vector6d BasicFlow::pressureLoads(const Motion& motion, double density) const {
  const Eigen::VectorXd p = pressure(motion, density);
  Vector6d loads = Vector6d::Zero();
  for (Eigen::Index i = 0; i < panelCount(); ++i) {
    loads -= p(i) * panels_[static_cast<std::size_t>(i)].area * generalizedNormals_.row(i).transpose();
  }
  return loads;
}

Eigen::MatrixX3d BasicFlow::velocityAt(const Motion& motion, const Eigen::MatrixX3d& points) const {
  const Strengths s = strengths(motion);
  return inducedGradient(points, {}, s.sigma, s.mu);
}

Eigen::MatrixX3d BasicFlow::velocityWithoutSheetAt(const Motion& motion,
                                                   const Eigen::MatrixX3d& points) const {
  const Strengths s = strengths(motion);
  return inducedGradient(points, {}, s.sigma, Eigen::VectorXd());
}

Eigen::Matrix<double, Eigen::Dynamic, 9> BasicFlow::velocityGradientWithoutSheetAt(
    const Motion& motion, const Eigen::MatrixX3d& points) const {
  Strengths s = strengths(motion);
  s.mu.resize(0);
  return velocityGradientOf(s, points, {});
}

Eigen::Matrix<double, Eigen::Dynamic, 9> BasicFlow::velocityGradientAt(
    const Motion& motion, const Eigen::MatrixX3d& points, const std::vector<int>& selfIndex) const {
  return velocityGradientOf(strengths(motion), points, selfIndex);
}

Eigen::Matrix<double, Eigen::Dynamic, 9> BasicFlow::velocityGradientOf(
    const Strengths& s, const Eigen::MatrixX3d& points, const std::vector<int>& selfIndex) const {
  Eigen::Matrix<double, Eigen::Dynamic, 9> result(points.rows(), 9);
  const Eigen::Index n = panelCount();
  const double step = 1e-6 * length_;
  parallelFor(0, static_cast<std::size_t>(points.rows()), [&](std::size_t row) {
    const Eigen::Index i = static_cast<Eigen::Index>(row);
    const Eigen::Vector3d x = points.row(i).transpose();
    const int self = row < selfIndex.size() ? selfIndex[row] : -1;
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto& panel = panels_[static_cast<std::size_t>(j)];
      Eigen::Matrix3d h = j == self ? bem::exactSourceInfluenceHessian(panel, panel.centroid).hessian
                                    : bem::sourceInfluenceHessian(panel, x, options_.panelOptions).hessian;
      if (!images_.empty()) {
        h += bem::sourceInfluenceHessian(images_[static_cast<std::size_t>(j)], x, options_.panelOptions)
                 .hessian;
      }
      hessian += s.sigma(j) * h;
    }
    // Wake strips: central differences of the (smooth off the vortex lines) Biot-Savart velocity.
    for (Eigen::Index k = 0; k < s.mu.size(); ++k) {
      for (int d = 0; d < 3; ++d) {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e(d) = step;
        const Eigen::Vector3d plus = stripGradient(static_cast<std::size_t>(k), x + e);
        const Eigen::Vector3d minus = stripGradient(static_cast<std::size_t>(k), x - e);
        hessian.col(d) += s.mu(k) * (plus - minus) / (2.0 * step);
      }
    }
    hessian = 0.5 * (hessian + hessian.transpose()).eval();
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        result(i, 3 * a + b) = hessian(a, b);
      }
    }
  });
  return result;
}

Eigen::MatrixX3d BasicFlow::normalDerivativeOfVelocity(const Motion& motion) const {
  const Eigen::MatrixX3d gradient = surfaceVelocity(motion);
  const Eigen::Index n = panelCount();
  Eigen::MatrixX3d result(n, 3);
  const Eigen::Vector3d mirror(1.0, 1.0, -1.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t pi = static_cast<std::size_t>(i);
    const Eigen::Vector3d normal = normals_.row(i).transpose();
    const Eigen::Vector3d xi = centroids_.row(i).transpose();
    const Eigen::Vector3d gi = gradient.row(i).transpose();
    // Tangent frame of the panel.
    Eigen::Vector3d t1 = panels_[pi].corners[1] - panels_[pi].corners[0];
    t1 = (t1 - t1.dot(normal) * normal).normalized();
    const Eigen::Vector3d t2 = normal.cross(t1);
    // Quadratic fit g(d) = g_i + A d + (quadratic terms), d = tangential offset; weights 1/|d|^2.
    // Neighbours across a sharp edge (stem, stern, keel, chine: normals more than 60 degrees apart) see the
    // flow on the other side of the edge; fitting through them gave m-terms 100-1000 times too large on the
    // end and keel panels of the Wigley hull. The fit is one-sided there, and uses every neighbour only when
    // the one-sided samples do not span the tangent plane.
    constexpr double kSmoothEdgeCosine = 0.5;
    const auto fit = [&](bool acrossEdges, Eigen::Matrix<double, 3, 2>& derivative) {
      Eigen::Matrix<double, 5, 5> normalMatrix = Eigen::Matrix<double, 5, 5>::Zero();
      Eigen::Matrix<double, 3, 5> moment = Eigen::Matrix<double, 3, 5>::Zero();
      Eigen::Matrix2d linearMatrix = Eigen::Matrix2d::Zero();
      Eigen::Matrix<double, 3, 2> linearMoment = Eigen::Matrix<double, 3, 2>::Zero();
      int samples = 0;
      const auto add = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& g) {
        const Eigen::Vector3d offset = x - xi;
        const Eigen::Vector2d d(offset.dot(t1), offset.dot(t2));
        const double weight = 1.0 / std::max(d.squaredNorm(), 1e-300);
        Eigen::Matrix<double, 5, 1> basis;
        basis << d.x(), d.y(), 0.5 * d.x() * d.x(), d.x() * d.y(), 0.5 * d.y() * d.y();
        normalMatrix += weight * basis * basis.transpose();
        moment += weight * (g - gi) * basis.transpose();
        linearMatrix += weight * d * d.transpose();
        linearMoment += weight * (g - gi) * d.transpose();
        ++samples;
      };
      const auto smooth = [&](int j) {
        return acrossEdges || normals_.row(j).dot(normal.transpose()) >= kSmoothEdgeCosine;
      };
      for (int j : neighbours_[pi]) {
        if (smooth(j))
          add(centroids_.row(j).transpose(), gradient.row(j).transpose());
      }
      if (!options_.unbounded && onWaterline_[pi]) {
        // Images of the panel and of its waterline neighbours (the flow is even in z).
        add(xi.cwiseProduct(mirror), gi.cwiseProduct(mirror));
        for (int j : neighbours_[pi]) {
          if (onWaterline_[static_cast<std::size_t>(j)] && smooth(j)) {
            add(Eigen::Vector3d(centroids_.row(j).transpose()).cwiseProduct(mirror),
                Eigen::Vector3d(gradient.row(j).transpose()).cwiseProduct(mirror));
          }
        }
      }
      // Columns: d(grad phi)/dt1, d(grad phi)/dt2 (quadratic fit when well posed, else linear).
      const Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> quadratic(normalMatrix);
      if (samples >= 6 && quadratic.rank() == 5) {
        derivative = (moment * quadratic.inverse()).leftCols<2>();
        return true;
      }
      // The weights make linearMatrix dimensionless: a determinant near zero means collinear samples.
      if (samples < 2 || std::abs(linearMatrix.determinant()) < 1e-6 * linearMatrix.squaredNorm())
        return false;
      derivative = linearMoment * linearMatrix.inverse();
      return true;
    };
    Eigen::Matrix<double, 3, 2> derivative = Eigen::Matrix<double, 3, 2>::Zero();
    if (!fit(false, derivative))
      fit(true, derivative);
    const Eigen::Vector3d h1 = derivative.col(0);
    const Eigen::Vector3d h2 = derivative.col(1);
    const Eigen::Vector3d hn = normal.dot(h1) * t1 + normal.dot(h2) * t2 - (t1.dot(h1) + t2.dot(h2)) * normal;
    result.row(i) = hn.transpose();
  }
  (void)motion;
  return result;
}

MatrixX6d BasicFlow::mTerms(const Motion& motion) const {
  const Eigen::MatrixX3d relative = relativeVelocity(motion);
  Eigen::MatrixX3d normalDerivative = normalDerivativeOfVelocity(motion);
  for (Eigen::Index i = 0; i < panelCount(); ++i) {
    const Eigen::RowVector3d rotation(-normals_(i, 1), normals_(i, 0), 0.0);
    normalDerivative.row(i) -= motion.r * rotation;
  }
  return mTermsFromFlow(centroids_, normals_, relative, normalDerivative);
}

MatrixX6d mTermsFromFlow(const Eigen::MatrixX3d& points, const Eigen::MatrixX3d& normals,
                         const Eigen::MatrixX3d& relativeVelocity, const Eigen::MatrixX3d& normalDerivative) {
  MatrixX6d terms(points.rows(), 6);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d x = points.row(i).transpose();
    const Eigen::Vector3d normal = normals.row(i).transpose();
    const Eigen::Vector3d w = relativeVelocity.row(i).transpose();
    const Eigen::Vector3d dw = normalDerivative.row(i).transpose();
    terms.block<1, 3>(i, 0) = -dw.transpose();
    terms.block<1, 3>(i, 3) = -(normal.cross(w) + x.cross(dw)).transpose();
  }
  return terms;
}

MatrixX6d uniformStreamMTerms(const Eigen::MatrixX3d& points, const Eigen::MatrixX3d& normals,
                              const Motion& motion) {
  Eigen::MatrixX3d relative(points.rows(), 3);
  Eigen::MatrixX3d normalDerivative(points.rows(), 3);
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Eigen::Vector3d x = points.row(i).transpose();
    relative.row(i) = -motion.bodyVelocity(x).transpose();
    // (n.grad)(-V) = -r (-n_y, n_x, 0)
    normalDerivative.row(i) = -motion.r * Eigen::RowVector3d(-normals(i, 1), normals(i, 0), 0.0);
  }
  return mTermsFromFlow(points, normals, relative, normalDerivative);
}

}  // namespace helmwave::basic_flow
