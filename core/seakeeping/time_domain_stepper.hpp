#pragma once
/// @file time_domain_stepper.hpp
/// @brief The time-domain Rankine panel solver as steppers: set up once, then advanced one time step at a
/// time by the caller. WaveStepper is a regular-wave run (runWave is a loop over it), RadiationStepper a
/// forced oscillation (runRadiation is a loop over it); docs/seakeeping.md, "Stepper".
///
/// Formulation: time_domain_solver.hpp. Frames, signs and units: core/common/conventions.hpp. All positions,
/// velocities and forces are in the horizontal body frame o-xyz moving at the forward speed U along +x (x
/// forward, y to port, z up, calm water z = 0); the body motions xi_1..xi_6 (surge, sway, heave, roll,
/// pitch, yaw) are perturbations about it, the rotations about body.reference; SI units throughout.

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "core/common/progress.hpp"
#include "core/mesh/panel_mesh.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/rankine_problem.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/waves/regular_wave.hpp"

namespace helmwave::seakeeping {

namespace detail {
class TimeDomainEngine;

/// An owning pointer whose copy owns a copy of the pointee (T's copy constructor); the pointee's type may be
/// incomplete where the pointer is declared, and must be complete where it is copied or destroyed.
template <class T>
class CopiedPointer {
 public:
  CopiedPointer() = default;
  explicit CopiedPointer(std::unique_ptr<T> pointer) : pointer_(std::move(pointer)) {}
  CopiedPointer(const CopiedPointer& other)
      : pointer_(other.pointer_ ? std::make_unique<T>(*other.pointer_) : nullptr) {}
  CopiedPointer(CopiedPointer&&) noexcept = default;
  CopiedPointer& operator=(CopiedPointer&&) noexcept = default;
  CopiedPointer& operator=(const CopiedPointer&) = delete;
  ~CopiedPointer() = default;
  T& operator*() const { return *pointer_; }
  T* operator->() const { return pointer_.get(); }

 private:
  std::unique_ptr<T> pointer_;
};
}  // namespace detail

/// A body in a regular incident wave, stepped in time by the caller: the solver state of one runWave.
///
/// The constructor does all of the set-up (free-surface grid from the encounter frequency, steady flow,
/// assembly and LU factorisation of the Rankine problem, upwind operator, beach, time step, the
/// infinite-frequency potentials psi_j with A_inf, the inertia of the free modes) and evaluates step 0
/// (t = 0, calm free surface, body at rest, start-up ramp at 0). Each step() advances the free surface and
/// the body by one time step dt and evaluates the new step, so that after n calls the accessors describe
/// step n, at t_n = n dt. The incident forcing is ramped in over TimeDomainOptions::rampPeriods encounter
/// periods.
///
/// The stepper owns copies of everything it uses (the options without their estimateReady callback, the hull
/// mesh, the restoring matrix, the wave, the free-surface grid) and keeps no reference or pointer to the
/// caller's objects; progress is used during construction only. Its memory does not grow with the number of
/// steps: it keeps the current step and the last three hull impulses that the second-order backward
/// difference of the impulse rate needs. Time series are the caller's to keep.
///
/// Not thread-safe (the factored problem has one work buffer). Movable, not copyable; a moved-from stepper
/// may only be destroyed or assigned to.
class WaveStepper {
 public:
  /// Sets up the run and evaluates step 0. wave.speed is ignored: the frame moves at options.speed.
  /// modes.free selects the free modes (none: the body is held fixed, diffraction only). Throws InputError
  /// (bad options or wave, encounter frequency not positive: following seas faster than the wave), MeshError
  /// (no waterline, singular matrix), CancelledError (through progress).
  WaveStepper(const SeakeepingBody& body, const waves::RegularWaveParameters& wave, const MotionModes& modes,
              const TimeDomainOptions& options, ProgressSink* progress = nullptr);
  ~WaveStepper();
  WaveStepper(WaveStepper&&) noexcept;
  WaveStepper& operator=(WaveStepper&&) noexcept;
  WaveStepper& operator=(const WaveStepper&) = delete;

  /// @name Sibling runs (several headings on one set-up)
  /// @{
  /// A run in another incident wave that shares this run's set-up: the free-surface grid, the factored
  /// problem and its transfer form, psi_j and A_inf, dt. Only the wave-dependent parts are made anew (the
  /// incident forcing's harmonics and their hull-column product, O(N_hull N_free)), so a sibling costs no
  /// assembly or factorisation. The wave must have this run's frequency, amplitude and depth and give the
  /// same encounter frequency (to 1e-12 relative): the grid and dt were made for it. At zero speed every
  /// heading qualifies; at forward speed the headings chi and -chi of a straight course do (the frame's
  /// sway breaks that). Call on a stepper at step 0 (InputError otherwise, and for a wave that does not
  /// qualify). A stepper whose set-up is shared cannot change its slow state (setSlowState: InputError).
  WaveStepper sibling(const waves::RegularWaveParameters& wave) const;
  /// Advances runs that share one set-up (sibling) by one step together, as step() would each: the
  /// free-surface and body updates run by run, and the solves of all of them as one multi-right-hand-side
  /// product (RankineProblem::solveFreeSurfaceMany: the factored block is read once per step for all runs,
  /// not once per run). The results equal step() on each to the rounding of the storage precision. Throws
  /// InputError when the runs do not share a set-up or are not at the same step, SolverDivergenceError as
  /// step() (the runs must not be stepped further then).
  static void stepTogether(const std::vector<WaveStepper*>& steppers);
  /// Number of runs sharing this run's set-up (1 when it shares it with none).
  int runsSharingSetUp() const;
  /// @}

  /// Advances from step n to step n + 1: the explicit free-surface update with d phi/dz of step n (and the
  /// double-body forcing of the incident wave), the symplectic-Euler body update
  /// xi'^{n+1} = xi'^n + dt xi''^n, xi^{n+1} = xi^n + dt xi'^{n+1}, then the solve and the forces of step
  /// n + 1. Throws SolverDivergenceError when the free-surface elevation or the body motion diverges (the
  /// stepper must not be stepped further then).
  void step();

  /// @name Slow state and incident wave (a maneuvering ship, core/coupling)
  /// @{
  /// Changes the slow state (u, v, r) [m/s, m/s, rad/s] of a run prepared with
  /// TimeDomainOptions::variableSlowState, from the next step on: steady flow, m-terms, upwind operator,
  /// convective force terms and the implicit motion matrix (a 6 x 6 LU). O(N) work, no assembly or
  /// factorisation. The incident wave is not changed (setIncidentWave). Throws InputError without
  /// variableSlowState, for a non-finite state, or when the new relative flow would make the time step
  /// unstable.
  void setSlowState(double u, double v, double r);
  /// The current slow state (u, v, r) [m/s, m/s, rad/s].
  Eigen::Vector3d slowState() const;
  /// Replaces the incident wave from the next evaluation on: relative heading, frame speed and sway, phase
  /// (a ship turning in an earth-fixed wave). The frequency, amplitude and depth must stay those of the run
  /// (InputError otherwise); the free-surface grid and time step were made for them.
  void setIncidentWave(const waves::RegularWaveParameters& parameters);
  /// @}

  /// @name Time
  /// @{
  /// Index n of the current step (0 after construction) [-].
  int stepIndex() const { return step_; }
  /// Time t_n = n dt of the current step [s].
  double time() const { return step_ * timeStep(); }
  /// Time step dt [s] (a whole fraction of the encounter period).
  double timeStep() const;
  /// Time steps per encounter period [-].
  int stepsPerPeriod() const;
  /// Encounter frequency omega_e [rad/s].
  double encounterFrequency() const { return wave_.encounterFrequency(); }
  /// Start-up ramp factor of the incident forcing at the current time, 0 at t = 0 to 1 after the ramp [-].
  double rampFactor() const { return ramp_; }
  /// @}

  /// @name Body
  /// @{
  /// Body motions xi_1..xi_6 at the current time [m, rad] (zero for fixed modes).
  const Vector6d& motions() const { return position_; }
  /// Body velocities dxi/dt at the current time [m/s, rad/s]: the mean of the staggered symplectic-Euler
  /// velocities before and after it (second order in dt).
  const Vector6d& velocities() const { return velocityAtStep_; }
  /// Body accelerations d^2xi/dt^2 of the current step [m/s^2, rad/s^2] (zero for fixed modes).
  const Vector6d& accelerations() const { return acceleration_; }
  /// Hydrodynamic force and moment on the body at the current step [N, N m] (moments about body.reference):
  /// Froude-Krylov plus disturbance pressure, the A_inf xi'' part included, without the hydrostatic
  /// restoring and the viscous roll damping (WaveResult::forcesTime). At step 1 the impulse rate is a
  /// first-order difference, at step 0 it is zero.
  const Vector6d& force() const { return force_; }
  /// The free modes.
  const MotionModes& modes() const { return modes_; }
  /// Infinite-frequency added mass A_inf of the motion equation [kg, kg m, kg m^2].
  const Matrix6d& infiniteFrequencyAddedMass() const { return infiniteAddedMass_; }
  /// @}

  /// @name Incident wave
  /// @{
  /// The incident wave (its speed is options.speed).
  const waves::RegularWave& incidentWave() const { return wave_; }
  /// Ramped incident elevation at the body-frame origin at the current time [m] (the phase reference).
  double incidentElevation() const { return incidentElevation_; }
  /// @}

  /// @name Fields of the current step
  /// @{
  /// Disturbance (scattered + radiated) wave elevation at the free-surface panel centroids [m] (#free
  /// surface, freeSurfaceMesh() order). By the scheme (zeta^{n+1} from d phi/dz^n, then phi^{n+1} from
  /// zeta^{n+1}) it is the elevation at t_n - dt/2 to second order (FirstOrderFields).
  const Eigen::VectorXd& freeSurfaceElevation() const;
  /// Disturbance velocity potential at the free-surface panel centroids [m^2/s] (#free surface).
  const Eigen::VectorXd& freeSurfacePotential() const;
  /// Total elevation at the free-surface panel centroids: the disturbance plus the ramped incident wave [m].
  Eigen::VectorXd totalFreeSurfaceElevation() const;
  /// Dynamic pressure at the hull panel centroids [Pa] (#hull): incident plus disturbance,
  /// -rho (d/dt + W.grad) phi with d/dt the second-order backward difference over the last two steps (the
  /// one-step difference at step 1, which is centred half a step early), without the hydrostatic part
  /// (WaveResult::hullPressure). Its integral over the hull of a fixed body is the force() of that step.
  Eigen::VectorXd hullPressure() const;
  /// The solve of the current step for phi~ = phi - sum_j xi'_j psi_j: hull potential, W.grad phi~ on the
  /// hull (forward speed only), d phi~/dz on the free surface and its source strengths (rankine_problem.hpp).
  /// The step itself needs only d phi/dz and 12 functionals of the hull outputs; the strengths and the hull
  /// outputs are evaluated here on the first call after a step (one back-substitution and one product with
  /// the hull rows), so a caller that wants them at every step pays that at every step.
  const RankineSolution& solution() const;
  /// Right-hand side of the current step's mixed problem [hull normal velocity d phi~/dn (#hull, m/s);
  /// free-surface potential (#free surface, m^2/s)] (RankineProblem order). The source strengths of phi~ are
  /// linear in it: a caller that wants only their period harmonics accumulates these and solves once
  /// (strengthsOfRightHandSides), instead of a back-substitution per step (TimeDomainOptions::transferSolve).
  const Eigen::VectorXd& rightHandSide() const { return rightHandSide_; }
  /// The source strengths of phi~ for right-hand sides in that layout (N x k complex) [m/s].
  Eigen::MatrixXcd strengthsOfRightHandSides(const Eigen::MatrixXcd& rightHandSides) const;
  /// Source strengths of psi_j, one column per mode ((#hull + #free surface) x 6) [m/s per unit xi'_j].
  const Eigen::MatrixXd& infiniteFrequencySourceStrengths() const { return psiStrengths_; }
  /// Source strengths of the whole disturbance potential phi = phi~ + sum_j xi'_j psi_j [m/s] (#hull + #free
  /// surface, RankineProblem order; SourceField).
  Eigen::VectorXd sourceStrengths() const;
  /// @}

  /// @name Discretisation
  /// @{
  /// The mean wetted hull mesh (a copy of the body's) [m].
  const mesh::PanelMesh& hullMesh() const;
  /// The free-surface O-grid.
  const FreeSurfaceGrid& freeSurfaceGrid() const;
  /// The free-surface panels (freeSurfaceGrid().mesh()) [m].
  const mesh::PanelMesh& freeSurfaceMesh() const;
  /// Steady relative velocity W at the hull collocation points (#hull x 3) [m/s].
  const Eigen::MatrixX3d& hullRelativeVelocity() const;
  /// Whether the run uses the double-body linearisation at forward speed.
  bool doubleBody() const;
  /// The discretisation used, with steps = stepIndex() and stepSeconds the mean wall-clock time of step().
  DiscretisationReport discretisation() const;
  /// @}

 private:
  /// Private copy (sibling): the engine's copy shares the grid and the factored problem.
  WaveStepper(const WaveStepper&);
  /// Solve and forces of the current step (incident forcing, BDF2 impulse rate, free-mode accelerations):
  /// prepareEvaluation, the solve, completeEvaluation.
  void evaluate();
  /// The free-surface and body updates of step() from step n to n + 1 (before the evaluation of n + 1).
  void advanceState();
  /// The right-hand side of the current step (rightHandSide_, hullCondition_, transferHullProduct_,
  /// incidentPressure_, ramp_), up to the solve.
  void prepareEvaluation();
  /// The solve of the current step alone (RankineProblem::solveFreeSurface).
  void solveCurrentStep();
  /// After the solve: impulse rate, forces, free-mode accelerations, divergence check.
  void completeEvaluation();
  /// Whether the step's hull-column product was precomputed (transfer form; prepareEvaluation).
  bool hullColumnsPrecomputed_ = false;
  /// stepTogether's right-hand sides, hull-column products, d phi/dz and functionals of the group (one column
  /// per run), held by the group's first run so that the steps reuse them.
  Eigen::MatrixXd groupRightHandSides_;
  Eigen::MatrixXd groupHullColumnsProducts_;
  Eigen::MatrixXd groupVerticalVelocities_;
  Eigen::MatrixXd groupFunctionals_;
  /// velocityDamping_ and the LU of M + A_inf + dt (B_v - K_w) over the free modes.
  void factorInertia();

  detail::CopiedPointer<detail::TimeDomainEngine> engine_;
  waves::RegularWave wave_;
  MotionModes modes_;
  /// Indices of the free modes.
  std::vector<int> free_;
  Matrix6d restoring_ = Matrix6d::Zero();
  double rampLength_ = 0.0;
  /// psi_j: d psi_j/dz on the free surface (#free surface x 6), psi_j on the hull (#hull x 6), W.grad psi_j
  /// on the hull (#hull x 6, zero at zero speed), source strengths ((#hull + #free surface) x 6).
  Eigen::MatrixXd psiVertical_;
  Eigen::MatrixXd psiHull_;
  Eigen::MatrixXd psiHullConvective_;
  Eigen::MatrixXd psiStrengths_;
  /// With variableSlowState: D_k . grad psi_j on the hull for the unit flows k = u, v, r (#hull x 3, one
  /// matrix per mode j).
  std::vector<Eigen::MatrixXd> psiDirectional_;
  /// Body mass matrix and linear viscous damping B_v [SI].
  Matrix6d mass_ = Matrix6d::Zero();
  Matrix6d viscousDamping_ = Matrix6d::Zero();
  Matrix6d infiniteAddedMass_ = Matrix6d::Zero();
  /// K_w = rho int (W.grad psi_j) n_i dS [kg/s, ...].
  Matrix6d convectiveDamping_ = Matrix6d::Zero();
  /// B_v - K_w, taken implicitly at the new velocity.
  Matrix6d velocityDamping_ = Matrix6d::Zero();
  /// LU of M + A_inf + dt (B_v - K_w) over the free modes.
  Eigen::PartialPivLU<Eigen::MatrixXd> inertiaSolver_;

  int step_ = 0;
  double ramp_ = 0.0;
  Vector6d position_ = Vector6d::Zero();
  /// Divergence limits of the motions (translations [m], rotations [rad]).
  Vector6d motionLimits_ = Vector6d::Constant(1e6);
  /// Symplectic-Euler velocity, (xi^n - xi^(n-1)) / dt: it belongs to t_n - dt/2.
  Vector6d velocity_ = Vector6d::Zero();
  /// Velocity at t_n: velocity_ + dt/2 acceleration_ (velocities()).
  Vector6d velocityAtStep_ = Vector6d::Zero();
  Vector6d acceleration_ = Vector6d::Zero();
  Vector6d force_ = Vector6d::Zero();
  double incidentElevation_ = 0.0;
  /// rho int phi~ n dS of steps n - 2, n - 1, n [kg m/s, kg m^2/s] (the BDF2 impulse rate).
  std::array<Vector6d, 3> impulse_{Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero()};
  /// Incident hull condition -d phi_I/dn (plus the m-terms of the motion) [m/s] and pressure [Pa] (#hull).
  Eigen::VectorXd hullCondition_;
  Eigen::VectorXd incidentPressure_;
  /// Functional rows of the lean solve (RankineProblem::solveFreeSurface), N columns: rows 0-5 the impulse
  /// int phi~ n_i dS, rows 6-11 the convective integral int (W.grad phi~) n_i dS (ConvectiveForceForm) of the
  /// current slow state; and, per unit flow (variableSlowState) or for the one steady flow, the convective
  /// rows of that flow (superposed by the slow state in combineConvectiveRows).
  Eigen::MatrixXd functionalRows_;
  std::vector<Eigen::MatrixXd> flowConvectiveRows_;
  Eigen::VectorXd functionals_;
  /// Superposes flowConvectiveRows_ with the slow state into rows 6-11 of functionalRows_.
  void combineConvectiveRows();
  /// Right-hand sides of the current and the two previous steps (empty before they exist), and the
  /// velocities at the previous two steps (the backward difference of hullPressure).
  Eigen::VectorXd rightHandSide_;
  Eigen::VectorXd previousRightHandSide_;
  Eigen::VectorXd secondPreviousRightHandSide_;
  Vector6d previousVelocity_ = Vector6d::Zero();
  Vector6d secondPreviousVelocity_ = Vector6d::Zero();
  /// Whether solution_ holds the hull outputs of the current step (they are evaluated on demand).
  mutable bool hullOutputsCurrent_ = false;
  /// Solves for the current step's source strengths into solution_ when the transfer form left them out.
  void ensureStrengths() const;
  /// Double-body forcing of the incident wave on the free surface [m/s, m^2/s^2] (empty otherwise).
  Eigen::VectorXd kinematicForcing_;
  Eigen::VectorXd dynamicForcing_;
  /// The incident forcing without the ramp: hull condition -n.grad phi_I [m/s], hull pressure [Pa] (#hull),
  /// and with the double body the free-surface forcing [m/s, m^2/s^2] (#free surface; else empty).
  struct IncidentForcing {
    Eigen::VectorXd hullCondition;
    Eigen::VectorXd hullPressure;
    Eigen::VectorXd kinematic;
    Eigen::VectorXd dynamic;
  };
  /// The forcing of `wave` at time t [s] (the formulas, evaluated point by point).
  void incidentForcingAt(const waves::RegularWave& wave, double t, IncidentForcing& forcing) const;
  /// In the body frame every term of the forcing is one harmonic of omega_e, q(t) = Re{Q e^{i omega_e t}}:
  /// its complex amplitudes Q, made from two evaluations when the incident wave or the slow state changes, so
  /// that a step costs one sincos instead of the wave's exponentials and sines at every panel.
  struct IncidentHarmonics {
    Eigen::VectorXcd hullCondition;
    Eigen::VectorXcd hullPressure;
    Eigen::VectorXcd kinematic;
    Eigen::VectorXcd dynamic;
  };
  IncidentHarmonics incidentHarmonics_;
  bool incidentHarmonicsCurrent_ = false;
  /// Transfer form: the hull columns of the free-surface rows times the parts of the hull condition, (C_F
  /// A^-1)(:, hull) Q_hull (#free surface, complex; refreshed with incidentHarmonics_) and, at speed, times
  /// the m-terms (#free surface x 6; with a changing slow state superposed from the products of the unit
  /// flows' m-terms, made once), so that a step multiplies only the free-surface columns with the
  /// free-surface potential. Empty otherwise.
  Eigen::VectorXcd transferIncident_;
  Eigen::MatrixXd transferMTerms_;
  std::vector<Eigen::MatrixXd> unitTransferMTerms_;
  Eigen::VectorXd transferHullProduct_;
  /// Makes transferMTerms_ for the current slow state (transfer form at speed; else nothing).
  void updateTransferMTerms();
  /// Makes incidentHarmonics_ for the current wave and slow state if they changed.
  void refreshIncidentHarmonics();
  mutable RankineSolution solution_;
  double stepSeconds_ = 0.0;
};

/// A forced oscillation xi_j(t) = amplitude ramp(t) sin(omega t) of one mode j (0..5) of a body held in calm
/// water, stepped in time by the caller: the solver state of one runRadiation. omega is the encounter
/// frequency at forward speed [rad/s]; the ramp lasts TimeDomainOptions::rampPeriods periods.
///
/// The constructor does the set-up (free-surface grid, steady flow, factored Rankine problem, upwind
/// operator, beach, time step) and evaluates step 0; each step() advances the free surface by one time step
/// and evaluates the next step. Frames and units as WaveStepper; it owns copies of what it uses in the same
/// way and keeps only the last three impulses. Not thread-safe; movable, not copyable.
class RadiationStepper {
 public:
  /// Throws InputError (mode outside 0..5, amplitude not positive, bad options), MeshError, CancelledError.
  RadiationStepper(const SeakeepingBody& body, int mode, double omega, double amplitude,
                   const TimeDomainOptions& options, ProgressSink* progress = nullptr);
  ~RadiationStepper();
  RadiationStepper(RadiationStepper&&) noexcept;
  RadiationStepper& operator=(RadiationStepper&&) noexcept;
  RadiationStepper(const RadiationStepper&) = delete;
  RadiationStepper& operator=(const RadiationStepper&) = delete;

  /// Advances the free surface from step n to step n + 1 and evaluates step n + 1. Throws
  /// SolverDivergenceError when the free-surface elevation diverges.
  void step();

  /// Index n of the current step [-].
  int stepIndex() const { return step_; }
  /// Time t_n = n dt [s].
  double time() const { return step_ * timeStep(); }
  /// Time step dt [s].
  double timeStep() const;
  /// Time steps per period of omega [-].
  int stepsPerPeriod() const;
  /// The forced mode j (0..5).
  int mode() const { return mode_; }
  /// Forced displacement xi_j at the current time [m or rad].
  double motion() const { return motion_; }
  /// rho int phi n_i dS for i = 0..5 [kg m/s, kg m^2/s] (the impulse whose rate is the inertial force).
  const Vector6d& impulse() const { return impulse_[2]; }
  /// Convective force rho int (W.grad phi) n_i dS [N, N m] (ConvectiveForceForm; zero at zero speed).
  const Vector6d& convectiveForce() const { return convectiveForce_; }
  /// Hydrodynamic force on mode i, the BDF2 rate of impulse() plus convectiveForce() [N, N m]; zero at steps
  /// 0 and 1 (RadiationResult::forces).
  const Vector6d& force() const { return force_; }
  /// Wave elevation and potential at the free-surface panel centroids [m, m^2/s] (#free surface).
  const Eigen::VectorXd& freeSurfaceElevation() const;
  const Eigen::VectorXd& freeSurfacePotential() const;
  /// The solve of the current step (rankine_problem.hpp).
  const RankineSolution& solution() const { return solution_; }
  /// The mean wetted hull mesh (a copy of the body's) and the free-surface O-grid [m].
  const mesh::PanelMesh& hullMesh() const;
  const FreeSurfaceGrid& freeSurfaceGrid() const;
  /// The discretisation used, with steps = stepIndex() and stepSeconds the mean wall-clock time of step().
  DiscretisationReport discretisation() const;

 private:
  /// Hull condition, solve and forces of the current step.
  void evaluate();

  std::unique_ptr<detail::TimeDomainEngine> engine_;
  int mode_ = 2;
  double omega_ = 0.0;
  double amplitude_ = 0.0;
  double rampLength_ = 0.0;
  int step_ = 0;
  double motion_ = 0.0;
  /// rho int phi n dS of steps n - 2, n - 1, n.
  std::array<Vector6d, 3> impulse_{Vector6d::Zero(), Vector6d::Zero(), Vector6d::Zero()};
  Vector6d convectiveForce_ = Vector6d::Zero();
  Vector6d force_ = Vector6d::Zero();
  /// Hull normal velocity of the forced motion (plus its m-terms at speed) [m/s] (#hull).
  Eigen::VectorXd hullCondition_;
  RankineSolution solution_;
  double stepSeconds_ = 0.0;
};

}  // namespace helmwave::seakeeping
