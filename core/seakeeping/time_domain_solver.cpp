#include "core/seakeeping/time_domain_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/seakeeping/frequency_response.hpp"
#include "core/seakeeping/harmonic_analysis.hpp"
#include "core/seakeeping/rankine_problem.hpp"
#include "core/seakeeping/time_domain_engine.hpp"
#include "core/seakeeping/time_domain_stepper.hpp"

namespace helmwave::seakeeping {

bool hasSteadyFlow(const TimeDomainOptions& options) {
  return options.speed != 0.0 || options.sway != 0.0 || options.yawRate != 0.0 || options.variableSlowState;
}

bool hasConvectedFreeSurface(const TimeDomainOptions& options) {
  return hasSteadyFlow(options) && options.linearisation != FreeSurfaceLinearisation::EncounterFrequency;
}

namespace {

/// The curve runs are for a straight course: InputError for a drift angle, yaw rate or changing state.
void refuseSlowState(const TimeDomainOptions& options, const char* command) {
  if (options.sway != 0.0 || options.yawRate != 0.0 || options.variableSlowState)
    throw InputError(
        std::string(command) +
        ": frequency curves are computed on a straight course only (no sway velocity or yaw rate)");
}

}  // namespace

std::string linearisationName(FreeSurfaceLinearisation linearisation) {
  switch (linearisation) {
    case FreeSurfaceLinearisation::NeumannKelvin:
      return "neumann-kelvin";
    case FreeSurfaceLinearisation::EncounterFrequency:
      return "encounter-frequency";
    case FreeSurfaceLinearisation::DoubleBody:
      break;
  }
  return "double-body";
}

std::string convectiveForceFormName(ConvectiveForceForm form) {
  switch (form) {
    case ConvectiveForceForm::Automatic:
      return "automatic";
    case ConvectiveForceForm::TuckMTerms:
      return "tuck-m-terms";
    case ConvectiveForceForm::PressureIntegral:
      break;
  }
  return "pressure-integral";
}

ConvectiveForceForm resolvedConvectiveForceForm(ConvectiveForceForm form,
                                                FreeSurfaceLinearisation linearisation, bool maneuvering) {
  if (form != ConvectiveForceForm::Automatic)
    return form;
  if (linearisation == FreeSurfaceLinearisation::EncounterFrequency)
    return ConvectiveForceForm::TuckMTerms;
  return linearisation == FreeSurfaceLinearisation::DoubleBody && !maneuvering
             ? ConvectiveForceForm::TuckMTerms
             : ConvectiveForceForm::PressureIntegral;
}

bool isManeuveringRun(const TimeDomainOptions& options) {
  return (options.variableSlowState && !options.surgeOnlySlowState) || options.sway != 0.0 ||
         options.yawRate != 0.0;
}

double stableTimeStep(double lambdaMax, double maximumConvectiveRate) {
  // Emplicit Euler with explicit upwind convection, per Fourier mode: the amplification matrix has
  // det = A^2 and trace 2A - b, with A = 1 - dt U c (upwind symbol c) and b = dt^2 g lambda; both roots stay
  // in the unit disc iff b <= (1 + A)^2. On the shortest grid mode A = 1 - 2 dt R, so the limit is dt sqrt(g
  // lambda) + 2 dt R <= 2 (docs/seakeeping.md). It reduces to 2 / sqrt(g lambda) at zero speed.
  return 2.0 / (std::sqrt(kGravity * lambdaMax) + 2.0 * std::max(0.0, maximumConvectiveRate));
}

namespace {

/// A record that ended (cap reached, or cut at the onset of growth) with its force at most this fraction of
/// its peak over the last tail window: the part of the transform that the truncation drops is of that order
/// relative to the peak, so the record-length limit of the usable range is not applied.
constexpr double kNegligibleTruncatedTail = 0.02;
/// Periods added at a time to a single-frequency record that has not settled
/// (TimeDomainOptions::periodLimit).
constexpr int kExtensionPeriods = 4;

using detail::Clock;
using detail::FrequencyBand;
using detail::secondsSince;
using Engine = detail::TimeDomainEngine;

}  // namespace

RadiationResult runRadiation(const SeakeepingBody& body, int mode, double omega, double amplitude,
                             const TimeDomainOptions& options, ProgressSink* progress) {
  RadiationStepper stepper(body, mode, omega, amplitude, options, progress);
  const int periodLimit = std::max(options.periods, options.periodLimit);
  int steps = stepper.stepsPerPeriod() * options.periods;

  RadiationResult result;
  result.mode = mode;
  result.omega = omega;
  result.amplitude = amplitude;
  // Records of rho int phi n_i dS and rho int (W.grad phi) n_i dS: the force F = d(rho Q)/dt + rho X is
  // fitted from them below (exact in time); the stepper's force (backward differences) is the time series.
  std::vector<std::vector<double>> rhoQ(6), rhoX(6);
  SteadyWindow window;
  for (;;) {
    const int n = stepper.stepIndex();
    result.times.push_back(stepper.time());
    result.motion.push_back(stepper.motion());
    for (int i = 0; i < 6; ++i) {
      rhoQ[static_cast<std::size_t>(i)].push_back(stepper.impulse()(i));
      rhoX[static_cast<std::size_t>(i)].push_back(stepper.convectiveForce()(i));
    }
    result.forces.push_back(stepper.force());
    if (n == steps) {
      // Steady window from the diagonal impulse (and its convective part at speed), quadrature by quadrature.
      std::vector<std::vector<double>> detection{rhoQ[static_cast<std::size_t>(mode)]};
      if (hasSteadyFlow(options)) {
        // The convective part joins the detection only when it matters against the inertial part of the
        // force.
        double impulseSize = 0.0, convectiveSize = 0.0;
        for (std::size_t s = 0; s < result.times.size(); ++s) {
          impulseSize = std::max(impulseSize, std::abs(rhoQ[static_cast<std::size_t>(mode)][s]) * omega);
          convectiveSize = std::max(convectiveSize, std::abs(rhoX[static_cast<std::size_t>(mode)][s]));
        }
        if (convectiveSize > 1e-3 * impulseSize)
          detection.push_back(rhoX[static_cast<std::size_t>(mode)]);
      }
      window = detectSteadyWindow(result.times, detection, omega, stepper.stepsPerPeriod(),
                                  static_cast<int>(std::ceil(options.rampPeriods)), options.steadyTolerance,
                                  options.minimumFitPeriods, true);
      const int recorded = n / stepper.stepsPerPeriod();
      if (window.settled || recorded >= periodLimit)
        break;
      steps = stepper.stepsPerPeriod() * std::min(periodLimit, recorded + kExtensionPeriods);
    }
    stepper.step();  // throws SolverDivergenceError when the free surface diverges
    if (progress != nullptr && n % 20 == 0) {
      progress->report(0.1 + 0.9 * n / static_cast<double>(steps), "time stepping (radiation)");
      throwIfCancelled(progress);
    }
  }
  for (int i = 0; i < 6; ++i) {
    const HarmonicFit q =
        fitHarmonic(result.times, rhoQ[static_cast<std::size_t>(i)], omega, window.begin, window.end);
    const HarmonicFit x =
        fitHarmonic(result.times, rhoX[static_cast<std::size_t>(i)], omega, window.begin, window.end);
    // F = d/dt(q_s sin + q_c cos) + (x_s sin + x_c cos) = F_s sin + F_c cos = -A xi'' - B xi'.
    const double forceSine = -omega * q.cosine + x.sine;
    const double forceCosine = omega * q.sine + x.cosine;
    result.addedMass(i) = forceSine / (amplitude * omega * omega);
    result.damping(i) = -forceCosine / (amplitude * omega);
  }
  result.periodsUsed = window.periods;
  result.settled = window.settled;
  result.steadyStartTime = window.startTime;
  result.periodsSimulated = static_cast<int>(result.times.size() - 1) / stepper.stepsPerPeriod();
  result.discretisation = stepper.discretisation();
  return result;
}

void CurveBandOptions::validate(const char* command) const {
  if (!(std::isfinite(omegaMin) && std::isfinite(omegaMax) && omegaMin > 0.0 && omegaMax > omegaMin)) {
    std::ostringstream message;
    message << command << ": the frequency range needs 0 < MIN < MAX, got " << omegaMin << ":" << omegaMax
            << " rad/s";
    throw InputError(message.str());
  }
  if (outputOmegas.empty() && (count < 2 || count > 10000))
    throw InputError(std::string(command) + ": the frequency range needs 2..10000 frequencies");
  for (const double omega : outputOmegas) {
    if (!(omega >= omegaMin * (1.0 - 1e-12) && omega <= omegaMax * (1.0 + 1e-12)))
      throw InputError(std::string(command) + ": an output frequency lies outside the band");
  }
  if (!(pulseWidthFactor > 0.0) || !(fineZoneWavelengths >= 0.0) || !(tailTolerance > 0.0) ||
      !(tailPeriods > 0.0)) {
    throw InputError(std::string(command) +
                     ": pulse width, fine zone, tail tolerance and tail periods must be positive");
  }
}

std::vector<double> CurveBandOptions::frequencies() const {
  if (!outputOmegas.empty())
    return outputOmegas;
  std::vector<double> omegas;
  for (int k = 0; k < count; ++k)
    omegas.push_back(omegaMin + (omegaMax - omegaMin) * k / (count - 1.0));
  return omegas;
}

std::vector<RadiationCurveResult> runRadiationCurves(
    const SeakeepingBody& body, const std::vector<int>& modes, const RadiationCurveOptions& band,
    const std::vector<double>& amplitudes, const TimeDomainOptions& options, ProgressSink* progress) {
  if (modes.empty() || modes.size() != amplitudes.size())
    throw InputError("radiation: give one amplitude per forced mode");
  for (std::size_t m = 0; m < modes.size(); ++m) {
    if (modes[m] < 0 || modes[m] > 5)
      throw InputError("radiation: mode must be 0..5 (surge..yaw)");
    if (!(amplitudes[m] > 0.0) || !std::isfinite(amplitudes[m]))
      throw InputError("radiation: amplitude must be positive");
  }
  band.validate("radiation");
  refuseSlowState(options, "radiation");
  const double shortestWave = 2.0 * kPi * kGravity / (band.omegaMax * band.omegaMax);
  const FrequencyBand grid{band.omegaMin, band.omegaMax, band.fineZoneWavelengths * shortestWave};
  // Steps per period of omegaMax (the time estimate counts `periods` periods of omegaMax).
  Engine engine(body, band.omegaMax, shortestWave, options, progress, &grid);
  const double largestAmplitude = *std::max_element(amplitudes.begin(), amplitudes.end());
  engine.divergenceLimit_ = 1e3 * largestAmplitude * std::max(1.0, body.length);
  const double dt = engine.dt_;
  const Eigen::Index nH = engine.nH_;
  const Eigen::Index nF = engine.nF_;
  const double rho = options.rho;
  const bool atSpeed = options.speed != 0.0;
  const std::size_t modeCount = modes.size();
  const Eigen::Index columns = static_cast<Eigen::Index>(modeCount);

  std::vector<RadiationCurveResult> results(modeCount);
  std::vector<GaussianPulse> pulses(modeCount);
  {
    RankineSolution solution;
    for (std::size_t m = 0; m < modeCount; ++m) {
      RadiationCurveResult& result = results[m];
      result.mode = modes[m];
      engine.problem_->solve(engine.normals_.col(modes[m]), Eigen::VectorXd::Zero(nF), solution);
      for (int i = 0; i < 6; ++i) {
        result.infiniteFrequencyAddedMass(i) =
            -rho * engine.weightedNormals_.col(i).dot(solution.hullPotential);
      }
      GaussianPulse& pulse = pulses[m];
      pulse.amplitude = amplitudes[m];
      pulse.carrier = 0.5 * (band.omegaMin + band.omegaMax);
      pulse.width = band.pulseWidthFactor / (0.5 * (band.omegaMax - band.omegaMin));
      pulse.centre = 3.5 * pulse.width;  // starts at exp(-12) of the peak
      result.pulseWidth = pulse.width;
    }
  }
  const GaussianPulse& shape = pulses.front();
  const double pulseEnd = 2.0 * shape.centre;
  const double longestPeriod = 2.0 * kPi / band.omegaMin;
  const double tailWindow = band.tailPeriods * longestPeriod;
  const double recordCap = pulseEnd + options.periods * longestPeriod;
  const int maximumSteps = static_cast<int>(std::ceil(recordCap / dt));
  const int tailSteps = std::max(1, static_cast<int>(std::ceil(tailWindow / dt)));
  // Free-surface state per forced mode (swapped into the engine for its update).
  std::vector<Eigen::VectorXd> elevations(modeCount, Eigen::VectorXd::Zero(nF));
  std::vector<Eigen::VectorXd> potentials(modeCount, Eigen::VectorXd::Zero(nF));

  // rhoQ[m][i], rhoX[m][i]: records of rho int phi n_i dS and rho int (W.grad phi) n_i dS of mode m.
  std::vector<std::vector<std::vector<double>>> rhoQ(modeCount, std::vector<std::vector<double>>(6));
  std::vector<std::vector<std::vector<double>>> rhoX(modeCount, std::vector<std::vector<double>>(6));
  std::vector<double> velocityRecord;  // of the unit-shape pulse; mode m's is amplitudes[m] times it
  std::vector<RankineSolution> solutions;
  Eigen::MatrixXd hullConditions(nH, columns);
  Eigen::MatrixXd surfacePotentials(nF, columns);
  // Per mode: whether its record has ended (decayed, or cut at the onset of growth) and where.
  std::vector<DecayMonitor> monitors(modeCount, DecayMonitor(band.tailTolerance, tailSteps));
  std::vector<bool> decayed(modeCount, false);
  std::vector<int> cutStep(modeCount, -1);
  const Clock::time_point loopStart = Clock::now();
  int n = 0;
  for (;; ++n) {
    const double t = n * dt;
    for (std::size_t m = 0; m < modeCount; ++m) {
      const int mode = modes[m];
      hullConditions.col(static_cast<Eigen::Index>(m)) = pulses[m].velocity(t) * engine.normals_.col(mode);
      if (atSpeed)
        hullConditions.col(static_cast<Eigen::Index>(m)) +=
            pulses[m].displacement(t) * engine.mTerms_.col(mode);
      surfacePotentials.col(static_cast<Eigen::Index>(m)) = potentials[m];
    }
    engine.problem_->solveMany(hullConditions, surfacePotentials, solutions);
    velocityRecord.push_back(shape.velocity(t) / shape.amplitude);
    bool allDecayed = true;
    for (std::size_t m = 0; m < modeCount; ++m) {
      RadiationCurveResult& result = results[m];
      const RankineSolution& solution = solutions[m];
      const Vector6d convective =
          atSpeed ? Vector6d(engine.convectiveIntegral(solution.hullPotential, solution.hullPotentialX))
                  : Vector6d::Zero();
      for (int i = 0; i < 6; ++i) {
        rhoQ[m][static_cast<std::size_t>(i)].push_back(
            rho * engine.weightedNormals_.col(i).dot(solution.hullPotential));
        rhoX[m][static_cast<std::size_t>(i)].push_back(rho * convective(i));
      }
      result.times.push_back(t);
      result.motion.push_back(pulses[m].displacement(t));
      Vector6d force = Vector6d::Zero();
      if (n >= 2) {
        for (int i = 0; i < 6; ++i) {
          const auto& q = rhoQ[m][static_cast<std::size_t>(i)];
          force(i) = (3.0 * q[static_cast<std::size_t>(n)] - 4.0 * q[static_cast<std::size_t>(n - 1)] +
                      q[static_cast<std::size_t>(n - 2)]) /
                         (2.0 * dt) +
                     rhoX[m][static_cast<std::size_t>(i)][static_cast<std::size_t>(n)];
        }
      }
      result.forces.push_back(force);
      const int mode = modes[m];
      // Tail: the largest |F_jj| over the last tail window, once the pulse is over.
      if (!decayed[m] && cutStep[m] < 0) {
        const DecayMonitor::Verdict verdict =
            monitors[m].observe(n, std::abs(force(mode)), t > pulseEnd + tailWindow);
        if (verdict == DecayMonitor::Verdict::Decayed) {
          decayed[m] = true;
        } else if (verdict == DecayMonitor::Verdict::Growth) {
          cutStep[m] = monitors[m].quietestStep();
          result.growthDetectedAt = t;
        }
      }
      allDecayed = allDecayed && (decayed[m] || cutStep[m] >= 0);
    }
    if (allDecayed || n >= maximumSteps)
      break;
    for (std::size_t m = 0; m < modeCount; ++m) {
      if (cutStep[m] >= 0)
        continue;  // its record is complete; the growing free surface is not stepped on
      std::swap(engine.elevation_, elevations[m]);
      std::swap(engine.potential_, potentials[m]);
      engine.advanceFreeSurface(solutions[m].freeSurfaceVerticalVelocity, t);
      std::swap(engine.elevation_, elevations[m]);
      std::swap(engine.potential_, potentials[m]);
    }
    if (progress != nullptr && n % 20 == 0) {
      progress->report(0.1 + 0.9 * n / static_cast<double>(maximumSteps), "time stepping (pulse)");
      throwIfCancelled(progress);
    }
  }
  engine.report_.steps = n;
  engine.report_.stepSeconds = secondsSince(loopStart) / std::max(1, n);
  const double recordLength = n * dt;

  const std::vector<double> outputOmegas = band.frequencies();
  const auto waveFrequency = [](double waveLength) { return std::sqrt(2.0 * kPi * kGravity / waveLength); };
  for (std::size_t m = 0; m < modeCount; ++m) {
    RadiationCurveResult& result = results[m];
    result.settled = decayed[m];
    result.tailRatio = monitors[m].tailRatio();
    // A record cut at the onset of growth ends at its quietest step (the velocity pulse is long over).
    std::vector<double> velocity = velocityRecord;
    double modeRecordLength = recordLength;
    if (cutStep[m] >= 0) {
      const auto keep = static_cast<std::size_t>(cutStep[m] + 1);
      for (int i = 0; i < 6; ++i) {
        rhoQ[m][static_cast<std::size_t>(i)].resize(keep);
        rhoX[m][static_cast<std::size_t>(i)].resize(keep);
      }
      velocity.resize(keep);
      result.times.resize(keep);
      result.motion.resize(keep);
      result.forces.resize(keep);
      modeRecordLength = cutStep[m] * dt;
    }
    for (const double omega : outputOmegas) {
      const std::complex<double> velocityTransform = amplitudes[m] * fourierTransform(velocity, dt, omega);
      Vector6d addedMass, damping;
      for (int i = 0; i < 6; ++i) {
        // F = d(rho Q)/dt + rho X: F(omega) = i omega Q(omega) + X(omega).
        const std::complex<double> forceTransform =
            std::complex<double>(0.0, omega) *
                fourierTransform(rhoQ[m][static_cast<std::size_t>(i)], dt, omega) +
            fourierTransform(rhoX[m][static_cast<std::size_t>(i)], dt, omega);
        const AddedMassDamping value =
            addedMassDampingFromTransforms(forceTransform, velocityTransform, omega);
        addedMass(i) = value.addedMass;
        damping(i) = value.damping;
      }
      result.omegas.push_back(omega);
      result.addedMass.push_back(addedMass);
      result.damping.push_back(damping);
    }

    // Usable range: each end is the tightest of the limits that apply to it.
    UsableRange& usable = result.usable;
    usable.min = band.omegaMin;
    usable.max = band.omegaMax;
    // At least 8 panels per wave length in the fine zone, at least 20 steps per period.
    usable.lowerMax(waveFrequency(8.0 * engine.grid_->maximumRadialSpacing()), "free-surface resolution");
    usable.lowerMax(2.0 * kPi / (20.0 * dt), "time step");
    // The beach at least one wave length wide.
    const double beachWidth = engine.grid_->domainSize() - engine.grid_->beachStart();
    usable.raiseMin(waveFrequency(beachWidth), "beach width");
    // When the force decayed within the record its transform is complete; otherwise the truncated tail
    // biases the low frequencies, taken as usable from two periods of record after the pulse on.
    if (!result.settled && result.tailRatio > kNegligibleTruncatedTail)
      usable.raiseMin(2.0 * 2.0 * kPi / std::max(modeRecordLength - pulseEnd, 1e-12), "record length");
    // The pulse spectrum above 1 % of its peak.
    const GaussianPulse& pulse = pulses[m];
    const double peakOmega = pulse.peakFrequency();
    const double peak = pulse.velocitySpectrum(peakOmega);
    for (int side = 0; side < 2; ++side) {
      double low = side == 0 ? 0.0 : peakOmega;
      double high = side == 0 ? peakOmega : peakOmega + 20.0 / pulse.width;
      for (int iteration = 0; iteration < 60; ++iteration) {
        const double middle = 0.5 * (low + high);
        const bool above = pulse.velocitySpectrum(middle) >= 0.01 * peak;
        if ((side == 0) == above)
          high = middle;
        else
          low = middle;
      }
      if (side == 0)
        usable.raiseMin(0.5 * (low + high), "pulse spectrum");
      else
        usable.lowerMax(0.5 * (low + high), "pulse spectrum");
    }
    result.discretisation = engine.report_;
  }
  return results;
}

RadiationCurveResult runRadiationCurve(const SeakeepingBody& body, int mode,
                                       const RadiationCurveOptions& band, double amplitude,
                                       const TimeDomainOptions& options, ProgressSink* progress) {
  return runRadiationCurves(body, {mode}, band, {amplitude}, options, progress).front();
}

namespace {

/// Encounter frequency of a deep-water wave of frequency omega at speed U and heading chi [rad/s].
double deepWaterEncounter(double omega, double speed, double heading) {
  return omega - omega * omega / kGravity * speed * std::cos(heading);
}

/// Wave frequency of an encounter frequency (the branch on which omega_e rises with omega); NaN when none.
double waveFrequencyOfEncounter(double omegaE, double speed, double heading) {
  const double c = speed * std::cos(heading) / kGravity;  // omega_e = omega - c omega^2
  if (std::abs(c) < 1e-14)
    return omegaE;
  if (c < 0.0)
    return (-1.0 + std::sqrt(1.0 - 4.0 * c * omegaE)) / (-2.0 * c);
  const double discriminant = 1.0 - 4.0 * c * omegaE;
  if (discriminant < 0.0)
    return std::numeric_limits<double>::quiet_NaN();
  return (1.0 - std::sqrt(discriminant)) / (2.0 * c);
}

}  // namespace

WaveCurveResult runWaveCurve(const SeakeepingBody& body, const WaveCurveOptions& band,
                             const TimeDomainOptions& options, ProgressSink* progress) {
  band.validate("seakeeping");
  refuseSlowState(options, "seakeeping");
  const double speed = options.speed;
  const double heading = band.heading;
  const double following = speed * std::cos(heading);
  if (following > 0.0 && band.omegaMax >= 0.5 * kGravity / following) {
    std::ostringstream message;
    message << "seakeeping: in following seas at " << speed << " m/s the encounter frequency stops rising at "
            << 0.5 * kGravity / following << " rad/s; the frequency range must end below it";
    throw InputError(message.str());
  }
  const double omegaEMin = deepWaterEncounter(band.omegaMin, speed, heading);
  const double omegaEMax = deepWaterEncounter(band.omegaMax, speed, heading);
  if (!(omegaEMin > 0.0)) {
    throw InputError(
        "seakeeping: the encounter frequency of MIN is not positive (following seas faster than "
        "the waves); not supported");
  }
  const double shortestWave = std::min(2.0 * kPi * kGravity / (omegaEMax * omegaEMax),
                                       2.0 * kPi * kGravity / (band.omegaMax * band.omegaMax));
  const FrequencyBand grid{omegaEMin, omegaEMax, band.fineZoneWavelengths * shortestWave};
  Engine engine(body, omegaEMax, shortestWave, options, progress, &grid);
  const double dt = engine.dt_;
  const Eigen::Index nH = engine.nH_;
  const Eigen::Index nF = engine.nF_;
  const double rho = options.rho;
  engine.divergenceLimit_ = 1e3 * std::max(1.0, body.length);

  // The packet: components equally spaced in encounter frequency, Gaussian amplitudes around the band
  // centre, phased so that the envelope peaks at the origin at t0. Their spacing makes the sum repeat only
  // after 2.5 record caps.
  const double carrier = 0.5 * (omegaEMin + omegaEMax);
  const double width = band.pulseWidthFactor / (0.5 * (omegaEMax - omegaEMin));
  const double t0 = 3.5 * width;
  const double pulseEnd = 2.0 * t0;
  const double longestPeriod = 2.0 * kPi / omegaEMin;
  const double tailWindow = band.tailPeriods * longestPeriod;
  const double recordCap = pulseEnd + std::min(options.periods, 4) * longestPeriod;
  const double spacing = 2.0 * kPi / (2.5 * recordCap);
  double encounterCap = std::numeric_limits<double>::infinity();
  if (following > 0.0)
    encounterCap = 0.999 * 0.25 * kGravity / following;
  std::vector<waves::RegularWave> components;
  std::vector<double> componentAmplitudes;
  for (double omegaE = std::max(spacing, carrier - 6.0 / width); omegaE <= carrier + 6.0 / width;
       omegaE += spacing) {
    if (omegaE >= encounterCap)
      break;
    const double omega = waveFrequencyOfEncounter(omegaE, speed, heading);
    if (!(omega > 0.0))
      continue;
    const double envelope = std::exp(-std::pow(0.5 * (omegaE - carrier) * width, 2));
    waves::RegularWaveParameters parameters;
    parameters.amplitude = envelope * spacing * width / (2.0 * std::sqrt(kPi));  // peak elevation about 1 m
    parameters.omega = omega;
    parameters.heading = heading;
    parameters.speed = speed;
    if (!(parameters.amplitude > 1e-12))
      continue;
    components.emplace_back(parameters);
    componentAmplitudes.push_back(parameters.amplitude);
  }
  const Eigen::Index count = static_cast<Eigen::Index>(components.size());
  if (count < 2)
    throw InputError("seakeeping: the wave packet has fewer than two components; widen the frequency range");

  // Complex coefficients C with q(t) = Re{C exp(i omega_e (t - t0))} of every incident quantity the run
  // needs, from each component at its local times 0 and a quarter period.
  const auto coefficient = [](double atZero, double atQuarter) {
    return std::complex<double>(atZero, -atQuarter);
  };
  const Eigen::MatrixX3d& centroids = engine.hull_.centroids();
  const Eigen::MatrixX3d& surfaceCentroids = engine.grid_->mesh().centroids();
  const bool doubleBody = engine.doubleBody_;
  Eigen::MatrixXcd hullCondition(nH, count), hullPressure(nH, count);
  Eigen::MatrixXcd kinematic(doubleBody ? nF : 0, count), dynamic(doubleBody ? nF : 0, count);
  Eigen::VectorXcd originElevation(count);
  for (Eigen::Index k = 0; k < count; ++k) {
    const waves::RegularWave& wave = components[static_cast<std::size_t>(k)];
    const double quarter = 0.5 * kPi / wave.encounterFrequency();
    originElevation(k) = coefficient(wave.elevation(0.0, 0.0, 0.0), wave.elevation(0.0, 0.0, quarter));
    for (Eigen::Index p = 0; p < nH; ++p) {
      const Eigen::Vector3d x = centroids.row(p).transpose();
      Eigen::Vector3d basicVelocity = engine.hullRelativeVelocity_.row(p).transpose();
      basicVelocity.x() += speed;
      double value[2][2];
      for (int q = 0; q < 2; ++q) {
        const double t = q == 0 ? 0.0 : quarter;
        const Eigen::Vector3d incidentVelocity = wave.velocity(x, t);
        value[0][q] = -engine.hull_.normals().row(p).dot(incidentVelocity.transpose());
        value[1][q] = wave.dynamicPressure(x, t, rho);
        if (doubleBody)
          value[1][q] -= rho * basicVelocity.dot(incidentVelocity);
      }
      hullCondition(p, k) = coefficient(value[0][0], value[0][1]);
      hullPressure(p, k) = coefficient(value[1][0], value[1][1]);
    }
    if (doubleBody) {
      const double step = 1e-4 * wave.waveLength();
      for (Eigen::Index p = 0; p < nF; ++p) {
        const double x = surfaceCentroids(p, 0), y = surfaceCentroids(p, 1);
        const Eigen::Vector2d basicVelocity = engine.basicFlowSurfaceVelocity_.row(p).transpose();
        double value[2][2];
        for (int q = 0; q < 2; ++q) {
          const double t = q == 0 ? 0.0 : quarter;
          const Eigen::Vector2d gradient(
              (wave.elevation(x + step, y, t) - wave.elevation(x - step, y, t)) / (2.0 * step),
              (wave.elevation(x, y + step, t) - wave.elevation(x, y - step, t)) / (2.0 * step));
          value[0][q] = engine.surfaceStrain_(p) * wave.elevation(x, y, t) - basicVelocity.dot(gradient);
          value[1][q] = -basicVelocity.dot(wave.velocity(Eigen::Vector3d(x, y, 0.0), t).head<2>());
        }
        kinematic(p, k) = coefficient(value[0][0], value[0][1]);
        dynamic(p, k) = coefficient(value[1][0], value[1][1]);
      }
    }
  }
  Eigen::VectorXd encounter(count);
  for (Eigen::Index k = 0; k < count; ++k)
    encounter(k) = components[static_cast<std::size_t>(k)].encounterFrequency();

  WaveCurveResult result;
  result.components = static_cast<int>(count);
  const int maximumSteps = static_cast<int>(std::ceil(recordCap / dt));
  const int tailSteps = std::max(1, static_cast<int>(std::ceil(tailWindow / dt)));
  engine.elevation_ = Eigen::VectorXd::Zero(nF);
  engine.potential_ = Eigen::VectorXd::Zero(nF);
  std::vector<std::vector<double>> rhoQ(6), rhoX(6), froudeKrylov(6);
  Eigen::VectorXcd phasor(count);
  Eigen::VectorXd bc(nH), pressure(nH), kinematicForcing, dynamicForcing;
  RankineSolution solution;
  DecayMonitor monitor(band.tailTolerance, tailSteps);
  const Clock::time_point loopStart = Clock::now();
  int n = 0;
  for (;; ++n) {
    const double t = n * dt;
    for (Eigen::Index k = 0; k < count; ++k)
      phasor(k) = std::polar(1.0, encounter(k) * (t - t0));
    bc = (hullCondition * phasor).real();
    pressure = (hullPressure * phasor).real();
    engine.problem_->solve(bc, engine.potential_, solution);
    const Vector6d convective =
        speed != 0.0 ? Vector6d(engine.convectiveIntegral(solution.hullPotential, solution.hullPotentialX))
                     : Vector6d::Zero();
    const Vector6d froude = -(engine.weightedNormals_.transpose() * pressure);
    for (int i = 0; i < 6; ++i) {
      rhoQ[static_cast<std::size_t>(i)].push_back(rho *
                                                  engine.weightedNormals_.col(i).dot(solution.hullPotential));
      rhoX[static_cast<std::size_t>(i)].push_back(rho * convective(i));
      froudeKrylov[static_cast<std::size_t>(i)].push_back(froude(i));
    }
    result.times.push_back(t);
    result.incidentElevation.push_back((originElevation.transpose() * phasor).real()(0));
    Vector6d force = froude + rho * convective;
    if (n >= 2) {
      for (int i = 0; i < 6; ++i) {
        const auto& q = rhoQ[static_cast<std::size_t>(i)];
        force(i) += (3.0 * q[static_cast<std::size_t>(n)] - 4.0 * q[static_cast<std::size_t>(n - 1)] +
                     q[static_cast<std::size_t>(n - 2)]) /
                    (2.0 * dt);
      }
    }
    result.forces.push_back(force);
    const double size = force.head<3>().norm() + force.tail<3>().norm() / std::max(body.length, 1e-12);
    const DecayMonitor::Verdict verdict = monitor.observe(n, size, t > pulseEnd + tailWindow);
    if (verdict == DecayMonitor::Verdict::Decayed) {
      result.settled = true;
      break;
    }
    if (verdict == DecayMonitor::Verdict::Growth) {
      // The force grows again although the packet has passed: cut the record where it was quietest, so that
      // the growing (non-physical) part does not enter the transform.
      result.growthDetectedAt = t;
      const auto keep = static_cast<std::size_t>(monitor.quietestStep() + 1);
      for (int i = 0; i < 6; ++i) {
        rhoQ[static_cast<std::size_t>(i)].resize(keep);
        rhoX[static_cast<std::size_t>(i)].resize(keep);
        froudeKrylov[static_cast<std::size_t>(i)].resize(keep);
      }
      result.times.resize(keep);
      result.incidentElevation.resize(keep);
      result.forces.resize(keep);
      n = monitor.quietestStep();
      break;
    }
    if (n >= maximumSteps)
      break;
    if (doubleBody) {
      kinematicForcing = (kinematic * phasor).real();
      // The dynamic update is centred half a step later (TimeDomainEngine::advanceFreeSurface).
      const double halfStep = options.centredFreeSurfaceStep ? 0.5 * dt : 0.0;
      Eigen::VectorXcd dynamicPhasor(count);
      for (Eigen::Index k = 0; k < count; ++k)
        dynamicPhasor(k) = std::polar(1.0, encounter(k) * (t + halfStep - t0));
      dynamicForcing = (dynamic * dynamicPhasor).real();
    }
    engine.advanceFreeSurface(solution.freeSurfaceVerticalVelocity, t, kinematicForcing, dynamicForcing);
    if (progress != nullptr && n % 20 == 0) {
      progress->report(0.1 + 0.9 * n / static_cast<double>(maximumSteps), "time stepping (wave packet)");
      throwIfCancelled(progress);
    }
  }
  result.tailRatio = monitor.tailRatio();
  engine.report_.steps = n;
  engine.report_.stepSeconds = secondsSince(loopStart) / std::max(1, n);
  const double recordLength = n * dt;

  const std::vector<double> outputOmegas = band.frequencies();
  for (const double omega : outputOmegas) {
    const double omegaE = deepWaterEncounter(omega, speed, heading);
    const std::complex<double> elevation = fourierTransform(result.incidentElevation, dt, omegaE);
    std::array<std::complex<double>, 6> force{};
    for (int i = 0; i < 6; ++i) {
      const std::complex<double> transform =
          fourierTransform(froudeKrylov[static_cast<std::size_t>(i)], dt, omegaE) +
          std::complex<double>(0.0, omegaE) *
              fourierTransform(rhoQ[static_cast<std::size_t>(i)], dt, omegaE) +
          fourierTransform(rhoX[static_cast<std::size_t>(i)], dt, omegaE);
      force[static_cast<std::size_t>(i)] = transform / elevation;
    }
    result.omegas.push_back(omega);
    result.omegasE.push_back(omegaE);
    result.force.push_back(force);
  }
  // Usable band (wave frequencies): resolution and time step at the high end, beach and record at the low
  // end, the packet spectrum at both (above 1 % of its peak).
  UsableRange& usable = result.usable;
  usable.min = band.omegaMin;
  usable.max = band.omegaMax;
  const auto toWave = [&](double omegaE) { return waveFrequencyOfEncounter(omegaE, speed, heading); };
  const double resolvedOmega = std::sqrt(2.0 * kPi * kGravity / (8.0 * engine.grid_->maximumRadialSpacing()));
  usable.lowerMax(resolvedOmega, "free-surface resolution");          // the incident wave itself
  usable.lowerMax(toWave(resolvedOmega), "free-surface resolution");  // the radiated (encounter) wave
  usable.lowerMax(toWave(2.0 * kPi / (20.0 * dt)), "time step");
  const double beachWidth = engine.grid_->domainSize() - engine.grid_->beachStart();
  usable.raiseMin(toWave(std::sqrt(2.0 * kPi * kGravity / beachWidth)), "beach width");
  if (!result.settled && result.tailRatio > kNegligibleTruncatedTail)
    usable.raiseMin(toWave(2.0 * 2.0 * kPi / std::max(recordLength - pulseEnd, 1e-12)), "record length");
  const double halfWidth = std::sqrt(std::log(100.0)) * 2.0 / width;  // envelope at 1 % of its peak
  usable.raiseMin(toWave(std::max(1e-9, carrier - halfWidth)), "packet spectrum");
  usable.lowerMax(toWave(carrier + halfWidth), "packet spectrum");
  result.discretisation = engine.report_;
  return result;
}

namespace {

/// What runWave records of one regular-wave run while it is stepped, and the fits at its end: the time
/// series, the snapshots of the last period, the period harmonics of FirstOrderFields, and the settling
/// checks that end the record (or extend it, TimeDomainOptions::periodLimit).
class WaveRecording {
 public:
  WaveRecording(const SeakeepingBody& body, const waves::RegularWaveParameters& waveParameters,
                const MotionModes& modes, const TimeDomainOptions& options, const WaveStepper& stepper)
      : body_(body),
        waveParameters_(waveParameters),
        modes_(modes),
        options_(options),
        omegaE_(stepper.encounterFrequency()),
        stepsPerPeriod_(stepper.stepsPerPeriod()),
        periodLimit_(std::max(options.periods, options.periodLimit)),
        steps_(stepsPerPeriod_ * options.periods),
        snapshotEvery_(std::max(1, stepsPerPeriod_ / 16)),
        rightHandSideHarmonics_(stepper.hullMesh().panelCount() + stepper.freeSurfaceMesh().panelCount(),
                                omegaE_, stepsPerPeriod_, periodLimit_),
        velocityHarmonics_(6, omegaE_, stepsPerPeriod_, periodLimit_),
        elevationHarmonics_(stepper.freeSurfaceMesh().panelCount(), omegaE_, stepsPerPeriod_, periodLimit_) {
    for (const bool free : modes.free)
      freeModes_ += free ? 1 : 0;
    result_.omega = waveParameters.omega;
    result_.omegaE = omegaE_;
    result_.waveAmplitude = waveParameters.amplitude;
    result_.modes = modes;
    result_.infiniteFrequencyAddedMass = stepper.infiniteFrequencyAddedMass();
  }

  /// The steps the record has now (it grows when the record is extended).
  int steps() const { return steps_; }

  /// Records the stepper's current step. True when the record ends here (settled, or at its period limit):
  /// the stepper must not be stepped for this run again, and finish gives the result.
  bool record(const WaveStepper& stepper) {
    const int n = stepper.stepIndex();
    const double t = stepper.time();
    // First harmonics of the source strengths and the free-surface elevation, period by period
    // (FirstOrderFields). The strengths sigma~ + xi'_j sigma_j of psi_j are linear in the right-hand side of
    // phi~ and in the velocities: their harmonics are accumulated and solved for once, in finish, so that
    // the steps need no back-substitution (TimeDomainOptions::transferSolve).
    rightHandSideHarmonics_.add(n, stepper.rightHandSide());
    velocityHarmonics_.add(n, stepper.velocities());
    elevationHarmonics_.add(n, stepper.freeSurfaceElevation());
    result_.times.push_back(t);
    result_.motions.push_back(stepper.motions());
    result_.forcesTime.push_back(stepper.force());
    result_.incidentElevation.push_back(stepper.incidentElevation());
    // Snapshots over the last period (rendering fields).
    if (n > steps_ - stepsPerPeriod_ && n % snapshotEvery_ == 0) {
      result_.snapshotTimes.push_back(t);
      result_.hullPressure.push_back(stepper.hullPressure());
      result_.freeSurfaceElevation.push_back(stepper.totalFreeSurfaceElevation());
    }
    if (n != steps_)
      return false;
    window_ = detectWindow();
    const int recorded = n / stepsPerPeriod_;
    if (window_.settled || recorded >= periodLimit_)
      return true;
    // Extend the record; the snapshots are retaken over its new last period.
    steps_ = stepsPerPeriod_ * std::min(periodLimit_, recorded + kExtensionPeriods);
    result_.snapshotTimes.clear();
    result_.hullPressure.clear();
    result_.freeSurfaceElevation.clear();
    return false;
  }

  /// The fits over the steady window and the first-order fields (after record returned true).
  WaveResult finish(const WaveStepper& stepper);

 private:
  /// Steady window from the free motions (or the forces when the body is fixed); signals that stay
  /// negligible (e.g. sway in head seas) are dropped: they would never "settle" in relative terms.
  SteadyWindow detectWindow() const {
    std::vector<std::vector<double>> detection;
    for (int j = 0; j < 6; ++j) {
      if (freeModes_ > 0 && !modes_.free[static_cast<std::size_t>(j)])
        continue;
      std::vector<double> signal;
      signal.reserve(result_.times.size());
      for (std::size_t s = 0; s < result_.times.size(); ++s)
        signal.push_back(freeModes_ > 0 ? result_.motions[s](j) : result_.forcesTime[s](j));
      detection.push_back(std::move(signal));
    }
    double largest = 0.0;
    std::vector<double> sizes;
    for (const auto& signal : detection) {
      double size = 0.0;
      for (std::size_t s = signal.size() / 2; s < signal.size(); ++s)
        size = std::max(size, std::abs(signal[s]));
      sizes.push_back(size);
      largest = std::max(largest, size);
    }
    std::vector<std::vector<double>> significant;
    for (std::size_t s = 0; s < detection.size(); ++s) {
      if (sizes[s] > 1e-3 * largest)
        significant.push_back(detection[s]);
    }
    return detectSteadyWindow(result_.times, significant, omegaE_, stepsPerPeriod_,
                              static_cast<int>(std::ceil(options_.rampPeriods)), options_.steadyTolerance,
                              options_.minimumFitPeriods);
  }

  const SeakeepingBody& body_;
  waves::RegularWaveParameters waveParameters_;
  MotionModes modes_;
  const TimeDomainOptions& options_;
  double omegaE_ = 0.0;
  int stepsPerPeriod_ = 0;
  int periodLimit_ = 0;
  int steps_ = 0;
  int snapshotEvery_ = 1;
  std::size_t freeModes_ = 0;
  PeriodHarmonics rightHandSideHarmonics_;
  PeriodHarmonics velocityHarmonics_;
  PeriodHarmonics elevationHarmonics_;
  SteadyWindow window_;
  WaveResult result_;
};

WaveResult WaveRecording::finish(const WaveStepper& stepper) {
  WaveResult result = std::move(result_);
  const SteadyWindow& window = window_;
  const double omegaE = omegaE_;
  const int stepsPerPeriod = stepsPerPeriod_;
  const MotionModes& modes = modes_;
  const Eigen::Index nF = stepper.freeSurfaceMesh().panelCount();
  for (int j = 0; j < 6; ++j) {
    std::vector<double> motion, force;
    for (std::size_t s = 0; s < result.times.size(); ++s) {
      motion.push_back(result.motions[s](j));
      force.push_back(result.forcesTime[s](j));
    }
    // A free mode without restoring (surge, sway, yaw: its row of the restoring matrix is zero) keeps the
    // drift velocity that the start-up gives it; it is fitted as a trend, not folded into the harmonic (which
    // made the tanker's free surge 11-23 % low, docs/mesh-import-wamit.md). Restored modes keep the plain
    // fit.
    const bool free = modes.free[static_cast<std::size_t>(j)];
    const bool withoutRestoring = body_.restoring.row(j).cwiseAbs().maxCoeff() == 0.0;
    result.rao[static_cast<std::size_t>(j)] =
        !free ? std::complex<double>(0.0, 0.0)
        : withoutRestoring
            ? fitHarmonicWithTrend(result.times, motion, omegaE, window.begin, window.end)
                      .complexAmplitude() /
                  waveParameters_.amplitude
            : fitHarmonic(result.times, motion, omegaE, window.begin, window.end).complexAmplitude() /
                  waveParameters_.amplitude;
    result.force[static_cast<std::size_t>(j)] =
        fitHarmonic(result.times, force, omegaE, window.begin, window.end).complexAmplitude() /
        waveParameters_.amplitude;
  }
  const int firstPeriod = static_cast<int>(window.begin) / stepsPerPeriod;
  const int lastPeriod = static_cast<int>(window.end) / stepsPerPeriod;
  FirstOrderFields& fields = result.firstOrder;
  fields.omegaE = omegaE;
  fields.freeSurfaceAround = stepper.freeSurfaceGrid().around();
  fields.hullRelativeVelocity = stepper.hullRelativeVelocity();
  fields.doubleBody = stepper.doubleBody();
  const Eigen::Index ringPanels =
      std::min<Eigen::Index>(nF, 2 * static_cast<Eigen::Index>(fields.freeSurfaceAround));
  // The step (zeta^{n+1} = zeta^n + dt d phi/dz^n, then phi^{n+1} = phi^n - g dt zeta^{n+1}) makes the
  // elevation sampled at t_n the elevation at t_n - dt/2, while the source strengths and motions belong to
  // t_n: the sampled amplitude lags by omega dt / 2 (3.7 degrees at 49 steps per period), which moved the
  // drift's waterline term by +11 % on the graded cylinder at k a = 0.5 (docs/drift.md). The fields handed
  // over are put back on the instants of the source strengths.
  const std::complex<double> halfStepLead = std::polar(1.0, 0.5 * omegaE * stepper.timeStep());
  fields.waterlineRingElevationPeriods =
      halfStepLead * elevationHarmonics_.blocks().block(0, firstPeriod, ringPanels, lastPeriod - firstPeriod);
  fields.sourceStrengthPeriods =
      stepper.strengthsOfRightHandSides(
          rightHandSideHarmonics_.blocks().middleCols(firstPeriod, lastPeriod - firstPeriod)) +
      stepper.infiniteFrequencySourceStrengths().cast<std::complex<double>>() *
          velocityHarmonics_.blocks().middleCols(firstPeriod, lastPeriod - firstPeriod);
  fields.sourceStrengths = fields.sourceStrengthPeriods.rowwise().mean();
  fields.freeSurfaceElevation = halfStepLead * elevationHarmonics_.amplitude(firstPeriod, lastPeriod);
  fields.motionPeriods = Eigen::MatrixXcd::Zero(6, lastPeriod - firstPeriod);
  fields.forcePeriods = Eigen::MatrixXcd::Zero(6, lastPeriod - firstPeriod);
  const std::size_t periodSamples = static_cast<std::size_t>(stepsPerPeriod);
  for (int j = 0; j < 6; ++j) {
    std::vector<double> motion, force;
    motion.reserve(result.times.size());
    force.reserve(result.times.size());
    for (std::size_t s = 0; s < result.times.size(); ++s) {
      motion.push_back(result.motions[s](j));
      force.push_back(result.forcesTime[s](j));
    }
    if (modes.free[static_cast<std::size_t>(j)]) {
      fields.motions(j) =
          fitHarmonicWithTrend(result.times, motion, omegaE, window.begin, window.end).complexAmplitude();
    }
    for (int p = firstPeriod; p < lastPeriod; ++p) {
      const std::size_t begin = static_cast<std::size_t>(p) * periodSamples;
      if (modes.free[static_cast<std::size_t>(j)]) {
        fields.motionPeriods(j, p - firstPeriod) =
            fitHarmonicWithTrend(result.times, motion, omegaE, begin, begin + periodSamples)
                .complexAmplitude();
      }
      fields.forcePeriods(j, p - firstPeriod) =
          fitHarmonic(result.times, force, omegaE, begin, begin + periodSamples).complexAmplitude();
    }
  }
  result.periodsUsed = window.periods;
  result.settled = window.settled;
  result.steadyStartTime = window.startTime;
  result.periodsSimulated = static_cast<int>(result.times.size() - 1) / stepsPerPeriod;
  result.discretisation = stepper.discretisation();
  result.freeSurfaceMesh = stepper.freeSurfaceMesh();
  return result;
}

}  // namespace

WaveResult runWave(const SeakeepingBody& body, const waves::RegularWaveParameters& waveParameters,
                   const MotionModes& modes, const TimeDomainOptions& options, ProgressSink* progress) {
  WaveStepper stepper(body, waveParameters, modes, options, progress);
  WaveRecording recording(body, waveParameters, modes, options, stepper);
  for (;;) {
    const int n = stepper.stepIndex();
    if (recording.record(stepper))
      break;
    stepper.step();  // throws SolverDivergenceError when the free surface or the body diverges
    if (progress != nullptr && n % 20 == 0) {
      progress->report(0.1 + 0.9 * n / static_cast<double>(recording.steps()), "time stepping (waves)");
      throwIfCancelled(progress);
    }
  }
  return recording.finish(stepper);
}

std::vector<WaveResult> runWaves(const SeakeepingBody& body,
                                 const std::vector<waves::RegularWaveParameters>& waves,
                                 const MotionModes& modes, const TimeDomainOptions& options,
                                 ProgressSink* progress) {
  std::vector<WaveResult> results(waves.size());
  if (waves.empty())
    return results;
  std::vector<WaveStepper> steppers;
  steppers.reserve(waves.size());
  steppers.emplace_back(body, waves.front(), modes, options, progress);
  for (std::size_t w = 1; w < waves.size(); ++w)
    steppers.push_back(steppers.front().sibling(waves[w]));  // InputError for a wave that cannot share
  std::vector<WaveRecording> recordings;
  recordings.reserve(waves.size());
  for (std::size_t w = 0; w < waves.size(); ++w)
    recordings.emplace_back(body, waves[w], modes, options, steppers[w]);
  const int group = static_cast<int>(waves.size());
  std::vector<std::size_t> active(waves.size());
  for (std::size_t w = 0; w < waves.size(); ++w)
    active[w] = w;
  for (;;) {
    // Runs whose record ends at this step leave the group; the others go on together.
    std::vector<std::size_t> going;
    for (const std::size_t w : active) {
      if (recordings[w].record(steppers[w])) {
        results[w] = recordings[w].finish(steppers[w]);
        results[w].discretisation.runsSharingSetUp = group;
      } else {
        going.push_back(w);
      }
    }
    active.swap(going);
    if (active.empty())
      break;
    const int n = steppers[active.front()].stepIndex();
    std::vector<WaveStepper*> pointers;
    for (const std::size_t w : active)
      pointers.push_back(&steppers[w]);
    WaveStepper::stepTogether(pointers);  // throws SolverDivergenceError as step()
    if (progress != nullptr && n % 20 == 0) {
      int steps = 0;
      for (const std::size_t w : active)
        steps = std::max(steps, recordings[w].steps());
      progress->report(0.1 + 0.9 * n / static_cast<double>(steps), "time stepping (waves, several headings)");
      throwIfCancelled(progress);
    }
  }
  return results;
}

}  // namespace helmwave::seakeeping
