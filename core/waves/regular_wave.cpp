#include "core/waves/regular_wave.hpp"

#include <cmath>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::waves {

RegularWave::RegularWave(const RegularWaveParameters& parameters) : parameters_(parameters) {
  if (!(std::isfinite(parameters.amplitude) && parameters.amplitude > 0.0)) {
    std::ostringstream message;
    message << "regular wave: amplitude must be positive and finite, got " << parameters.amplitude << " m";
    throw InputError(message.str());
  }
  if (!std::isfinite(parameters.speed) || !std::isfinite(parameters.heading) ||
      !std::isfinite(parameters.sway) || !std::isfinite(parameters.phase)) {
    throw InputError("regular wave: speed, sway, heading and phase must be finite");
  }
  k_ = waves::waveNumber(parameters.omega, parameters.depth);
  omegaE_ = waves::encounterFrequency(parameters.omega, k_, parameters.speed, parameters.heading);
  cosHeading_ = std::cos(parameters.heading);
  sinHeading_ = std::sin(parameters.heading);
  if (parameters.sway != 0.0)
    omegaE_ -= k_ * parameters.sway * sinHeading_;
}

double RegularWave::waveLength() const {
  return 2.0 * kPi / k_;
}

double RegularWave::phase(double x, double y, double t) const {
  return omegaE_ * t - k_ * (x * cosHeading_ + y * sinHeading_) + parameters_.phase;
}

double RegularWave::depthFactor(double z) const {
  if (std::isinf(parameters_.depth))
    return std::exp(k_ * z);
  const double h = parameters_.depth;
  // cosh(k(z+h))/cosh(kh) written with exponentials that cannot overflow for large k h.
  return (std::exp(k_ * z) + std::exp(-k_ * (z + 2.0 * h))) / (1.0 + std::exp(-2.0 * k_ * h));
}

double RegularWave::depthFactorDerivative(double z) const {
  if (std::isinf(parameters_.depth))
    return k_ * std::exp(k_ * z);
  const double h = parameters_.depth;
  return k_ * (std::exp(k_ * z) - std::exp(-k_ * (z + 2.0 * h))) / (1.0 + std::exp(-2.0 * k_ * h));
}

double RegularWave::elevation(double x, double y, double t) const {
  return parameters_.amplitude * std::cos(phase(x, y, t));
}

Eigen::Vector2d RegularWave::elevationGradient(double x, double y, double t) const {
  // d theta/dx = -k cos chi, d theta/dy = -k sin chi.
  const double slope = parameters_.amplitude * k_ * std::sin(phase(x, y, t));
  return Eigen::Vector2d(slope * cosHeading_, slope * sinHeading_);
}

double RegularWave::potential(const Eigen::Vector3d& p, double t) const {
  return -kGravity * parameters_.amplitude / parameters_.omega * depthFactor(p.z()) *
         std::sin(phase(p.x(), p.y(), t));
}

Eigen::Vector3d RegularWave::velocity(const Eigen::Vector3d& p, double t) const {
  const double scale = -kGravity * parameters_.amplitude / parameters_.omega;
  const double theta = phase(p.x(), p.y(), t);
  const double horizontal = scale * depthFactor(p.z()) * std::cos(theta) * (-k_);
  return Eigen::Vector3d(horizontal * cosHeading_, horizontal * sinHeading_,
                         scale * depthFactorDerivative(p.z()) * std::sin(theta));
}

double RegularWave::potentialRateInBodyFrame(const Eigen::Vector3d& p, double t) const {
  return -kGravity * parameters_.amplitude / parameters_.omega * depthFactor(p.z()) * omegaE_ *
         std::cos(phase(p.x(), p.y(), t));
}

double RegularWave::dynamicPressure(const Eigen::Vector3d& p, double t, double rho) const {
  return rho * kGravity * parameters_.amplitude * depthFactor(p.z()) * std::cos(phase(p.x(), p.y(), t));
}

}  // namespace helmwave::waves
