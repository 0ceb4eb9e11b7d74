#include "core/seakeeping/rankine_problem.hpp"

#include <cblas.h>

#include <chrono>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>

#include "core/bem/source_panel.hpp"
#include "core/common/errors.hpp"
#include "core/common/parallel_for.hpp"
#include "core/seakeeping/source_field.hpp"

namespace helmwave::seakeeping {

namespace {

std::vector<Eigen::MatrixX3d> uniformDirection(Eigen::Index rows, bool enabled) {
  if (!enabled)
    return {};
  Eigen::MatrixX3d directions = Eigen::MatrixX3d::Zero(rows, 3);
  directions.col(0).setOnes();
  return {directions};
}

std::vector<Eigen::MatrixX3d> singleField(const Eigen::MatrixX3d& directions) {
  if (directions.rows() == 0)
    return {};
  return {directions};
}

}  // namespace

RankineProblem::RankineProblem(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                               bool withHullXDerivative, ProgressSink* progress)
    : RankineProblem(hull, freeSurface, uniformDirection(hull.panelCount(), withHullXDerivative), progress) {}

RankineProblem::RankineProblem(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                               const Eigen::MatrixX3d& hullDirections, ProgressSink* progress)
    : RankineProblem(hull, freeSurface, singleField(hullDirections), progress) {}

RankineProblem::RankineProblem(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                               const std::vector<Eigen::MatrixX3d>& hullDirectionFields,
                               ProgressSink* progress, bem::SolvePrecision precision)
    : hullCount_(hull.panelCount()),
      freeSurfaceCount_(freeSurface.panelCount()),
      withX_(!hullDirectionFields.empty()),
      fieldCount_(static_cast<int>(hullDirectionFields.size())),
      weights_(Eigen::VectorXd::Ones(static_cast<Eigen::Index>(hullDirectionFields.size()))) {
  for (const Eigen::MatrixX3d& field : hullDirectionFields)
    if (field.rows() != hull.panelCount())
      throw InputError("Rankine problem: the hull direction field needs one row per hull panel");
  if (hullCount_ == 0)
    throw MeshError("Rankine problem: the wetted hull has no panels");
  const auto start = std::chrono::steady_clock::now();
  const Eigen::Index n = hullCount_ + freeSurfaceCount_;
  std::vector<bem::SourcePanel> panels = sourcePanels(hull);
  {
    std::vector<bem::SourcePanel> surface = sourcePanels(freeSurface);
    panels.insert(panels.end(), surface.begin(), surface.end());
  }
  // Hull collocation points are the centroids of the flat (mean-plane) source panels, not the mesh
  // centroids: on a warped quadrilateral the mesh centroid lies off the projected panel by a tiny height,
  // and the self-influence takes the jump of the side it lies on. When that side is the body side, the
  // diagonal becomes +2 pi instead of -2 pi (half the Wigley hull panels, giving negative added mass and
  // damping); the in-plane panel centroid is evaluated as the fluid-side limit (PlaneSide::Positive).
  Eigen::MatrixX3d hullCentroids(hullCount_, 3);
  for (Eigen::Index i = 0; i < hullCount_; ++i)
    hullCentroids.row(i) = panels[static_cast<std::size_t>(i)].centroid.transpose();
  const Eigen::MatrixX3d& hullNormals = hull.normals();
  const Eigen::MatrixX3d& surfaceCentroids = freeSurface.centroids();

  const Eigen::Index outputRows = freeSurfaceCount_ + hullCount_ * (1 + fieldCount_);
  const bem::SourcePanelOptions options;
  // The influence matrix and the output rows in the precision of the solves (double or float storage).
  const auto assemble = [&](auto& matrix, auto& outputs) {
    using Scalar = typename std::decay_t<decltype(matrix)>::Scalar;
    matrix.resize(n, n);
    outputs.resize(outputRows, n);
    // One column (source panel j) per task: column-major storage makes this cache-friendly.
    parallelFor(0, static_cast<std::size_t>(n), [&](std::size_t column) {
      const Eigen::Index j = static_cast<Eigen::Index>(column);
      const bem::SourcePanel& source = panels[column];
      for (Eigen::Index i = 0; i < hullCount_; ++i) {
        const Eigen::Vector3d x = hullCentroids.row(i).transpose();
        const bem::SourceInfluence influence = bem::sourceInfluence(source, x, options);
        matrix(i, j) = static_cast<Scalar>(hullNormals.row(i).dot(influence.gradient.transpose()));
        outputs(freeSurfaceCount_ + i, j) = static_cast<Scalar>(influence.potential);
        for (int k = 0; k < fieldCount_; ++k)
          outputs(freeSurfaceCount_ + hullCount_ * (1 + k) + i, j) = static_cast<Scalar>(
              hullDirectionFields[static_cast<std::size_t>(k)].row(i).dot(influence.gradient.transpose()));
      }
      for (Eigen::Index i = 0; i < freeSurfaceCount_; ++i) {
        const Eigen::Vector3d x = surfaceCentroids.row(i).transpose();
        // Free-surface panels have normals -z (into the fluid): the fluid side is their +n side.
        const bem::SourceInfluence influence =
            bem::sourceInfluence(source, x, options, bem::PlaneSide::Positive);
        matrix(hullCount_ + i, j) = static_cast<Scalar>(influence.potential);
        outputs(i, j) = static_cast<Scalar>(influence.gradient.z());
      }
    });
    throwIfCancelled(progress);
    const auto assembled = std::chrono::steady_clock::now();
    assemblySeconds_ = std::chrono::duration<double>(assembled - start).count();
    if (progress != nullptr)
      progress->report(0.5, "factoring the influence matrix");
    try {
      solver_ = bem::DenseLuSolver(std::move(matrix));  // factored in place, no copy of the N x N storage
    } catch (const SolverDivergenceError& error) {
      throw MeshError(std::string("Rankine problem: ") + error.what() +
                      "; check the hull and free-surface meshes for overlapping or degenerate panels");
    }
    return assembled;
  };
  std::chrono::steady_clock::time_point assembled;
  if (precision == bem::SolvePrecision::Single) {
    Eigen::MatrixXf matrix;
    assembled = assemble(matrix, singleOutputs_);
    singleStrengths_.resize(n);
    singleOutputWork_.resize(outputRows);
  } else {
    Eigen::MatrixXd matrix;
    assembled = assemble(matrix, outputs_);
  }
  factorSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - assembled).count();
  work_.resize(n);
  outputWork_.resize(outputRows);
  outputRows_ = outputRows;
  throwIfCancelled(progress);
}

void RankineProblem::evaluateOutputs(const double* strengths, Eigen::Index columns, double* outputs) const {
  const Eigen::Index n = hullCount_ + freeSurfaceCount_;
  const int rows = static_cast<int>(outputRows_);
  if (columns == 1) {
    applyRows(0, outputRows_, strengths, outputs);
    return;
  }
  if (singleOutputs_.size() == 0) {
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, rows, static_cast<int>(columns),
                static_cast<int>(n), 1.0, outputs_.data(), rows, strengths, static_cast<int>(n), 0.0, outputs,
                rows);
    return;
  }
  const Eigen::MatrixXf single = Eigen::Map<const Eigen::MatrixXd>(strengths, n, columns).cast<float>();
  Eigen::MatrixXf result(outputRows_, columns);
  cblas_sgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, rows, static_cast<int>(columns), static_cast<int>(n),
              1.0f, singleOutputs_.data(), rows, single.data(), static_cast<int>(n), 0.0f, result.data(),
              rows);
  Eigen::Map<Eigen::MatrixXd>(outputs, outputRows_, columns) = result.cast<double>();
}

void RankineProblem::solve(const Eigen::VectorXd& hullNormalVelocity,
                           const Eigen::VectorXd& freeSurfacePotential, RankineSolution& solution) const {
  work_.head(hullCount_) = hullNormalVelocity;
  work_.tail(freeSurfaceCount_) = freeSurfacePotential;
  if (transfer_) {
    solution.freeSurfaceVerticalVelocity.resize(freeSurfaceCount_);
    applyRows(0, freeSurfaceCount_, work_.data(), solution.freeSurfaceVerticalVelocity.data());
    solver_.solveInPlace(work_);
    solution.sourceStrengths = work_;
    evaluateHullOutputs(solution);
    return;
  }
  solver_.solveInPlace(work_);
  evaluateOutputs(work_.data(), 1, outputWork_.data());
  solution.freeSurfaceVerticalVelocity = outputWork_.head(freeSurfaceCount_);
  solution.hullPotential = outputWork_.segment(freeSurfaceCount_, hullCount_);
  solution.sourceStrengths = work_;
  fillDirectional(outputWork_.data(), solution);
}

Eigen::MatrixXd RankineProblem::functionalRows(int block, const Eigen::MatrixXd& weights) const {
  if (block < 0 || block > fieldCount_)
    throw InputError("Rankine problem: no hull output block " + std::to_string(block));
  if (weights.rows() != hullCount_)
    throw InputError("Rankine problem: functional weights need one row per hull panel");
  const Eigen::Index first = freeSurfaceCount_ + hullCount_ * block;
  if (singleOutputs_.size() == 0)
    return weights.transpose() * outputs_.middleRows(first, hullCount_);
  return weights.transpose() * singleOutputs_.middleRows(first, hullCount_).cast<double>();
}

void RankineProblem::applyRows(Eigen::Index firstRow, Eigen::Index rowCount, const double* vector,
                               double* out) const {
  applyBlock(firstRow, rowCount, 0, hullCount_ + freeSurfaceCount_, vector, out);
}

void RankineProblem::applyBlock(Eigen::Index firstRow, Eigen::Index rowCount, Eigen::Index firstColumn,
                                Eigen::Index columnCount, const double* vector, double* out) const {
  if (rowCount == 0)
    return;
  const int rows = static_cast<int>(rowCount);
  const int columns = static_cast<int>(columnCount);
  const Eigen::Index lead = outputRows_;
  const Eigen::Index offset = firstRow + firstColumn * lead;
  if (singleOutputs_.size() == 0) {
    cblas_dgemv(CblasColMajor, CblasNoTrans, rows, columns, 1.0, outputs_.data() + offset,
                static_cast<int>(lead), vector, 1, 0.0, out, 1);
    return;
  }
  singleStrengths_.head(columnCount) = Eigen::Map<const Eigen::VectorXd>(vector, columnCount).cast<float>();
  cblas_sgemv(CblasColMajor, CblasNoTrans, rows, columns, 1.0f, singleOutputs_.data() + offset,
              static_cast<int>(lead), singleStrengths_.data(), 1, 0.0f, singleOutputWork_.data(), 1);
  Eigen::Map<Eigen::VectorXd>(out, rowCount) = singleOutputWork_.head(rowCount).cast<double>();
}

Eigen::MatrixXd RankineProblem::transferHullColumns(const Eigen::MatrixXd& hullVectors) const {
  if (!transfer_)
    throw InputError("Rankine problem: the hull columns of the transfer form need useTransferForm");
  if (hullVectors.rows() != hullCount_)
    throw InputError("Rankine problem: hull vectors of the wrong size");
  const Eigen::Index k = hullVectors.cols();
  Eigen::MatrixXd product(freeSurfaceCount_, k);
  if (k == 0 || freeSurfaceCount_ == 0)
    return product;
  // One gemv per column: the block is read once per column, but BLAS gemm with so few columns first copies
  // (packs) the whole block and was 2.4 times slower for two columns on the S-175 (3768 x 2109 floats).
  for (Eigen::Index column = 0; column < k; ++column)
    applyBlock(0, freeSurfaceCount_, 0, hullCount_, hullVectors.col(column).data(),
               product.col(column).data());
  return product;
}

void RankineProblem::solveFreeSurface(const Eigen::VectorXd& hullNormalVelocity,
                                      const Eigen::VectorXd& freeSurfacePotential,
                                      const Eigen::MatrixXd& functionalRows, RankineSolution& solution,
                                      Eigen::VectorXd& functionals,
                                      const Eigen::VectorXd* hullColumnsProduct) const {
  const Eigen::Index n = hullCount_ + freeSurfaceCount_;
  if (hullNormalVelocity.size() != hullCount_ || freeSurfacePotential.size() != freeSurfaceCount_ ||
      functionalRows.cols() != n)
    throw InputError("Rankine problem: right-hand side or functional rows of the wrong size");
  if (hullColumnsProduct != nullptr && (!transfer_ || hullColumnsProduct->size() != freeSurfaceCount_))
    throw InputError(
        "Rankine problem: a hull-column product needs the transfer form and #free surface values");
  work_.head(hullCount_) = hullNormalVelocity;
  work_.tail(freeSurfaceCount_) = freeSurfacePotential;
  if (transfer_) {
    solution.sourceStrengths.resize(0);
  } else {
    solver_.solveInPlace(work_);
    solution.sourceStrengths = work_;
  }
  solution.freeSurfaceVerticalVelocity.resize(freeSurfaceCount_);
  if (hullColumnsProduct != nullptr) {
    applyBlock(0, freeSurfaceCount_, hullCount_, freeSurfaceCount_, work_.data() + hullCount_,
               solution.freeSurfaceVerticalVelocity.data());
    solution.freeSurfaceVerticalVelocity += *hullColumnsProduct;
  } else {
    applyRows(0, freeSurfaceCount_, work_.data(), solution.freeSurfaceVerticalVelocity.data());
  }
  functionals.resize(functionalRows.rows());
  functionals.noalias() = functionalRows * work_;
  solution.hullPotential.resize(0);
  solution.hullPotentialX.resize(0);
  solution.hullDirectionalDerivatives.resize(0, 0);
}

void RankineProblem::solveFreeSurfaceMany(const Eigen::MatrixXd& rightHandSides,
                                          const Eigen::MatrixXd& hullColumnsProducts,
                                          const Eigen::MatrixXd& functionalRows,
                                          Eigen::MatrixXd& verticalVelocities,
                                          Eigen::MatrixXd& functionals) const {
  const Eigen::Index n = hullCount_ + freeSurfaceCount_;
  const Eigen::Index k = rightHandSides.cols();
  if (!transfer_)
    throw InputError("Rankine problem: solveFreeSurfaceMany needs the transfer form");
  if (rightHandSides.rows() != n || hullColumnsProducts.rows() != freeSurfaceCount_ ||
      hullColumnsProducts.cols() != k || functionalRows.cols() != n)
    throw InputError(
        "Rankine problem: right-hand sides, hull-column products or functional rows of the wrong size");
  verticalVelocities.resize(freeSurfaceCount_, k);
  functionals.resize(functionalRows.rows(), k);
  if (k == 0)
    return;
  functionals.noalias() = functionalRows * rightHandSides;
  if (freeSurfaceCount_ == 0)
    return;
  if (k < kManyColumnsForGemm) {
    for (Eigen::Index column = 0; column < k; ++column)
      applyBlock(0, freeSurfaceCount_, hullCount_, freeSurfaceCount_,
                 rightHandSides.col(column).data() + hullCount_, verticalVelocities.col(column).data());
  } else {
    // OpenBLAS's gemm is several times faster per column on a multiple of its column blocking than on a few
    // columns more or less (S-175 sizes, bench/bench_seakeeping.cpp): the columns are padded with zeros.
    const Eigen::Index padded = (k + kGemmColumnMultiple - 1) / kGemmColumnMultiple * kGemmColumnMultiple;
    const int rows = static_cast<int>(freeSurfaceCount_);
    const int columns = static_cast<int>(padded);
    const int lead = static_cast<int>(outputRows_);
    const Eigen::Index offset = hullCount_ * outputRows_;  // row 0 of the free-surface columns
    // One product for either storage precision, in work matrices kept between steps (no allocation once
    // their size is reached).
    const auto paddedProduct = [&](auto& potentials, auto& product, const auto* block, auto gemm) {
      using Scalar = typename std::decay_t<decltype(potentials)>::Scalar;
      potentials.resize(freeSurfaceCount_, padded);
      potentials.rightCols(padded - k).setZero();
      potentials.leftCols(k) = rightHandSides.bottomRows(freeSurfaceCount_).template cast<Scalar>();
      product.resize(freeSurfaceCount_, padded);
      gemm(CblasColMajor, CblasNoTrans, CblasNoTrans, rows, columns, rows, Scalar(1), block + offset, lead,
           potentials.data(), rows, Scalar(0), product.data(), rows);
      verticalVelocities = product.leftCols(k).template cast<double>();
    };
    if (singleOutputs_.size() == 0)
      paddedProduct(manyPotentials_, manyProduct_, outputs_.data(), cblas_dgemm);
    else
      paddedProduct(manySinglePotentials_, manySingleProduct_, singleOutputs_.data(), cblas_sgemm);
  }
  verticalVelocities += hullColumnsProducts;
}

void RankineProblem::useTransferForm() {
  if (transfer_)
    return;
  // C_F A^-1 = (A^-T C_F^T)^T, in the precision of the factors.
  if (singleOutputs_.size() == 0) {
    Eigen::MatrixXd transposed = outputs_.topRows(freeSurfaceCount_).transpose();
    solver_.solveTransposedInPlace(transposed);
    outputs_.topRows(freeSurfaceCount_) = transposed.transpose();
  } else {
    Eigen::MatrixXf transposed = singleOutputs_.topRows(freeSurfaceCount_).transpose();
    solver_.solveTransposedInPlace(transposed);
    singleOutputs_.topRows(freeSurfaceCount_) = transposed.transpose();
  }
  transfer_ = true;
}

Eigen::MatrixXd RankineProblem::transferRows(const Eigen::MatrixXd& rows) const {
  if (rows.cols() != unknownCount())
    throw InputError("Rankine problem: rows to transfer need N columns");
  if (solver_.precision() == bem::SolvePrecision::Double) {
    Eigen::MatrixXd transposed = rows.transpose();
    solver_.solveTransposedInPlace(transposed);
    return transposed.transpose();
  }
  Eigen::MatrixXf transposed = rows.transpose().cast<float>();
  solver_.solveTransposedInPlace(transposed);
  return transposed.transpose().cast<double>();
}

Eigen::MatrixXcd RankineProblem::solveStrengths(const Eigen::MatrixXcd& rightHandSides) const {
  const Eigen::Index k = rightHandSides.cols();
  if (k == 1) {
    // Two single back-substitutions: LAPACK getrs with two right-hand sides goes through the blocked
    // triangular solve and took 12.5 ms against 2 x 3.9 ms on the S-175 (N = 5877, single precision).
    Eigen::VectorXd real = rightHandSides.col(0).real();
    Eigen::VectorXd imaginary = rightHandSides.col(0).imag();
    solver_.solveInPlace(real);
    solver_.solveInPlace(imaginary);
    Eigen::MatrixXcd result(rightHandSides.rows(), 1);
    result.col(0).real() = real;
    result.col(0).imag() = imaginary;
    return result;
  }
  Eigen::MatrixXd parts(rightHandSides.rows(), 2 * k);
  parts.leftCols(k) = rightHandSides.real();
  parts.rightCols(k) = rightHandSides.imag();
  const Eigen::MatrixXd strengths = solver_.solve(parts);
  Eigen::MatrixXcd result(strengths.rows(), k);
  result.real() = strengths.leftCols(k);
  result.imag() = strengths.rightCols(k);
  return result;
}

void RankineProblem::solveStrengthsInPlace(Eigen::Ref<Eigen::VectorXd> rightHandSideThenStrengths) const {
  solver_.solveInPlace(rightHandSideThenStrengths);
}

void RankineProblem::evaluateHullOutputs(RankineSolution& solution) const {
  const Eigen::Index n = hullCount_ + freeSurfaceCount_;
  if (solution.sourceStrengths.size() != n)
    throw InputError("Rankine problem: source strengths of the wrong size");
  // The hull rows follow the free-surface rows; the result is written where evaluateOutputs puts it.
  applyRows(freeSurfaceCount_, outputRows_ - freeSurfaceCount_, solution.sourceStrengths.data(),
            outputWork_.data() + freeSurfaceCount_);
  solution.hullPotential = outputWork_.segment(freeSurfaceCount_, hullCount_);
  fillDirectional(outputWork_.data(), solution);
}

void RankineProblem::setDirectionWeights(const Eigen::VectorXd& weights) {
  if (weights.size() != fieldCount_ || !weights.allFinite())
    throw InputError("Rankine problem: one finite weight per hull direction field is needed");
  weights_ = weights;
  unitWeight_ = fieldCount_ == 1 && weights_(0) == 1.0;
  weighted_ = true;
}

void RankineProblem::fillDirectional(const double* outputs, RankineSolution& solution) const {
  if (!withX_) {
    solution.hullPotentialX.resize(0);
    solution.hullDirectionalDerivatives.resize(0, 0);
    return;
  }
  const Eigen::Map<const Eigen::MatrixXd> blocks(outputs + freeSurfaceCount_ + hullCount_, hullCount_,
                                                 fieldCount_);
  if (unitWeight_) {
    solution.hullPotentialX = blocks.col(0);
    solution.hullDirectionalDerivatives.resize(0, 0);
    return;
  }
  solution.hullPotentialX = blocks * weights_;
  if (fieldCount_ > 1 || weighted_)
    solution.hullDirectionalDerivatives = blocks;
  else
    solution.hullDirectionalDerivatives.resize(0, 0);
}

void RankineProblem::solveMany(const Eigen::MatrixXd& hullNormalVelocities,
                               const Eigen::MatrixXd& freeSurfacePotentials,
                               std::vector<RankineSolution>& solutions) const {
  if (transfer_)
    throw InputError("Rankine problem: solveMany is not available in the transfer form");
  const Eigen::Index n = hullCount_ + freeSurfaceCount_;
  const Eigen::Index k = hullNormalVelocities.cols();
  if (hullNormalVelocities.rows() != hullCount_ || freeSurfacePotentials.rows() != freeSurfaceCount_ ||
      freeSurfacePotentials.cols() != k) {
    throw InputError("Rankine problem: right-hand sides of the wrong size");
  }
  Eigen::MatrixXd rightHandSides(n, k);
  rightHandSides.topRows(hullCount_) = hullNormalVelocities;
  rightHandSides.bottomRows(freeSurfaceCount_) = freeSurfacePotentials;
  const Eigen::MatrixXd strengths = solver_.solve(rightHandSides);
  Eigen::MatrixXd outputs(outputRows_, k);
  evaluateOutputs(strengths.data(), k, outputs.data());
  solutions.resize(static_cast<std::size_t>(k));
  for (Eigen::Index c = 0; c < k; ++c) {
    RankineSolution& solution = solutions[static_cast<std::size_t>(c)];
    solution.freeSurfaceVerticalVelocity = outputs.col(c).head(freeSurfaceCount_);
    solution.hullPotential = outputs.col(c).segment(freeSurfaceCount_, hullCount_);
    fillDirectional(outputs.col(c).data(), solution);
    solution.sourceStrengths.resize(0);
  }
}

std::size_t RankineProblem::memoryBytes() const {
  return solver_.memoryBytes() + sizeof(double) * static_cast<std::size_t>(outputs_.size()) +
         sizeof(float) * static_cast<std::size_t>(singleOutputs_.size());
}

}  // namespace helmwave::seakeeping
