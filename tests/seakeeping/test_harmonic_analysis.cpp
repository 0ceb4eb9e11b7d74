// Harmonic least-squares fit and transient detection on synthetic records with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/seakeeping/harmonic_analysis.hpp"

using namespace helmwave;
using namespace helmwave::seakeeping;

namespace {

constexpr double kOmega = 2.0;
constexpr double kPeriod = 2 * kPi / kOmega;
constexpr int kSteps = 50;

struct Record {
  std::vector<double> times;
  std::vector<double> values;
};

/// Samples y(t) at kSteps per period for `periods` periods.
Record sample(int periods, const std::function<double(double)>& y) {
  Record record;
  for (int s = 0; s < periods * kSteps; ++s) {
    record.times.push_back(s * kPeriod / kSteps);
    record.values.push_back(y(record.times.back()));
  }
  return record;
}

/// Error of the window's fit against the steady complex amplitude (relative to its modulus).
double windowError(const Record& record, const SteadyWindow& window, std::complex<double> steady) {
  const HarmonicFit fit = fitHarmonic(record.times, record.values, kOmega, window.begin, window.end);
  return std::abs(fit.complexAmplitude() - steady) / std::abs(steady);
}

/// Steady signal cos(omega t) plus a transient of relative size `size` decaying with e-folding time
/// tauPeriods periods at the same frequency, shifted by 1 rad: the slow start-up of a Rankine radiation
/// record (docs/seakeeping-convergence.md), whose one-period fits change little from period to period.
double slowTransient(double t, double size, double tauPeriods) {
  return std::cos(kOmega * t) + size * std::exp(-t / (tauPeriods * kPeriod)) * std::cos(kOmega * t + 1.0);
}

}  // namespace

// A pure harmonic with offset is recovered to round-off over whole periods.
TEST(HarmonicAnalysis, ExactFit) {
  const double omega = 1.7;
  std::vector<double> t, y;
  for (int s = 0; s < 400; ++s) {
    t.push_back(s * (2 * kPi / omega) / 40);
    y.push_back(0.3 + 1.2 * std::sin(omega * t.back()) - 0.4 * std::cos(omega * t.back()));
  }
  const HarmonicFit fit = fitHarmonic(t, y, omega, 40, 400);
  EXPECT_NEAR(fit.mean, 0.3, 1e-12);
  EXPECT_NEAR(fit.sine, 1.2, 1e-12);
  EXPECT_NEAR(fit.cosine, -0.4, 1e-12);
  EXPECT_NEAR(std::arg(fit.complexAmplitude()), std::atan2(-1.2, -0.4), 1e-12);
}

// A clean harmonic with an offset is steady from the first allowed period: the whole record after skipPeriods
// is used and the fit is exact.
TEST(HarmonicAnalysis, CleanHarmonicUsesWholeRecord) {
  const Record record = sample(14, [](double t) { return 0.2 + std::cos(kOmega * t + 0.3); });
  const SteadyWindow window = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 2, 0.01, 3);
  EXPECT_TRUE(window.settled);
  EXPECT_EQ(window.begin, 2u * kSteps);
  EXPECT_EQ(window.periods, 12);
  EXPECT_NEAR(window.startTime, 2 * kPeriod, 1e-12);
  EXPECT_LT(windowError(record, window, std::polar(1.0, 0.3)), 1e-12);
}

// A fast transient at another frequency (2 exp(-t/T) sin(1.3 omega t)): the window starts once it has died
// out. At period p the transient is 2 e^-p; tolerance 1 % (a half of it for the block fits, a quarter for the
// extrapolated bias) needs p >= about 5, and the fit must then be within 0.25 % (tolerance / 4).
TEST(HarmonicAnalysis, DetectsEndOfFastTransient) {
  const Record record = sample(20, [](double t) {
    return std::cos(kOmega * t) + 2.0 * std::exp(-t / kPeriod) * std::sin(1.3 * kOmega * t);
  });
  const SteadyWindow window = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 1, 0.01, 3);
  EXPECT_TRUE(window.settled);
  EXPECT_GE(window.startTime, 4 * kPeriod);
  EXPECT_LE(window.startTime, 9 * kPeriod);
  EXPECT_LT(windowError(record, window, 1.0), 0.0025);
}

// A slow transient of 4 % with an e-folding time of 4 periods in a 20-period record. Its one-period fits
// change by at most 0.04 (1 - e^-0.25) = 0.9 % per period, so a detector comparing consecutive one-period
// fits at 1 % accepts the window from period 1 on, and that window's fit is 0.64 % off the steady amplitude.
// The extrapolated-transient test must bring the error below tolerance / 2 = 0.5 %.
TEST(HarmonicAnalysis, SlowTransientDoesNotBiasTheFit) {
  const Record record = sample(20, [](double t) { return slowTransient(t, 0.04, 4.0); });
  const SteadyWindow window = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 1, 0.01, 3);
  EXPECT_TRUE(window.settled);
  EXPECT_GE(window.startTime, 3 * kPeriod);
  EXPECT_LT(windowError(record, window, 1.0), 0.0025);
  // A stricter tolerance moves the window later and the error below the new tolerance / 4.
  const SteadyWindow strict = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 1, 0.002, 3);
  EXPECT_TRUE(strict.settled);
  EXPECT_GT(strict.begin, window.begin);
  EXPECT_LT(windowError(record, strict, 1.0), 0.0005);
}

// The same 4 % transient decaying over 8 periods in a 14-period record: even the last 4 periods (the shortest
// window) still hold 0.04 * 8 (e^-1.25 - e^-1.75) / 4 = 0.9 % of it, more than tolerance / 4, so no window is
// steady and the detector must say so (a one-period-change detector reports settled with a 1.7 % error).
// With 40 periods the same transient has died out and the window must be settled and within 0.25 %.
TEST(HarmonicAnalysis, RecordEndingInsideSlowTransientIsNotSettled) {
  const Record shortRecord = sample(14, [](double t) { return slowTransient(t, 0.04, 8.0); });
  const SteadyWindow unsettled =
      detectSteadyWindow(shortRecord.times, {shortRecord.values}, kOmega, kSteps, 2, 0.01, 3);
  EXPECT_FALSE(unsettled.settled);
  EXPECT_EQ(unsettled.periods, 3);
  EXPECT_EQ(unsettled.end, 14u * kSteps);
  const Record longRecord = sample(40, [](double t) { return slowTransient(t, 0.04, 8.0); });
  const SteadyWindow settled =
      detectSteadyWindow(longRecord.times, {longRecord.values}, kOmega, kSteps, 2, 0.01, 3);
  EXPECT_TRUE(settled.settled);
  EXPECT_LT(windowError(longRecord, settled, 1.0), 0.0025);
}

// A growing record never settles: the detector falls back to the last minimumPeriods periods and says so.
TEST(HarmonicAnalysis, GrowingRecordIsNotSettled) {
  const Record record = sample(20, [](double t) { return std::exp(0.1 * t) * std::cos(kOmega * t); });
  const SteadyWindow fallback = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 1, 0.01, 3);
  EXPECT_FALSE(fallback.settled);
  EXPECT_EQ(fallback.periods, 3);
  EXPECT_EQ(fallback.end, 20u * kSteps);
}

// A slowly beating record (a lightly damped free oscillation at 0.8 omega, 5 % of the steady amplitude,
// e-folding time 30 periods) is not steady within 20 periods: two-period block fits swing by more than 1 %.
TEST(HarmonicAnalysis, BeatingRecordIsNotSettled) {
  const Record record = sample(20, [](double t) {
    return std::cos(kOmega * t) + 0.05 * std::exp(-t / (30 * kPeriod)) * std::cos(0.8 * kOmega * t);
  });
  const SteadyWindow window = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 1, 0.01, 3);
  EXPECT_FALSE(window.settled);
}

// Several signals: the window is that of the slowest one (a clean signal alone would start at period 1).
TEST(HarmonicAnalysis, SlowestSignalSetsTheWindow) {
  const Record slow = sample(20, [](double t) { return slowTransient(t, 0.04, 4.0); });
  const Record clean = sample(20, [](double t) { return 3.0 * std::sin(kOmega * t); });
  const SteadyWindow alone = detectSteadyWindow(clean.times, {clean.values}, kOmega, kSteps, 1, 0.01, 3);
  const SteadyWindow both =
      detectSteadyWindow(slow.times, {clean.values, slow.values}, kOmega, kSteps, 1, 0.01, 3);
  EXPECT_EQ(alone.begin, 1u * kSteps);
  EXPECT_TRUE(both.settled);
  EXPECT_GT(both.begin, alone.begin);
  EXPECT_LT(windowError(slow, both, 1.0), 0.0025);
}

// Wrong input is a typed error, not a crash.
TEST(HarmonicAnalysis, RejectsRecordShorterThanMinimum) {
  const Record record = sample(2, [](double t) { return std::cos(kOmega * t); });
  EXPECT_THROW(detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 1, 0.01, 3), InputError);
}

// A force whose quadrature part is a twentieth of its in-phase part (the hemisphere's heave at K a = 3 has
// damping 0.047 against added mass 0.42), with a slow transient of 3 % of the amplitude in the quadrature
// part alone (e-folding 4 periods), 40 periods. Tested against the amplitude, tolerance 1 % starts the window
// at period 6 with the quadrature 1.6 % off its steady value (required: more than 1 %); quadrature-wise, at
// period 15 and 0.23 % off (required: below 0.5 %, the tolerance / 4 of a tenth of the amplitude).
TEST(HarmonicAnalysis, QuadratureWiseTestSettlesASmallDampingPart) {
  const double quadrature = 0.05;
  const Record record = sample(40, [quadrature](double t) {
    return std::cos(kOmega * t) + (quadrature + 0.03 * std::exp(-t / (4.0 * kPeriod))) * std::sin(kOmega * t);
  });
  const auto quadratureError = [&](const SteadyWindow& window) {
    const HarmonicFit fit = fitHarmonic(record.times, record.values, kOmega, window.begin, window.end);
    return std::abs(fit.sine / quadrature - 1.0);
  };
  const SteadyWindow loose = detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 2, 0.01, 3);
  const SteadyWindow strict =
      detectSteadyWindow(record.times, {record.values}, kOmega, kSteps, 2, 0.01, 3, true);
  std::printf("quadrature error: against the amplitude %.4f from period %zu, quadrature-wise %.4f from %zu\n",
              quadratureError(loose), loose.begin / kSteps, quadratureError(strict), strict.begin / kSteps);
  EXPECT_TRUE(loose.settled);
  EXPECT_TRUE(strict.settled);
  EXPECT_GT(strict.begin, loose.begin);
  EXPECT_GT(quadratureError(loose), 0.01) << quadratureError(loose);
  EXPECT_LT(quadratureError(strict), 0.005) << quadratureError(strict);
}
