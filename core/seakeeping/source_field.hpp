#pragma once
/// @file source_field.hpp
/// @brief The flow of the time-domain solution anywhere in the fluid: potential and velocity of the
/// Rankine source distribution on the hull and free-surface panels (RankineProblem's unknowns), for
/// post-processing such as the mean drift loads (core/drift) on the hull and on a control surface.
///
/// Conventions of core/bem/source_panel.hpp: phi(x) = sum_j sigma_j Phi_j(x) with Phi_j the integral of
/// 1/r over panel j (no -1/(4 pi)); hull panels first, then free-surface panels, the order of
/// RankineProblem. A point lying in the plane of a panel is evaluated as the limit from that panel's +n
/// side (the fluid for hull panels and for the free-surface panels, whose normals point down).

#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/bem/source_panel.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::seakeeping {

/// Flat source panels of a mesh, in panel order (mean-plane projection of warped quadrilaterals).
std::vector<bem::SourcePanel> sourcePanels(const mesh::PanelMesh& mesh);

/// The source distribution of one hull mesh and one free-surface mesh (body frame [m]).
class SourceField {
 public:
  SourceField(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface);

  /// Number of source panels (#hull + #free surface).
  Eigen::Index panelCount() const { return static_cast<Eigen::Index>(panels_.size()); }
  Eigen::Index hullCount() const { return hullCount_; }
  /// Collocation points of the hull panels: the centroids of their flat source panels (#hull x 3) [m].
  Eigen::MatrixX3d hullCollocationPoints() const;

  /// Complex potential [m^2/s] and velocity [m/s] at points (#points x 3, body frame [m]) of K source
  /// distributions given as complex strengths (#panels x K; e.g. first-harmonic amplitudes [m/s]).
  /// potential is #points x K; velocity[c] (c = x, y, z) is #points x K. Parallel over the points.
  void evaluate(const Eigen::MatrixX3d& points, const Eigen::MatrixXcd& strengths,
                Eigen::MatrixXcd& potential, std::array<Eigen::MatrixXcd, 3>& velocity) const;
  /// Second derivatives of the potential [1/s] at points for K distributions: hessian[c] is #points x K for
  /// the components c = xx, yy, zz, xy, xz, yz (exact panel Hessian within the far-field distance, point
  /// source beyond; finite at interior points of a panel, unbounded on its edges).
  void evaluateHessian(const Eigen::MatrixX3d& points, const Eigen::MatrixXcd& strengths,
                       std::array<Eigen::MatrixXcd, 6>& hessian) const;

 private:
  std::vector<bem::SourcePanel> panels_;
  Eigen::Index hullCount_ = 0;
};

/// The potential and velocity of a source distribution at fixed points as dense influence matrices (single
/// precision storage, 16 bytes per panel and point): for a caller that evaluates many distributions at the
/// same points one after another, such as the drift refits of the direct coupling (a few hundred per
/// maneuver), where SourceField::evaluate would redo #points x #panels exact influences each time. Built once
/// (the same work as one SourceField::evaluate), then each evaluation is one matrix product. The results
/// agree with SourceField::evaluate to the single-precision rounding of the coefficients and strengths (about
/// 1e-6 relative).
class SourceFieldOperator {
 public:
  SourceFieldOperator() = default;
  /// The operator of the hull and free-surface meshes' sources (SourceField order) at points (#points x 3,
  /// body frame [m]). Parallel over the points.
  SourceFieldOperator(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                      const Eigen::MatrixX3d& points);

  /// Whether this operator was built for these points and this many panels (exact comparison).
  bool matches(const Eigen::MatrixX3d& points, Eigen::Index panelCount) const;
  /// As SourceField::evaluate at the operator's points. Throws InputError for strengths of the wrong size.
  void evaluate(const Eigen::MatrixXcd& strengths, Eigen::MatrixXcd& potential,
                std::array<Eigen::MatrixXcd, 3>& velocity) const;
  /// Memory held [bytes].
  std::size_t memoryBytes() const;

 private:
  Eigen::MatrixX3d points_;
  Eigen::Index panelCount_ = 0;
  /// Potential and velocity x, y, z influences, one column per point (#panels x #points).
  std::array<Eigen::MatrixXf, 4> influences_;
};

}  // namespace helmwave::seakeeping
