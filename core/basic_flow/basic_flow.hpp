#pragma once
/// @file basic_flow.hpp
/// @brief The steady basic flow Phi_B of method.md section 3: the double body (mean wetted hull plus its
/// mirror image in z = 0, so dPhi_B/dz = 0 on z = 0) with dPhi_B/dn = V.n on the hull,
/// V = (u - r y, v + r x, 0), plus a trailing vortex (normal-dipole) sheet shed from the stern with a
/// linearised Kutta condition so that drift and yaw produce lift. Or, with `unbounded`, a closed body in
/// unbounded fluid without image and without wake (sphere and spheroid checks).
///
/// Representation: phi(x) = sum_j sigma_j Phi_j(x) (+ images) + sum_k mu_k Psi_k(x) (+ images), Phi_j the
/// unit 1/r source panel, Psi_k the unit dipole wake strip (core/bem/source_panel.hpp). Collocation at the
/// panel centroids with the fluid-side limit (diagonal -2 pi). One dense matrix per symmetry class is
/// assembled and LU-factored once in the constructor; every unit solution and every (u, v, r) reuses it.
///
/// Unit solutions: phi_j with dphi_j/dn = n_j, the generalised normal (n, x cross n), j = 1..6, x about the
/// body-frame origin (midship, calm waterline). The basic flow is linear in (u, v, r):
///   Phi_B = u phi_1 + v phi_2^L + r phi_6^L,
/// where phi_2^L, phi_6^L are the sway and yaw solutions WITH the trailing sheet and Kutta condition (the
/// non-lifting phi_2, phi_6 are used for the added mass). In the double body, modes 1, 2, 6 are even in z
/// (image of equal strength) and modes 3, 4, 5 odd (image of opposite strength, phi = 0 on z = 0); the
/// latter need a second matrix and are solved only for the added mass.
///
/// Trailing sheet (docs/basic-flow.md): the trailing edge is the stern profile, i.e. for every height the
/// aftmost centreplane (|y| < 1e-6 L) vertex of the wetted mesh in the aft half, chained by mesh edges
/// from the keel up to the waterline. Each trailing-edge segment k sheds a flat strip in the centreplane,
/// carried straight downstream along -x over wakeLengthFactor hull lengths, of constant dipole strength
/// mu_k (a horseshoe vortex system; the potential jump across it is Gamma_k = 4 pi mu_k); the images in
/// z = 0 have the same strength. Kutta condition (linearised equal pressure, one per segment): on the
/// two panels sharing the segment (port P and starboard S), for the lifting modes m = 2, 6,
///   W_1(P) . W_m(P) = W_1(S) . W_m(S),  W_1 = grad phi_1 - e_x,  W_m = grad phi_m^L - V_m,
/// i.e. the first-order pressure -rho U (W_1 . W_m) v is equal on both sides (pressure for the surge
/// flow is symmetric). The surge flow itself is taken non-lifting (exact for port-starboard symmetric
/// hulls).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "core/bem/dense_lu_solver.hpp"
#include "core/bem/influence_matrix.hpp"
#include "core/bem/source_panel.hpp"
#include "core/common/progress.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::basic_flow {

/// 6-vector (surge, sway, heave, roll, pitch, yaw) quantities.
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
/// #P x 6 per-panel generalised quantities (m-terms).
using MatrixX6d = Eigen::Matrix<double, Eigen::Dynamic, 6>;

/// Steady horizontal motion of the body frame: u, v [m/s] along x (forward) and y (port), r [rad/s]
/// about z (positive counter-clockwise seen from above).
struct Motion {
  double u = 0.0;
  double v = 0.0;
  double r = 0.0;
  /// Velocity V(x) = (u - r y, v + r x, 0) of the body point x [m/s].
  Eigen::Vector3d bodyVelocity(const Eigen::Vector3d& x) const { return {u - r * x.y(), v + r * x.x(), 0.0}; }
};

/// Options of the basic-flow solver.
struct BasicFlowOptions {
  /// True: the mesh is a closed body in unbounded fluid (no image, no wake); it must be closed.
  /// False: the mesh is the mean wetted hull (z <= 0) and the double body with image in z = 0 is solved.
  bool unbounded = false;
  /// Double body only: shed the trailing vortex sheet with a Kutta condition (lift in drift and yaw).
  bool trailingWake = true;
  /// Length of the wake strips behind the trailing edge [hull lengths].
  double wakeLengthFactor = 30.0;
  /// Chordwise pieces of the bound dipole sheet inside the hull (strength growing linearly from 0 at the
  /// bow to the wake strength at the trailing edge).
  int boundSheetPieces = 20;
  /// Also solve heave, roll, pitch (the odd-in-z modes of the double body; second matrix) for the added
  /// mass. Without them those rows and columns of addedMass are zero.
  bool antisymmetricModes = true;
  /// Switch distances of the panel influence.
  bem::SourcePanelOptions panelOptions;
  /// Panel-averaged (flux-conserving) Neumann rows for close panel pairs, see bem::AssemblyRequest.
  double averagingFactor = 2.0;
};

/// The trailing edge and its wake strips.
struct TrailingEdge {
  /// Trailing-edge points from the keel up to the waterline [m] (segments between consecutive points).
  std::vector<Eigen::Vector3d> points;
  /// For each segment: the indices of the port (y > 0) and starboard hull panels sharing it.
  std::vector<std::array<int, 2>> kuttaPanels;
  /// For each segment: the Kutta control point, half a panel size downstream of the segment midpoint [m].
  std::vector<Eigen::Vector3d> kuttaPoints;
  /// For each segment: the wake strip (in the centreplane, from the segment to wakeLengthFactor L aft).
  std::vector<bem::SourcePanel> strips;
};

/// Double-body (or unbounded) basic flow of one hull, factored once.
class BasicFlow {
 public:
  /// Assembles and factors the influence matrices and solves the unit problems. hull: the mean wetted
  /// surface (double body) or the closed body (unbounded), normals into the fluid. Throws MeshError for an
  /// empty mesh (e.g. a hull entirely above the water), a wetted panel above z = 0, an open mesh with
  /// `unbounded`, or a zero-area panel (naming the panel).
  BasicFlow(const mesh::PanelMesh& hull, const BasicFlowOptions& options = {},
            ProgressSink* progress = nullptr);

  Eigen::Index panelCount() const { return static_cast<Eigen::Index>(panels_.size()); }
  const std::vector<bem::SourcePanel>& panels() const { return panels_; }
  const BasicFlowOptions& options() const { return options_; }
  /// Panel centroids (collocation points) #P x 3 [m] and unit normals #P x 3.
  const Eigen::MatrixX3d& centroids() const { return centroids_; }
  const Eigen::MatrixX3d& normals() const { return normals_; }
  /// Generalised normals (n, x cross n) #P x 6.
  const MatrixX6d& generalizedNormals() const { return generalizedNormals_; }
  /// The trailing edge (empty when there is no wake).
  const TrailingEdge& trailingEdge() const { return trailingEdge_; }
  bool hasWake() const { return !trailingEdge_.strips.empty(); }

  /// Added-mass matrix [kg, kg m, kg m^2] in the body frame of the DOUBLE body (hull + image) or of the
  /// closed body (unbounded): A_ij = -rho integral phi_i n_j dS. For the double body the mean wetted hull's
  /// own value is half of it: rigid-lid (zero-frequency) added mass in surge, sway, yaw and their
  /// couplings, and infinite-frequency (phi = 0 on z = 0) added mass in heave, roll, pitch; the
  /// even-odd couplings are zero by symmetry.
  Matrix6d addedMass(double density) const;

  /// Source strengths sigma (#P) and wake dipole strengths mu (#strips) of Phi_B for the motion.
  Eigen::VectorXd sourceStrengths(const Motion& motion) const;
  Eigen::VectorXd wakeStrengths(const Motion& motion) const;
  /// Potential jump across each wake strip, Gamma_k = phi(y = 0+) - phi(y = 0-) = 4 pi mu_k [m^2/s]: the
  /// circulation of the trailing-edge segment k (docs/basic-flow.md).
  Eigen::VectorXd wakeCirculation(const Motion& motion) const;
  /// Lateral force [N] on the meshed hull from the Kutta-Joukowski theorem, rho U sum_k Gamma_k dz_k over
  /// the hull's own trailing edge (z <= 0), U = u. A check of pressureLoads, not a replacement.
  double kuttaJoukowskiLateralForce(const Motion& motion, double density) const;

  /// grad Phi_B at the panel centroids #P x 3 [m/s]: the tangential part from the source distribution
  /// (fluid-side limit, 2 pi self term), the normal part V.n from the boundary condition.
  Eigen::MatrixX3d surfaceVelocity(const Motion& motion) const;
  /// Relative steady velocity W = grad Phi_B - V at the panel centroids #P x 3 [m/s].
  Eigen::MatrixX3d relativeVelocity(const Motion& motion) const;
  /// Steady pressure p = rho/2 (|V|^2 - |W|^2) at the centroids [Pa] (Bernoulli in the body frame).
  Eigen::VectorXd pressure(const Motion& motion, double density) const;
  /// Pressure coefficient Cp = 1 - |W|^2 / U^2 with U = sqrt(u^2 + v^2) (the body-frame origin speed) [-].
  Eigen::VectorXd pressureCoefficient(const Motion& motion) const;
  /// Force and moment about the origin on the meshed hull (only the real panels: the wetted hull, not
  /// the image), F = -integral p n dS, M = -integral p (x cross n) dS [N, N m], body frame.
  Vector6d pressureLoads(const Motion& motion, double density) const;

  /// grad Phi_B at field points #X x 3 [m] off the hull (free-surface points, points in the fluid)
  /// [m/s]. For points that are hull centroids use surfaceVelocity (the self term needs the side).
  Eigen::MatrixX3d velocityAt(const Motion& motion, const Eigen::MatrixX3d& points) const;
  /// The same without the trailing sheet's induced velocity (sources and images only; the sheet still sets
  /// the source strengths through the Kutta condition). For the free surface of the wave problem: the
  /// sheet's piecewise-constant strips put concentrated vortex lines along x at their edges, whose velocity
  /// on the free surface behind the stern is unbounded on coarse free-surface panels (docs/coupling.md).
  Eigen::MatrixX3d velocityWithoutSheetAt(const Motion& motion, const Eigen::MatrixX3d& points) const;
  /// velocityGradientAt without the sheet (as velocityWithoutSheetAt).
  Eigen::Matrix<double, Eigen::Dynamic, 9> velocityGradientWithoutSheetAt(
      const Motion& motion, const Eigen::MatrixX3d& points) const;
  /// grad grad Phi_B (symmetric 3x3 per point, row-major in 9 columns: xx xy xz yx ... zz) at field points
  /// #X x 3 [1/s]. selfIndex(i) = panel whose centroid point i is (or -1 / empty vector).
  Eigen::Matrix<double, Eigen::Dynamic, 9> velocityGradientAt(const Motion& motion,
                                                              const Eigen::MatrixX3d& points,
                                                              const std::vector<int>& selfIndex = {}) const;

  /// (grad grad Phi_B) n on every hull panel #P x 3 [1/s], by surface differentiation: the tangential
  /// derivatives H t_k = d(grad Phi_B)/dt_k along the hull come from a weighted least-squares fit of
  /// grad Phi_B (surfaceVelocity) over the panels sharing a vertex with the panel (and their images in
  /// z = 0 for the double body); then t_k . H n = n . H t_k (symmetry) and n . H n = -(t_1.H t_1 +
  /// t_2.H t_2) (Laplace). Constant flat panels do not give usable second derivatives ON the hull
  /// directly (the jump terms of a curved single layer are missing), so this is the hull-point method;
  /// velocityGradientAt is for points in the fluid at least a panel size away from the hull.
  Eigen::MatrixX3d normalDerivativeOfVelocity(const Motion& motion) const;

  /// The m-terms on every hull panel (method.md section 3) for the motion, #P x 6:
  ///   m_{1..3} = -(n.grad) W,  m_{4..6} = -(n.grad)(x cross W) = -(n cross W + x cross (n.grad) W),
  /// W = grad Phi_B - V, (n.grad) W = (grad grad Phi_B) n - r (-n_y, n_x, 0) with (grad grad Phi_B) n
  /// from normalDerivativeOfVelocity. Units [1/s], [-] per unit motion amplitude as in the body boundary
  /// condition sum_j xi_j m_j.
  MatrixX6d mTerms(const Motion& motion) const;

 private:
  struct Strengths {
    Eigen::VectorXd sigma;
    Eigen::VectorXd mu;
  };
  Strengths strengths(const Motion& motion) const;
  /// velocityGradientAt for given strengths (mu empty: without the sheet).
  Eigen::Matrix<double, Eigen::Dynamic, 9> velocityGradientOf(const Strengths& s,
                                                              const Eigen::MatrixX3d& points,
                                                              const std::vector<int>& selfIndex) const;
  /// sum over sources (+images) and strips (+images) of the gradient at points.
  Eigen::MatrixX3d inducedGradient(const Eigen::MatrixX3d& points, const std::vector<int>& selfIndex,
                                   const Eigen::VectorXd& sigma, const Eigen::VectorXd& mu) const;
  /// grad of unit source j (+ its image) at x; targetPanel >= 0 when x is that panel's centroid (then
  /// close sources are averaged over the target panel, consistent with the Neumann rows).
  Eigen::Vector3d unitSourceGradient(std::size_t j, const Eigen::Vector3d& x, int targetPanel) const;
  /// Gradient rows: 3 x (#P + #strips) matrix of the influence of unit sigma_j / mu_k at one point.
  Eigen::Matrix3Xd gradientRows(const Eigen::Vector3d& point, int selfPanel) const;
  void findTrailingEdge(const mesh::PanelMesh& hull);
  /// grad of the unit dipole system k (wake strip + bound sheet + images) at x.
  Eigen::Vector3d stripGradient(std::size_t k, const Eigen::Vector3d& x) const;
  void solveLiftingModes(const bem::DenseLuSolver& evenSolver);

  BasicFlowOptions options_;
  std::vector<bem::SourcePanel> panels_;
  std::vector<bem::SourcePanel> images_;
  std::vector<bem::PanelQuadrature> quadratures_;
  std::vector<bem::PanelQuadrature> imageQuadratures_;
  /// Panels sharing a vertex with each panel (the panel itself excluded).
  std::vector<std::vector<int>> neighbours_;
  /// Panels touching z = 0 (their images are neighbours in the double body).
  std::vector<char> onWaterline_;
  Eigen::MatrixX3d centroids_;
  Eigen::MatrixX3d normals_;
  MatrixX6d generalizedNormals_;
  TrailingEdge trailingEdge_;
  /// Dipole elements of each wake unknown (wake strip, bound-sheet pieces, images) with their weights.
  std::vector<std::vector<std::pair<bem::SourcePanel, double>>> stripElements_;
  /// Non-lifting unit source strengths, #P x 6 (columns of unsolved modes are zero).
  Eigen::MatrixXd unitSigma_;
  /// Unit potentials at the centroids, #P x 6.
  Eigen::MatrixXd unitPotential_;
  /// Lifting sway and yaw: sigma #P x 2 and mu #strips x 2 (columns: sway, yaw).
  Eigen::MatrixXd liftingSigma_;
  Eigen::MatrixXd liftingMu_;
  double length_ = 0.0;
};

/// m-terms from a given relative velocity W (#P x 3) and its normal derivative (n.grad)W (#P x 3) at
/// points x (#P x 3) with normals n: m_{1..3} = -(n.grad)W, m_{4..6} = -(n cross W + x cross (n.grad)W).
MatrixX6d mTermsFromFlow(const Eigen::MatrixX3d& points, const Eigen::MatrixX3d& normals,
                         const Eigen::MatrixX3d& relativeVelocity, const Eigen::MatrixX3d& normalDerivative);

/// The Neumann-Kelvin limit: Phi_B = 0, W = -V, for panels at points with normals. For a uniform stream
/// (r = 0, W = (-U, 0, 0)) this is exactly (0, 0, 0, 0, U n3, -U n2).
MatrixX6d uniformStreamMTerms(const Eigen::MatrixX3d& points, const Eigen::MatrixX3d& normals,
                              const Motion& motion);

}  // namespace helmwave::basic_flow
