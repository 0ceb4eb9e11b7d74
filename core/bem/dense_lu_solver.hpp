#pragma once
/// @file dense_lu_solver.hpp
/// @brief A dense square system factored once (LU with partial pivoting, LAPACK dgetrf through
/// LAPACKE/OpenBLAS) and solved for any number of right-hand sides (dgetrs). This is the only file of the
/// project that calls LAPACKE; Eigen is not switched to LAPACK globally.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace helmwave::bem {

/// Precision of the factorisation and the solves.
enum class SolvePrecision {
  /// Double precision (LAPACK dgetrf, dgetrs).
  Double,
  /// Single precision (LAPACK sgetrf, sgetrs), right-hand sides and solutions in double: half the memory,
  /// and half the bytes read per back-substitution, which is memory-bound. The solution differs from the
  /// double one by about the single-precision epsilon times the condition number (on the Rankine problems of
  /// docs/seakeeping.md, "Single-precision solve": reported RAOs and drift loads within 1e-5).
  Single
};

/// LU factorisation of a dense n x n matrix, reused for every right-hand side.
class DenseLuSolver {
 public:
  DenseLuSolver() = default;
  /// Factors matrix (n x n) in place, in double precision: pass it with std::move to avoid a copy of the
  /// n x n storage. Throws SolverDivergenceError when the matrix is exactly singular or holds NaN/Inf,
  /// InputError when it is not square.
  explicit DenseLuSolver(Eigen::MatrixXd matrix);
  /// The same in single precision (SolvePrecision::Single).
  explicit DenseLuSolver(Eigen::MatrixXf matrix);

  /// Solves A x = b for one right-hand side (n).
  Eigen::VectorXd solve(const Eigen::VectorXd& rightHandSide) const;
  /// Solves A x = b in place for one right-hand side: on entry b (n), on return x. No allocation (one
  /// LAPACK dgetrs back-substitution, 2 n^2 flops), for time loops. Throws InputError for a wrong size.
  void solveInPlace(Eigen::Ref<Eigen::VectorXd> rightHandSideThenSolution) const;
  /// Solves A X = B for several right-hand sides (n x k) in one LAPACK call.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rightHandSides) const;

  /// Solves A^T X = B in place for several right-hand sides (n x k; LAPACK getrs with 'T'), in the
  /// precision of the factors: B must be float for a single-precision factorisation and double for a double
  /// one (InputError otherwise, or for a wrong size). X^T = B^T A^-1, so that rows R become R A^-1.
  void solveTransposedInPlace(Eigen::Ref<Eigen::MatrixXf> rightHandSidesThenSolutions) const;
  void solveTransposedInPlace(Eigen::Ref<Eigen::MatrixXd> rightHandSidesThenSolutions) const;

  /// Order n of the system.
  Eigen::Index size() const { return static_cast<Eigen::Index>(pivots_.size()); }
  bool factored() const { return !pivots_.empty(); }
  SolvePrecision precision() const { return precision_; }
  /// Reciprocal condition number in the 1-norm (LAPACK dgecon estimate); near 0 means ill-conditioned.
  double reciprocalCondition() const { return reciprocalCondition_; }
  /// Memory held by the LU factors and pivots [bytes].
  std::size_t memoryBytes() const {
    return sizeof(double) * static_cast<std::size_t>(factors_.size()) +
           sizeof(float) * static_cast<std::size_t>(singleFactors_.size() + singleWork_.size()) +
           sizeof(int) * pivots_.size();
  }

 private:
  SolvePrecision precision_ = SolvePrecision::Double;
  Eigen::MatrixXd factors_;        ///< double-precision factors (empty in single precision)
  Eigen::MatrixXf singleFactors_;  ///< single-precision factors (empty in double precision)
  /// The single-precision right-hand side of solveInPlace (one solver is used by one thread at a time).
  mutable Eigen::VectorXf singleWork_;
  std::vector<int> pivots_;
  double reciprocalCondition_ = 0.0;
};

}  // namespace helmwave::bem
