#include "core/coupling/earth_wave.hpp"

#include <cmath>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/waves/dispersion.hpp"

namespace helmwave::coupling {

EarthWave makeEarthWave(double amplitude, double omega, double direction, const std::string& where) {
  auto fail = [&](const std::string& what, double value) {
    std::ostringstream message;
    message << where << ": " << what << ", got " << value;
    throw InputError(message.str());
  };
  if (!(amplitude >= 0.0) || !std::isfinite(amplitude)) {
    fail("wave amplitude must be >= 0 m", amplitude);
  }
  if (!(omega > 0.0) || !std::isfinite(omega)) {
    fail("wave frequency must be > 0 rad/s", omega);
  }
  if (!std::isfinite(direction)) {
    fail("wave direction must be finite", direction);
  }
  EarthWave wave;
  wave.amplitude = amplitude;
  wave.omega = omega;
  wave.waveNumber = waves::deepWaterWaveNumber(omega);
  wave.waveLength = 2.0 * kPi / wave.waveNumber;
  wave.direction = direction;
  const double ratio = steepness(wave);
  if (ratio > kBreakingSteepness) {
    std::ostringstream message;
    message << where << ": the wave is steeper than breaking: H/lambda = " << ratio
            << " > 1/7 (H = 2 zeta_a = " << 2.0 * amplitude << " m, lambda = " << wave.waveLength
            << " m); reduce the amplitude or lengthen the wave";
    throw InputError(message.str());
  }
  return wave;
}

double steepness(const EarthWave& wave) {
  return 2.0 * wave.amplitude / wave.waveLength;
}

std::optional<std::string> linearRangeWarning(const EarthWave& wave) {
  const double slope = wave.waveNumber * wave.amplitude;
  if (slope <= kLinearRangeWaveSlope) {
    return std::nullopt;
  }
  std::ostringstream message;
  message
      << "warning: the wave is beyond the linear range: k zeta_a = " << slope << " > "
      << kLinearRangeWaveSlope << " (H/lambda = " << steepness(wave)
      << " > 1/31.4); the mean wave loads scale with zeta_a^2 only for small slopes, results are approximate";
  return message.str();
}

double relativeHeading(const EarthWave& wave, double psi) {
  double chi = std::fmod(wave.direction - psi, 2.0 * kPi);
  if (chi < 0.0) {
    chi += 2.0 * kPi;
  }
  return chi >= 2.0 * kPi ? 0.0 : chi;
}

double encounterFrequency(const EarthWave& wave, const maneuvering::BodyFrameState& state) {
  const double chi = wave.direction - state.psi;
  return wave.omega - wave.waveNumber * (state.u * std::cos(chi) + state.v * std::sin(chi));
}

double driftAngle(const maneuvering::BodyFrameState& state) {
  return std::atan2(-state.v, state.u);
}

void fillWaveColumns(const EarthWave& wave, maneuvering::ManeuverTimeSeries& series) {
  series.relativeWaveHeading.resize(series.size());
  series.encounterFrequency.resize(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    maneuvering::BodyFrameState state;
    state.psi = series.psi[i];
    state.u = series.u[i];
    state.v = series.v[i];
    series.relativeWaveHeading[i] = relativeHeading(wave, state.psi);
    series.encounterFrequency[i] = encounterFrequency(wave, state);
  }
}

}  // namespace helmwave::coupling
