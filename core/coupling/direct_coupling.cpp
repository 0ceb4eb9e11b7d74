#include "core/coupling/direct_coupling.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/seakeeping/source_field.hpp"
#include "core/waves/dispersion.hpp"

namespace helmwave::coupling {

namespace {

using Complex = std::complex<double>;

/// Complex weights w_n of the least-squares fit q(t) ~ c0 (+ c1 t) + a cos(omega t) + b sin(omega t) over the
/// sample times, so that the complex amplitude Q = a - i b (q = Re{Q e^{i omega t}}) is sum_n w_n q_n.
Eigen::VectorXcd harmonicWeights(const std::vector<double>& times, double omega, bool trend) {
  const Eigen::Index n = static_cast<Eigen::Index>(times.size());
  const int columns = trend ? 4 : 3;
  Eigen::MatrixXd basis(n, columns);
  const double centre = 0.5 * (times.front() + times.back());
  for (Eigen::Index s = 0; s < n; ++s) {
    const double t = times[static_cast<std::size_t>(s)];
    basis(s, 0) = 1.0;
    basis(s, 1) = std::cos(omega * t);
    basis(s, 2) = std::sin(omega * t);
    if (trend)
      basis(s, 3) = t - centre;
  }
  // Rows 1 and 2 of the pseudo-inverse (B^T B)^{-1} B^T.
  const Eigen::MatrixXd normal = basis.transpose() * basis;
  const Eigen::MatrixXd pseudoInverse = normal.ldlt().solve(basis.transpose());
  return pseudoInverse.row(1).transpose().cast<Complex>() -
         Complex(0.0, 1.0) * pseudoInverse.row(2).transpose();
}

}  // namespace

std::vector<std::array<Complex, 2>> harmonicRunCoefficients(const std::vector<double>& times,
                                                            const Eigen::VectorXcd& weights,
                                                            const std::vector<HarmonicRun>& runs) {
  std::vector<std::array<Complex, 2>> coefficients;
  coefficients.reserve(runs.size());
  for (const HarmonicRun& run : runs) {
    if (run.first + run.count > times.size() ||
        run.first + run.count > static_cast<std::size_t>(weights.size()))
      throw InputError("harmonic runs: a run reaches past the samples");
    Complex alpha = 0.0, beta = 0.0;
    for (std::size_t n = run.first; n < run.first + run.count; ++n) {
      const Complex w = weights(static_cast<Eigen::Index>(n));
      alpha += 0.5 * w * std::polar(1.0, run.omega * times[n]);
      beta += 0.5 * w * std::polar(1.0, -run.omega * times[n]);
    }
    coefficients.push_back({alpha, beta});
  }
  return coefficients;
}

DirectWaveLoads::DirectWaveLoads(const seakeeping::SeakeepingBody& body, const EarthWave& wave,
                                 double approachSpeed, const DirectCouplingOptions& options,
                                 ProgressSink* progress)
    : body_(body), wave_(wave), options_(options) {
  if (!(wave.amplitude > 0.0))
    throw InputError("direct coupling: the wave amplitude must be positive (calm water needs no coupling)");
  if (!(approachSpeed >= 0.0) || !std::isfinite(approachSpeed))
    throw InputError("direct coupling: the approach speed must be finite and >= 0");
  // The smallest encounter frequency over the headings of a turn at up to the approach speed.
  const double lowestEncounter = wave.omega - wave.waveNumber * approachSpeed;
  if (!(lowestEncounter > 0.2 * wave.omega)) {
    std::ostringstream message;
    message << "direct coupling: in following seas at " << approachSpeed
            << " m/s the encounter frequency of a " << wave.waveLength << " m wave falls to "
            << lowestEncounter
            << " rad/s (below 0.2 omega); the wave problem cannot follow a turn through such headings; use "
               "--coupling table";
    throw InputError(message.str());
  }
  seakeeping::TimeDomainOptions numerics = options.numerics;
  numerics.speed = approachSpeed;
  numerics.sway = 0.0;
  numerics.yawRate = 0.0;
  numerics.variableSlowState = true;
  numerics.surgeOnlySlowState = options.straightCourseWaveProblem;
  numerics.estimateReady = options.numerics.estimateReady;
  waves::RegularWaveParameters initial;
  initial.amplitude = wave.amplitude;
  initial.omega = wave.omega;
  initial.heading = relativeHeading(wave, 0.0);
  initial.speed = approachSpeed;
  stepper_ = std::make_unique<seakeeping::WaveStepper>(body, initial, options.modes, numerics, progress);
  hullPoints_ =
      seakeeping::SourceField(stepper_->hullMesh(), stepper_->freeSurfaceMesh()).hullCollocationPoints();
  const int around = stepper_->freeSurfaceGrid().around();
  waterlinePoints_.resize(around, 3);
  for (int i = 0; i < around; ++i)
    waterlinePoints_.row(i) =
        0.5 *
        (stepper_->freeSurfaceMesh().corner(i, 0) + stepper_->freeSurfaceMesh().corner(i, 1)).transpose();
  if (stepper_->doubleBody()) {
    // The drift's basic flow on the hull (the lifting double body of the run), once per unit motion.
    basic_flow::BasicFlowOptions flowOptions;
    flowOptions.trailingWake = true;
    flowOptions.antisymmetricModes = false;
    const basic_flow::BasicFlow flow(body.wetted.mesh, flowOptions);
    for (int k = 0; k < 3; ++k) {
      basic_flow::Motion unit;
      (k == 0 ? unit.u : k == 1 ? unit.v : unit.r) = 1.0;
      unitBasicVelocity_[static_cast<std::size_t>(k)] = flow.surfaceVelocity(unit);
      unitBasicNormalDerivative_[static_cast<std::size_t>(k)] = flow.normalDerivativeOfVelocity(unit);
    }
  }
  const double dt = stepper_->timeStep();
  const int warmUpSteps =
      static_cast<int>(std::ceil(options.warmUpPeriods * stepper_->stepsPerPeriod() - 1e-9));
  warmUpTime_ = warmUpSteps * dt;
  historyLength_ = static_cast<std::size_t>(std::ceil(2.0 * kPi / lowestEncounter / dt)) + 2;
  // The approach: straight course at U0, midship at X = U0 (t - T_w), Y = 0, psi = 0.
  maneuvering::BodyFrameState approach;
  approach.x = -approachSpeed * warmUpTime_;
  approach.u = approachSpeed;
  freeze(approach, 0.0);
  record();
  for (int n = 0; n < warmUpSteps; ++n) {
    stepOnce();
    if (progress != nullptr && n % 20 == 0) {
      progress->report(0.2 + 0.8 * n / static_cast<double>(warmUpSteps), "wave problem: approach course");
      throwIfCancelled(progress);
    }
  }
  refit(0.0);
}

DirectWaveLoads::~DirectWaveLoads() = default;

void DirectWaveLoads::freeze(const maneuvering::BodyFrameState& state, double seakeepingTime) {
  frozenState_ = Eigen::Vector3d(state.u, state.v, state.r);
  double heading = relativeHeading(wave_, state.psi);
  if (options_.straightCourseWaveProblem) {
    // The table's lookup point (TableWaveLoads::query): speed U along the ship's heading, no drift, no yaw.
    frozenState_ = Eigen::Vector3d(std::hypot(state.u, state.v), 0.0, 0.0);
  }
  stepper_->setSlowState(frozenState_(0), frozenState_(1), frozenState_(2));
  waves::RegularWaveParameters parameters;
  parameters.amplitude = wave_.amplitude;
  parameters.omega = wave_.omega;
  parameters.heading = heading;
  parameters.speed = frozenState_(0);
  parameters.sway = frozenState_(1);
  const waves::RegularWave body(parameters);
  // Earth phase at the midship point: omega t - k (X cos chi0 + Y sin chi0); the body-frame wave has
  // omega_e t + theta_0 there.
  const double earthPhase =
      wave_.omega * seakeepingTime -
      wave_.waveNumber * (state.x * std::cos(wave_.direction) + state.y * std::sin(wave_.direction));
  parameters.phase = std::remainder(earthPhase - body.encounterFrequency() * seakeepingTime, 2.0 * kPi);
  frozenWave_ = parameters;
  stepper_->setIncidentWave(parameters);
  // The incident drift terms of this interval, from two instants a quarter encounter period apart.
  const seakeeping::WaveStepper& s = *stepper_;
  auto interval = std::make_shared<IncidentInterval>();
  interval->omegaE = s.incidentWave().encounterFrequency();
  interval->amplitudes = drift::incidentDriftAmplitudes(s.incidentWave(), interval->omegaE, hullPoints_,
                                                        s.hullRelativeVelocity(), waterlinePoints_);
  currentIncident_ = std::move(interval);
}

void DirectWaveLoads::record() {
  const seakeeping::WaveStepper& s = *stepper_;
  Sample sample;
  sample.time = s.time();
  if (rightHandSideHistory_.cols() == 0)
    rightHandSideHistory_.resize(s.rightHandSide().size(), static_cast<Eigen::Index>(historyLength_) + 1);
  sample.rightHandSideColumn = nextRightHandSideColumn_;
  rightHandSideHistory_.col(nextRightHandSideColumn_) = s.rightHandSide();
  nextRightHandSideColumn_ = (nextRightHandSideColumn_ + 1) % rightHandSideHistory_.cols();
  sample.velocities = s.velocities();
  const Eigen::Index ring = std::min<Eigen::Index>(
      s.freeSurfaceMesh().panelCount(), 2 * static_cast<Eigen::Index>(s.freeSurfaceGrid().around()));
  sample.waterlineElevation = s.freeSurfaceElevation().head(ring);
  sample.motions = s.motions();
  sample.forces = s.force();
  sample.incident = currentIncident_;
  history_.push_back(std::move(sample));
  while (history_.size() > historyLength_)
    history_.pop_front();
}

void DirectWaveLoads::stepOnce() {
  stepper_->step();
  record();
}

void DirectWaveLoads::advance(const maneuvering::BodyFrameState& state) {
  const double target = state.time + warmUpTime_;
  const double dt = stepper_->timeStep();
  if (target < stepper_->time() - 0.5 * dt - 1e-9) {
    std::ostringstream message;
    message << "direct coupling: the maneuver went back in time (t = " << state.time << " s after "
            << stepper_->time() - warmUpTime_ << " s)";
    throw InputError(message.str());
  }
  while (stepper_->time() + 0.5 * dt <= target)
    stepOnce();
  const double period = 2.0 * kPi / waves::RegularWave(frozenWave_).encounterFrequency();
  if (stepper_->time() - lastFitTime_ >= options_.updateFraction * period - 1e-9)
    refit(state.time);
  // The pose belongs to the sample's time, which the step grid meets only to within half a step.
  freeze(state, target);
}

void DirectWaveLoads::refit(double maneuverTime) {
  const seakeeping::WaveStepper& s = *stepper_;
  const waves::RegularWave frozen(frozenWave_);
  const double omegaE = frozen.encounterFrequency();
  const double dt = s.timeStep();
  const std::size_t periodSamples =
      std::min(history_.size(), static_cast<std::size_t>(std::lround(2.0 * kPi / omegaE / dt)) + 1);
  std::vector<double> times;
  for (std::size_t k = history_.size() - periodSamples; k < history_.size(); ++k)
    times.push_back(history_[k].time);
  const Eigen::VectorXcd weights = harmonicWeights(times, omegaE, false);
  const Eigen::VectorXcd trendWeights = harmonicWeights(times, omegaE, true);
  const Sample& last = history_.back();
  // The fit of the right-hand sides: the ring of columns times the weights of its samples (zero elsewhere).
  Eigen::MatrixXd columnWeights = Eigen::MatrixXd::Zero(rightHandSideHistory_.cols(), 2);
  Eigen::Matrix<Complex, 6, 1> velocities = Eigen::Matrix<Complex, 6, 1>::Zero();
  Eigen::VectorXcd ringElevation = Eigen::VectorXcd::Zero(last.waterlineElevation.size());
  Eigen::Matrix<Complex, 6, 1> motions = Eigen::Matrix<Complex, 6, 1>::Zero();
  Eigen::Matrix<Complex, 6, 1> forces = Eigen::Matrix<Complex, 6, 1>::Zero();
  Eigen::MatrixX3cd incidentVelocity = Eigen::MatrixX3cd::Zero(hullPoints_.rows(), 3);
  Eigen::MatrixX3cd incidentConvected = Eigen::MatrixX3cd::Zero(hullPoints_.rows(), 3);
  Eigen::VectorXcd incidentElevation = Eigen::VectorXcd::Zero(waterlinePoints_.rows());
  // The incident terms, interval by interval (harmonicRunCoefficients).
  std::vector<HarmonicRun> runs;
  std::vector<const IncidentInterval*> intervals;
  for (std::size_t k = 0; k < periodSamples; ++k) {
    const IncidentInterval* interval = history_[history_.size() - periodSamples + k].incident.get();
    if (intervals.empty() || intervals.back() != interval) {
      runs.push_back(HarmonicRun{k, 0, interval->omegaE});
      intervals.push_back(interval);
    }
    ++runs.back().count;
  }
  const std::vector<std::array<Complex, 2>> runCoefficients = harmonicRunCoefficients(times, weights, runs);
  for (std::size_t run = 0; run < runs.size(); ++run) {
    const drift::IncidentDriftAmplitudes& interval = intervals[run]->amplitudes;
    const Complex alpha = runCoefficients[run][0], beta = runCoefficients[run][1];
    incidentVelocity += alpha * interval.velocity + beta * interval.velocity.conjugate();
    incidentConvected += alpha * interval.convectedVelocity + beta * interval.convectedVelocity.conjugate();
    incidentElevation += alpha * interval.waterlineElevation + beta * interval.waterlineElevation.conjugate();
  }
  for (std::size_t k = 0; k < periodSamples; ++k) {
    const Sample& sample = history_[history_.size() - periodSamples + k];
    const Eigen::Index index = static_cast<Eigen::Index>(k);
    columnWeights(sample.rightHandSideColumn, 0) = weights(index).real();
    columnWeights(sample.rightHandSideColumn, 1) = weights(index).imag();
    velocities += weights(index) * sample.velocities.cast<Complex>();
    ringElevation += weights(index) * sample.waterlineElevation.cast<Complex>();
    motions += trendWeights(index) * sample.motions.cast<Complex>();
    forces += weights(index) * sample.forces.cast<Complex>();
  }
  for (int j = 0; j < 6; ++j)
    if (!options_.modes.free[static_cast<std::size_t>(j)])
      motions(j) = 0.0;
  // The strengths of phi~ + xi'_j psi_j are linear in the right-hand side and the velocities: one solve per
  // fit instead of one per step (seakeeping::TimeDomainOptions::transferSolve).
  const Eigen::MatrixXd fittedParts = rightHandSideHistory_ * columnWeights;
  const Eigen::VectorXcd rightHandSide =
      fittedParts.col(0).cast<Complex>() + Complex(0.0, 1.0) * fittedParts.col(1);
  const Eigen::VectorXcd strengths = s.strengthsOfRightHandSides(rightHandSide) +
                                     s.infiniteFrequencySourceStrengths().cast<Complex>() * velocities;
  // The elevation sampled at t_n belongs to t_n - dt/2 (seakeeping::FirstOrderFields).
  ringElevation *= std::polar(1.0, 0.5 * omegaE * dt);

  seakeeping::WaveResult result;
  result.omega = wave_.omega;
  result.omegaE = omegaE;
  result.waveAmplitude = wave_.amplitude;
  result.modes = options_.modes;
  for (int j = 0; j < 6; ++j)
    result.force[static_cast<std::size_t>(j)] = forces(j) / wave_.amplitude;
  seakeeping::FirstOrderFields& fields = result.firstOrder;
  fields.omegaE = omegaE;
  fields.sourceStrengths = strengths;
  fields.sourceStrengthPeriods = strengths;
  fields.motions = motions;
  fields.motionPeriods = motions;
  fields.forcePeriods = forces;
  fields.freeSurfaceElevation = Eigen::VectorXcd::Zero(s.freeSurfaceMesh().panelCount());
  fields.freeSurfaceElevation.head(ringElevation.size()) = ringElevation;
  fields.waterlineRingElevationPeriods = ringElevation;
  fields.hullRelativeVelocity = s.hullRelativeVelocity();
  fields.doubleBody = s.doubleBody();
  fields.freeSurfaceAround = s.freeSurfaceGrid().around();
  result.freeSurfaceMesh = s.freeSurfaceMesh();
  result.discretisation = s.discretisation();

  drift::MeanDriftOptions driftOptions = options_.drift;
  driftOptions.rho = options_.numerics.rho;
  driftOptions.farField = false;
  driftOptions.yawRate = frozenState_(2);
  driftOptions.incidentVelocity = incidentVelocity;
  driftOptions.incidentConvectedVelocity = incidentConvected;
  driftOptions.incidentWaterlineElevation = incidentElevation;
  driftOptions.fieldCache = &driftField_;
  if (s.doubleBody()) {
    driftOptions.basicFlowVelocity = Eigen::MatrixX3d::Zero(unitBasicVelocity_[0].rows(), 3);
    driftOptions.basicFlowNormalDerivative = driftOptions.basicFlowVelocity;
    for (int k = 0; k < 3; ++k) {
      driftOptions.basicFlowVelocity += frozenState_(k) * unitBasicVelocity_[static_cast<std::size_t>(k)];
      driftOptions.basicFlowNormalDerivative +=
          frozenState_(k) * unitBasicNormalDerivative_[static_cast<std::size_t>(k)];
    }
  }
  const drift::MeanDriftLoads mean = drift::computeMeanDrift(body_, result, frozenWave_, driftOptions);
  const seakeeping::Vector6d total = mean.nearField.total();
  loads_.X = total(0);
  loads_.Y = total(1);
  loads_.N = drift::yawMomentAboutOrigin(total, body_.reference);
  lastFitTime_ = s.time();
  DirectCouplingRecord entry;
  entry.time = maneuverTime;
  entry.encounterFrequency = omegaE;
  entry.relativeHeading = frozenWave_.heading;
  entry.loads = loads_;
  entry.heaveAmplitude = std::abs(motions(2));
  entry.rollAmplitude = std::abs(motions(3));
  entry.pitchAmplitude = std::abs(motions(4));
  entry.sharpEdgeShare = mean.sharpEdgeShare;
  records_.push_back(entry);
}

double DirectWaveLoads::timeStep() const {
  return stepper_->timeStep();
}

Eigen::Index DirectWaveLoads::hullPanels() const {
  return stepper_->hullMesh().panelCount();
}

Eigen::Index DirectWaveLoads::freeSurfacePanels() const {
  return stepper_->freeSurfaceMesh().panelCount();
}

int DirectWaveLoads::steps() const {
  return stepper_->stepIndex();
}

double DirectWaveLoads::secondsPerStep() const {
  return stepper_->discretisation().stepSeconds;
}

maneuvering::ExternalLoadFunction externalLoadFunction(const DirectWaveLoads& loads) {
  return [&loads](const maneuvering::BodyFrameState&) { return loads.loads(); };
}

maneuvering::AcceptedStepFunction acceptedStepFunction(DirectWaveLoads& loads) {
  return [&loads](const maneuvering::BodyFrameState& state) { loads.advance(state); };
}

std::size_t recordsWithSharpEdgeShare(const std::vector<DirectCouplingRecord>& records) {
  return static_cast<std::size_t>(std::count_if(records.begin(), records.end(), [](const auto& entry) {
    return entry.sharpEdgeShare >= drift::kSharpEdgeShareWarning;
  }));
}

double largestSharpEdgeShare(const std::vector<DirectCouplingRecord>& records) {
  double largest = 0.0;
  for (const DirectCouplingRecord& entry : records)
    largest = std::max(largest, entry.sharpEdgeShare);
  return largest;
}

}  // namespace helmwave::coupling
