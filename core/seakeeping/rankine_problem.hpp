#pragma once
/// @file rankine_problem.hpp
/// @brief The mixed boundary-value problem of the time-domain Rankine panel method: Rankine sources (1/r) of
/// constant strength on the mean wetted hull and on the free-surface grid; Neumann condition (given normal
/// velocity) at the hull panel centroids, Dirichlet condition (given potential) at the free-surface panel
/// centroids. The influence matrix depends on geometry only: it is assembled once (in parallel) and
/// LU-factored once (bem::DenseLuSolver, LAPACK dgetrf); each solve is one back-substitution (dgetrs, 2 N^2
/// flops) and one matrix-vector product for the outputs (hull potential, optional hull x-velocity,
/// free-surface vertical velocity; 2 outputRows() N flops), with no allocation.

#include <Eigen/Core>
#include <vector>

#include "core/bem/dense_lu_solver.hpp"
#include "core/common/progress.hpp"
#include "core/mesh/panel_mesh.hpp"

namespace helmwave::seakeeping {

/// Outputs of one solve.
struct RankineSolution {
  /// Potential at the hull panel centroids [m^2/s] (#hull).
  Eigen::VectorXd hullPotential;
  /// Directional derivative d_p . grad phi at the hull centroids (#hull; empty unless requested): d phi/dx
  /// [m/s] with the withHullXDerivative constructor, W . grad phi [m^2/s^2] with a per-panel direction field
  /// W (the steady relative velocity, for the convective pressure term at forward speed). With several
  /// direction fields D_k it is sum_k w_k D_k . grad phi (setDirectionWeights).
  Eigen::VectorXd hullPotentialX;
  /// With several direction fields, or weights set by setDirectionWeights: D_k . grad phi at the hull
  /// centroids, one column per field (#hull x fields); empty with one unweighted field or none.
  Eigen::MatrixXd hullDirectionalDerivatives;
  /// d phi / d z at the free-surface centroids [m/s] (#free surface).
  Eigen::VectorXd freeSurfaceVerticalVelocity;
  /// The source strengths sigma [m/s] (#hull + #free surface; phi = sum_j sigma_j int 1/r dS, SourceField).
  Eigen::VectorXd sourceStrengths;
};

/// The factored mixed problem on one hull mesh and one free-surface mesh (both body frame [m]).
class RankineProblem {
 public:
  /// Assembles and factors the matrix. withHullXDerivative also prepares d phi/dx on the hull (needed at
  /// forward speed). Throws MeshError when the matrix is singular (e.g. overlapping panels), CancelledError
  /// when progress asks to stop.
  RankineProblem(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface, bool withHullXDerivative,
                 ProgressSink* progress = nullptr);
  /// As above, with the hull output rows d_p . grad phi for a per-panel direction field (#hull x 3, body
  /// frame; e.g. the steady relative velocity W [m/s]) instead of d/dx; an empty matrix means no such rows.
  RankineProblem(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                 const Eigen::MatrixX3d& hullDirections, ProgressSink* progress = nullptr);
  /// As above with several direction fields D_k (each #hull x 3): one block of output rows per field, so
  /// that a steady flow W = sum_k w_k D_k that changes during a run (a maneuvering ship: the unit flows of
  /// u, v and r) needs no new assembly, only new weights (setDirectionWeights; all 1 at first).
  /// precision: storage of the LU factors and of the output rows for the solves (bem::SolvePrecision;
  /// the assembly and the factorisation are in double precision either way).
  RankineProblem(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                 const std::vector<Eigen::MatrixX3d>& hullDirectionFields, ProgressSink* progress = nullptr,
                 bem::SolvePrecision precision = bem::SolvePrecision::Double);

  /// Number of hull direction fields (0: no directional output).
  int directionFieldCount() const { return fieldCount_; }
  /// Weights w_k of the direction fields in RankineSolution::hullPotentialX (one per field). Throws
  /// InputError for the wrong size or a non-finite weight.
  void setDirectionWeights(const Eigen::VectorXd& weights);

  Eigen::Index hullCount() const { return hullCount_; }
  Eigen::Index freeSurfaceCount() const { return freeSurfaceCount_; }
  /// Order N of the mixed system (#hull + #free surface).
  Eigen::Index unknownCount() const { return hullCount_ + freeSurfaceCount_; }
  /// Rows of the output matrix: #free surface + #hull (+ #hull with the x-derivative).
  Eigen::Index outputRows() const { return outputRows_; }
  /// Storage of the factors and output rows.
  bem::SolvePrecision precision() const { return solver_.precision(); }

  /// Solves for the source strengths given the hull normal velocity d phi/dn [m/s] (#hull, n into the fluid)
  /// and the free-surface potential [m^2/s] (#free surface), and evaluates the outputs into solution.
  void solve(const Eigen::VectorXd& hullNormalVelocity, const Eigen::VectorXd& freeSurfacePotential,
             RankineSolution& solution) const;

  /// The same for several independent problems at once (one column each: hull normal velocities #hull x k,
  /// free-surface potentials #free surface x k): one LAPACK back-substitution and one matrix product for all
  /// k, so the factors and the output matrix are read once per step instead of k times. solutions gets k
  /// entries (sourceStrengths left empty).
  void solveMany(const Eigen::MatrixXd& hullNormalVelocities, const Eigen::MatrixXd& freeSurfacePotentials,
                 std::vector<RankineSolution>& solutions) const;

  /// Memory held by the matrices [bytes].
  std::size_t memoryBytes() const;

  /// Wall-clock time of the parallel influence-matrix assembly [s].
  double assemblySeconds() const { return assemblySeconds_; }
  /// Wall-clock time of the LU factorisation (with its condition estimate) [s].
  double factorSeconds() const { return factorSeconds_; }
  /// Reciprocal 1-norm condition number of the mixed influence matrix (LAPACK dgecon estimate) [-].
  double reciprocalCondition() const { return solver_.reciprocalCondition(); }

 private:
  Eigen::Index hullCount_ = 0;
  Eigen::Index freeSurfaceCount_ = 0;
  bool withX_ = false;
  int fieldCount_ = 0;
  /// Weights of the direction fields, and whether they are all exactly 1 with one field (then the output
  /// rows are copied as they are).
  Eigen::VectorXd weights_;
  bool unitWeight_ = true;
  bool weighted_ = false;  ///< setDirectionWeights was called: the blocks are returned (the weights change)
  /// LU factors of the mixed influence matrix (N by N).
  bem::DenseLuSolver solver_;
  /// Fills the directional outputs of one solution from the output rows (column `column` of outputs).
  void fillDirectional(const double* outputs, RankineSolution& solution) const;
  /// Output rows: [d/dz at free surface; potential at hull; D_k . grad at hull, k = 1..fields] by N, in
  /// double (outputs_) or single (singleOutputs_) precision; the other one is empty.
  Eigen::MatrixXd outputs_;
  Eigen::MatrixXf singleOutputs_;
  Eigen::Index outputRows_ = 0;
  /// outputs = rows x strengths (n x k) for the precision in use.
  void evaluateOutputs(const double* strengths, Eigen::Index columns, double* outputs) const;
  mutable Eigen::VectorXf singleStrengths_;
  mutable Eigen::VectorXf singleOutputWork_;
  double assemblySeconds_ = 0.0;
  double factorSeconds_ = 0.0;
  mutable Eigen::VectorXd work_;
  mutable Eigen::VectorXd outputWork_;
};

}  // namespace helmwave::seakeeping
