// The spectrum of the discrete zero-speed free-surface problem: the Dirichlet-to-Neumann map D (free-surface
// potential -> d phi/dz with the hull held fixed, d phi/dn = 0) of the Rankine panel discretisation, and the
// one-step amplification matrix of the emplicit-Euler update with the damping beach. A mode of D with a
// complex eigenvalue mu grows like exp(Re sqrt(-g mu) t) even without a time-step error: that is the slow
// zero-speed growth seen on the S-175 restrained at 0 kn (docs/seakeeping-s175.md section 3) and on the MSS
// tanker's packet run (docs/mesh-import-wamit.md). The fine case is a diagnostic, run by hand:
//   test_seakeeping --gtest_also_run_disabled_tests --gtest_filter='FreeSurfaceSpectrum.*'
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/parameter_spec.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/rankine_problem.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

struct SpectrumCase {
  const char* hull;
  int panels;
  double omega;
  FreeSurfaceGridOptions grid;
};

/// D (#free surface square) of the hull mesh and grid: column j is d phi/dz for phi = e_j on the free
/// surface.
Eigen::MatrixXd dirichletToNeumann(const RankineProblem& problem) {
  const Eigen::Index nH = problem.hullCount();
  const Eigen::Index nF = problem.freeSurfaceCount();
  Eigen::MatrixXd map(nF, nF);
  const Eigen::Index chunk = 256;
  std::vector<RankineSolution> solutions;
  for (Eigen::Index start = 0; start < nF; start += chunk) {
    const Eigen::Index columns = std::min(chunk, nF - start);
    const Eigen::MatrixXd hull = Eigen::MatrixXd::Zero(nH, columns);
    Eigen::MatrixXd surface = Eigen::MatrixXd::Zero(nF, columns);
    for (Eigen::Index c = 0; c < columns; ++c)
      surface(start + c, c) = 1.0;
    problem.solveMany(hull, surface, solutions);
    for (Eigen::Index c = 0; c < columns; ++c)
      map.col(start + c) = solutions[static_cast<std::size_t>(c)].freeSurfaceVerticalVelocity;
  }
  return map;
}

/// The largest growth rate sqrt(-g mu) over the eigenvalues mu of D [1/s] (printing the leading ones), and,
/// when HELMWAVE_SPECTRUM_STEP is set, the one-step amplification matrix's leading eigenvalues.
double analyse(const SpectrumCase& spectrumCase) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = spectrumCase.panels;
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse(spectrumCase.hull), meshOptions);
  const double waveLength = 2.0 * kPi * kGravity / (spectrumCase.omega * spectrumCase.omega);
  const FreeSurfaceGrid grid(meshWaterline(hull.wetted.mesh), waveLength, waveLength, spectrumCase.grid);
  const RankineProblem problem(hull.wetted.mesh, grid.mesh(), false);
  const Eigen::Index nF = grid.panelCount();
  std::printf("%s: %ld hull + %ld free-surface panels, %d around, domain %.1f m, beach from %.1f m\n",
              spectrumCase.hull, static_cast<long>(problem.hullCount()), static_cast<long>(nF), grid.around(),
              grid.domainSize(), grid.beachStart());
  const Eigen::MatrixXd map = dirichletToNeumann(problem);
  const Eigen::MatrixX3d centroids = grid.mesh().centroids();
  // Continuous-time growth rate of each eigenvalue mu of D without the beach: s^2 = -g mu.
  Eigen::EigenSolver<Eigen::MatrixXd> solver(map);
  const Eigen::VectorXcd mu = solver.eigenvalues();
  std::vector<std::pair<double, Eigen::Index>> growth;
  for (Eigen::Index k = 0; k < mu.size(); ++k) {
    const std::complex<double> s = std::sqrt(-kGravity * mu(k));
    growth.emplace_back(std::abs(s.real()), k);
  }
  std::sort(growth.rbegin(), growth.rend());
  int negative = 0;
  for (Eigen::Index k = 0; k < mu.size(); ++k)
    negative += mu(k).real() < 0.0 ? 1 : 0;
  std::printf("eigenvalues of D with negative real part: %d of %ld\n", negative, static_cast<long>(nF));
  std::printf("largest growth rates without the beach (rate 1/s, mu, |x|max at x, y, ring):\n");
  for (int r = 0; r < 12 && r < static_cast<int>(growth.size()); ++r) {
    const Eigen::Index k = growth[static_cast<std::size_t>(r)].second;
    const Eigen::VectorXcd vector = solver.eigenvectors().col(k);
    Eigen::Index where = 0;
    vector.cwiseAbs().maxCoeff(&where);
    std::printf("  %.4f  mu = %.4g %+.4gi  at x %.1f y %.1f ring %ld\n",
                growth[static_cast<std::size_t>(r)].first, mu(k).real(), mu(k).imag(), centroids(where, 0),
                centroids(where, 1), static_cast<long>(where / grid.around()));
  }
  if (std::getenv("HELMWAVE_SPECTRUM_STEP") == nullptr)
    return growth.front().first;  // the one-step matrix (twice the size) only on request
  // One step of the emplicit-Euler update with the beach (nu = profile omega), dt from 70 steps per period.
  const double dt = 2.0 * kPi / spectrumCase.omega / 70.0;
  const Eigen::VectorXd nu = grid.beachProfile() * spectrumCase.omega;
  Eigen::MatrixXd coupling = map;
  coupling.diagonal() += nu.cwiseProduct(nu) / kGravity;
  Eigen::MatrixXd step(2 * nF, 2 * nF);
  const Eigen::VectorXd keep = Eigen::VectorXd::Ones(nF) - 2.0 * dt * nu;
  step.topLeftCorner(nF, nF) = keep.asDiagonal();
  step.topRightCorner(nF, nF) = dt * coupling;
  step.bottomLeftCorner(nF, nF) = -kGravity * dt * Eigen::MatrixXd(keep.asDiagonal());
  step.bottomRightCorner(nF, nF) = Eigen::MatrixXd::Identity(nF, nF) - kGravity * dt * dt * coupling;
  Eigen::EigenSolver<Eigen::MatrixXd> stepSolver(step);
  const Eigen::VectorXcd amplification = stepSolver.eigenvalues();
  std::vector<std::pair<double, Eigen::Index>> largest;
  for (Eigen::Index k = 0; k < amplification.size(); ++k)
    largest.emplace_back(std::abs(amplification(k)), k);
  std::sort(largest.rbegin(), largest.rend());
  std::printf(
      "largest |amplification| per step (dt %.4f s), growth rate 1/s, period s, |zeta|max at x, y, ring:\n",
      dt);
  for (int r = 0; r < 12; ++r) {
    const Eigen::Index k = largest[static_cast<std::size_t>(r)].second;
    const Eigen::VectorXcd vector = stepSolver.eigenvectors().col(k).head(nF);
    Eigen::Index where = 0;
    vector.cwiseAbs().maxCoeff(&where);
    const double rate = std::log(largest[static_cast<std::size_t>(r)].first) / dt;
    const double angle = std::abs(std::arg(amplification(k)));
    std::printf("  %.6f rate %.4f period %.2f at x %.1f y %.1f ring %ld\n",
                largest[static_cast<std::size_t>(r)].first, rate, angle > 0.0 ? 2.0 * kPi * dt / angle : 0.0,
                centroids(where, 0), centroids(where, 1), static_cast<long>(where / grid.around()));
  }
  return growth.front().first;
}

SpectrumCase coarseS175(int panels, bool offsetRings) {
  SpectrumCase spectrumCase{"s175", panels, 0.5027, {}};
  spectrumCase.grid.panelsPerWavelength = 6.0;
  spectrumCase.grid.domainWavelengths = 1.5;
  spectrumCase.grid.beachWavelengths = 0.75;
  spectrumCase.grid.offsetRings = offsetRings;
  return spectrumCase;
}

}  // namespace

// S-175, 342 hull + 1178 free-surface panels, lambda 244 m: with rings translated along the rays, D has
// complex eigenvalue pairs whose modes sit on the centre line 10-30 m ahead of the stem and grow at
// 0.073-0.089 1/s (e-folding 11-14 s, measured; the restrained 0 kn run at 866 hull panels diverged after 184
// s). With the offset rings the largest rate is 0.0016 1/s (e-folding 10 minutes, far longer than any
// record). About 30 s.
TEST(FreeSurfaceSpectrum, OffsetRingsRemoveTheGrowingModesAheadOfTheStem) {
  const double offset = analyse(coarseS175(300, true));
  const double ray = analyse(coarseS175(300, false));
  EXPECT_LT(offset, 0.01);
  EXPECT_GT(ray, 0.05) << "the case no longer shows the growth it guards against";
}

// The same at 866 hull + 2346 free-surface panels (8 minutes with HELMWAVE_SPECTRUM_STEP): ray rings 0.106
// 1/s (one-step matrix at 70 steps per period: 0.152 1/s), offset rings 0.036 1/s (one mode on ring 1 at the
// stem), then 0.002 1/s. HELMWAVE_SPECTRUM_RAY_RINGS=1 for the ray rings, HELMWAVE_SPECTRUM_PANELS=N,
// HELMWAVE_SPECTRUM_FIRST_SPACING=metres for the first ring.
TEST(FreeSurfaceSpectrum, DISABLED_S175CoarseZeroSpeed) {
  int panels = 800;
  if (const char* text = std::getenv("HELMWAVE_SPECTRUM_PANELS"))
    panels = std::atoi(text);
  SpectrumCase spectrumCase = coarseS175(panels, std::getenv("HELMWAVE_SPECTRUM_RAY_RINGS") == nullptr);
  if (const char* text = std::getenv("HELMWAVE_SPECTRUM_FIRST_SPACING"))
    spectrumCase.grid.firstSpacing = std::atof(text);  // [m]; 0: the mean waterline segment
  analyse(spectrumCase);
}
