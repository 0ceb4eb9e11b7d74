#include "core/seakeeping/time_domain_stepper.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/seakeeping/time_domain_engine.hpp"

namespace helmwave::seakeeping {

namespace {

using Complex = std::complex<double>;

/// The wave seen in the frame moving at the run's speed (and sway velocity).
waves::RegularWave waveAtSpeed(const waves::RegularWaveParameters& wave, const TimeDomainOptions& options) {
  waves::RegularWaveParameters parameters = wave;
  parameters.speed = options.speed;
  parameters.sway = options.sway;
  return waves::RegularWave(parameters);
}

}  // namespace

WaveStepper::WaveStepper(const SeakeepingBody& body, const waves::RegularWaveParameters& waveParameters,
                         const MotionModes& modes, const TimeDomainOptions& options, ProgressSink* progress)
    : wave_(waveAtSpeed(waveParameters, options)), modes_(modes), restoring_(body.restoring) {
  const waves::RegularWaveParameters& parameters = wave_.parameters();
  const double omegaE = wave_.encounterFrequency();
  if (!(omegaE > 1e-6 * parameters.omega)) {
    std::ostringstream message;
    message << "seakeeping: the encounter frequency " << omegaE
            << " rad/s is not positive (following seas faster than the wave); not supported";
    throw InputError(message.str());
  }
  engine_ = detail::CopiedPointer<detail::TimeDomainEngine>(std::make_unique<detail::TimeDomainEngine>(
      body, omegaE, wave_.waveLength(), options, progress, nullptr, options.transferSolve));
  detail::TimeDomainEngine& engine = *engine_;
  engine.divergenceLimit_ = 1e3 * parameters.amplitude * std::max(1.0, wave_.waveNumber() * body.length);
  // The motions' own limits: 100 times the wave amplitude (translations, m) and 100 times the wave slope
  // k zeta_a (rotations, rad), each times max(1, k L); far above any response of the linear problem, and
  // reached long before the free-surface limit when a mode of the body equations grows.
  const double scale = 1e2 * parameters.amplitude * std::max(1.0, wave_.waveNumber() * body.length);
  motionLimits_ << scale, scale, scale, scale * wave_.waveNumber(), scale * wave_.waveNumber(),
      scale * wave_.waveNumber();
  const Eigen::Index nH = engine.nH_;
  const Eigen::Index nF = engine.nF_;
  const double rho = options.rho;
  const bool moving = engine.moving_;

  // Infinite-frequency potentials psi_j (d psi/dn = n_j, psi = 0 on z = 0), A_inf and the convective matrix.
  psiVertical_.resize(nF, 6);
  psiHull_.resize(nH, 6);
  psiHullConvective_ = Eigen::MatrixXd::Zero(nH, 6);
  psiStrengths_.resize(nH + nF, 6);
  {
    RankineSolution solution;
    const Eigen::VectorXd zeroSurface = Eigen::VectorXd::Zero(nF);
    for (int j = 0; j < 6; ++j) {
      engine.problem_->solve(engine.normals_.col(j), zeroSurface, solution);
      psiVertical_.col(j) = solution.freeSurfaceVerticalVelocity;
      psiHull_.col(j) = solution.hullPotential;
      psiStrengths_.col(j) = solution.sourceStrengths;
      if (moving) {
        psiHullConvective_.col(j) = solution.hullPotentialX;
        if (solution.hullDirectionalDerivatives.cols() > 0)
          psiDirectional_.push_back(solution.hullDirectionalDerivatives);
        convectiveDamping_.col(j) =
            rho * engine.convectiveIntegral(solution.hullPotential, solution.hullPotentialX);
      }
      for (int i = 0; i < 6; ++i)
        infiniteAddedMass_(i, j) = -rho * engine.weightedNormals_.col(i).dot(solution.hullPotential);
    }
  }
  for (int j = 0; j < 6; ++j) {
    if (modes.free[static_cast<std::size_t>(j)])
      free_.push_back(j);
  }
  mass_ = body.mass;
  if (body.rollDampingFraction > 0.0 && body.restoring(3, 3) > 0.0) {
    viscousDamping_(3, 3) = 2.0 * body.rollDampingFraction *
                            std::sqrt((body.mass(3, 3) + infiniteAddedMass_(3, 3)) * body.restoring(3, 3));
  }
  factorInertia();
  rampLength_ = options.rampPeriods * 2.0 * kPi / omegaE;
  engine.elevation_ = Eigen::VectorXd::Zero(nF);
  engine.potential_ = Eigen::VectorXd::Zero(nF);
  hullCondition_.resize(nH);
  incidentPressure_.resize(nH);
  // The functionals of the lean solve: the impulse, and the convective integral per steady flow.
  const Eigen::Index n = nH + nF;
  functionalRows_ = Eigen::MatrixXd::Zero(moving ? 12 : 6, n);
  functionalRows_.topRows(6) = engine.problem_->functionalRows(0, engine.weightedNormals_);
  if (moving) {
    const std::size_t flows = engine.unitFlows_.empty() ? 1 : engine.unitFlows_.size();
    for (std::size_t k = 0; k < flows; ++k) {
      if (engine.convectiveForce_ == ConvectiveForceForm::TuckMTerms) {
        // -int m_i phi dS, with the m-terms of unit flow k (they superpose like the flows).
        const Eigen::MatrixXd weightedMTerms =
            engine.unitFlows_.empty() ? engine.weightedMTerms_
                                      : Eigen::MatrixXd(engine.unitFlows_[k].mTerms.array().colwise() *
                                                        engine.hull_.areas().array());
        flowConvectiveRows_.push_back(-engine.problem_->functionalRows(0, weightedMTerms));
      } else {
        flowConvectiveRows_.push_back(
            engine.problem_->functionalRows(1 + static_cast<int>(k), engine.weightedNormals_));
      }
    }
  }
  if (engine.options_.transferSolve) {
    if (progress != nullptr)
      progress->report(0.09, "transfer form of the free-surface rows");
    const detail::Clock::time_point transferStart = detail::Clock::now();
    engine.problem_->useTransferForm();
    functionalRows_.topRows(6) = engine.problem_->transferRows(functionalRows_.topRows(6));
    for (Eigen::MatrixXd& rows : flowConvectiveRows_)
      rows = engine.problem_->transferRows(rows);
    updateTransferMTerms();
    engine.report_.setupSeconds += detail::secondsSince(transferStart);
    throwIfCancelled(progress);
  }
  if (moving)
    combineConvectiveRows();
  rightHandSide_.resize(n);
  kinematicForcing_ = Eigen::VectorXd::Zero(engine.doubleBody_ ? nF : 0);
  dynamicForcing_ = Eigen::VectorXd::Zero(engine.doubleBody_ ? nF : 0);
  evaluate();
}

WaveStepper::~WaveStepper() = default;
WaveStepper::WaveStepper(WaveStepper&&) noexcept = default;
WaveStepper& WaveStepper::operator=(WaveStepper&&) noexcept = default;
WaveStepper::WaveStepper(const WaveStepper&) = default;

WaveStepper WaveStepper::sibling(const waves::RegularWaveParameters& waveParameters) const {
  if (step_ != 0)
    throw InputError("seakeeping: a sibling run is made from a run at step 0");
  const waves::RegularWave wave = waveAtSpeed(waveParameters, engine_->options_);
  const waves::RegularWaveParameters& current = wave_.parameters();
  const waves::RegularWaveParameters& given = wave.parameters();
  const double omegaE = wave_.encounterFrequency();
  if (given.omega != current.omega || given.amplitude != current.amplitude || given.depth != current.depth ||
      !(std::abs(wave.encounterFrequency() - omegaE) <= 1e-12 * omegaE)) {
    std::ostringstream message;
    message
        << "seakeeping: a sibling run needs the frequency, amplitude, depth and encounter frequency of the "
           "run it shares its set-up with (omega_e "
        << omegaE << " rad/s; the wave at heading " << given.heading << " rad gives "
        << wave.encounterFrequency() << " rad/s)";
    throw InputError(message.str());
  }
  WaveStepper other(*this);
  other.wave_ = wave;
  other.incidentHarmonicsCurrent_ = false;
  // Step 0 again in the new wave: a calm free surface, the body at rest, the impulse history empty.
  other.impulse_ = {Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero()};
  other.stepSeconds_ = 0.0;
  other.evaluate();
  return other;
}

int WaveStepper::runsSharingSetUp() const {
  return static_cast<int>(engine_->problem_.use_count());
}

void WaveStepper::stepTogether(const std::vector<WaveStepper*>& steppers) {
  if (steppers.empty())
    return;
  const WaveStepper& first = *steppers.front();
  for (const WaveStepper* stepper : steppers) {
    if (stepper->engine_->problem_ != first.engine_->problem_ || stepper->step_ != first.step_)
      throw InputError("seakeeping: runs stepped together must share one set-up and be at the same step");
  }
  const detail::Clock::time_point start = detail::Clock::now();
  const Eigen::Index k = static_cast<Eigen::Index>(steppers.size());
  for (WaveStepper* stepper : steppers) {
    stepper->advanceState();
    stepper->prepareEvaluation();
  }
  const bool batched = k > 1 && std::all_of(steppers.begin(), steppers.end(), [](const WaveStepper* stepper) {
                         return stepper->hullColumnsPrecomputed_;
                       });
  if (batched) {
    // The group's matrices live in the first run and are reused from step to step.
    WaveStepper& lead = *steppers.front();
    const detail::TimeDomainEngine& engine = *lead.engine_;
    const Eigen::Index n = engine.nH_ + engine.nF_;
    Eigen::MatrixXd& rightHandSides = lead.groupRightHandSides_;
    Eigen::MatrixXd& hullColumnsProducts = lead.groupHullColumnsProducts_;
    Eigen::MatrixXd& verticalVelocities = lead.groupVerticalVelocities_;
    Eigen::MatrixXd& functionals = lead.groupFunctionals_;
    rightHandSides.resize(n, k);
    hullColumnsProducts.resize(engine.nF_, k);
    for (Eigen::Index c = 0; c < k; ++c) {
      const WaveStepper& stepper = *steppers[static_cast<std::size_t>(c)];
      rightHandSides.col(c) = stepper.rightHandSide_;
      hullColumnsProducts.col(c) = stepper.transferHullProduct_;
    }
    // One functional-row matrix for all: rows 0-5 depend on the hull only, rows 6-11 on the slow state, which
    // siblings share.
    engine.problem_->solveFreeSurfaceMany(rightHandSides, hullColumnsProducts, lead.functionalRows_,
                                          verticalVelocities, functionals);
    for (Eigen::Index c = 0; c < k; ++c) {
      WaveStepper& stepper = *steppers[static_cast<std::size_t>(c)];
      RankineSolution& solution = stepper.solution_;
      solution.sourceStrengths.resize(0);
      solution.freeSurfaceVerticalVelocity = verticalVelocities.col(c);
      solution.hullPotential.resize(0);
      solution.hullPotentialX.resize(0);
      solution.hullDirectionalDerivatives.resize(0, 0);
      stepper.functionals_ = functionals.col(c);
      stepper.hullOutputsCurrent_ = false;
    }
  } else {
    for (WaveStepper* stepper : steppers)
      stepper->solveCurrentStep();
  }
  for (WaveStepper* stepper : steppers)
    stepper->completeEvaluation();
  const double share = detail::secondsSince(start) / static_cast<double>(k);
  for (WaveStepper* stepper : steppers)
    stepper->stepSeconds_ += share;
}

void WaveStepper::factorInertia() {
  const Eigen::Index nFree = static_cast<Eigen::Index>(free_.size());
  // Velocity-proportional forces (-D xi', D = B_v - K_w) are taken implicitly: at the mean of the old and the
  // new velocity, (M + A_inf + dt/2 D) xi'' = F - C xi - D xi'^n (TimeDomainOptions::
  // trapezoidalVelocityDamping; second order, since the symplectic-Euler velocity is staggered by half a
  // step), or at the new velocity, (M + A_inf + dt D) xi'' = ...; either keeps strong convective terms at
  // speed stable.
  velocityDamping_ = viscousDamping_ - convectiveDamping_;
  const double dampingWeight = engine_->options_.trapezoidalVelocityDamping ? 0.5 : 1.0;
  Eigen::MatrixXd inertia(nFree, nFree);
  for (Eigen::Index a = 0; a < nFree; ++a) {
    for (Eigen::Index b = 0; b < nFree; ++b) {
      const int i = free_[static_cast<std::size_t>(a)], j = free_[static_cast<std::size_t>(b)];
      inertia(a, b) = mass_(i, j) + infiniteAddedMass_(i, j);
      inertia(a, b) += dampingWeight * engine_->dt_ * velocityDamping_(i, j);
    }
  }
  inertiaSolver_.compute(inertia);
}

void WaveStepper::combineConvectiveRows() {
  const detail::TimeDomainEngine& engine = *engine_;
  if (engine.unitFlows_.empty()) {
    functionalRows_.bottomRows(6) = flowConvectiveRows_.front();
    return;
  }
  functionalRows_.bottomRows(6).setZero();
  for (std::size_t k = 0; k < flowConvectiveRows_.size(); ++k)
    functionalRows_.bottomRows(6) += engine.slowState_(static_cast<Eigen::Index>(k)) * flowConvectiveRows_[k];
}

void WaveStepper::setSlowState(double u, double v, double r) {
  detail::TimeDomainEngine& engine = *engine_;
  engine.applySlowState(u, v, r);
  combineConvectiveRows();
  incidentHarmonicsCurrent_ = false;
  updateTransferMTerms();
  const Eigen::Vector3d weights(u, v, r);
  for (int j = 0; j < 6; ++j) {
    const Eigen::MatrixXd& directional = psiDirectional_[static_cast<std::size_t>(j)];
    psiHullConvective_.col(j) = directional * weights.head(directional.cols());  // one column if surge only
    convectiveDamping_.col(j) =
        engine.options_.rho * engine.convectiveIntegral(psiHull_.col(j), psiHullConvective_.col(j));
  }
  factorInertia();
}

Eigen::Vector3d WaveStepper::slowState() const {
  return engine_->slowState_;
}

void WaveStepper::setIncidentWave(const waves::RegularWaveParameters& parameters) {
  const waves::RegularWaveParameters& current = wave_.parameters();
  if (parameters.omega != current.omega || parameters.amplitude != current.amplitude ||
      parameters.depth != current.depth) {
    throw InputError(
        "seakeeping: a new incident wave must keep the frequency, amplitude and depth of the run");
  }
  wave_ = waves::RegularWave(parameters);
  incidentHarmonicsCurrent_ = false;
}

void WaveStepper::incidentForcingAt(const waves::RegularWave& wave, double t,
                                    IncidentForcing& forcing) const {
  const detail::TimeDomainEngine& engine = *engine_;
  const Eigen::Index nH = engine.nH_;
  const double rho = engine.options_.rho;
  const basic_flow::Motion frame{engine.slowState_(0), engine.slowState_(1), engine.slowState_(2)};
  const Eigen::MatrixX3d& centroids = engine.hull_.centroids();
  forcing.hullCondition.resize(nH);
  forcing.hullPressure.resize(nH);
  for (Eigen::Index p = 0; p < nH; ++p) {
    const Eigen::Vector3d x = centroids.row(p).transpose();
    const Eigen::Vector3d incidentVelocity = wave.velocity(x, t);
    forcing.hullCondition(p) = -engine.hull_.normals().row(p).dot(incidentVelocity.transpose());
    forcing.hullPressure(p) = wave.dynamicPressure(x, t, rho);
    if (engine.doubleBody_) {
      // p_I = -rho (d/dt + W.grad) phi_I: the Neumann-Kelvin part is dynamicPressure; the double body adds
      // -rho grad Phi_B . grad phi_I, grad Phi_B = W + V(x), V = (u - r y, v + r x, 0).
      const Eigen::Vector3d basicVelocity =
          engine.hullRelativeVelocity_.row(p).transpose() + frame.bodyVelocity(x);
      forcing.hullPressure(p) -= rho * basicVelocity.dot(incidentVelocity);
    }
  }
  if (!engine.doubleBody_) {
    forcing.kinematic.resize(0);
    forcing.dynamic.resize(0);
    return;
  }
  // The incident wave satisfies the Neumann-Kelvin free-surface conditions; in the double-body ones it
  // leaves the forcing Phi_zz zeta_I - grad Phi_B . grad zeta_I (kinematic) and -grad Phi_B . grad phi_I
  // (dynamic) on the disturbance (docs/seakeeping.md).
  const Eigen::Index nF = engine.nF_;
  const Eigen::MatrixX3d& surfaceCentroids = engine.grid_->mesh().centroids();
  forcing.kinematic.resize(nF);
  forcing.dynamic.resize(nF);
  for (Eigen::Index p = 0; p < nF; ++p) {
    const double x = surfaceCentroids(p, 0), y = surfaceCentroids(p, 1);
    const Eigen::Vector2d elevationGradient = wave.elevationGradient(x, y, t);
    const Eigen::Vector2d basicVelocity = engine.basicFlowSurfaceVelocity_.row(p).transpose();
    forcing.kinematic(p) =
        engine.surfaceStrain_(p) * wave.elevation(x, y, t) - basicVelocity.dot(elevationGradient);
    forcing.dynamic(p) = -basicVelocity.dot(wave.velocity(Eigen::Vector3d(x, y, 0.0), t).head<2>());
  }
}

void WaveStepper::refreshIncidentHarmonics() {
  if (incidentHarmonicsCurrent_)
    return;
  // q(t) = A cos(omega_e t + theta) gives Q = A e^{i theta} = q(0) + i q(0 with the wave's phase less
  // pi/2), for any omega_e.
  IncidentForcing inPhase;
  IncidentForcing quadrature;
  incidentForcingAt(wave_, 0.0, inPhase);
  waves::RegularWaveParameters shifted = wave_.parameters();
  shifted.phase -= 0.5 * kPi;
  incidentForcingAt(waves::RegularWave(shifted), 0.0, quadrature);
  const Complex i(0.0, 1.0);
  incidentHarmonics_.hullCondition = inPhase.hullCondition.cast<Complex>() + i * quadrature.hullCondition;
  incidentHarmonics_.hullPressure = inPhase.hullPressure.cast<Complex>() + i * quadrature.hullPressure;
  incidentHarmonics_.kinematic = inPhase.kinematic.cast<Complex>() + i * quadrature.kinematic;
  incidentHarmonics_.dynamic = inPhase.dynamic.cast<Complex>() + i * quadrature.dynamic;
  const detail::TimeDomainEngine& engine = *engine_;
  if (engine.problem_->transferForm()) {
    Eigen::MatrixXd parts(engine.nH_, 2);
    parts.col(0) = inPhase.hullCondition;
    parts.col(1) = quadrature.hullCondition;
    const Eigen::MatrixXd product = engine.problem_->transferHullColumns(parts);
    transferIncident_ = product.col(0).cast<Complex>() + i * product.col(1);
  }
  incidentHarmonicsCurrent_ = true;
}

void WaveStepper::updateTransferMTerms() {
  const detail::TimeDomainEngine& engine = *engine_;
  if (!engine.problem_->transferForm() || !engine.moving_) {
    transferMTerms_.resize(0, 0);
    return;
  }
  if (engine.unitFlows_.empty()) {
    transferMTerms_ = engine.problem_->transferHullColumns(engine.mTerms_);
    return;
  }
  // The m-terms are the unit flows' superposed with the slow state (TimeDomainEngine::superposedFlow).
  if (unitTransferMTerms_.empty())
    for (const detail::TimeDomainEngine::SteadyFlowFields& unitFlow : engine.unitFlows_)
      unitTransferMTerms_.push_back(engine.problem_->transferHullColumns(unitFlow.mTerms));
  transferMTerms_ = Eigen::MatrixXd::Zero(engine.nF_, 6);
  for (std::size_t k = 0; k < unitTransferMTerms_.size(); ++k)
    transferMTerms_ += engine.slowState_(static_cast<Eigen::Index>(k)) * unitTransferMTerms_[k];
}

void WaveStepper::evaluate() {
  prepareEvaluation();
  solveCurrentStep();
  completeEvaluation();
}

void WaveStepper::prepareEvaluation() {
  detail::TimeDomainEngine& engine = *engine_;
  const Eigen::Index nH = engine.nH_;
  const bool moving = engine.moving_;
  const int n = step_;
  const double t = n * engine.dt_;
  const double r = detail::Ramp{rampLength_}.value(t);
  ramp_ = r;
  refreshIncidentHarmonics();
  hullColumnsPrecomputed_ = engine.problem_->transferForm() && transferIncident_.size() == engine.nF_ &&
                            (!moving || transferMTerms_.rows() == engine.nF_);
  {
    const Complex rotation = r * std::polar(1.0, wave_.encounterFrequency() * t);
    hullCondition_ = (incidentHarmonics_.hullCondition * rotation).real();
    incidentPressure_ = (incidentHarmonics_.hullPressure * rotation).real();
    if (hullColumnsPrecomputed_)
      transferHullProduct_ = (transferIncident_ * rotation).real();
  }
  if (moving) {
    hullCondition_ += engine.mTerms_ * position_;
    if (hullColumnsPrecomputed_)
      transferHullProduct_ += transferMTerms_ * position_;
  }
  if (n > 0) {
    secondPreviousRightHandSide_.swap(previousRightHandSide_);
    previousRightHandSide_.swap(rightHandSide_);
  }
  rightHandSide_.resize(nH + engine.nF_);
  rightHandSide_.head(nH) = hullCondition_;
  rightHandSide_.tail(engine.nF_) = engine.potential_;
}

void WaveStepper::solveCurrentStep() {
  detail::TimeDomainEngine& engine = *engine_;
  engine.problem_->solveFreeSurface(hullCondition_, engine.potential_, functionalRows_, solution_,
                                    functionals_, hullColumnsPrecomputed_ ? &transferHullProduct_ : nullptr);
  hullOutputsCurrent_ = false;
}

void WaveStepper::completeEvaluation() {
  detail::TimeDomainEngine& engine = *engine_;
  const double rho = engine.options_.rho;
  const bool moving = engine.moving_;
  const double dt = engine.dt_;
  const int n = step_;
  const double t = n * dt;
  const double r = ramp_;
  const Vector6d p0 = rho * functionals_.head<6>();
  impulse_[0] = impulse_[1];
  impulse_[1] = impulse_[2];
  impulse_[2] = p0;
  Vector6d impulseRate = Vector6d::Zero();
  if (n >= 2) {
    impulseRate = (3.0 * impulse_[2] - 4.0 * impulse_[1] + impulse_[0]) / (2.0 * dt);
  } else if (n == 1) {
    impulseRate = (impulse_[2] - impulse_[1]) / dt;
  }
  Vector6d froudeKrylov = -(engine.weightedNormals_.transpose() * incidentPressure_);
  Vector6d convective = Vector6d::Zero();
  if (moving)
    convective = rho * functionals_.segment<6>(6);
  acceleration_ = Vector6d::Zero();
  const Eigen::Index nFree = static_cast<Eigen::Index>(free_.size());
  if (nFree > 0) {
    const Vector6d rightHandSide =
        froudeKrylov + impulseRate + convective - restoring_ * position_ - velocityDamping_ * velocity_;
    Eigen::VectorXd reduced(nFree);
    for (Eigen::Index a = 0; a < nFree; ++a)
      reduced(a) = rightHandSide(free_[static_cast<std::size_t>(a)]);
    const Eigen::VectorXd solved = inertiaSolver_.solve(reduced);
    for (Eigen::Index a = 0; a < nFree; ++a)
      acceleration_(free_[static_cast<std::size_t>(a)]) = solved(a);
  }
  // The symplectic-Euler velocity belongs to t_n - dt/2 (velocity_ = (xi^n - xi^(n-1)) / dt); the mean of it
  // and the next one is the velocity at t_n, to second order. Everything that needs the velocity at the
  // instant of this step (the free surface's kinematic forcing by psi_j, the force, the harmonics that
  // FirstOrderFields hands to the drift) takes this one: with the staggered one the body's radiation lagged
  // the fluid by omega dt / 2, an error of first order in dt (the floating hemisphere's drift at K a = 1
  // moved by 13 % from 40 to 640 steps per period; docs/drift.md).
  velocityAtStep_ = velocity_ + 0.5 * dt * acceleration_;
  // Hydrodynamic force, the A_inf xi'' part included.
  force_ = froudeKrylov + impulseRate + convective + convectiveDamping_ * velocityAtStep_ -
           infiniteAddedMass_ * acceleration_;
  incidentElevation_ = r * wave_.elevation(0.0, 0.0, t);
  Eigen::Index worstMode = 0;
  const double worstRatio = position_.cwiseAbs().cwiseQuotient(motionLimits_).maxCoeff(&worstMode);
  if (!position_.allFinite() || worstRatio > 1.0) {
    static const char* const kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    std::ostringstream message;
    message << "seakeeping: the body motion diverged at t = " << t << " s (" << kModeNames[worstMode] << " "
            << position_(worstMode) << (worstMode < 3 ? " m" : " rad") << ", limit "
            << motionLimits_(worstMode) << "); likely cause: time step " << dt
            << " s too large, a mode without restoring left free, or an unstable slow state (u, v, r) = ("
            << engine.slowState_(0) << ", " << engine.slowState_(1) << ", " << engine.slowState_(2) << ")";
    throw SolverDivergenceError(message.str());
  }
}

void WaveStepper::ensureStrengths() const {
  if (solution_.sourceStrengths.size() == rightHandSide_.size())
    return;
  solution_.sourceStrengths = rightHandSide_;
  engine_->problem_->solveStrengthsInPlace(solution_.sourceStrengths);
}

Eigen::MatrixXcd WaveStepper::strengthsOfRightHandSides(const Eigen::MatrixXcd& rightHandSides) const {
  return engine_->problem_->solveStrengths(rightHandSides);
}

const RankineSolution& WaveStepper::solution() const {
  ensureStrengths();
  if (!hullOutputsCurrent_) {
    engine_->problem_->evaluateHullOutputs(solution_);
    hullOutputsCurrent_ = true;
  }
  return solution_;
}

void WaveStepper::step() {
  const detail::Clock::time_point start = detail::Clock::now();
  advanceState();
  evaluate();
  stepSeconds_ += detail::secondsSince(start);
}

void WaveStepper::advanceState() {
  detail::TimeDomainEngine& engine = *engine_;
  const double dt = engine.dt_;
  const double t = time();
  const double r = ramp_;
  const Eigen::VectorXd verticalVelocity =
      solution_.freeSurfaceVerticalVelocity + psiVertical_ * velocityAtStep_;
  if (engine.doubleBody_) {
    refreshIncidentHarmonics();
    const Complex rotation = r * std::polar(1.0, wave_.encounterFrequency() * t);
    kinematicForcing_ = (incidentHarmonics_.kinematic * rotation).real();
    // The dynamic update is centred half a step later (TimeDomainEngine::advanceFreeSurface).
    const double dynamicTime = engine.options_.centredFreeSurfaceStep ? t + 0.5 * dt : t;
    const Complex dynamicRotation = detail::Ramp{rampLength_}.value(dynamicTime) *
                                    std::polar(1.0, wave_.encounterFrequency() * dynamicTime);
    dynamicForcing_ = (incidentHarmonics_.dynamic * dynamicRotation).real();
  }
  engine.advanceFreeSurface(verticalVelocity, t, kinematicForcing_, dynamicForcing_);
  secondPreviousVelocity_ = previousVelocity_;
  previousVelocity_ = velocityAtStep_;
  velocity_ += dt * acceleration_;
  position_ += dt * velocity_;
  ++step_;
}

double WaveStepper::timeStep() const {
  return engine_->dt_;
}

int WaveStepper::stepsPerPeriod() const {
  return engine_->stepsPerPeriod_;
}

const Eigen::VectorXd& WaveStepper::freeSurfaceElevation() const {
  return engine_->elevation_;
}

const Eigen::VectorXd& WaveStepper::freeSurfacePotential() const {
  return engine_->potential_;
}

Eigen::VectorXd WaveStepper::totalFreeSurfaceElevation() const {
  const Eigen::MatrixX3d& surfaceCentroids = engine_->grid_->mesh().centroids();
  const double t = time();
  Eigen::VectorXd elevation = engine_->elevation_;
  for (Eigen::Index p = 0; p < elevation.size(); ++p)
    elevation(p) += ramp_ * wave_.elevation(surfaceCentroids(p, 0), surfaceCentroids(p, 1), t);
  return elevation;
}

Eigen::VectorXd WaveStepper::hullPressure() const {
  const double rho = engine_->options_.rho;
  // phi~ + xi'_j psi_j on the hull at this step and the previous two (zero before step 0).
  const RankineSolution& current = solution();
  const Eigen::VectorXd total = current.hullPotential + psiHull_ * velocityAtStep_;
  const auto totalAt = [this, &total](const Eigen::VectorXd& rightHandSide, const Vector6d& velocity) {
    if (rightHandSide.size() == 0)
      return Eigen::VectorXd::Zero(total.size()).eval();
    RankineSolution earlier;
    earlier.sourceStrengths = rightHandSide;
    engine_->problem_->solveStrengthsInPlace(earlier.sourceStrengths);
    engine_->problem_->evaluateHullOutputs(earlier);
    return (earlier.hullPotential + psiHull_ * velocity).eval();
  };
  const Eigen::VectorXd previousTotal = totalAt(previousRightHandSide_, previousVelocity_);
  Eigen::VectorXd rate;
  if (secondPreviousRightHandSide_.size() > 0) {
    // The same second-order backward difference as the impulse rate of force().
    const Eigen::VectorXd secondPreviousTotal =
        totalAt(secondPreviousRightHandSide_, secondPreviousVelocity_);
    rate = (3.0 * total - 4.0 * previousTotal + secondPreviousTotal) / (2.0 * engine_->dt_);
  } else {
    rate = (total - previousTotal) / engine_->dt_;
  }
  Eigen::VectorXd pressure = incidentPressure_ - rho * rate;
  if (engine_->moving_)
    pressure -= rho * (current.hullPotentialX + psiHullConvective_ * velocityAtStep_);
  return pressure;
}

Eigen::VectorXd WaveStepper::sourceStrengths() const {
  ensureStrengths();
  return solution_.sourceStrengths + psiStrengths_ * velocityAtStep_;
}

const mesh::PanelMesh& WaveStepper::hullMesh() const {
  return engine_->hull_;
}

const FreeSurfaceGrid& WaveStepper::freeSurfaceGrid() const {
  return *engine_->grid_;
}

const mesh::PanelMesh& WaveStepper::freeSurfaceMesh() const {
  return engine_->grid_->mesh();
}

const Eigen::MatrixX3d& WaveStepper::hullRelativeVelocity() const {
  return engine_->hullRelativeVelocity_;
}

bool WaveStepper::doubleBody() const {
  return engine_->doubleBody_;
}

DiscretisationReport WaveStepper::discretisation() const {
  DiscretisationReport report = engine_->report_;
  report.steps = step_;
  report.stepSeconds = stepSeconds_ / std::max(1, step_);
  report.runsSharingSetUp = runsSharingSetUp();
  return report;
}

RadiationStepper::RadiationStepper(const SeakeepingBody& body, int mode, double omega, double amplitude,
                                   const TimeDomainOptions& options, ProgressSink* progress)
    : mode_(mode), omega_(omega), amplitude_(amplitude) {
  if (mode < 0 || mode > 5)
    throw InputError("radiation: mode must be 0..5 (surge..yaw)");
  if (!(amplitude > 0.0) || !std::isfinite(amplitude))
    throw InputError("radiation: amplitude must be positive");
  engine_ = std::make_unique<detail::TimeDomainEngine>(body, omega, kPi * 4.0 * kGravity / (omega * omega),
                                                       options, progress);
  detail::TimeDomainEngine& engine = *engine_;
  engine.divergenceLimit_ = 1e3 * amplitude * std::max(1.0, body.length);
  rampLength_ = options.rampPeriods * 2.0 * kPi / omega;
  engine.elevation_ = Eigen::VectorXd::Zero(engine.nF_);
  engine.potential_ = Eigen::VectorXd::Zero(engine.nF_);
  hullCondition_.resize(engine.nH_);
  evaluate();
}

RadiationStepper::~RadiationStepper() = default;
RadiationStepper::RadiationStepper(RadiationStepper&&) noexcept = default;
RadiationStepper& RadiationStepper::operator=(RadiationStepper&&) noexcept = default;

void RadiationStepper::evaluate() {
  detail::TimeDomainEngine& engine = *engine_;
  const double rho = engine.options_.rho;
  const bool moving = engine.moving_;
  const double dt = engine.dt_;
  const int n = step_;
  const double t = n * dt;
  const detail::Ramp ramp{rampLength_};
  const double displacement = amplitude_ * ramp.value(t) * std::sin(omega_ * t);
  const double velocity =
      amplitude_ * (ramp.rate(t) * std::sin(omega_ * t) + ramp.value(t) * omega_ * std::cos(omega_ * t));
  hullCondition_ = velocity * engine.normals_.col(mode_);
  if (moving)
    hullCondition_ += displacement * engine.mTerms_.col(mode_);
  engine.problem_->solve(hullCondition_, engine.potential_, solution_);
  motion_ = displacement;
  const Vector6d convective =
      moving ? Vector6d(engine.convectiveIntegral(solution_.hullPotential, solution_.hullPotentialX))
             : Vector6d::Zero();
  impulse_[0] = impulse_[1];
  impulse_[1] = impulse_[2];
  for (int i = 0; i < 6; ++i) {
    impulse_[2](i) = rho * engine.weightedNormals_.col(i).dot(solution_.hullPotential);
    convectiveForce_(i) = rho * convective(i);
  }
  // Force: F = d(rho Q)/dt + rho X, X = int (W.grad phi) n dS (backward differences).
  force_ = Vector6d::Zero();
  if (n >= 2) {
    for (int i = 0; i < 6; ++i)
      force_(i) =
          (3.0 * impulse_[2](i) - 4.0 * impulse_[1](i) + impulse_[0](i)) / (2.0 * dt) + convectiveForce_(i);
  }
}

void RadiationStepper::step() {
  const detail::Clock::time_point start = detail::Clock::now();
  engine_->advanceFreeSurface(solution_.freeSurfaceVerticalVelocity, time());
  ++step_;
  evaluate();
  stepSeconds_ += detail::secondsSince(start);
}

double RadiationStepper::timeStep() const {
  return engine_->dt_;
}

int RadiationStepper::stepsPerPeriod() const {
  return engine_->stepsPerPeriod_;
}

const Eigen::VectorXd& RadiationStepper::freeSurfaceElevation() const {
  return engine_->elevation_;
}

const Eigen::VectorXd& RadiationStepper::freeSurfacePotential() const {
  return engine_->potential_;
}

const mesh::PanelMesh& RadiationStepper::hullMesh() const {
  return engine_->hull_;
}

const FreeSurfaceGrid& RadiationStepper::freeSurfaceGrid() const {
  return *engine_->grid_;
}

DiscretisationReport RadiationStepper::discretisation() const {
  DiscretisationReport report = engine_->report_;
  report.steps = step_;
  report.stepSeconds = stepSeconds_ / std::max(1, step_);
  return report;
}

}  // namespace helmwave::seakeeping
