// Seakeeping speed (issue 5 acceptance): S-175 with about 1500 hull and 4000 free-surface panels must run at
// least 20 time steps per second on the 2-core machine after a one-time set-up under 60 s; report set-up
// time, time per step and memory.
//
// Case: S-175 (built-in hull, 1584 panels), Fn 0.275, head seas, lambda / L = 1, body fixed. The free-surface
// grid is the one the time-domain solver builds for that case (radiated wave length of the encounter
// frequency, ring 0 from the hull mesh's waterline) with the options kGridOptions below.
//
// Benchmarks (run in this order):
//  - BM_RunWaveFixedBody: the REAL time loop, one full seakeeping::runWave (set-up + all steps + analysis);
//    reports the solver's own DiscretisationReport (setupSeconds, stepSeconds).
//  - BM_SeakeepingSetup: the set-up split into grid, parallel influence-matrix assembly and LU
//    (RankineProblem timings), with the LU rate (2/3 N^3 flops).
//  - BM_RankineTransferSolve: one step's solve in the transfer form (free-surface rows times A^-1 and 12
//    functional rows applied to the right-hand side), with the transfer time;
//  - BM_RankineSolve: one back-substitution + output product (2 N^2 + 2 rows N flops, N^2 + rows N doubles
//    read: memory bound).
//  - BM_SeakeepingTimeStep: one solve + the free-surface update (what one step of the time loop does besides
//    the hull boundary condition and the forces).
//  - BM_MultiRhsStep: the step's product for k runs sharing one set-up
//  (RankineProblem::solveFreeSurfaceMany),
//    time per run and step and GFLOP/s, k = 1..13, double and single precision.
// Memory: matrix bytes (RankineProblem::memoryBytes) and the process peak resident set (getrusage).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/common/conventions.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/rankine_problem.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/dispersion.hpp"
#include "core/waves/regular_wave.hpp"

using namespace helmwave;

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kFroude = 0.275;
constexpr double kWaveLengthOverLength = 1.0;
constexpr double kMegabyte = 1e6;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Peak resident set size of this process so far [bytes] (Linux reports ru_maxrss in kB).
double peakResidentBytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1024.0 * static_cast<double>(usage.ru_maxrss);
}

/// Free-surface grid options giving about 4000 panels for this case: the domain reaches one ship length
/// outside the waterline (one radiated wave length, 61 m, is less), radial panels up to lambda_e / 8.3
/// (1584 + 4032 panels with the grid of this commit).
seakeeping::FreeSurfaceGridOptions gridOptions() {
  seakeeping::FreeSurfaceGridOptions grid;
  grid.domainWavelengths = 1.0;
  grid.minimumDomainLengths = 1.0;
  grid.panelsPerWavelength = 8.3;
  grid.growthRatio = 1.12;
  return grid;
}

/// S-175, 1584 panels (targetPanels 1500).
const mesh::BuiltinHull& s175() {
  static const mesh::BuiltinHull hull = [] {
    mesh::HullMeshOptions options;
    options.targetPanels = 1500;
    return mesh::makeBuiltinHull(ParameterSpec::parse("s175"), options);
  }();
  return hull;
}

/// The incident wave of the case (lambda = L, head seas, at the forward speed of Fn 0.275).
waves::RegularWaveParameters incidentWave(double length) {
  waves::RegularWaveParameters wave;
  wave.amplitude = 1.0;
  wave.omega = waves::frequencyFromWaveLength(kWaveLengthOverLength * length);
  wave.heading = kPi;
  wave.speed = kFroude * std::sqrt(kGravity * length);
  return wave;
}

/// Counters every benchmark reports.
void addSizeCounters(benchmark::State& state, Eigen::Index hullPanels, Eigen::Index surfacePanels,
                     std::size_t matrixBytes) {
  state.counters["hull_panels"] = static_cast<double>(hullPanels);
  state.counters["fs_panels"] = static_cast<double>(surfacePanels);
  state.counters["matrix_MB"] = static_cast<double>(matrixBytes) / kMegabyte;
  state.counters["peak_rss_MB"] = peakResidentBytes() / kMegabyte;
}

// The real time loop: seakeeping::runWave with the body fixed (diffraction), 5 encounter periods (2 of
// ramp, 3 fitted), time step chosen by the solver from its stability limit (stepsPerPeriod 0).
void BM_RunWaveFixedBody(benchmark::State& state) {
  const mesh::BuiltinHull& hull = s175();
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = hull.length;
  // ShipX/VERES S-175 input (shared/reference/s175): KG 9.55 m (ZG 0.05 m above the waterline), radii of
  // gyration 8.331, 42, 42 m. With the body fixed only the reference point of the force moments matters.
  body.reference = seakeeping::floatingCentreOfGravity(hull.wetted.mesh, 9.55, hull.draft);
  const double rho = kSeaWaterDensity;
  body.mass = seakeeping::rigidBodyMass(rho * seakeeping::computeHydrostatics(hull.wetted.mesh).volume,
                                        Eigen::Vector3d(8.331, 42.0, 42.0));
  body.restoring = seakeeping::hydrostaticRestoring(hull.wetted.mesh, rho, body.reference, body.reference);
  const waves::RegularWaveParameters wave = incidentWave(hull.length);
  seakeeping::TimeDomainOptions options;
  options.rho = rho;
  options.speed = wave.speed;
  options.grid = gridOptions();
  options.stepsPerPeriod = 0;
  options.periods = 5;
  options.minimumFitPeriods = 3;
  seakeeping::WaveResult result;
  double wallSeconds = 0.0;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    result = seakeeping::runWave(body, wave, seakeeping::MotionModes{}, options);
    wallSeconds = secondsSince(start);
    benchmark::DoNotOptimize(result.force);
  }
  const seakeeping::DiscretisationReport& report = result.discretisation;
  addSizeCounters(state, report.hullPanels, report.freeSurfacePanels, report.matrixBytes);
  state.counters["setup_s"] = report.setupSeconds;
  state.counters["step_ms"] = 1e3 * report.stepSeconds;
  state.counters["steps_per_s"] = report.stepSeconds > 0.0 ? 1.0 / report.stepSeconds : 0.0;
  state.counters["steps"] = report.steps;
  state.counters["dt_s"] = report.timeStep;
  state.counters["run_s"] = wallSeconds;
  std::fprintf(
      stderr,
      "runWave S-175 Fn %.3f head seas lambda/L %.1f fixed body (omega_e %.4f rad/s, %s): %ld hull + %ld "
      "free-surface panels, %.0f MB of matrices, set-up %.2f s, %d steps of dt %.4f s at %.2f ms "
      "per step (%.1f steps/s), whole run %.2f s, peak RSS %.0f MB\n",
      kFroude, kWaveLengthOverLength, result.omegaE, report.linearisation.c_str(),
      static_cast<long>(report.hullPanels), static_cast<long>(report.freeSurfacePanels),
      static_cast<double>(report.matrixBytes) / kMegabyte, report.setupSeconds, report.steps, report.timeStep,
      1e3 * report.stepSeconds, report.stepSeconds > 0.0 ? 1.0 / report.stepSeconds : 0.0, wallSeconds,
      peakResidentBytes() / kMegabyte);
}
BENCHMARK(BM_RunWaveFixedBody)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

/// The factored problem of the case, built once and shared by the component benchmarks.
struct S175Problem {
  std::unique_ptr<seakeeping::FreeSurfaceGrid> grid;
  std::unique_ptr<seakeeping::RankineProblem> problem;
  Eigen::SparseMatrix<double> convective;
  double gridSeconds = 0.0;
  double problemSeconds = 0.0;
};

const S175Problem& problem() {
  static const std::unique_ptr<S175Problem> instance = [] {
    auto p = std::make_unique<S175Problem>();
    const mesh::BuiltinHull& hull = s175();
    const waves::RegularWave wave(incidentWave(hull.length));
    const double omegaE = wave.encounterFrequency();
    const double radiatedWaveLength = 2.0 * kPi * kGravity / (omegaE * omegaE);
    const Clock::time_point start = Clock::now();
    p->grid = std::make_unique<seakeeping::FreeSurfaceGrid>(
        seakeeping::meshWaterline(hull.wetted.mesh), radiatedWaveLength, radiatedWaveLength, gridOptions());
    p->convective = p->grid->convectiveOperator(-wave.parameters().speed, 0.0);
    p->gridSeconds = secondsSince(start);
    const Clock::time_point problemStart = Clock::now();
    p->problem = std::make_unique<seakeeping::RankineProblem>(hull.wetted.mesh, p->grid->mesh(), true);
    p->problemSeconds = secondsSince(problemStart);
    return p;
  }();
  return *instance;
}

/// Floating-point operations of one RankineProblem::solve: 2 N^2 (forward + back substitution) + 2 rows N
/// (output product).
double solveFlops(const seakeeping::RankineProblem& rankine) {
  const double n = static_cast<double>(rankine.unknownCount());
  return 2.0 * n * n + 2.0 * static_cast<double>(rankine.outputRows()) * n;
}

/// Bytes of matrix data one solve reads: the N x N factors and the rows x N output matrix.
double solveBytes(const seakeeping::RankineProblem& rankine) {
  const double n = static_cast<double>(rankine.unknownCount());
  return sizeof(double) * (n * n + static_cast<double>(rankine.outputRows()) * n);
}

void BM_SeakeepingSetup(benchmark::State& state) {
  const S175Problem& p = problem();
  for (auto _ : state)
    benchmark::DoNotOptimize(p.problemSeconds);
  const seakeeping::RankineProblem& rankine = *p.problem;
  const double n = static_cast<double>(rankine.unknownCount());
  addSizeCounters(state, rankine.hullCount(), rankine.freeSurfaceCount(), rankine.memoryBytes());
  state.counters["grid_s"] = p.gridSeconds;
  state.counters["assembly_s"] = rankine.assemblySeconds();
  state.counters["lu_s"] = rankine.factorSeconds();
  state.counters["setup_s"] = p.gridSeconds + p.problemSeconds;
  state.counters["lu_GFLOP_per_s"] = 2.0 / 3.0 * n * n * n / rankine.factorSeconds() / 1e9;
  std::fprintf(
      stderr,
      "set-up: grid + convective operator %.3f s, assembly %.2f s, LU %.2f s (%.1f GFLOP/s, N = %.0f, "
      "rcond %.2e), total %.2f s; matrices %.0f MB, peak RSS %.0f MB\n",
      p.gridSeconds, rankine.assemblySeconds(), rankine.factorSeconds(),
      2.0 / 3.0 * n * n * n / rankine.factorSeconds() / 1e9, n, rankine.reciprocalCondition(),
      p.gridSeconds + p.problemSeconds, static_cast<double>(rankine.memoryBytes()) / kMegabyte,
      peakResidentBytes() / kMegabyte);
}
BENCHMARK(BM_SeakeepingSetup)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_RankineSolve(benchmark::State& state) {
  const S175Problem& p = problem();
  const seakeeping::RankineProblem& rankine = *p.problem;
  const Eigen::VectorXd hullNormalVelocity = Eigen::VectorXd::Random(rankine.hullCount());
  const Eigen::VectorXd surfacePotential = Eigen::VectorXd::Random(rankine.freeSurfaceCount());
  seakeeping::RankineSolution solution;
  for (auto _ : state) {
    rankine.solve(hullNormalVelocity, surfacePotential, solution);
    benchmark::DoNotOptimize(solution.freeSurfaceVerticalVelocity.data());
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["solves_per_s"] = benchmark::Counter(iterations, benchmark::Counter::kIsRate);
  state.counters["GFLOP_per_s"] =
      benchmark::Counter(iterations * solveFlops(rankine) / 1e9, benchmark::Counter::kIsRate);
  state.counters["GB_per_s"] =
      benchmark::Counter(iterations * solveBytes(rankine) / 1e9, benchmark::Counter::kIsRate);
  state.counters["rows"] = static_cast<double>(rankine.outputRows());
  state.counters["N"] = static_cast<double>(rankine.unknownCount());
}
// Real time: the BLAS threads' work counts, not just the main thread's CPU time.
BENCHMARK(BM_RankineSolve)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_SeakeepingTimeStep(benchmark::State& state) {
  const S175Problem& p = problem();
  const seakeeping::RankineProblem& rankine = *p.problem;
  const Eigen::VectorXd hullNormalVelocity = Eigen::VectorXd::Random(rankine.hullCount());
  Eigen::VectorXd potential = Eigen::VectorXd::Random(rankine.freeSurfaceCount()) * 1e-3;
  Eigen::VectorXd elevation = Eigen::VectorXd::Zero(rankine.freeSurfaceCount());
  seakeeping::RankineSolution solution;
  const double dt = 0.01;
  for (auto _ : state) {
    rankine.solve(hullNormalVelocity, potential, solution);
    elevation += dt * (solution.freeSurfaceVerticalVelocity - p.convective * elevation);
    potential += dt * (-kGravity * elevation - p.convective * potential);
    benchmark::DoNotOptimize(potential.data());
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = benchmark::Counter(iterations, benchmark::Counter::kIsRate);
  state.counters["GFLOP_per_s"] =
      benchmark::Counter(iterations * solveFlops(rankine) / 1e9, benchmark::Counter::kIsRate);
  addSizeCounters(state, rankine.hullCount(), rankine.freeSurfaceCount(), rankine.memoryBytes());
}
BENCHMARK(BM_SeakeepingTimeStep)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

/// The same problem in the transfer form (RankineProblem::useTransferForm), built once on first use, with the
/// transfer time.
struct TransferProblem {
  std::unique_ptr<seakeeping::RankineProblem> problem;
  double transferSeconds = 0.0;
};

const TransferProblem& transferProblem() {
  static const std::unique_ptr<TransferProblem> instance = [] {
    auto t = std::make_unique<TransferProblem>();
    const S175Problem& p = problem();
    t->problem = std::make_unique<seakeeping::RankineProblem>(s175().wetted.mesh, p.grid->mesh(), true);
    const Clock::time_point start = Clock::now();
    t->problem->useTransferForm();
    t->transferSeconds = secondsSince(start);
    return t;
  }();
  return *instance;
}

// One step's solve in the transfer form (the default of the wave runs): d phi/dz on the free surface and 12
// functional rows from the right-hand side, 2 (F + 12) N flops and F N matrix entries read; no
// back-substitution.
void BM_RankineTransferSolve(benchmark::State& state) {
  const TransferProblem& t = transferProblem();
  const seakeeping::RankineProblem& rankine = *t.problem;
  const Eigen::VectorXd hullNormalVelocity = Eigen::VectorXd::Random(rankine.hullCount());
  const Eigen::VectorXd surfacePotential = Eigen::VectorXd::Random(rankine.freeSurfaceCount());
  const Eigen::MatrixXd functionalRows = Eigen::MatrixXd::Random(12, rankine.unknownCount());
  seakeeping::RankineSolution solution;
  Eigen::VectorXd functionals;
  for (auto _ : state) {
    rankine.solveFreeSurface(hullNormalVelocity, surfacePotential, functionalRows, solution, functionals);
    benchmark::DoNotOptimize(solution.freeSurfaceVerticalVelocity.data());
  }
  const double iterations = static_cast<double>(state.iterations());
  const double n = static_cast<double>(rankine.unknownCount());
  const double rows = static_cast<double>(rankine.freeSurfaceCount()) + 12.0;
  state.counters["solves_per_s"] = benchmark::Counter(iterations, benchmark::Counter::kIsRate);
  state.counters["GFLOP_per_s"] =
      benchmark::Counter(iterations * 2.0 * rows * n / 1e9, benchmark::Counter::kIsRate);
  state.counters["transfer_s"] = t.transferSeconds;
  state.counters["N"] = n;
}
BENCHMARK(BM_RankineTransferSolve)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

/// The transfer-form problem in single precision (the storage of the wave runs' default), built on first use.
const seakeeping::RankineProblem& singleTransferProblem() {
  static const std::unique_ptr<seakeeping::RankineProblem> instance = [] {
    auto rankine = std::make_unique<seakeeping::RankineProblem>(s175().wetted.mesh, problem().grid->mesh(),
                                                                std::vector<Eigen::MatrixX3d>{}, nullptr,
                                                                bem::SolvePrecision::Single);
    rankine->useTransferForm();
    return rankine;
  }();
  return *instance;
}

// The multi-right-hand-side step of runs that share a set-up (seakeeping::runWaves, the drift tables at zero
// speed): RankineProblem::solveFreeSurfaceMany for k runs (argument 0), in double (argument 1 = 0) or single
// (1) precision. Reports the time per run and step (the call's time / k) and the GFLOP/s of the product,
// 2 (F F + 12 N) k flops. One gemv per run below kManyColumnsForGemm columns, one gemm from there on.
void BM_MultiRhsStep(benchmark::State& state) {
  const auto k = static_cast<Eigen::Index>(state.range(0));
  const seakeeping::RankineProblem& rankine =
      state.range(1) == 0 ? *transferProblem().problem : singleTransferProblem();
  const Eigen::Index nH = rankine.hullCount(), nF = rankine.freeSurfaceCount(), n = nH + nF;
  const Eigen::MatrixXd rightHandSides = Eigen::MatrixXd::Random(n, k);
  const Eigen::MatrixXd products = Eigen::MatrixXd::Random(nF, k);
  const Eigen::MatrixXd functionalRows = Eigen::MatrixXd::Random(12, n);
  Eigen::MatrixXd vertical, functionals;
  for (auto _ : state) {
    rankine.solveFreeSurfaceMany(rightHandSides, products, functionalRows, vertical, functionals);
    benchmark::DoNotOptimize(vertical.data());
  }
  const double iterations = static_cast<double>(state.iterations());
  const double flops = 2.0 *
                       (static_cast<double>(nF) * static_cast<double>(nF) + 12.0 * static_cast<double>(n)) *
                       static_cast<double>(k);
  state.counters["runs"] = static_cast<double>(k);
  state.counters["ms_per_run_step"] = benchmark::Counter(
      iterations * static_cast<double>(k) / 1e3, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["GFLOP_per_s"] = benchmark::Counter(iterations * flops / 1e9, benchmark::Counter::kIsRate);
  state.counters["single"] = static_cast<double>(state.range(1));
  state.counters["N"] = static_cast<double>(n);
}
BENCHMARK(BM_MultiRhsStep)
    ->ArgsProduct({{1, 2, 3, 4, 7, 13}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
