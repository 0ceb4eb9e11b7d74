#include "core/seakeeping/resource_estimate.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <unistd.h>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::seakeeping {
namespace {

/// Solves the solver runs besides the time steps: 40 power-iteration solves for the stability limit and 6
/// for the infinite-frequency potentials.
constexpr double kSetupSolves = 46.0;

std::string gigabytes(double bytes) {
  std::ostringstream text;
  text << std::setprecision(bytes < 1e9 ? 2 : 3) << bytes / 1e9 << " GB";
  return text.str();
}

}  // namespace

std::size_t residentMemoryBytes() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long sizePages = 0;
  unsigned long long residentPages = 0;
  if (!(statm >> sizePages >> residentPages))
    return 0;
  const long pageSize = sysconf(_SC_PAGESIZE);
  return static_cast<std::size_t>(residentPages) * static_cast<std::size_t>(pageSize > 0 ? pageSize : 4096);
}

std::size_t availableMemoryBytes() {
  if (const char* override = std::getenv("HELMWAVE_AVAILABLE_MEMORY_BYTES")) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long value = std::strtoull(override, &end, 10);
    if (end != override && *end == '\0' && errno == 0 && override[0] != '-')
      return static_cast<std::size_t>(value);
  }
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  unsigned long long kilobytes = 0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit) {
    if (key == "MemAvailable:")
      return static_cast<std::size_t>(kilobytes) * 1024U;
  }
  return 0;
}

ResourceEstimate estimateResources(const FreeSurfaceGrid& grid, Eigen::Index hullPanels, double omegaE,
                                   const TimeDomainOptions& options, bool transferForm) {
  ResourceEstimate estimate;
  const bool atSpeed = options.speed != 0.0;
  const double nH = static_cast<double>(hullPanels);
  const Eigen::Index unknowns = hullPanels + grid.panelCount();
  const Eigen::Index outputRows = grid.panelCount() + hullPanels * (atSpeed ? 2 : 1);
  const double n = static_cast<double>(unknowns);
  const double rows = static_cast<double>(outputRows);
  estimate.unknowns = unknowns;
  estimate.outputRows = outputRows;
  const double scalarBytes = options.solvePrecision == bem::SolvePrecision::Single ? 4.0 : 8.0;
  const double surfaceRows = static_cast<double>(grid.panelCount());
  estimate.runBytes =
      static_cast<std::size_t>(scalarBytes * (n * n + rows * n + (transferForm ? surfaceRows * n : 0.0)) +
                               4.0 * n) +
      kBytesPerUnknown * static_cast<std::size_t>(unknowns);
  estimate.memoryBytes = residentMemoryBytes() + estimate.runBytes;
  estimate.availableBytes = availableMemoryBytes();

  // Steps per period as the solver will choose them, with the continuous estimate pi / dx_min of the
  // largest Dirichlet-to-Neumann eigenvalue (the solver measures it by power iteration after the LU).
  const double period = 2.0 * kPi / omegaE;
  long long perPeriod = options.stepsPerPeriod;
  if (perPeriod <= 0) {
    double convectiveRate = 0.0;
    if (atSpeed && hasConvectedFreeSurface(options)) {
      const Eigen::SparseMatrix<double> convection = grid.convectiveOperator(-options.speed, 0.0);
      for (Eigen::Index p = 0; p < convection.rows(); ++p)
        convectiveRate = std::max(convectiveRate, convection.coeff(p, p));
    }
    const double limit = stableTimeStep(kPi / grid.minimumSpacing(), convectiveRate);
    const double fraction = atSpeed ? std::min(options.stabilityFactor, options.forwardSpeedStepFraction)
                                    : options.stabilityFactor;
    perPeriod = std::max(40LL, static_cast<long long>(std::ceil(period / (fraction * limit))));
    const Eigen::VectorXd& beach = grid.beachProfile();
    if (beach.size() > 0)  // the automatic step keeps nu_max dt <= 0.5
      perPeriod =
          std::max(perPeriod, static_cast<long long>(std::ceil(period * beach.maxCoeff() * omegaE / 0.5)));
  }
  estimate.steps = perPeriod * options.periods;

  const bool basicFlow = atSpeed && options.linearisation == FreeSurfaceLinearisation::DoubleBody;
  estimate.assemblySeconds = (n * n + (basicFlow ? 2.0 * nH * nH : 0.0)) / kInfluencePerSecond;
  // Single precision reads half the bytes per solve and factors about twice as fast (the basic flow's LU
  // stays in double).
  const double precisionRate = options.solvePrecision == bem::SolvePrecision::Single ? 2.0 : 1.0;
  estimate.factorSeconds =
      (2.0 / 3.0) * (n * n * n / precisionRate + (basicFlow ? nH * nH * nH : 0.0)) / kLuFlops;
  const double solveFlops = 2.0 * n * n + 2.0 * rows * n;
  if (transferForm) {
    estimate.transferSeconds = 2.0 * n * n * surfaceRows / (precisionRate * kLuFlops);
    estimate.steppingSeconds = (kSetupSolves * solveFlops +
                                static_cast<double>(estimate.steps) * (2.0 * surfaceRows * n + 24.0 * n)) /
                               (precisionRate * kSolveFlops);
  } else {
    estimate.steppingSeconds =
        (static_cast<double>(estimate.steps) + kSetupSolves) * solveFlops / (precisionRate * kSolveFlops);
  }
  estimate.seconds =
      estimate.assemblySeconds + estimate.factorSeconds + estimate.transferSeconds + estimate.steppingSeconds;
  return estimate;
}

std::string describeEstimate(const ResourceEstimate& estimate) {
  std::ostringstream text;
  text << "N = " << estimate.unknowns << " unknowns, about "
       << gigabytes(static_cast<double>(estimate.memoryBytes)) << " of memory at the peak ("
       << gigabytes(static_cast<double>(estimate.runBytes)) << " for the run";
  if (estimate.availableBytes > 0)
    text << ", " << gigabytes(static_cast<double>(estimate.availableBytes)) << " available";
  text << ")";
  text << " and " << std::setprecision(2) << std::fixed << estimate.seconds << " s (assembly "
       << estimate.assemblySeconds << " s, LU " << estimate.factorSeconds << " s, ";
  if (estimate.transferSeconds > 0.0)
    text << "transfer " << estimate.transferSeconds << " s, ";
  text << estimate.steps << " steps " << estimate.steppingSeconds << " s)";
  return text.str();
}

void refuseIfMemoryExceeded(const ResourceEstimate& estimate, const FreeSurfaceGridOptions& grid,
                            Eigen::Index hullPanels) {
  if (estimate.availableBytes == 0 || estimate.runBytes <= estimate.availableBytes)
    return;
  std::ostringstream message;
  message << "seakeeping: the run would need about " << gigabytes(static_cast<double>(estimate.runBytes))
          << " of memory (N = " << estimate.unknowns << " unknowns: " << hullPanels << " hull + "
          << estimate.unknowns - hullPanels << " free-surface panels; the memory grows as N^2) but only "
          << gigabytes(static_cast<double>(estimate.availableBytes))
          << " are available; reduce the free-surface panels with --fs-panels-per-wavelength (now "
          << grid.panelsPerWavelength << "), --fs-domain (now " << grid.domainWavelengths
          << " wave lengths) or --fs-beach (now " << grid.beachWavelengths
          << "), or the hull panels with --panels";
  throw InputError(message.str());
}

}  // namespace helmwave::seakeeping
