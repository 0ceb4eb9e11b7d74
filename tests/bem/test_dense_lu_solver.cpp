// bem::DenseLuSolver (LAPACK dgetrf/dgetrs): solutions of systems with a known exact solution (b = A x_exact
// built from a chosen x_exact). Tolerance 1e-12 relative: the matrices are diagonally dominant (condition
// number about 10), so the backward-stable LU is accurate to a few machine epsilons times that.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <limits>

#include "core/bem/dense_lu_solver.hpp"
#include "core/common/errors.hpp"

namespace {

using helmwave::bem::DenseLuSolver;

/// A well-conditioned non-symmetric n x n matrix (random entries in [-1, 1], diagonal + n), fixed seed.
Eigen::MatrixXd diagonallyDominant(Eigen::Index n) {
  std::srand(12345);
  Eigen::MatrixXd matrix = Eigen::MatrixXd::Random(n, n);
  matrix.diagonal().array() += static_cast<double>(n);
  return matrix;
}

}  // namespace

TEST(DenseLuSolver, SolveInPlaceRecoversTheExactSolution) {
  const Eigen::Index n = 200;
  const Eigen::MatrixXd matrix = diagonallyDominant(n);
  const Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const DenseLuSolver solver{Eigen::MatrixXd(matrix)};
  EXPECT_GT(solver.reciprocalCondition(), 0.01);
  Eigen::VectorXd x = matrix * exact;
  solver.solveInPlace(x);
  EXPECT_LT((x - exact).norm() / exact.norm(), 1e-12);
  // The allocating single- and multi-right-hand-side forms give the same solution.
  const Eigen::VectorXd b = matrix * exact;
  EXPECT_LT((solver.solve(b) - exact).norm() / exact.norm(), 1e-12);
  const Eigen::MatrixXd twoColumns = solver.solve(Eigen::MatrixXd(matrix * Eigen::MatrixXd::Identity(n, 2)));
  EXPECT_LT((twoColumns - Eigen::MatrixXd::Identity(n, 2)).norm(), 1e-12);
  EXPECT_EQ(solver.memoryBytes(), sizeof(double) * n * n + sizeof(int) * n);
}

TEST(DenseLuSolver, SolveInPlaceOnASegmentLeavesTheRestUntouched) {
  const Eigen::Index n = 50;
  const Eigen::MatrixXd matrix = diagonallyDominant(n);
  const DenseLuSolver solver{Eigen::MatrixXd(matrix)};
  const Eigen::VectorXd exact = Eigen::VectorXd::Constant(n, 0.5);
  Eigen::VectorXd storage = Eigen::VectorXd::Constant(n + 7, 9.0);
  storage.segment(3, n) = matrix * exact;
  solver.solveInPlace(storage.segment(3, n));
  EXPECT_LT((storage.segment(3, n) - exact).norm() / exact.norm(), 1e-12);
  EXPECT_EQ(storage.head(3), Eigen::VectorXd::Constant(3, 9.0));
  EXPECT_EQ(storage.tail(4), Eigen::VectorXd::Constant(4, 9.0));
}

TEST(DenseLuSolver, RejectsWrongSizesAndSingularMatrices) {
  const DenseLuSolver solver{diagonallyDominant(10)};
  Eigen::VectorXd wrong = Eigen::VectorXd::Ones(9);
  EXPECT_THROW(solver.solveInPlace(wrong), helmwave::InputError);
  Eigen::MatrixXd singular = Eigen::MatrixXd::Ones(4, 4);
  EXPECT_THROW(DenseLuSolver{singular}, helmwave::SolverDivergenceError);
  EXPECT_THROW(DenseLuSolver{Eigen::MatrixXd(Eigen::MatrixXd::Ones(3, 4))}, helmwave::InputError);
  EXPECT_THROW(DenseLuSolver{Eigen::MatrixXf(Eigen::MatrixXf::Ones(4, 4))}, helmwave::SolverDivergenceError);
  Eigen::MatrixXf withNaN = Eigen::MatrixXf::Identity(3, 3);
  withNaN(1, 2) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(DenseLuSolver{withNaN}, helmwave::SolverDivergenceError);
}

// Single precision (sgetrf/sgetrs): the solution of a well-conditioned system is within a few float epsilons
// (1.2e-7) times its condition number of the exact one, from both the in-place and the multi-right-hand-side
// forms, and the factors take half the memory of the double ones.
TEST(DenseLuSolver, SinglePrecisionSolvesToFloatAccuracyInHalfTheMemory) {
  const Eigen::Index n = 300;
  const Eigen::MatrixXd matrix = diagonallyDominant(n);
  const DenseLuSolver single{Eigen::MatrixXf(matrix.cast<float>())};
  const DenseLuSolver reference{Eigen::MatrixXd(matrix)};
  EXPECT_EQ(single.precision(), helmwave::bem::SolvePrecision::Single);
  EXPECT_EQ(reference.precision(), helmwave::bem::SolvePrecision::Double);
  EXPECT_EQ(single.size(), n);
  const Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd x = matrix * exact;
  single.solveInPlace(x);
  const double error = (x - exact).norm() / exact.norm();
  EXPECT_LT(error, 1e-6);
  EXPECT_GT(error, 1e-12);  // it is the single-precision solve, not the double one
  const Eigen::MatrixXd two = single.solve(Eigen::MatrixXd(matrix * Eigen::MatrixXd::Identity(n, 2)));
  EXPECT_LT((two - Eigen::MatrixXd::Identity(n, 2)).norm(), 1e-6);
  EXPECT_LT(single.memoryBytes(), reference.memoryBytes() / 2 + sizeof(float) * n + sizeof(int) * n + 1);
  EXPECT_NEAR(single.reciprocalCondition(), reference.reciprocalCondition(),
              1e-3 * reference.reciprocalCondition());
}

// The transposed solve A^T X = B (rows R become R A^-1, RankineProblem's transfer form) in both precisions,
// against right-hand sides built from known solutions; a float right-hand side is refused by a double
// factorisation and the other way round.
TEST(DenseLuSolver, TransposedSolveRecoversTheExactSolution) {
  const Eigen::Index n = 150;
  const Eigen::MatrixXd matrix = diagonallyDominant(n);
  Eigen::MatrixXd exact(n, 3);
  exact.col(0) = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  exact.col(1) = Eigen::VectorXd::Ones(n);
  exact.col(2) = Eigen::VectorXd::LinSpaced(n, 3.0, 0.5).array().sin();
  const DenseLuSolver solver{Eigen::MatrixXd(matrix)};
  Eigen::MatrixXd x = matrix.transpose() * exact;
  solver.solveTransposedInPlace(x);
  EXPECT_LT((x - exact).norm() / exact.norm(), 1e-12);
  const DenseLuSolver single{Eigen::MatrixXf(matrix.cast<float>())};
  Eigen::MatrixXf y = (matrix.transpose() * exact).cast<float>();
  single.solveTransposedInPlace(y);
  EXPECT_LT((y.cast<double>() - exact).norm() / exact.norm(), 1e-5);
  Eigen::MatrixXf wrongPrecision = y;
  EXPECT_THROW(solver.solveTransposedInPlace(wrongPrecision), helmwave::InputError);
  EXPECT_THROW(single.solveTransposedInPlace(x), helmwave::InputError);
  Eigen::MatrixXd wrongSize(n - 1, 2);
  EXPECT_THROW(solver.solveTransposedInPlace(wrongSize), helmwave::InputError);
}
