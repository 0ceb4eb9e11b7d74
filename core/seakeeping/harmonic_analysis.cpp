#include "core/seakeeping/harmonic_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::seakeeping {

HarmonicFit fitHarmonic(const std::vector<double>& times, const std::vector<double>& values, double omega,
                        std::size_t begin, std::size_t end) {
  if (end <= begin + 3 || end > times.size() || times.size() != values.size()) {
    throw InputError("harmonic fit: needs at least 4 samples inside the record");
  }
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rightHandSide = Eigen::Vector3d::Zero();
  for (std::size_t s = begin; s < end; ++s) {
    const Eigen::Vector3d basis(1.0, std::sin(omega * times[s]), std::cos(omega * times[s]));
    normal += basis * basis.transpose();
    rightHandSide += basis * values[s];
  }
  const Eigen::Vector3d coefficients = normal.ldlt().solve(rightHandSide);
  return HarmonicFit{coefficients(0), coefficients(1), coefficients(2)};
}

HarmonicFit fitHarmonicWithTrend(const std::vector<double>& times, const std::vector<double>& values,
                                 double omega, std::size_t begin, std::size_t end) {
  if (end <= begin + 4 || end > times.size() || times.size() != values.size()) {
    throw InputError("harmonic fit: needs at least 5 samples inside the record");
  }
  const double origin = times[begin];
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rightHandSide = Eigen::Vector4d::Zero();
  for (std::size_t s = begin; s < end; ++s) {
    const Eigen::Vector4d basis(1.0, times[s] - origin, std::sin(omega * times[s]),
                                std::cos(omega * times[s]));
    normal += basis * basis.transpose();
    rightHandSide += basis * values[s];
  }
  const Eigen::Vector4d coefficients = normal.ldlt().solve(rightHandSide);
  return HarmonicFit{coefficients(0), coefficients(2), coefficients(3)};
}

namespace {
/// One-period fits of a record (complex amplitudes, conventions.hpp time factor), periods 0..count-1.
std::vector<std::complex<double>> onePeriodFits(const std::vector<double>& times,
                                                const std::vector<double>& values, double omega,
                                                std::size_t steps, int count) {
  std::vector<std::complex<double>> fits;
  fits.reserve(static_cast<std::size_t>(count));
  for (int p = 0; p < count; ++p) {
    const std::size_t begin = static_cast<std::size_t>(p) * steps;
    fits.push_back(fitHarmonic(times, values, omega, begin, begin + steps).complexAmplitude());
  }
  return fits;
}

/// Least-squares fit of f_j ~ F + C r^j (j = 0..n-1) with r on a grid in [0, kLargestDecayRatio]; returns the
/// limit F of the best-fitting r.
constexpr double kLargestDecayRatio = 0.95;
/// Smallest scale of one quadrature in the tests of detectSteadyWindow, as a fraction of the amplitude [-].
constexpr double kSmallestQuadratureFraction = 0.1;
constexpr int kDecayRatioSteps = 95;

std::complex<double> decayingTransientLimit(const std::complex<double>* fits, int count) {
  double bestResidual = std::numeric_limits<double>::infinity();
  std::complex<double> bestLimit = fits[0];
  for (int g = 0; g <= kDecayRatioSteps; ++g) {
    const double ratio = kLargestDecayRatio * g / kDecayRatioSteps;
    // Normal equations of the two real basis functions 1 and r^j (applied to real and imaginary parts alike).
    double sumBasis = 0.0, sumBasisSquared = 0.0;
    std::complex<double> sumFits = 0.0, sumBasisFits = 0.0;
    double power = 1.0;
    for (int j = 0; j < count; ++j) {
      sumBasis += power;
      sumBasisSquared += power * power;
      sumFits += fits[j];
      sumBasisFits += power * fits[j];
      power *= ratio;
    }
    const double samples = static_cast<double>(count);
    const double determinant = samples * sumBasisSquared - sumBasis * sumBasis;
    if (!(determinant > 1e-12 * samples * sumBasisSquared))
      continue;
    const std::complex<double> limit = (sumBasisSquared * sumFits - sumBasis * sumBasisFits) / determinant;
    const std::complex<double> transient = (samples * sumBasisFits - sumBasis * sumFits) / determinant;
    double residual = 0.0;
    power = 1.0;
    for (int j = 0; j < count; ++j) {
      residual += std::norm(fits[j] - limit - transient * power);
      power *= ratio;
    }
    if (residual < bestResidual) {
      bestResidual = residual;
      bestLimit = limit;
    }
  }
  return bestLimit;
}

}  // namespace

SteadyWindow detectSteadyWindow(const std::vector<double>& times,
                                const std::vector<std::vector<double>>& signals, double omega,
                                int stepsPerPeriod, int skipPeriods, double tolerance, int minimumPeriods,
                                bool quadratureWise) {
  if (stepsPerPeriod < 4 || minimumPeriods < 1 || !(tolerance > 0.0)) {
    throw InputError(
        "harmonic analysis: needs at least 4 steps per period, a positive minimum number of "
        "periods and a positive tolerance");
  }
  const std::size_t steps = static_cast<std::size_t>(stepsPerPeriod);
  const int totalPeriods = static_cast<int>(times.size() / steps);
  if (totalPeriods < minimumPeriods) {
    throw InputError("harmonic analysis: the record is shorter than the minimum number of periods to fit");
  }
  // One-period fits of each signal; over whole periods of equally spaced samples the fit over several
  // periods is exactly the mean of their one-period fits, so every block and window fit below is a mean.
  std::vector<std::vector<std::complex<double>>> fits;
  std::vector<double> floorScale;
  for (const auto& signal : signals) {
    fits.push_back(onePeriodFits(times, signal, omega, steps, totalPeriods));
    double largest = 0.0;
    for (int p = totalPeriods / 2; p < totalPeriods; ++p)
      largest = std::max(largest, std::abs(fits.back()[static_cast<std::size_t>(p)]));
    floorScale.push_back(1e-3 * largest);
  }
  // Does the window [p, totalPeriods) pass for every signal?
  const auto passes = [&](int p) {
    const int length = totalPeriods - p;
    for (std::size_t s = 0; s < fits.size(); ++s) {
      const std::complex<double>* window = fits[s].data() + p;
      std::complex<double> windowFit = 0.0;
      for (int j = 0; j < length; ++j)
        windowFit += window[j];
      windowFit /= static_cast<double>(length);
      const double scale = std::max(std::abs(windowFit), floorScale[s]);
      if (!(scale > 0.0))
        continue;  // an identically zero signal is steady
      // quadratureWise: each quadrature (the cosine and the sine part of the fit) is tested against its own
      // size, down to kSmallestQuadratureFraction of the amplitude, so that a damping that is a tenth of the
      // force settles to the tolerance of its own value, not of the added-mass part's.
      const double cosineScale = std::max(std::abs(windowFit.real()), kSmallestQuadratureFraction * scale);
      const double sineScale = std::max(std::abs(windowFit.imag()), kSmallestQuadratureFraction * scale);
      const auto within = [&](std::complex<double> difference, double fraction) {
        if (!quadratureWise)
          return std::abs(difference) < fraction * tolerance * scale;
        return std::abs(difference.real()) < fraction * tolerance * cosineScale &&
               std::abs(difference.imag()) < fraction * tolerance * sineScale;
      };
      // (1) Every block of kSteadyBlockPeriods periods agrees with the window fit.
      for (int k = 0; k + kSteadyBlockPeriods <= length; ++k) {
        std::complex<double> block = 0.0;
        for (int j = k; j < k + kSteadyBlockPeriods; ++j)
          block += window[j];
        block /= static_cast<double>(kSteadyBlockPeriods);
        if (!within(block - windowFit, 0.5))
          return false;
      }
      // (2) The part of a decaying transient F + C r^j still inside the window fit is small.
      const std::complex<double> limit = decayingTransientLimit(window, length);
      if (!within(windowFit - limit, 0.25))
        return false;
    }
    return true;
  };
  SteadyWindow window;
  const int shortestWindow = std::max(minimumPeriods, 2 * kSteadyBlockPeriods);
  const int latestStart = totalPeriods - shortestWindow;
  for (int p = std::max(1, skipPeriods); p <= latestStart; ++p) {
    // Two consecutive starts must pass, so that a chance agreement does not end the transient.
    if (passes(p) && (p + 1 > latestStart || passes(p + 1))) {
      window.settled = true;
      window.begin = static_cast<std::size_t>(p) * steps;
      break;
    }
  }
  if (!window.settled)
    window.begin = static_cast<std::size_t>(totalPeriods - minimumPeriods) * steps;
  window.end = static_cast<std::size_t>(totalPeriods) * steps;
  window.periods = static_cast<int>((window.end - window.begin) / steps);
  window.startTime = times[window.begin];
  return window;
}

PeriodHarmonics::PeriodHarmonics(Eigen::Index size, double omega, int stepsPerPeriod, int periods)
    : blocks_(Eigen::MatrixXcd::Zero(size, std::max(0, periods))),
      omega_(omega),
      dt_(2.0 * kPi / (omega * stepsPerPeriod)),
      stepsPerPeriod_(stepsPerPeriod) {
  if (stepsPerPeriod < 4 || !(omega > 0.0) || periods < 1)
    throw InputError("harmonic analysis: period harmonics need omega > 0, 4 steps per period and 1 period");
}

void PeriodHarmonics::add(int n, const Eigen::Ref<const Eigen::VectorXd>& values) {
  const int block = n / stepsPerPeriod_;
  if (block >= blocks_.cols() || n < 0)
    return;
  const std::complex<double> weight =
      std::polar(2.0 / stepsPerPeriod_, -omega_ * dt_ * static_cast<double>(n));
  blocks_.col(block) += weight * values.cast<std::complex<double>>();
  if ((n + 1) % stepsPerPeriod_ == 0)
    completed_ = std::max(completed_, block + 1);
}

void PeriodHarmonics::add(int n, const Eigen::Ref<const Eigen::VectorXd>& base,
                          const Eigen::Ref<const Eigen::MatrixXd>& columns,
                          const Eigen::Ref<const Eigen::VectorXd>& weights) {
  const int block = n / stepsPerPeriod_;
  if (block >= blocks_.cols() || n < 0)
    return;
  combined_.noalias() = columns * weights;  // the buffer is reused: no allocation in the time loop
  combined_ += base;
  add(n, combined_);
}

Eigen::VectorXcd PeriodHarmonics::amplitude(int first, int last) const {
  if (first < 0 || last > completed_ || last <= first)
    throw InputError("harmonic analysis: the window lies outside the completed periods");
  return blocks_.middleCols(first, last - first).rowwise().mean();
}

}  // namespace helmwave::seakeeping
