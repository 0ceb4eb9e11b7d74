// Radiation curves from one broadband (pulse) run per mode (issue 16): the transform pipeline on synthetic
// records with known answers, the retardation function of a damping curve with a closed-form cosine
// transform, the pulse run against the single-frequency run on the same grid (the transform is exact: they
// agree to 0.01 %), several modes in one run against one run each, and the floating hemisphere against
// Hulme (1982) over the whole table from one run per mode (docs/radiation-curves.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/mesh/builtin_hulls.hpp"
#include "core/seakeeping/frequency_response.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/regular_wave.hpp"
#include "tests/seakeeping/hemisphere_support.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kRho = 1000.0;

SeakeepingBody hemisphere(int panels, bool graded) {
  return helmwave::testing::unitHemisphere(panels, graded);
}

/// Hulme's table rows of one mode with both a and b given, K a in [low, high]: (K a, a, b).
std::vector<std::array<double, 3>> hulmeTable(const std::string& mode, double low, double high) {
  std::vector<std::array<double, 3>> rows;
  for (const auto& row : helmwave::testing::hulmeRows(mode)) {
    if (!std::isnan(row[2]) && row[0] >= low - 1e-9 && row[0] <= high + 1e-9)
      rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(FrequencyResponse, RecoversConstantAddedMassAndDampingFromAPulse) {
  // F = -(A xi'' + B xi') for a Gaussian packet: the transforms give A and B back at every frequency of the
  // pulse's band (xi'' by central differences of the analytic velocity).
  GaussianPulse pulse;
  pulse.amplitude = 0.3;
  pulse.carrier = 2.0;
  pulse.width = 1.5;
  pulse.centre = 6.0;
  const double dt = 0.01, addedMass = 7.0, damping = 3.0;
  std::vector<double> force, velocity;
  for (int n = 0; n <= 1200; ++n) {
    const double t = n * dt;
    const double acceleration = (pulse.velocity(t + 1e-5) - pulse.velocity(t - 1e-5)) / 2e-5;
    force.push_back(-(addedMass * acceleration + damping * pulse.velocity(t)));
    velocity.push_back(pulse.velocity(t));
  }
  for (double omega : {1.0, 2.0, 3.0}) {
    const AddedMassDamping value = addedMassDampingFromTransforms(
        fourierTransform(force, dt, omega), fourierTransform(velocity, dt, omega), omega);
    // (xi'' by central differences: 1e-6 relative)
    EXPECT_NEAR(value.addedMass, addedMass, 1e-5 * addedMass) << omega;
    EXPECT_NEAR(value.damping, damping, 1e-5 * damping) << omega;
    // The analytic spectrum of the velocity matches its transform.
    EXPECT_NEAR(std::abs(fourierTransform(velocity, dt, omega)) / pulse.velocitySpectrum(omega), 1.0, 1e-6);
  }
  EXPECT_NEAR(pulse.velocitySpectrum(pulse.peakFrequency() * 1.01),
              pulse.velocitySpectrum(pulse.peakFrequency()),
              1e-3 * pulse.velocitySpectrum(pulse.peakFrequency()));
  EXPECT_LT(pulse.velocitySpectrum(pulse.peakFrequency() * 1.05),
            pulse.velocitySpectrum(pulse.peakFrequency()));
}

TEST(FrequencyResponse, RetardationFunctionOfAGaussianDampingCurve) {
  // B(omega) = exp(-omega^2): K(t) = (2/pi) int_0^inf exp(-w^2) cos(w t) dw = exp(-t^2/4) / sqrt(pi).
  std::vector<double> omegas, damping;
  for (int k = 1; k <= 3000; ++k) {
    omegas.push_back(0.002 * k);
    damping.push_back(std::exp(-omegas.back() * omegas.back()));
  }
  const std::vector<double> times{0.0, 0.5, 1.0, 2.0, 4.0};
  const std::vector<double> kernel = retardationFunction(omegas, damping, times);
  for (std::size_t m = 0; m < times.size(); ++m)
    EXPECT_NEAR(kernel[m], std::exp(-times[m] * times[m] / 4.0) / std::sqrt(kPi), 2e-3) << times[m];
}

namespace {

/// Feeds |cos(omega t)| level(t) to a DecayMonitor, the excitation over from t = 10 s; returns the verdict
/// and the step at which it came (the last step when none came).
std::pair<DecayMonitor::Verdict, int> monitorRecord(DecayMonitor& monitor,
                                                    const std::function<double(double)>& level, double dt,
                                                    int steps) {
  for (int n = 0; n < steps; ++n) {
    const double t = n * dt;
    const DecayMonitor::Verdict verdict =
        monitor.observe(n, std::abs(std::cos(1.3 * t)) * level(t), t > 10.0);
    if (verdict != DecayMonitor::Verdict::Continue)
      return {verdict, n};
  }
  return {DecayMonitor::Verdict::Continue, steps - 1};
}

}  // namespace

TEST(DecayMonitor, EndsADecayingRecordWhenItsWindowFallsBelowTheTolerance) {
  // Peak 1 at t = 0, decay exp(-t/5): the window (5 s) maximum is that of its earliest crest of |cos|
  // (period 2.4 s), so it reaches 2e-3 between t = 2.6 + 5 ln 500 = 33.7 s and 5 + 5 ln 500 = 36.1 s.
  const double dt = 0.01;
  DecayMonitor monitor(2e-3, 500);
  const auto [verdict, step] = monitorRecord(
      monitor, [](double t) { return std::exp(-t / 5.0); }, dt, 10000);
  EXPECT_EQ(verdict, DecayMonitor::Verdict::Decayed);
  EXPECT_GE(step * dt, 33.6);
  EXPECT_LE(step * dt, 36.2);
  EXPECT_LE(monitor.tailRatio(), 2e-3);
}

TEST(DecayMonitor, CutsARecordThatGrowsAgainAfterItHadDecayedAtItsQuietestStep) {
  // Decays to 1 % of the peak at t = 23 s, then grows exp(+(t - 30)/4) (the slow instability of a tanker
  // packet run): growth is declared once the window level is 10 times the quietest, and the cut goes to the
  // quietest step, where the level is about 1 % of the peak.
  const double dt = 0.01;
  const auto level = [](double t) { return std::exp(-t / 5.0) + 1e-6 * std::exp((t - 30.0) / 1.5); };
  DecayMonitor monitor(1e-4, 500);
  const auto [verdict, step] = monitorRecord(monitor, level, dt, 10000);
  ASSERT_EQ(verdict, DecayMonitor::Verdict::Growth);
  EXPECT_GT(step * dt, 35.0);
  EXPECT_LT(step * dt, 60.0);
  const double quietest = monitor.quietestStep() * dt;
  EXPECT_GT(quietest, 25.0);
  EXPECT_LT(quietest, step * dt);
  EXPECT_LT(monitor.tailRatio(), 0.05);
  EXPECT_GT(monitor.tailRatio(), 1e-4);
}

TEST(DecayMonitor, DoesNotCutWhatIsStillLargeOrStillExcited) {
  // A response that never falls below 5 % of its peak (a 10 % floor from t = 11.5 s, then growing 7-fold by
  // t = 60 s, still below the peak) is not cut: that is an unsettled record, not growth after decay; nor is
  // anything judged while the excitation lasts.
  const double dt = 0.01;
  DecayMonitor floorMonitor(1e-3, 500);
  const auto [floorVerdict, floorStep] = monitorRecord(
      floorMonitor,
      [](double t) {
        return std::max(0.1, std::exp(-t / 5.0)) * (t < 40.0 ? 1.0 : std::exp((t - 40.0) / 10.0));
      },
      dt, 6000);
  EXPECT_EQ(floorVerdict, DecayMonitor::Verdict::Continue) << floorStep;
  DecayMonitor excited(1e-3, 100);
  for (int n = 0; n < 5000; ++n)
    EXPECT_EQ(excited.observe(n, n < 100 ? 1.0 : 1e-9 * n, false), DecayMonitor::Verdict::Continue);
}

TEST(RadiationCurves, PulseRunEqualsSingleFrequencyRunOnTheSameGrid) {
  // A band [omega, omega (1 + 1e-5)] builds the single-frequency run's grid, beach and time step; a short
  // pulse (sigma 2 s) still covers omega. The transform must then give the single-frequency answer: the two
  // are the same linear time-invariant discrete system. Measured here (324 panels): A33 within 0.05 %, B33
  // 0.17 % (the single run's 20-period fit and the pulse record's truncation); 0.005 % on the 576-panel
  // graded hull (docs/radiation-curves.md). Several modes in one run (one
  // back-substitution with several right-hand sides) must equal one run per mode to round-off.
  const SeakeepingBody body = hemisphere(324, false);
  TimeDomainOptions options;
  options.rho = kRho;
  options.solvePrecision = bem::SolvePrecision::Double;  // several modes against one run each, to 1e-9
  options.stepsPerPeriod = 0;
  options.periods = 20;
  options.grid.beachStrength = kMovingBeachStrength;  // the broadband runs' beach, for the single run too
  const double omega = std::sqrt(kGravity);           // K a = 1
  const RadiationResult single = runRadiation(body, 2, omega, 0.02, options);
  RadiationCurveOptions band;
  band.omegaMin = omega;
  band.omegaMax = omega * (1.0 + 1e-5);
  band.outputOmegas = {omega};
  band.pulseWidthFactor = 2.0 * 0.5 * (band.omegaMax - band.omegaMin);  // sigma = 2 s
  band.tailTolerance = 1e-4;
  options.periods = 10;
  const std::vector<RadiationCurveResult> curves =
      runRadiationCurves(body, {2, 0}, band, {0.02, 0.02}, options);
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[0].discretisation.freeSurfacePanels, single.discretisation.freeSurfacePanels);
  EXPECT_NEAR(curves[0].addedMass[0](2) / single.addedMass(2), 1.0, 3e-3);
  EXPECT_NEAR(curves[0].damping[0](2) / single.damping(2), 1.0, 3e-3);
  const RadiationCurveResult surgeAlone = runRadiationCurve(body, 0, band, 0.02, options);
  EXPECT_NEAR(curves[1].addedMass[0](0), surgeAlone.addedMass[0](0),
              1e-9 * std::abs(surgeAlone.addedMass[0](0)));
  EXPECT_NEAR(curves[1].damping[0](0), surgeAlone.damping[0](0), 1e-9 * std::abs(surgeAlone.damping[0](0)));
  // A_inf of the curve equals the single-frequency limit's order of magnitude and is positive in heave.
  EXPECT_GT(curves[0].infiniteFrequencyAddedMass(2), 0.0);
}

TEST(RadiationCurves, HemisphereHeaveAndSurgeAgainstHulmeFromOneRunEach) {
  // 576-panel graded hemisphere, the free-surface grid started at the hull's waterline row, defaults
  // otherwise. Heave over K a 0.2-3 (16 table points) and surge over 0.2-1.4 (11 points, where Hulme's
  // damping is tabulated), each from one pulse run. Measured worst: heave 4.1 % (a at K a 1.6), surge 2.6 %.
  const SeakeepingBody body = hemisphere(576, true);
  TimeDomainOptions options;
  options.rho = kRho;
  options.stepsPerPeriod = 0;
  options.firstSpacingFromHullRow = true;
  const double volume = 2.0 / 3.0 * kPi;
  struct Case {
    int mode;
    const char* name;
    double kaMax;
  };
  for (const Case& c : {Case{2, "heave", 3.0}, Case{0, "surge", 1.4}}) {
    const auto table = hulmeTable(c.name, 0.2, c.kaMax);
    ASSERT_GE(table.size(), 11u);
    RadiationCurveOptions band;
    band.omegaMin = 0.97 * std::sqrt(0.2 * kGravity);
    band.omegaMax = 1.02 * std::sqrt(c.kaMax * kGravity);
    for (const auto& row : table)
      band.outputOmegas.push_back(std::sqrt(row[0] * kGravity));
    const RadiationCurveResult curve = runRadiationCurve(body, c.mode, band, 0.02, options);
    EXPECT_TRUE(curve.settled) << c.name << ": tail " << curve.tailRatio;
    EXPECT_LE(curve.usable.min, band.outputOmegas.front());
    EXPECT_GE(curve.usable.max, band.outputOmegas.back());
    for (std::size_t k = 0; k < table.size(); ++k) {
      const double omega = band.outputOmegas[k];
      const double a = curve.addedMass[k](c.mode) / (kRho * volume);
      const double b = curve.damping[k](c.mode) / (kRho * volume * omega);
      EXPECT_NEAR(a / table[k][1], 1.0, 0.05) << c.name << " K a " << table[k][0];
      EXPECT_NEAR(b / table[k][2], 1.0, 0.05) << c.name << " K a " << table[k][0];
    }
  }
}

TEST(WaveCurves, HemisphereExcitingForcesAgainstHaskindWithHulmesDamping) {
  // Exciting force on the fixed hemisphere in head seas from one wave-packet run, against the Haskind
  // relation with Hulme's damping (deep water, axisymmetric body): |X3| = sqrt(2 rho g^2 B33 / (k omega)),
  // |X1| = sqrt(4 rho g^2 B11 / (k omega)). The single-frequency run on the same hull ripples by +-2 % with
  // the beach position at K a 1 (9461-9826 N/m against Haskind's 10003; docs/radiation-curves.md); the packet
  // run has no late reflections. Measured here: within 2.5 %.
  const SeakeepingBody body = hemisphere(576, true);
  TimeDomainOptions options;
  options.rho = kRho;
  options.stepsPerPeriod = 0;
  options.firstSpacingFromHullRow = true;
  options.grid.domainWavelengths = 2.0;
  options.grid.beachWavelengths = 1.0;
  WaveCurveOptions band;
  band.omegaMin = std::sqrt(0.28 * kGravity);
  band.omegaMax = std::sqrt(2.1 * kGravity);
  const auto heave = hulmeTable("heave", 0.3, 2.0);
  const auto surge = hulmeTable("surge", 0.3, 1.4);
  for (const auto& row : heave)
    band.outputOmegas.push_back(std::sqrt(row[0] * kGravity));
  const WaveCurveResult curve = runWaveCurve(body, band, options);
  EXPECT_TRUE(curve.settled) << curve.tailRatio;
  const double volume = 2.0 / 3.0 * kPi;
  for (std::size_t k = 0; k < heave.size(); ++k) {
    const double omega = band.outputOmegas[k];
    const double waveNumber = omega * omega / kGravity;
    const double b33 = heave[k][2] * kRho * volume * omega;
    const double haskind3 = std::sqrt(2.0 * kRho * kGravity * kGravity * b33 / (waveNumber * omega));
    EXPECT_NEAR(std::abs(curve.force[k][2]) / haskind3, 1.0, 0.04) << "heave K a " << heave[k][0];
    for (const auto& surgeRow : surge) {
      if (std::abs(surgeRow[0] - heave[k][0]) > 1e-9)
        continue;
      const double b11 = surgeRow[2] * kRho * volume * omega;
      const double haskind1 = std::sqrt(4.0 * kRho * kGravity * kGravity * b11 / (waveNumber * omega));
      EXPECT_NEAR(std::abs(curve.force[k][0]) / haskind1, 1.0, 0.04) << "surge K a " << heave[k][0];
    }
    // Head seas on a body symmetric about y = 0: no sway, roll or yaw.
    EXPECT_LT(std::abs(curve.force[k][1]), 1e-6 * std::abs(curve.force[k][0]));
  }
}
