#include "core/seakeeping/source_field.hpp"

#include <array>
#include <complex>

#include "core/common/errors.hpp"
#include "core/common/parallel_for.hpp"

namespace helmwave::seakeeping {

std::vector<bem::SourcePanel> sourcePanels(const mesh::PanelMesh& mesh) {
  std::vector<bem::SourcePanel> panels(static_cast<std::size_t>(mesh.panelCount()));
  for (Eigen::Index p = 0; p < mesh.panelCount(); ++p) {
    const int corners = mesh.panels()[static_cast<std::size_t>(p)].cornerCount();
    Eigen::Vector3d points[4];
    for (int c = 0; c < corners; ++c)
      points[c] = mesh.corner(p, c);
    panels[static_cast<std::size_t>(p)] = bem::makeSourcePanel(points, corners);
  }
  return panels;
}

SourceField::SourceField(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface)
    : panels_(sourcePanels(hull)), hullCount_(hull.panelCount()) {
  const std::vector<bem::SourcePanel> surface = sourcePanels(freeSurface);
  panels_.insert(panels_.end(), surface.begin(), surface.end());
}

Eigen::MatrixX3d SourceField::hullCollocationPoints() const {
  Eigen::MatrixX3d points(hullCount_, 3);
  for (Eigen::Index p = 0; p < hullCount_; ++p)
    points.row(p) = panels_[static_cast<std::size_t>(p)].centroid.transpose();
  return points;
}

void SourceField::evaluate(const Eigen::MatrixX3d& points, const Eigen::MatrixXcd& strengths,
                           Eigen::MatrixXcd& potential, std::array<Eigen::MatrixXcd, 3>& velocity) const {
  if (strengths.rows() != panelCount())
    throw InputError("source field: the strengths need one row per hull and free-surface panel");
  const Eigen::Index count = points.rows();
  const Eigen::Index columns = strengths.cols();
  potential = Eigen::MatrixXcd::Zero(count, columns);
  for (auto& component : velocity)
    component = Eigen::MatrixXcd::Zero(count, columns);
  // Row-major copy of the strengths so that one panel's K values are contiguous.
  const Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = strengths;
  const bem::SourcePanelOptions options;
  parallelFor(0, static_cast<std::size_t>(count), [&](std::size_t index) {
    const Eigen::Index i = static_cast<Eigen::Index>(index);
    const Eigen::Vector3d x = points.row(i).transpose();
    Eigen::RowVectorXcd phi = Eigen::RowVectorXcd::Zero(columns);
    std::array<Eigen::RowVectorXcd, 3> gradient;
    for (auto& component : gradient)
      component = Eigen::RowVectorXcd::Zero(columns);
    for (std::size_t j = 0; j < panels_.size(); ++j) {
      const bem::SourceInfluence influence = bem::sourceInfluence(panels_[j], x, options);
      const auto sigma = rows.row(static_cast<Eigen::Index>(j));
      phi += influence.potential * sigma;
      for (int c = 0; c < 3; ++c)
        gradient[static_cast<std::size_t>(c)] += influence.gradient(c) * sigma;
    }
    potential.row(i) = phi;
    for (int c = 0; c < 3; ++c)
      velocity[static_cast<std::size_t>(c)].row(i) = gradient[static_cast<std::size_t>(c)];
  });
}

void SourceField::evaluateHessian(const Eigen::MatrixX3d& points, const Eigen::MatrixXcd& strengths,
                                  std::array<Eigen::MatrixXcd, 6>& hessian) const {
  if (strengths.rows() != panelCount())
    throw InputError("source field: the strengths need one row per hull and free-surface panel");
  const Eigen::Index count = points.rows();
  const Eigen::Index columns = strengths.cols();
  for (auto& component : hessian)
    component = Eigen::MatrixXcd::Zero(count, columns);
  const Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = strengths;
  const bem::SourcePanelOptions options;
  constexpr int kRow[6] = {0, 1, 2, 0, 0, 1};
  constexpr int kColumn[6] = {0, 1, 2, 1, 2, 2};
  parallelFor(0, static_cast<std::size_t>(count), [&](std::size_t index) {
    const Eigen::Index i = static_cast<Eigen::Index>(index);
    const Eigen::Vector3d x = points.row(i).transpose();
    std::array<Eigen::RowVectorXcd, 6> sums;
    for (auto& component : sums)
      component = Eigen::RowVectorXcd::Zero(columns);
    for (std::size_t j = 0; j < panels_.size(); ++j) {
      const bem::SourceInfluenceHessian influence = bem::sourceInfluenceHessian(panels_[j], x, options);
      const auto sigma = rows.row(static_cast<Eigen::Index>(j));
      for (int c = 0; c < 6; ++c)
        sums[static_cast<std::size_t>(c)] += influence.hessian(kRow[c], kColumn[c]) * sigma;
    }
    for (int c = 0; c < 6; ++c)
      hessian[static_cast<std::size_t>(c)].row(i) = sums[static_cast<std::size_t>(c)];
  });
}

SourceFieldOperator::SourceFieldOperator(const mesh::PanelMesh& hull, const mesh::PanelMesh& freeSurface,
                                         const Eigen::MatrixX3d& points)
    : points_(points) {
  std::vector<bem::SourcePanel> panels = sourcePanels(hull);
  const std::vector<bem::SourcePanel> surface = sourcePanels(freeSurface);
  panels.insert(panels.end(), surface.begin(), surface.end());
  panelCount_ = static_cast<Eigen::Index>(panels.size());
  for (Eigen::MatrixXf& influence : influences_)
    influence.resize(panelCount_, points.rows());
  const bem::SourcePanelOptions options;
  parallelFor(0, static_cast<std::size_t>(points.rows()), [&](std::size_t index) {
    const Eigen::Index i = static_cast<Eigen::Index>(index);
    const Eigen::Vector3d x = points.row(i).transpose();
    for (std::size_t j = 0; j < panels.size(); ++j) {
      const bem::SourceInfluence influence = bem::sourceInfluence(panels[j], x, options);
      const Eigen::Index row = static_cast<Eigen::Index>(j);
      influences_[0](row, i) = static_cast<float>(influence.potential);
      for (int c = 0; c < 3; ++c)
        influences_[static_cast<std::size_t>(c) + 1](row, i) = static_cast<float>(influence.gradient(c));
    }
  });
}

bool SourceFieldOperator::matches(const Eigen::MatrixX3d& points, Eigen::Index panelCount) const {
  return panelCount == panelCount_ && points.rows() == points_.rows() && points == points_;
}

void SourceFieldOperator::evaluate(const Eigen::MatrixXcd& strengths, Eigen::MatrixXcd& potential,
                                   std::array<Eigen::MatrixXcd, 3>& velocity) const {
  if (strengths.rows() != panelCount_ || panelCount_ == 0)
    throw InputError("source field operator: the strengths need one row per hull and free-surface panel");
  const Eigen::Index k = strengths.cols();
  const Eigen::Index count = points_.rows();
  // Real and imaginary parts as 2 k float columns. One pass over the influences, one point's column at a
  // time (it stays in cache for the 2 k dot products): memory-bound, where a BLAS product with so few
  // columns spends its time packing the matrices (20 ms against about 6 ms on the S-175's 2400 points).
  Eigen::MatrixXf parts(panelCount_, 2 * k);
  parts.leftCols(k) = strengths.real().cast<float>();
  parts.rightCols(k) = strengths.imag().cast<float>();
  potential.resize(count, k);
  for (Eigen::MatrixXcd& component : velocity)
    component.resize(count, k);
  parallelFor(0, static_cast<std::size_t>(count), [&](std::size_t index) {
    const Eigen::Index i = static_cast<Eigen::Index>(index);
    for (std::size_t c = 0; c < influences_.size(); ++c) {
      const auto column = influences_[c].col(i);
      Eigen::MatrixXcd& target = c == 0 ? potential : velocity[c - 1];
      for (Eigen::Index q = 0; q < k; ++q)
        target(i, q) = std::complex<double>(column.dot(parts.col(q)), column.dot(parts.col(k + q)));
    }
  });
}

std::size_t SourceFieldOperator::memoryBytes() const {
  std::size_t bytes = 0;
  for (const Eigen::MatrixXf& influence : influences_)
    bytes += sizeof(float) * static_cast<std::size_t>(influence.size());
  return bytes;
}

}  // namespace helmwave::seakeeping
