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

}  // namespace helmwave::seakeeping
