#include "core/bem/dense_lu_solver.hpp"

#include <lapacke.h>

#include <string>

#include "core/common/errors.hpp"

static_assert(sizeof(lapack_int) == sizeof(int), "LAPACKE with 32-bit integers expected");

namespace helmwave::bem {

namespace {

/// Checks the matrix, factors it in place (getrf, pivots filled) and returns its reciprocal condition
/// estimate (gecon). Factor: the LAPACK routines of the scalar type.
template <typename Matrix, typename Factor, typename Condition>
double factorInPlace(Matrix& matrix, std::vector<int>& pivots, Factor factor, Condition condition) {
  if (matrix.rows() != matrix.cols()) {
    throw InputError("LU solver needs a square matrix (got " + std::to_string(matrix.rows()) + " x " +
                     std::to_string(matrix.cols()) + ")");
  }
  if (!matrix.allFinite()) {
    throw SolverDivergenceError("influence matrix holds NaN or Inf values (degenerate panels?)");
  }
  const lapack_int n = static_cast<lapack_int>(matrix.rows());
  if (n == 0) {
    return 0.0;
  }
  const auto norm1 = matrix.cwiseAbs().colwise().sum().maxCoeff();
  pivots.resize(static_cast<std::size_t>(n));
  // The _work variants skip LAPACKE's NaN scan of the whole matrix: the factors are checked finite above,
  // and in getrs that scan would read the n x n factors a second time per solve (it doubled the cost of a
  // back-substitution, measured in bench/bench_seakeeping.cpp).
  const lapack_int info = factor(LAPACK_COL_MAJOR, n, n, matrix.data(), n, pivots.data());
  if (info > 0) {
    throw SolverDivergenceError("influence matrix is singular (zero pivot in column " + std::to_string(info) +
                                "): coincident or duplicated panels?");
  }
  if (info < 0) {
    throw SolverDivergenceError("LAPACK getrf rejected argument " + std::to_string(-info));
  }
  typename Matrix::Scalar rcond = 0;
  return condition(LAPACK_COL_MAJOR, '1', n, matrix.data(), n, norm1, &rcond) == 0 ? rcond : 0.0;
}

}  // namespace

DenseLuSolver::DenseLuSolver(Eigen::MatrixXd matrix) : factors_(std::move(matrix)) {
  reciprocalCondition_ = factorInPlace(factors_, pivots_, LAPACKE_dgetrf_work, LAPACKE_dgecon);
}

DenseLuSolver::DenseLuSolver(Eigen::MatrixXf matrix)
    : precision_(SolvePrecision::Single), singleFactors_(std::move(matrix)) {
  reciprocalCondition_ = factorInPlace(singleFactors_, pivots_, LAPACKE_sgetrf_work, LAPACKE_sgecon);
  singleWork_.resize(singleFactors_.rows());
}

Eigen::MatrixXd DenseLuSolver::solve(const Eigen::MatrixXd& rightHandSides) const {
  if (rightHandSides.rows() != size()) {
    throw InputError("right-hand side has " + std::to_string(rightHandSides.rows()) + " rows, system has " +
                     std::to_string(size()));
  }
  Eigen::MatrixXd solution = rightHandSides;
  if (size() == 0 || solution.cols() == 0) {
    return solution;
  }
  const lapack_int n = static_cast<lapack_int>(size());
  if (precision_ == SolvePrecision::Single) {
    Eigen::MatrixXf single = solution.cast<float>();
    const lapack_int info =
        LAPACKE_sgetrs_work(LAPACK_COL_MAJOR, 'N', n, static_cast<lapack_int>(single.cols()),
                            singleFactors_.data(), n, pivots_.data(), single.data(), n);
    if (info != 0) {
      throw SolverDivergenceError("LAPACK sgetrs failed (info " + std::to_string(info) + ")");
    }
    return single.cast<double>();
  }
  const lapack_int info =
      LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, static_cast<lapack_int>(solution.cols()), factors_.data(),
                          n, pivots_.data(), solution.data(), n);
  if (info != 0) {
    throw SolverDivergenceError("LAPACK dgetrs failed (info " + std::to_string(info) + ")");
  }
  return solution;
}

Eigen::VectorXd DenseLuSolver::solve(const Eigen::VectorXd& rightHandSide) const {
  Eigen::VectorXd solution = rightHandSide;
  solveInPlace(solution);
  return solution;
}

void DenseLuSolver::solveInPlace(Eigen::Ref<Eigen::VectorXd> rightHandSideThenSolution) const {
  if (rightHandSideThenSolution.size() != size()) {
    throw InputError("right-hand side has " + std::to_string(rightHandSideThenSolution.size()) +
                     " rows, system has " + std::to_string(size()));
  }
  if (size() == 0) {
    return;
  }
  const lapack_int n = static_cast<lapack_int>(size());
  if (precision_ == SolvePrecision::Single) {
    singleWork_ = rightHandSideThenSolution.cast<float>();
    const lapack_int info = LAPACKE_sgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, singleFactors_.data(), n,
                                                pivots_.data(), singleWork_.data(), n);
    if (info != 0) {
      throw SolverDivergenceError("LAPACK sgetrs failed (info " + std::to_string(info) + ")");
    }
    rightHandSideThenSolution = singleWork_.cast<double>();
    return;
  }
  const lapack_int info = LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', n, 1, factors_.data(), n, pivots_.data(),
                                              rightHandSideThenSolution.data(), n);
  if (info != 0) {
    throw SolverDivergenceError("LAPACK dgetrs failed (info " + std::to_string(info) + ")");
  }
}

namespace {

/// A^T X = B in place with LAPACK getrs ('T') of the matching precision (sgetrs or dgetrs); checks the size
/// and the contiguous column-major layout that LAPACK needs.
template <typename Scalar, typename Getrs>
void transposedSolve(Eigen::Ref<Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>> rightHandSides,
                     const Scalar* factors, const std::vector<int>& pivots, Getrs getrs,
                     const char* routine) {
  const Eigen::Index n = static_cast<Eigen::Index>(pivots.size());
  if (rightHandSides.rows() != n || rightHandSides.outerStride() != rightHandSides.rows())
    throw InputError("transposed solve: right-hand sides of the wrong size or layout");
  if (n == 0 || rightHandSides.cols() == 0)
    return;
  const lapack_int order = static_cast<lapack_int>(n);
  const lapack_int info = getrs(LAPACK_COL_MAJOR, 'T', order, static_cast<lapack_int>(rightHandSides.cols()),
                                factors, order, pivots.data(), rightHandSides.data(), order);
  if (info != 0)
    throw SolverDivergenceError(std::string("LAPACK ") + routine + " (transposed) failed (info " +
                                std::to_string(info) + ")");
}

}  // namespace

void DenseLuSolver::solveTransposedInPlace(Eigen::Ref<Eigen::MatrixXf> rightHandSidesThenSolutions) const {
  if (precision_ != SolvePrecision::Single)
    throw InputError("transposed solve: float right-hand sides need a single-precision factorisation");
  transposedSolve<float>(rightHandSidesThenSolutions, singleFactors_.data(), pivots_, LAPACKE_sgetrs_work,
                         "sgetrs");
}

void DenseLuSolver::solveTransposedInPlace(Eigen::Ref<Eigen::MatrixXd> rightHandSidesThenSolutions) const {
  if (precision_ != SolvePrecision::Double)
    throw InputError("transposed solve: double right-hand sides need a double-precision factorisation");
  transposedSolve<double>(rightHandSidesThenSolutions, factors_.data(), pivots_, LAPACKE_dgetrs_work,
                          "dgetrs");
}

}  // namespace helmwave::bem
