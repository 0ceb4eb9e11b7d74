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

}  // namespace helmwave::seakeeping
