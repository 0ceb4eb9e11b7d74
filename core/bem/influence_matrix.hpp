#pragma once
/// @file influence_matrix.hpp
/// @brief Dense influence matrices of constant-strength source panels at collocation points, assembled in
/// parallel (helmwave::parallelFor over source panels, contiguous column writes), and the mesh-to-panel
/// conversion with its checks.
///
/// Entry (i, j) of the normal-derivative matrix is n_i . grad Phi_j(x_i), Phi_j = integral 1/r over panel
/// j (source_panel.hpp). When x_i is the centroid of panel j itself the +n (fluid) side limit is used, so
/// the diagonal holds -2 pi for a flat panel. The potential matrix holds Phi_j(x_i).
///
/// Images: ImagePlane::EvenInZ adds the influence of the mirror image of every panel in z = 0 with the
/// same strength (d phi/dz = 0 on z = 0: the double body, rigid free surface); OddInZ subtracts it
/// (phi = 0 on z = 0). The matrices stay n x n: only the real panels carry unknowns.

#include <Eigen/Core>
#include <vector>

#include "core/bem/source_panel.hpp"
#include "core/common/progress.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::bem {

/// Mirror images in the plane z = 0 added to every source panel.
enum class ImagePlane {
  /// Unbounded fluid, no image.
  None,
  /// Image of equal strength: d phi / dz = 0 on z = 0 (double body).
  EvenInZ,
  /// Image of opposite strength: phi = 0 on z = 0.
  OddInZ
};

/// Source panels of a mesh, in panel order. Throws MeshError naming the panel index for a zero-area or
/// otherwise degenerate panel.
std::vector<SourcePanel> makeSourcePanels(const mesh::PanelMesh& mesh);
/// The mirror image of a panel in z = 0 (corner order reversed so the normal is mirrored too).
SourcePanel mirroredInZ(const SourcePanel& panel);

/// Influence of unit sources on panels `sources` at points, with optional images.
struct InfluenceMatrices {
  /// points x sources: Phi_j(x_i) [m]; empty when not requested.
  Eigen::MatrixXd potential;
  /// points x sources: n_i . grad Phi_j(x_i) [-]; empty when not requested.
  Eigen::MatrixXd normalDerivative;
};

/// What to assemble.
struct AssemblyRequest {
  bool potential = true;
  bool normalDerivative = true;
  ImagePlane image = ImagePlane::None;
  SourcePanelOptions options;
  /// Self-influence only (collocation on the panels themselves): for target panels closer than
  /// averagingFactor panel diameters (the larger of the two panels, centroid to centroid), the normal
  /// derivative is the AVERAGE over the target panel instead of the centroid value,
  ///   K_ij = (1/A_i) integral_i n_i . grad Phi_j dS = (1/A_i) integral_j Omega_i(xi) dS(xi),
  /// evaluated exactly in x (Omega_i = solid angle of panel i, source_panel.hpp) and by a 7-point rule per
  /// triangle in xi. The averaged rows conserve the flux of every source panel (Gauss), which removes
  /// the first-order error of centroid collocation on curved hulls (docs/bem.md: the sphere's added
  /// mass error drops from 2.8% to 0.12% at 2048 panels). 0 disables it.
  double averagingFactor = 2.0;
};

/// Assembles the influence of `sources` at the collocation points `points` (#points x 3 [m]) with unit
/// normals `normals` (#points x 3). selfIndex(i) = j means point i is the centroid of source j (use the
/// +n side limit there); pass an empty vector when no point lies on a panel. Reports progress and checks
/// for cancellation per block of columns (sink may be null).
InfluenceMatrices assembleInfluence(const std::vector<SourcePanel>& sources, const Eigen::MatrixX3d& points,
                                    const Eigen::MatrixX3d& normals, const std::vector<int>& selfIndex,
                                    const AssemblyRequest& request, ProgressSink* progress = nullptr);

/// The usual case: collocation at the centroids of the source panels themselves, with their normals.
InfluenceMatrices assembleSelfInfluence(const std::vector<SourcePanel>& panels,
                                        const AssemblyRequest& request, ProgressSink* progress = nullptr);

/// Quadrature points xi [m] and weights (weight times area [m^2]) on a panel: the 7-point Dunavant rule
/// (degree 5) on each triangle. A quadrilateral is split along its shorter diagonal (along both, with half
/// the weight each, when they are exactly equal), so that the rule does not depend on which corner the
/// panel's vertex list starts at: a mirror image panel (its list starts at another corner) gets the mirror
/// image points. With the 0-2 diagonal always, a trapezoid and its mirror image got different points, which
/// made the S-175's double-body flow 10 % asymmetric on its bow face (test BasicFlowMirror).
struct PanelQuadrature {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> weights;
};
PanelQuadrature panelQuadrature(const SourcePanel& panel);
/// Average over the target panel of n_t . grad Phi_s, (1/A_t) integral_s Omega_t(xi) dS(xi), with the
/// source panel given by its quadrature (exact in x, quadrature in xi) [-].
double averagedNormalDerivative(const SourcePanel& target, const PanelQuadrature& source);
/// Average over the target panel of grad Phi_s, -(1/A_t) integral_s grad Phi_t(xi) dS(xi) [-].
Eigen::Vector3d averagedGradient(const SourcePanel& target, const PanelQuadrature& source);

/// Centroids (#P x 3) and normals (#P x 3) of the panels.
Eigen::MatrixX3d panelCentroids(const std::vector<SourcePanel>& panels);
Eigen::MatrixX3d panelNormals(const std::vector<SourcePanel>& panels);

}  // namespace helmwave::bem
