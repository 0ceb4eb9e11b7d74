// Radiation curves from one broadband run (issue 16): the floating hemisphere's heave curve at 30
// frequencies over K a 0.2-3 from one pulse run, at about 2100 hull panels (the size of the NEMOH comparison
// of the issue: 30 single-frequency NEMOH solves take about 3 minutes there). Reports panels, set-up, time
// per step, steps, the whole run and the back-substitution GFLOP/s. Not part of the pass/fail suite:
//   build/bin/bench_radiation_curve
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/common/conventions.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

using namespace helmwave;

namespace {

using Clock = std::chrono::steady_clock;

void BM_HemisphereHeaveCurve(benchmark::State& state) {
  mesh::HullMeshOptions meshOptions;
  meshOptions.targetPanels = static_cast<int>(state.range(0));
  const auto hull = mesh::makeBuiltinHull(ParameterSpec::parse("hemisphere:r=1,grading=1"), meshOptions);
  seakeeping::SeakeepingBody body;
  body.wetted = hull.wetted;
  body.length = 2.0;
  // The CLI's curve defaults (radiation --omega-range): domain 2 and beach 1 wave length of MIN, grid
  // started at the hull's waterline row.
  seakeeping::TimeDomainOptions options;
  options.rho = 1000.0;
  options.stepsPerPeriod = 0;
  options.firstSpacingFromHullRow = true;
  options.grid.domainWavelengths = 2.0;
  options.grid.beachWavelengths = 1.0;
  seakeeping::RadiationCurveOptions band;
  band.omegaMin = 0.97 * std::sqrt(0.2 * kGravity);
  band.omegaMax = 1.02 * std::sqrt(3.0 * kGravity);
  band.count = 30;
  seakeeping::RadiationCurveResult result;
  double wallSeconds = 0.0;
  for (auto _ : state) {
    const Clock::time_point start = Clock::now();
    result = seakeeping::runRadiationCurve(body, 2, band, 0.02, options);
    wallSeconds = std::chrono::duration<double>(Clock::now() - start).count();
    benchmark::DoNotOptimize(result.damping);
  }
  const auto& report = result.discretisation;
  const double unknowns = static_cast<double>(report.hullPanels + report.freeSurfacePanels);
  // Per step: the LU back-substitution (2 N^2) and the output rows (free surface + hull: 2 N rows N).
  const double flopsPerStep = 2.0 * unknowns * unknowns + 2.0 * unknowns * unknowns;
  state.counters["hull_panels"] = static_cast<double>(report.hullPanels);
  state.counters["fs_panels"] = static_cast<double>(report.freeSurfacePanels);
  state.counters["setup_s"] = report.setupSeconds;
  state.counters["step_ms"] = 1e3 * report.stepSeconds;
  state.counters["steps"] = report.steps;
  state.counters["run_s"] = wallSeconds;
  state.counters["step_GFLOPs"] = report.stepSeconds > 0.0 ? 1e-9 * flopsPerStep / report.stepSeconds : 0.0;
  std::fprintf(
      stderr,
      "hemisphere heave curve, %zu frequencies %.3f-%.3f rad/s: %ld hull + %ld free-surface panels, "
      "set-up %.1f s, %d steps of %.4f s at %.1f ms (%.1f GFLOP/s), whole run %.1f s, record %.2f s, "
      "%s\n",
      result.omegas.size(), band.omegaMin, band.omegaMax, static_cast<long>(report.hullPanels),
      static_cast<long>(report.freeSurfacePanels), report.setupSeconds, report.steps, report.timeStep,
      1e3 * report.stepSeconds, 1e-9 * flopsPerStep / std::max(report.stepSeconds, 1e-12), wallSeconds,
      result.times.back(), result.settled ? "decayed" : "NOT decayed");
}
BENCHMARK(BM_HemisphereHeaveCurve)
    ->Arg(576)
    ->Arg(2100)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
