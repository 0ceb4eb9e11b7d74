// SourceFieldOperator (precomputed influences at fixed points, single-precision storage) against
// SourceField::evaluate (exact influences per call) on a small hemisphere with a free-surface ring, at points
// on the hull, in the fluid and on the free surface, for two complex distributions: the potential and the
// velocity agree to 1e-5 of their largest values (the float rounding of the coefficients and strengths is
// about 1e-7; a wrong component order, transpose or imaginary part is off by O(1)).
#include <gtest/gtest.h>

#include <array>
#include <complex>
#include <random>

#include "core/common/errors.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/source_field.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

TEST(SourceFieldOperator, GivesTheExactEvaluationToSinglePrecision) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = 120;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1"), meshOptions);
  FreeSurfaceGridOptions gridOptions;
  gridOptions.panelsPerWavelength = 6.0;
  gridOptions.domainWavelengths = 1.0;
  gridOptions.beachWavelengths = 0.5;
  const FreeSurfaceGrid grid(meshWaterline(hull.wetted.mesh), 6.0, 6.0, gridOptions);
  const SourceField field(hull.wetted.mesh, grid.mesh());
  Eigen::MatrixX3d points(5, 3);
  points.topRows(3) = field.hullCollocationPoints().topRows(3);
  points.row(3) << 0.3, -1.8, -0.4;
  points.row(4) << 2.5, 0.5, 0.0;
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXcd strengths(field.panelCount(), 2);
  for (Eigen::Index i = 0; i < strengths.size(); ++i)
    strengths.data()[i] = std::complex<double>(uniform(generator), uniform(generator));

  Eigen::MatrixXcd exactPotential, potential;
  std::array<Eigen::MatrixXcd, 3> exactVelocity, velocity;
  field.evaluate(points, strengths, exactPotential, exactVelocity);
  const SourceFieldOperator fieldOperator(hull.wetted.mesh, grid.mesh(), points);
  EXPECT_TRUE(fieldOperator.matches(points, field.panelCount()));
  EXPECT_FALSE(fieldOperator.matches(points.topRows(4), field.panelCount()));
  EXPECT_FALSE(fieldOperator.matches(points, field.panelCount() - 1));
  EXPECT_EQ(fieldOperator.memoryBytes(),
            4 * sizeof(float) * static_cast<std::size_t>(field.panelCount() * 5));
  fieldOperator.evaluate(strengths, potential, velocity);
  ASSERT_EQ(potential.rows(), 5);
  ASSERT_EQ(potential.cols(), 2);
  EXPECT_LE((potential - exactPotential).cwiseAbs().maxCoeff(), 1e-5 * exactPotential.cwiseAbs().maxCoeff());
  for (int c = 0; c < 3; ++c) {
    EXPECT_LE((velocity[c] - exactVelocity[c]).cwiseAbs().maxCoeff(),
              1e-5 * exactVelocity[c].cwiseAbs().maxCoeff())
        << "component " << c;
  }
  EXPECT_THROW(fieldOperator.evaluate(strengths.topRows(3), potential, velocity), InputError);
}
