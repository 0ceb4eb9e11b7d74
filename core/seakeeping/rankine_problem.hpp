#pragma once
/// @file rankine_problem.hpp
/// @brief The mixed boundary-value problem of the time-domain Rankine panel method: Rankine sources (1/r) of
/// constant strength on the mean wetted hull and on the free-surface grid; Neumann condition (given normal
/// velocity) at the hull panel centroids, Dirichlet condition (given potential) at the free-surface panel
/// centroids. The influence matrix depends on geometry only: it is assembled once (in parallel) and
/// LU-factored once (bem::DenseLuSolver, LAPACK dgetrf); each solve is one back-substitution (dgetrs, 2 N^2
/// flops) and one matrix-vector product for the outputs (hull potential, optional hull x-velocity,
/// free-surface vertical velocity; 2 outputRows() N flops), with no allocation. The time steps of the
/// regular-wave runs use the transfer form instead (useTransferForm, solveFreeSurface): the free-surface rows
/// times A^-1 applied to the right-hand side, no back-substitution (docs/seakeeping.md, "Transfer form").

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

  /// Rows of linear functionals of one block of hull outputs, for solveFreeSurface: weights^T times the
  /// output rows of the block (block 0: the hull potential; block 1 + k: direction field k), so that
  /// functionalRows(0, W) sigma = W^T phi_hull without the #hull rows being read at every solve. weights is
  /// #hull x m [any unit]; the result is m x N (double precision, whatever the solve precision). One pass
  /// over the block's rows. Throws InputError for a wrong size or a block that does not exist.
  Eigen::MatrixXd functionalRows(int block, const Eigen::MatrixXd& weights) const;

  /// The lean solve of a time step: the source strengths, d phi/dz on the free surface and the functionals
  /// functionalRows * sigma (m) of the hull outputs (in transfer form: functionalRows * right-hand side, and
  /// no source strengths), without the hull outputs themselves (hullPotential,
  /// hullPotentialX and hullDirectionalDerivatives are left empty; evaluateHullOutputs fills them from the
  /// strengths when they are wanted). Per solve it reads the factors and the #free surface output rows, not
  /// the 1 + fields blocks of #hull rows (30 % fewer bytes on the S-175 at speed; in the transfer form only
  /// the free-surface rows: docs/seakeeping.md, "Transfer form"). No allocation once the outputs have their
  /// sizes.
  ///
  /// hullColumnsProduct (transfer form only; else InputError): when given, the product of the free-surface
  /// rows' hull columns with hullNormalVelocity, precomputed by the caller (transferHullColumns of the
  /// parts the hull condition is made of). The step then reads only the #free surface x #free surface block
  /// of the rows (36 % fewer bytes on the S-175 at the defaults). hullNormalVelocity still enters the
  /// functionals.
  void solveFreeSurface(const Eigen::VectorXd& hullNormalVelocity,
                        const Eigen::VectorXd& freeSurfacePotential, const Eigen::MatrixXd& functionalRows,
                        RankineSolution& solution, Eigen::VectorXd& functionals,
                        const Eigen::VectorXd* hullColumnsProduct = nullptr) const;
  /// The lean solves of one time step of k runs that share this problem (in the transfer form only; else
  /// InputError): column c of rightHandSides (N x k, [hull normal velocity; free-surface potential], the
  /// layout of solveFreeSurface) and of hullColumnsProducts (#free surface x k, the precomputed product of
  /// the free-surface rows' hull columns with column c's hull part) belong to run c. Gives d phi/dz on the
  /// free surface (#free surface x k) and functionalRows * rightHandSides (m x k). From kManyColumnsForGemm
  /// columns on it is one BLAS gemm over the #free surface x #free surface block, its columns padded with
  /// zeros to a multiple of kGemmColumnMultiple, so that the block is read once for all k (the
  /// multi-right-hand-side step of the drift tables, docs/seakeeping.md, "Several headings on one set-up");
  /// with fewer, one gemv per column, which is then faster. The result equals k solveFreeSurface calls to
  /// the rounding of the storage precision.
  void solveFreeSurfaceMany(const Eigen::MatrixXd& rightHandSides, const Eigen::MatrixXd& hullColumnsProducts,
                            const Eigen::MatrixXd& functionalRows, Eigen::MatrixXd& verticalVelocities,
                            Eigen::MatrixXd& functionals) const;
  /// Columns from which solveFreeSurfaceMany uses gemm, and the multiple its columns are padded to
  /// (OpenBLAS 0.3.21 on the project machine, single precision: per column, gemm on 16 columns was 4.4 times
  /// faster than one gemv, on 13 columns 2 times; padded to 16, 13 columns are 2.8 times faster than 13
  /// gemvs; in double precision 5 columns padded to 16 are the first to beat their gemvs, in single 4 about
  /// break even; bench/bench_seakeeping.cpp, BM_MultiRhsStep).
  static constexpr Eigen::Index kManyColumnsForGemm = 5;
  static constexpr Eigen::Index kGemmColumnMultiple = 16;
  /// Transfer form only (else InputError): the hull columns of the free-surface rows, (C_F A^-1)(:, hull),
  /// times #hull x k vectors, in the storage precision (one BLAS gemv over that block per column; for the
  /// few columns a step needs, gemm's packing of the block costs more): #free surface x k.
  Eigen::MatrixXd transferHullColumns(const Eigen::MatrixXd& hullVectors) const;

  /// Switches to the transfer form: the free-surface output rows C_F are replaced by C_F A^-1 (one LAPACK
  /// getrs with #free surface right-hand sides, 2 N^2 #free surface flops, once), so that d phi/dz on the
  /// free surface follows from the right-hand side by one matrix-vector product without the
  /// back-substitution. From then on solveFreeSurface takes the functional rows in transfer form
  /// (transferRows) and leaves the source strengths empty (solveStrengths gives them when they are wanted);
  /// solve still gives every output, solveMany is refused (InputError). The memory does not grow. Idempotent.
  void useTransferForm();
  /// Whether useTransferForm was called.
  bool transferForm() const { return transfer_; }
  /// Rows R (m x N) times A^-1: functional rows of the source strengths made rows of the right-hand side
  /// (getrs with 'T' and m right-hand sides).
  Eigen::MatrixXd transferRows(const Eigen::MatrixXd& rows) const;
  /// The source strengths of right-hand sides [hull normal velocity; free-surface potential], one column
  /// each (N x k complex: real and imaginary parts are solved together).
  Eigen::MatrixXcd solveStrengths(const Eigen::MatrixXcd& rightHandSides) const;
  /// The same for one real right-hand side, in place (N).
  void solveStrengthsInPlace(Eigen::Ref<Eigen::VectorXd> rightHandSideThenStrengths) const;

  /// Fills the hull outputs (hullPotential, hullPotentialX, hullDirectionalDerivatives, as solve does) of a
  /// solution from its source strengths. Throws InputError when the strengths have the wrong size.
  void evaluateHullOutputs(RankineSolution& solution) const;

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
  bool transfer_ = false;
  /// out (rowCount) = output rows [firstRow, firstRow + rowCount) times vector (N: the source strengths, or
  /// the right-hand side for the free-surface rows in transfer form), in the storage precision. One BLAS
  /// gemv.
  void applyRows(Eigen::Index firstRow, Eigen::Index rowCount, const double* vector, double* out) const;
  /// The same over the columns [firstColumn, firstColumn + columnCount) only (vector has columnCount
  /// entries).
  void applyBlock(Eigen::Index firstRow, Eigen::Index rowCount, Eigen::Index firstColumn,
                  Eigen::Index columnCount, const double* vector, double* out) const;
  mutable Eigen::VectorXf singleOutputWork_;
  double assemblySeconds_ = 0.0;
  double factorSeconds_ = 0.0;
  mutable Eigen::VectorXd work_;
  mutable Eigen::VectorXd outputWork_;
  /// solveFreeSurfaceMany's padded free-surface potentials and product, in the storage precision.
  mutable Eigen::MatrixXd manyPotentials_;
  mutable Eigen::MatrixXd manyProduct_;
  mutable Eigen::MatrixXf manySinglePotentials_;
  mutable Eigen::MatrixXf manySingleProduct_;
};

}  // namespace helmwave::seakeeping
