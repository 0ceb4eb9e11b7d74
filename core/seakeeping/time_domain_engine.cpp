#include "core/seakeeping/time_domain_engine.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"

namespace helmwave::seakeeping::detail {

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

namespace {

void validateOptions(const TimeDomainOptions& options, double omega) {
  if (!(std::isfinite(omega) && omega > 0.0)) {
    std::ostringstream message;
    message << "seakeeping: the (encounter) frequency must be positive and finite, got " << omega << " rad/s";
    throw InputError(message.str());
  }
  if (!(options.rho > 0.0) || !std::isfinite(options.rho))
    throw InputError("seakeeping: --rho must be positive");
  if (!std::isfinite(options.speed) || !std::isfinite(options.sway) || !std::isfinite(options.yawRate))
    throw InputError("seakeeping: the speed, sway velocity and yaw rate must be finite");
  if (options.stepsPerPeriod < 0)
    throw InputError("seakeeping: steps per period must be positive (or 0 = automatic)");
  if (options.periods < options.minimumFitPeriods + 2) {
    std::ostringstream message;
    message << "seakeeping: " << options.periods << " periods are too few (need at least "
            << options.minimumFitPeriods + 2 << " for the ramp and the fit)";
    throw InputError(message.str());
  }
}

}  // namespace

TimeDomainEngine::TimeDomainEngine(const SeakeepingBody& body, double omegaE, double shortestWaveLength,
                                   const TimeDomainOptions& options, ProgressSink* progress,
                                   const FrequencyBand* band, bool transferForm)
    : options_(options), hull_(body.wetted.mesh) {
  // The copy keeps no caller callback (it may capture objects that do not outlive the engine); the estimate
  // is reported through the caller's options below, once.
  options_.estimateReady = nullptr;
  const Clock::time_point start = Clock::now();
  validateOptions(options, omegaE);
  if (body.wetted.waterlines.empty()) {
    throw MeshError(
        "seakeeping: the hull has no waterline (a submerged body needs no free-surface fitting; "
        "not supported by the seakeeping solver)");
  }
  if (progress != nullptr)
    progress->report(0.0, "building the free-surface grid");
  const double beachOmega = band != nullptr ? band->omegaMin : omegaE;
  const double radiatedWaveLength = 2.0 * kPi * kGravity / (beachOmega * beachOmega);
  double resolved = std::min(2.0 * kPi * kGravity / (omegaE * omegaE), shortestWaveLength);
  // At forward speed the transverse Kelvin wave length 2 pi U^2 / g (= 2 pi Fn^2 L) is resolved too when it
  // is at least a quarter of the body length (Fn >= 0.2); shorter steady-like waves carry little energy.
  const double frameSpeed = std::hypot(options.speed, options.sway);  // speed of the body-frame origin
  if (frameSpeed != 0.0 && hasConvectedFreeSurface(options)) {
    const double kelvin = 2.0 * kPi * frameSpeed * frameSpeed / kGravity;
    if (kelvin >= 0.25 * body.length)
      resolved = std::min(resolved, kelvin);
  }
  // Ring 0 of the grid from the hull mesh's own boundary on z = 0 (exactly matching the hull panels); the
  // given waterline only when that boundary is not a closed loop.
  mesh::VertexMatrix waterline = meshWaterline(body.wetted.mesh);
  if (waterline.rows() < 3)
    waterline = body.wetted.waterlines.front();
  // Broadband runs keep the rest values (the resolution their curves were validated with) at any speed.
  const GridDefaults gridDefaults = band != nullptr                    ? GridDefaults::Broadband
                                    : hasConvectedFreeSurface(options) ? GridDefaults::MovingFrame
                                                                       : GridDefaults::Rest;
  FreeSurfaceGridOptions gridOptions = withAutomaticGridValues(options.grid, gridDefaults);
  if (options.firstSpacingFromHullRow && gridOptions.firstSpacing == 0.0) {
    gridOptions.firstSpacing = waterlinePanelHeight(body.wetted.mesh);
  } else if (options.firstSpacingFromHullRowAtZeroSpeed && gridOptions.firstSpacing == 0.0 &&
             !hasSteadyFlow(options)) {
    if (const std::optional<double> height = findWaterlinePanelHeight(body.wetted.mesh)) {
      gridOptions.firstSpacing = *height;
      gridOptions.firstSpacingAtMostSegment = true;
    }
  }
  if (band != nullptr)
    gridOptions.fineZoneDistance = band->fineZoneDistance;
  grid_ = std::make_shared<const FreeSurfaceGrid>(waterline, radiatedWaveLength, resolved, gridOptions);
  gridOptions_ = gridOptions;
  nH_ = hull_.panelCount();
  nF_ = grid_->panelCount();
  report_.estimate = estimateResources(*grid_, nH_, omegaE, options, transferForm);
  refuseIfMemoryExceeded(report_.estimate, gridOptions, nH_);
  if (options.estimateReady)
    options.estimateReady(report_.estimate);
  if (progress != nullptr)
    progress->report(0.05, "assembling the influence matrix");
  normals_ = generalizedNormals(hull_, body.reference);
  prepareSteadyFlow(body, progress);
  std::vector<Eigen::MatrixX3d> directionFields;
  if (!unitFlows_.empty()) {
    for (const SteadyFlowFields& unitFlow : unitFlows_)
      directionFields.push_back(unitFlow.hullRelativeVelocity);
  } else if (moving_) {
    directionFields.push_back(hullRelativeVelocity_);
  }
  problem_ = std::make_shared<RankineProblem>(hull_, grid_->mesh(), directionFields, progress,
                                              options.solvePrecision);
  if (!unitFlows_.empty())
    problem_->setDirectionWeights(slowState_.head(static_cast<Eigen::Index>(unitFlows_.size())));
  convective_ = grid_->convectiveOperator(surfaceRelativeVelocity_);
  weightedNormals_ = normals_.array().colwise() * hull_.areas().array();
  nu_ = grid_->beachProfile() * beachOmega;

  // Stability: largest eigenvalue of the discrete Dirichlet-to-Neumann map phi -> d phi/dz (power
  // iteration).
  Eigen::VectorXd v = Eigen::VectorXd::Ones(nF_);
  for (Eigen::Index p = 0; p < nF_; p += 2)
    v(p) = -1.0;  // start from the checkerboard (shortest) mode
  v.normalize();
  const Eigen::VectorXd zeroHull = Eigen::VectorXd::Zero(nH_);
  RankineSolution solution;
  double lambda = 0.0;
  for (int iteration = 0; iteration < 40; ++iteration) {
    problem_->solve(zeroHull, v, solution);
    lambda = solution.freeSurfaceVerticalVelocity.norm();
    if (!(lambda > 0.0))
      break;
    v = solution.freeSurfaceVerticalVelocity / lambda;
  }
  double convectiveRate = 0.0;  // largest diagonal of the upwind operator [1/s]
  for (Eigen::Index p = 0; p < convective_.rows(); ++p)
    convectiveRate = std::max(convectiveRate, convective_.coeff(p, p));
  dirichletToNeumannMaximum_ = lambda;
  // Given steps are checked against the initial state (with the margin of a changing slow state); the
  // automatic step covers the slow states a maneuver will reach (slowStateEnvelopeRate); every later state
  // is checked when it is set (applySlowState).
  if (options.variableSlowState)
    convectiveRate *= kSlowStateConvectiveMargin;
  stableDt_ = stableTimeStep(lambda, convectiveRate);
  const double period = 2.0 * kPi / omegaE;
  const double beachRate = nu_.size() > 0 ? nu_.maxCoeff() : 0.0;  // nu_max [1/s]
  constexpr double kBeachAutomaticLimit = 0.5;
  constexpr double kBeachLimit = 0.9;
  int steps = options.stepsPerPeriod;
  if (steps == 0) {
    const double automaticRate = options.variableSlowState && unitFlows_.size() == 3
                                     ? std::max(convectiveRate, slowStateEnvelopeRate(body.length))
                                     : convectiveRate;
    // The weak short-wave instability grows with the convective Courant number at the gravity-wave limit,
    // C0 = 2 R / sqrt(g lambda_max): the automatic fraction goes from stabilityFactor at C0 = 0 (so that
    // U -> 0 gives the zero-speed step) to forwardSpeedStepFraction from C0 = 0.1 on.
    const double courantAtGravityLimit = 2.0 * automaticRate / std::sqrt(kGravity * lambda);
    const double blend = std::min(1.0, courantAtGravityLimit / 0.1);
    const double fraction = options.stabilityFactor +
                            blend * (std::min(options.stabilityFactor, options.forwardSpeedStepFraction) -
                                     options.stabilityFactor);
    const double automaticStable = stableTimeStep(lambda, automaticRate);
    steps = std::max(40, static_cast<int>(std::ceil(period / (fraction * automaticStable))));
    // The beach term -2 nu zeta is stepped explicitly: keep nu_max dt <= 0.5 (the defaults give 0.35).
    if (beachRate > 0.0)
      steps = std::max(steps, static_cast<int>(std::ceil(period * beachRate / kBeachAutomaticLimit)));
  }
  dt_ = period / steps;
  if (dt_ > options.stabilityFactor * stableDt_) {
    std::ostringstream message;
    message << "seakeeping: time step " << dt_ << " s (" << steps
            << " steps per period) exceeds the stability limit " << stableDt_
            << " s of the free-surface grid (smallest panel " << grid_->minimumSpacing()
            << " m, explicit Euler / Vada-Nakos, safety factor " << options.stabilityFactor
            << "); use at least "
            << static_cast<int>(std::ceil(period / (options.stabilityFactor * stableDt_)))
            << " steps per period or coarser free-surface panels next to the hull";
    throw InputError(message.str());
  }
  if (beachRate * dt_ > kBeachLimit) {
    // Explicit Euler on d zeta/dt = -2 nu zeta alone needs nu dt < 1; with the coupling to the gravity
    // waves a 2.5-wave-length beach at nu_max dt = 0.98 diverged (hemisphere, K a 3,
    // docs/seakeeping-hemisphere.md).
    std::ostringstream message;
    message << "seakeeping: the damping beach is too strong for the time step: nu_max dt = "
            << beachRate * dt_ << " > " << kBeachLimit << " (beach strength " << gridOptions_.beachStrength
            << ", width " << grid_->beachWidth() / radiatedWaveLength
            << " wave lengths, nu_max = " << beachRate << " 1/s, dt = " << dt_
            << " s); use a shorter or weaker beach (--fs-beach) or at least "
            << static_cast<int>(std::ceil(period * beachRate / kBeachLimit)) << " steps per period";
    throw InputError(message.str());
  }
  stepsPerPeriod_ = steps;
  report_.hullPanels = nH_;
  report_.freeSurfacePanels = nF_;
  report_.timeStep = dt_;
  report_.stableTimeStep = stableDt_;
  report_.panelsPerWavelength = gridOptions_.panelsPerWavelength;
  report_.domainWavelengths = gridOptions_.domainWavelengths;
  report_.beachWavelengths = grid_->beachWidth() / radiatedWaveLength;  // with minimumBeachLengths applied
  report_.beachStrength = gridOptions_.beachStrength;
  report_.domainSize = grid_->domainSize();
  report_.beachStart = grid_->beachStart();
  report_.firstSpacing = grid_->firstRadialSpacing();
  report_.matrixBytes = problem_->memoryBytes();
  report_.linearisation = linearisationName(options.linearisation);
  report_.solvePrecision = options.solvePrecision == bem::SolvePrecision::Single ? "single" : "double";
  convectiveForce_ =
      resolvedConvectiveForceForm(options.convectiveForce, options.linearisation, isManeuveringRun(options));
  report_.convectiveForce = convectiveForceFormName(convectiveForce_);
  report_.setupSeconds = secondsSince(start);
}

void TimeDomainEngine::prepareSteadyFlow(const SeakeepingBody& body, ProgressSink* progress) {
  const TimeDomainOptions& o = options_;
  moving_ = hasSteadyFlow(o);
  slowState_ = Eigen::Vector3d(o.speed, o.sway, o.yawRate);
  const bool doubleBody = o.linearisation == FreeSurfaceLinearisation::DoubleBody && moving_;
  std::unique_ptr<basic_flow::BasicFlow> flow;
  if (doubleBody) {
    if (progress != nullptr)
      progress->report(0.02, "double-body basic flow");
    basic_flow::BasicFlowOptions flowOptions;
    // A straight course (u only) of a symmetric hull has no lift; drift and yaw shed the trailing sheet.
    flowOptions.trailingWake =
        o.sway != 0.0 || o.yawRate != 0.0 || (o.variableSlowState && !o.surgeOnlySlowState);
    flowOptions.antisymmetricModes = false;
    flow = std::make_unique<basic_flow::BasicFlow>(hull_, flowOptions);
  }
  if (o.variableSlowState) {
    unitFlows_.clear();
    // A surge-only slow state needs the surge flow alone (one block of hull output rows, not three).
    const int unitFlowCount = o.surgeOnlySlowState ? 1 : 3;
    for (int k = 0; k < unitFlowCount; ++k) {
      Eigen::Vector3d unit = Eigen::Vector3d::Zero();
      unit(k) = 1.0;
      unitFlows_.push_back(steadyFlowOf(body, flow.get(), unit(0), unit(1), unit(2)));
    }
    useSteadyFlow(superposedFlow(slowState_));
  } else {
    useSteadyFlow(steadyFlowOf(body, flow.get(), o.speed, o.sway, o.yawRate));
  }
  doubleBody_ = doubleBody;
}

TimeDomainEngine::SteadyFlowFields TimeDomainEngine::steadyFlowOf(const SeakeepingBody& body,
                                                                  const basic_flow::BasicFlow* flow, double u,
                                                                  double v, double r) const {
  const basic_flow::Motion motion{u, v, r};
  const Eigen::MatrixX3d& surfacePoints = grid_->mesh().centroids();
  const Eigen::MatrixX3d& hullPoints = hull_.centroids();
  const Eigen::MatrixX3d& normals = hull_.normals();
  SteadyFlowFields fields;
  // The uniform (rotating) stream W = -V(x), V = (u - r y, v + r x, 0), and its m-terms about the origin:
  // m_{1..3} = -(n.grad) W = (-r n_y, r n_x, 0), m_{4..6} = -(n x W) + x x m_{1..3}.
  fields.surfaceRelativeVelocity.resize(nF_, 2);
  for (Eigen::Index p = 0; p < nF_; ++p)
    fields.surfaceRelativeVelocity.row(p) =
        -motion.bodyVelocity(surfacePoints.row(p).transpose()).head<2>().transpose();
  fields.hullRelativeVelocity.resize(nH_, 3);
  Eigen::MatrixXd originMTerms(nH_, 6);
  for (Eigen::Index p = 0; p < nH_; ++p) {
    const Eigen::Vector3d x = hullPoints.row(p).transpose();
    const Eigen::Vector3d n = normals.row(p).transpose();
    const Eigen::Vector3d relative = -motion.bodyVelocity(x);
    fields.hullRelativeVelocity.row(p) = relative.transpose();
    const Eigen::Vector3d translation(-r * n.y(), r * n.x(), 0.0);
    originMTerms.row(p).head<3>() = translation.transpose();
    originMTerms.row(p).tail<3>() = (-n.cross(relative) + x.cross(translation)).transpose();
  }
  fields.basicFlowSurfaceVelocity = Eigen::MatrixX2d::Zero(nF_, 2);
  fields.surfaceStrain = Eigen::VectorXd::Zero(nF_);
  if (flow != nullptr) {
    // On the free surface without the trailing sheet's own induced velocity (BasicFlow::
    // velocityWithoutSheetAt): its discrete vortex lines make it unbounded behind the stern.
    const Eigen::MatrixX3d surfaceVelocity = flow->velocityWithoutSheetAt(motion, surfacePoints);
    const Eigen::Matrix<double, Eigen::Dynamic, 9> surfaceGradient =
        flow->velocityGradientWithoutSheetAt(motion, surfacePoints);
    fields.surfaceRelativeVelocity += surfaceVelocity.leftCols<2>();
    // Phi_zz = -(Phi_xx + Phi_yy) on z = 0 (Laplace; the double body has Phi_z = 0 there).
    fields.surfaceStrain = -(surfaceGradient.col(0) + surfaceGradient.col(4));
    fields.basicFlowSurfaceVelocity = surfaceVelocity.leftCols<2>();
    fields.hullRelativeVelocity = flow->relativeVelocity(motion);
    originMTerms = flow->mTerms(motion);
  }
  // An unconvected (encounter-frequency) free surface: zeta_t = phi_z, phi_t = -g zeta; the hull keeps the
  // stream's m-terms and its -U d/dx in the pressure.
  if (!hasConvectedFreeSurface(options_))
    fields.surfaceRelativeVelocity.setZero();
  // m-terms about the reference point: m_{4..6} = -(n.grad)(x' cross W) with x' = x - reference,
  // = m_{4..6}(origin) - reference cross m_{1..3} (the translation part shifts like a moment arm).
  fields.mTerms = originMTerms;
  for (Eigen::Index p = 0; p < nH_; ++p) {
    const Eigen::Vector3d translation = originMTerms.row(p).head<3>().transpose();
    fields.mTerms.row(p).segment<3>(3) -= body.reference.cross(translation).transpose();
  }
  return fields;
}

void TimeDomainEngine::useSteadyFlow(const SteadyFlowFields& fields) {
  surfaceRelativeVelocity_ = fields.surfaceRelativeVelocity;
  hullRelativeVelocity_ = fields.hullRelativeVelocity;
  basicFlowSurfaceVelocity_ = fields.basicFlowSurfaceVelocity;
  surfaceStrain_ = fields.surfaceStrain;
  mTerms_ = fields.mTerms;
  weightedMTerms_ = mTerms_.array().colwise() * hull_.areas().array();
}

TimeDomainEngine::SteadyFlowFields TimeDomainEngine::superposedFlow(const Eigen::Vector3d& state) const {
  SteadyFlowFields combined;
  combined.surfaceRelativeVelocity = Eigen::MatrixX2d::Zero(nF_, 2);
  combined.hullRelativeVelocity = Eigen::MatrixX3d::Zero(nH_, 3);
  combined.basicFlowSurfaceVelocity = Eigen::MatrixX2d::Zero(nF_, 2);
  combined.surfaceStrain = Eigen::VectorXd::Zero(nF_);
  combined.mTerms = Eigen::MatrixXd::Zero(nH_, 6);
  for (std::size_t k = 0; k < unitFlows_.size(); ++k) {
    const SteadyFlowFields& unitFlow = unitFlows_[k];
    combined.surfaceRelativeVelocity +=
        state(static_cast<Eigen::Index>(k)) * unitFlow.surfaceRelativeVelocity;
    combined.hullRelativeVelocity += state(static_cast<Eigen::Index>(k)) * unitFlow.hullRelativeVelocity;
    combined.basicFlowSurfaceVelocity +=
        state(static_cast<Eigen::Index>(k)) * unitFlow.basicFlowSurfaceVelocity;
    combined.surfaceStrain += state(static_cast<Eigen::Index>(k)) * unitFlow.surfaceStrain;
    combined.mTerms += state(static_cast<Eigen::Index>(k)) * unitFlow.mTerms;
  }
  return combined;
}

double TimeDomainEngine::slowStateEnvelopeRate(double length) const {
  // The drift and the yaw rate of a turn carry the relative flow across panels that the straight course
  // leaves in its stagnation region (the S-175 bow face), and the speed loss does not make up for it. The
  // envelope: sway up to kSlowStateSwayFraction u0 and yaw rate up to kSlowStateYawRateFactor u0 / L of
  // either sign, each with the initial surge u0.
  const double u0 = slowState_(0);
  const double swayLimit = kSlowStateSwayFraction * std::abs(u0);
  const double yawRateLimit = kSlowStateYawRateFactor * std::abs(u0) / length;
  double rate = 0.0;
  for (const double sway : {-swayLimit, 0.0, swayLimit}) {
    for (const double yawRate : {-yawRateLimit, 0.0, yawRateLimit}) {
      const SteadyFlowFields probe = superposedFlow(Eigen::Vector3d(u0, sway, yawRate));
      const Eigen::SparseMatrix<double> convection = grid_->convectiveOperator(probe.surfaceRelativeVelocity);
      for (Eigen::Index p = 0; p < convection.rows(); ++p)
        rate = std::max(rate, convection.coeff(p, p));
    }
  }
  return kSlowStateConvectiveMargin * rate;
}

void TimeDomainEngine::applySlowState(double u, double v, double r) {
  if (unitFlows_.empty())
    throw InputError(
        "seakeeping: the slow state can change only in a run prepared for it (variableSlowState)");
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(r))
    throw InputError("seakeeping: the slow state (u, v, r) must be finite");
  if (sharesProblem())
    throw InputError(
        "seakeeping: the slow state of a run that shares its factored problem with sibling runs cannot "
        "change (their direction weights are one)");
  if (options_.surgeOnlySlowState && (v != 0.0 || r != 0.0))
    throw InputError("seakeeping: the run was prepared for a straight course (surgeOnlySlowState): v = " +
                     std::to_string(v) + " m/s, r = " + std::to_string(r) + " rad/s refused");
  const Eigen::Vector3d state(u, v, r);
  SteadyFlowFields combined = superposedFlow(state);
  Eigen::SparseMatrix<double> convective = grid_->convectiveOperator(combined.surfaceRelativeVelocity);
  double convectiveRate = 0.0;
  for (Eigen::Index p = 0; p < convective.rows(); ++p)
    convectiveRate = std::max(convectiveRate, convective.coeff(p, p));
  const double stable = stableTimeStep(dirichletToNeumannMaximum_, convectiveRate);
  if (dt_ > options_.stabilityFactor * stable) {
    std::ostringstream message;
    message << "seakeeping: the slow state u = " << u << " m/s, v = " << v << " m/s, r = " << r
            << " rad/s makes the time step " << dt_ << " s unstable (limit "
            << options_.stabilityFactor * stable << " s for the relative flow); use more steps per period";
    throw InputError(message.str());
  }
  useSteadyFlow(combined);
  convective_ = std::move(convective);
  problem_->setDirectionWeights(state.head(static_cast<Eigen::Index>(unitFlows_.size())));
  slowState_ = state;
}

void TimeDomainEngine::advanceFreeSurface(const Eigen::VectorXd& verticalVelocity, double time,
                                          const Eigen::VectorXd& kinematicForcing,
                                          const Eigen::VectorXd& dynamicForcing) {
  // Time levels: phi^n and d phi/dz^n belong to t_n, the elevation zeta^n to t_n - dt/2 (the step is
  // staggered). The kinematic update is centred at t_n, the dynamic one at t_n + dt/2. The relative flow's
  // terms in zeta (convection, strain) are wanted at t_n and the convected potential at t_n + dt/2: with
  // centredFreeSurfaceStep they are taken there by a half explicit step (a midpoint predictor), which makes
  // the step second order in dt at forward speed; without it they lag by dt/2 (first order: the scheme before
  // 24 Dec, session 16). The beach terms stay at the start of the step: they are an absorber, not physics,
  // and centring them moved the hemisphere's B33 at K a = 1 by 0.9 % (away from Hulme) through the beach's
  // reflection.
  const bool centred = options_.centredFreeSurfaceStep;
  const auto flowTerms = [&](const Eigen::VectorXd& elevation) {
    Eigen::VectorXd terms = -(convective_ * elevation);
    if (doubleBody_)
      terms += surfaceStrain_.cwiseProduct(elevation);
    return terms;
  };
  Eigen::VectorXd elevationForcing = verticalVelocity - 2.0 * nu_.cwiseProduct(elevation_) +
                                     nu_.cwiseProduct(nu_).cwiseProduct(potential_) / kGravity;
  if (kinematicForcing.size() == nF_)
    elevationForcing += kinematicForcing;
  Eigen::VectorXd elevationRate = elevationForcing + flowTerms(elevation_);
  if (centred)
    elevationRate = elevationForcing + flowTerms(elevation_ + (0.5 * dt_) * elevationRate);
  elevation_ += dt_ * elevationRate;
  Eigen::VectorXd potentialForcing = -kGravity * elevation_;
  if (dynamicForcing.size() == nF_)
    potentialForcing += dynamicForcing;
  Eigen::VectorXd potentialRate = potentialForcing - convective_ * potential_;
  if (centred)
    potentialRate = potentialForcing - convective_ * (potential_ + (0.5 * dt_) * potentialRate);
  potential_ += dt_ * potentialRate;
  checkFinite(time + dt_);
}

Vector6d TimeDomainEngine::convectiveIntegral(const Eigen::VectorXd& hullPotential,
                                              const Eigen::VectorXd& hullPotentialConvected) const {
  if (convectiveForce_ == ConvectiveForceForm::TuckMTerms)
    return -(weightedMTerms_.transpose() * hullPotential);
  return weightedNormals_.transpose() * hullPotentialConvected;
}

void TimeDomainEngine::checkFinite(double time) const {
  Eigen::Index worst = 0;
  const double largest = elevation_.cwiseAbs().maxCoeff(&worst);
  const Eigen::RowVector3d where = grid_->mesh().centroids().row(worst);
  if (!std::isfinite(largest) || largest > divergenceLimit_) {
    std::ostringstream message;
    message << "seakeeping: the free-surface elevation diverged at t = " << time
            << " s (max |zeta| = " << largest << " m at x = " << where.x() << " m, y = " << where.y()
            << " m, free-surface ring " << worst / grid_->around() << "); likely cause: time step " << dt_
            << " s too large for the smallest free-surface panel " << grid_->minimumSpacing()
            << " m, or too weak a beach (strength " << gridOptions_.beachStrength << ") reflecting waves back"
            << hint_;
    throw SolverDivergenceError(message.str());
  }
}

}  // namespace helmwave::seakeeping::detail
