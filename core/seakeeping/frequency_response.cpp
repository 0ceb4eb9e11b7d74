#include "core/seakeeping/frequency_response.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/conventions.hpp"

namespace helmwave::seakeeping {

void UsableRange::raiseMin(double omega, const char* why) {
  if (std::isfinite(omega) && omega > min) {
    min = omega;
    minLimit = why;
  }
}

void UsableRange::lowerMax(double omega, const char* why) {
  if (std::isfinite(omega) && omega < max) {
    max = omega;
    maxLimit = why;
  }
}

bool UsableRange::contains(double omega) const {
  return omega >= min * (1.0 - 1e-12) && omega <= max * (1.0 + 1e-12);
}

DecayMonitor::DecayMonitor(double tailTolerance, int tailSteps, double growthFactor, double passedFraction)
    : tailTolerance_(tailTolerance),
      tailSteps_(std::max(1, tailSteps)),
      growthFactor_(growthFactor),
      passedFraction_(passedFraction),
      window_(static_cast<std::size_t>(std::max(1, tailSteps)), 0.0) {}

DecayMonitor::Verdict DecayMonitor::observe(int step, double level, bool excitationOver) {
  window_[static_cast<std::size_t>(seen_ % tailSteps_)] = level;
  ++seen_;
  peak_ = std::max(peak_, level);
  if (!excitationOver || seen_ < tailSteps_)
    return Verdict::Continue;
  tailLevel_ = *std::max_element(window_.begin(), window_.end());
  if (tailLevel_ <= tailTolerance_ * peak_)
    return Verdict::Decayed;
  if (quietestStep_ < 0 || tailLevel_ < quietest_) {
    quietest_ = tailLevel_;
    quietestStep_ = step;
  } else if (quietest_ < passedFraction_ * peak_ && tailLevel_ > growthFactor_ * quietest_) {
    tailLevel_ = quietest_;
    return Verdict::Growth;
  }
  return Verdict::Continue;
}

std::complex<double> fourierTransform(const std::vector<double>& samples, double dt, double omega) {
  const std::size_t count = samples.size();
  if (count == 0)
    return {0.0, 0.0};
  // exp(-i omega t_n) by recurrence, renormalised now and then against drift.
  const std::complex<double> step = std::polar(1.0, -omega * dt);
  std::complex<double> phase(1.0, 0.0);
  std::complex<double> sum(0.0, 0.0);
  for (std::size_t n = 0; n < count; ++n) {
    const double weight = (n == 0 || n + 1 == count) ? 0.5 : 1.0;
    sum += weight * samples[n] * phase;
    phase *= step;
    if (n % 256 == 255)
      phase = std::polar(1.0, -omega * dt * static_cast<double>(n + 1));
  }
  return sum * dt;
}

double GaussianPulse::displacement(double t) const {
  const double s = (t - centre) / width;
  return amplitude * std::exp(-s * s) * std::cos(carrier * (t - centre));
}

double GaussianPulse::velocity(double t) const {
  const double s = (t - centre) / width;
  const double envelope = amplitude * std::exp(-s * s);
  const double phase = carrier * (t - centre);
  return envelope * (-2.0 * s / width * std::cos(phase) - carrier * std::sin(phase));
}

double GaussianPulse::velocitySpectrum(double omega) const {
  const double below = 0.5 * (omega - carrier) * width;
  const double above = 0.5 * (omega + carrier) * width;
  return std::abs(amplitude) * width * std::sqrt(kPi) * 0.5 * omega *
         (std::exp(-below * below) + std::exp(-above * above));
}

double GaussianPulse::peakFrequency() const {
  // Golden-section search on [0, carrier + 6 / width] (the spectrum is unimodal there).
  double low = 0.0, high = carrier + 6.0 / width;
  constexpr double kRatio = 0.6180339887498949;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double a = high - kRatio * (high - low);
    const double b = low + kRatio * (high - low);
    if (velocitySpectrum(a) < velocitySpectrum(b))
      low = a;
    else
      high = b;
  }
  return 0.5 * (low + high);
}

AddedMassDamping addedMassDampingFromTransforms(std::complex<double> force, std::complex<double> velocity,
                                                double omega) {
  const std::complex<double> impedance = -force / velocity;  // B + i omega A
  return {impedance.imag() / omega, impedance.real()};
}

std::vector<double> retardationFunction(const std::vector<double>& omegas, const std::vector<double>& damping,
                                        const std::vector<double>& times) {
  std::vector<double> nodes{0.0};
  std::vector<double> values{0.0};
  for (std::size_t k = 0; k < omegas.size() && k < damping.size(); ++k) {
    nodes.push_back(omegas[k]);
    values.push_back(damping[k]);
  }
  std::vector<double> kernel(times.size(), 0.0);
  for (std::size_t m = 0; m < times.size(); ++m) {
    const double t = times[m];
    double integral = 0.0;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
      const double w0 = nodes[k], w1 = nodes[k + 1];
      const double b0 = values[k], b1 = values[k + 1];
      const double h = w1 - w0;
      if (!(h > 0.0))
        continue;
      if (std::abs(t * h) < 1e-4) {
        // int (b0 + (b1 - b0) s) cos(w t) dw with cos ~ 1 - (w t)^2 / 2 over a short interval.
        const double mid = 0.5 * (w0 + w1);
        integral += 0.5 * (b0 + b1) * h * std::cos(mid * t);
        continue;
      }
      // Exact: int_{w0}^{w1} (b0 + slope (w - w0)) cos(w t) dw.
      const double slope = (b1 - b0) / h;
      const double s0 = std::sin(w0 * t), s1 = std::sin(w1 * t);
      const double c0 = std::cos(w0 * t), c1 = std::cos(w1 * t);
      integral += (b1 * s1 - b0 * s0) / t + slope * (c1 - c0) / (t * t);
    }
    kernel[m] = 2.0 / kPi * integral;
  }
  return kernel;
}

}  // namespace helmwave::seakeeping
