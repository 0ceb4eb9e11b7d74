#pragma once
/// @file time_domain_solver.hpp
/// @brief Time-domain Rankine panel seakeeping: forced-oscillation radiation (added mass and damping),
/// diffraction (exciting forces) and free 6-DOF motions in a regular incident wave, at zero or forward speed.
///
/// Formulation (docs/seakeeping.md; shared method section 4), body frame moving at U along +x, steady
/// relative flow W: the double-body flow grad Phi_B - (U, 0, 0) (default) or the uniform stream (-U, 0, 0)
/// (Neumann-Kelvin, Phi_zz = 0, m = (0,0,0,0,U n3,-U n2)):
///   free surface  d zeta/dt = -W.grad zeta + Phi_zz zeta + d phi/dz - 2 nu zeta + (nu^2/g) phi  (explicit)
///                 d phi/dt  = -W.grad phi - g zeta                                     (implicit in zeta)
///   hull          d phi/dn  = sum_j (dxi_j/dt n_j + xi_j m_j) - d phi_I/dn
///   pressure      p = -rho (d phi/dt + W.grad phi); its convective force term rho int (W.grad phi) n dS is
///                 evaluated as -rho int m phi dS (Tuck) or directly (ConvectiveForceForm)
/// phi is the disturbance (scattered + radiated) potential; the incident wave satisfies the free-surface
/// conditions itself and enters through the hull condition and the Froude-Krylov force. W.grad is an upwind
/// difference on the structured free-surface grid. nu is the beach (free_surface_grid.hpp).
///
/// Motions: phi = phi~ + sum_j dxi_j/dt psi_j, with psi_j the infinite-frequency potentials (d psi_j/dn = n_j
/// on the hull, psi_j = 0 on z = 0) and A_inf = -rho int psi_j n_i dS, so that
///   (M + A_inf) xi'' + C xi = F_FK + d/dt(rho int phi~ n dS) + rho int W.grad(phi~ + xi'_j psi_j) n dS - B_v
///   xi'
/// and the body-motion coupling stays explicit and stable (Kring 1994).

#include <Eigen/Core>
#include <complex>
#include <functional>
#include <string>
#include <vector>

#include "core/bem/dense_lu_solver.hpp"
#include "core/common/conventions.hpp"
#include "core/common/progress.hpp"
#include "core/mesh/panel_mesh.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/frequency_response.hpp"
#include "core/seakeeping/resource_estimate.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/waves/regular_wave.hpp"

namespace helmwave::seakeeping {

/// Linearisation of the free-surface conditions.
enum class FreeSurfaceLinearisation {
  /// Uniform stream W = (-U, 0, 0).
  NeumannKelvin,
  /// Double-body basic flow (core/basic_flow, straight course) with its leading-order terms: W = grad Phi_B -
  /// U,
  /// Phi_zz in the kinematic condition, the basic-flow m-terms on the hull. The default.
  DoubleBody,
  /// The zero-speed free-surface conditions at the encounter frequency (zeta_t = phi_z, phi_t = -g zeta: no
  /// convective terms on the free surface), the uniform stream on the hull (its m-terms and the -U d/dx of
  /// the pressure). The model of strip theory and of 3-D codes with the zero-speed Green function at omega_e
  /// (Salvesen, Tuck & Faltinsen 1970): for comparison with them, not a forward-speed free surface. With
  /// Tuck's force form it gives their speed relations exactly (A35 = A35(0) - U B33(0) / omega_e^2, ...).
  EncounterFrequency
};

/// Name used in outputs ("neumann-kelvin", "double-body", "encounter-frequency").
std::string linearisationName(FreeSurfaceLinearisation linearisation);

/// How the convective part rho int (W.grad phi) n_i dS of the hydrodynamic force is evaluated at forward
/// speed.
enum class ConvectiveForceForm {
  /// TuckMTerms with the double body on a straight course and with the encounter-frequency free surface;
  /// PressureIntegral with Neumann-Kelvin (the validated pairs, docs/seakeeping.md) and in every other
  /// maneuvering run (isManeuveringRun: a drift angle, a yaw rate or a slow state that changes while the run
  /// goes), where the m-term form makes roll unstable on fine hull meshes (docs/coupling.md, "The convective
  /// force of a maneuvering ship").
  Automatic,
  /// Tuck's theorem: int (W.grad phi) n_i dS = -int m_i phi dS (Ogilvie & Tuck 1969), with the m-terms of the
  /// body condition. Exact for the double body (W.n = 0 on the hull, W along the waterline), and the form for
  /// which the force is the reciprocity integral rho int phi_j d phi_i(-U)/dn dS, so that the Timman-Newman
  /// relations hold (double body). No tangential hull derivative of phi.
  TuckMTerms,
  /// The pressure integral itself, W.grad phi at the hull collocation points from the panel solution.
  PressureIntegral
};

/// The form actually used for a linearisation and a run that is or is not a maneuvering one (resolves
/// Automatic).
ConvectiveForceForm resolvedConvectiveForceForm(ConvectiveForceForm form,
                                                FreeSurfaceLinearisation linearisation, bool maneuvering);

struct TimeDomainOptions;
/// True for a run of a maneuvering ship: sway or yaw rate in the slow state, or variableSlowState without
/// surgeOnlySlowState.
bool isManeuveringRun(const TimeDomainOptions& options);

/// Name used in outputs ("automatic", "tuck-m-terms", "pressure-integral").
std::string convectiveForceFormName(ConvectiveForceForm form);

/// Numerical settings shared by all time-domain runs.
struct TimeDomainOptions {
  /// Water density [kg/m^3].
  double rho = 1025.0;
  /// Forward speed U [m/s] along +x (the surge velocity u of the slow maneuvering state).
  double speed = 0.0;
  /// Sway velocity v [m/s] of the body frame along +y (to port) and yaw rate r [rad/s] (counter-clockwise
  /// from above) of the slow maneuvering state: the steady flow becomes W = grad Phi_B - (u - r y, v + r x,
  /// 0), with the lifting double-body flow (trailing vortex sheet) of core/basic_flow and its m-terms
  /// (method.md section 3). Both 0 on a straight course (the validated case).
  double sway = 0.0;
  double yawRate = 0.0;
  /// Prepare the run for changes of the slow state (u, v, r) while it runs (WaveStepper::setSlowState, the
  /// direct coupling of a maneuver): the unit flows of u, v and r are solved once and superposed, so that a
  /// change costs O(N) and no new factorisation; the hull output rows of the Rankine problem then hold one
  /// block per unit flow (memory: 2 #hull x N more doubles). The automatic time step is chosen for an
  /// envelope of maneuvering slow states (kSlowStateSwayFraction, kSlowStateYawRateFactor) with a margin
  /// (kSlowStateConvectiveMargin).
  bool variableSlowState = false;
  /// With variableSlowState: the slow state changes in u only, v = r = 0 throughout (the straight-course
  /// wave problem of the direct coupling, coupling::DirectCouplingOptions::straightCourseWaveProblem). No
  /// trailing sheet, the surge unit flow only (one block of hull output rows instead of three), the automatic
  /// step covers u up to its initial value (with the margin, no sway and yaw envelope), the convective force
  /// is that of a straight course, and a sway or yaw rate is refused.
  bool surgeOnlySlowState = false;
  FreeSurfaceLinearisation linearisation = FreeSurfaceLinearisation::DoubleBody;
  /// Evaluation of the convective force term at forward speed.
  ConvectiveForceForm convectiveForce = ConvectiveForceForm::Automatic;
  /// Free-surface grid settings (resolution, extent, beach).
  FreeSurfaceGridOptions grid;
  /// Precision of the influence matrix, its LU factors and the output rows (bem::SolvePrecision). Single
  /// halves the memory and the time per step (the back-substitution and the output product read the n^2
  /// matrices once per step, at the memory bandwidth); the results differ from double precision by about
  /// 1e-6 relative (docs/seakeeping.md, "Single-precision solve").
  bem::SolvePrecision solvePrecision = bem::SolvePrecision::Single;
  /// Regular-wave runs (WaveStepper, runWave, the direct coupling): step in the transfer form
  /// (RankineProblem::useTransferForm). The free-surface rows become C_F A^-1 once at set-up (2 N^2 #free
  /// surface flops, about 1-10 s), and each step reads only them: no back-substitution, no hull rows (the
  /// force comes from 12 functional rows); the source strengths are solved only where they are used (period
  /// harmonics, pressure snapshots). About 3 times fewer bytes per step on the S-175 at speed; the results
  /// agree with the back-substitution form to the rounding of the solve precision (docs/seakeeping.md,
  /// "Transfer form").
  bool transferSolve = true;
  /// When grid.firstSpacing is 0: start the free-surface grid at the height of the hull's top panel row
  /// (waterlinePanelHeight) instead of the waterline segment length. With a hull mesh graded toward the
  /// waterline this shrinks the panels on both sides of the hull/free-surface junction, whose error is first
  /// order in their size (hemisphere:grading=1: heave damping at K a = 3 +3 % against Hulme instead of +14 %;
  /// docs/seakeeping-hemisphere.md).
  bool firstSpacingFromHullRow = false;
  /// At zero speed (no steady flow), when grid.firstSpacing is 0 and firstSpacingFromHullRow is false: start
  /// the free-surface grid at the hull's top-row height when that is shorter than the waterline segment (the
  /// automatic default). The junction error is first order in the size of the panels on both sides of the
  /// waterline: on the MSS tanker (top row 0.80 m, segments 2.3 m) sway damping at T 11.48 s goes from -8.7 %
  /// to -4.8 % against WAMIT, on the default hemisphere (grading 0.75) heave damping at K a = 3 from +9 % to
  /// +4 % against Hulme (docs/seakeeping-hemisphere.md, "Defaults at zero speed"). Forward-speed grids keep
  /// the segment-length start they were validated with (Wigley III, S-175). false: the segment length always.
  bool firstSpacingFromHullRowAtZeroSpeed = true;
  /// Time steps per (encounter) period [-].
  int stepsPerPeriod = 50;
  /// Simulated periods [-].
  int periods = 14;
  /// Start-up ramp length in periods [-] (smooth 0.5 (1 - cos) ramp of the forcing).
  double rampPeriods = 2.0;
  /// Tolerance of the transient detector [-] (detectSteadyWindow, harmonic_analysis.hpp): two-period block
  /// fits within half of it of the window fit, and a fitted decaying transient leaving less than a quarter of
  /// it.
  double steadyTolerance = 0.01;
  /// Least number of whole periods in the final fit [-].
  int minimumFitPeriods = 3;
  /// Single-frequency runs (runRadiation, runWave): a record of `periods` periods that has not settled is
  /// extended, kExtensionPeriods at a time, until it settles or reaches this many periods [-] (0 or at most
  /// `periods`: never extended). The CLI's radiation and seakeeping commands set 40 when --periods is not
  /// given; drift tables do not extend. Radiation records are tested quadrature by quadrature
  /// (detectSteadyWindow), so a small damping part must settle too.
  int periodLimit = 0;
  /// Safety factor on the stability limit: dt must be <= factor * dt_max [-].
  double stabilityFactor = 0.9;
  /// At forward speed, the automatic time step is this fraction of dt_max [-] (blended from stabilityFactor
  /// at U = 0 to this value once the convective Courant number at the gravity-wave limit reaches 0.1).
  /// Between about 0.6 and 1 of the limit the emplicit-Euler/upwind scheme has a weak instability of the
  /// short waves (up to 2-5 % growth per step on the model problem of stableTimeStep, docs/seakeeping.md); at
  /// 0.5 it is below 2e-3 per step.
  double forwardSpeedStepFraction = 0.5;
  /// The velocity-proportional forces of the motion equation (viscous roll damping and the convective
  /// damping of the steady flow, -D xi') at the mean of the old and the new velocity (true, the default:
  /// second order, consistent with the staggered velocity of the symplectic-Euler motion update) or at the
  /// new velocity alone (false: backward Euler, first order; the scheme before 24 Dec). On the S-175 at
  /// Fn 0.275, lambda/L 1.25, halving the automatic step moves heave by 0.03 % and pitch by 1.4 % with the
  /// mean, 0.4 % and 2.0 % with the new velocity; both tend to the same limit
  /// (docs/seakeeping-convergence.md).
  bool trapezoidalVelocityDamping = true;
  /// The free-surface terms of the relative flow (convection W.grad, the double body's strain) and the
  /// double body's dynamic forcing at the instants on which the staggered step centres them (true, the
  /// default: a midpoint predictor, second order in dt) or at the start of the step (false: first order, the
  /// scheme before 24 Dec, session 16). The beach terms stay at the start of the step either way. No effect
  /// at zero speed.
  bool centredFreeSurfaceStep = true;
  /// Called once with the memory and time estimate, after the free-surface grid is built and before the
  /// influence matrix is assembled (e.g. to print it); may be empty. A run whose memory would exceed the
  /// available memory is refused with InputError before this call (resource_estimate.hpp).
  std::function<void(const ResourceEstimate&)> estimateReady;
};

/// Whether the options describe a moving body frame (u, v or r non-zero, or a slow state that may change):
/// then the steady flow, its m-terms and the convective terms are present.
bool hasSteadyFlow(const TimeDomainOptions& options);

/// Whether the free surface is convected by the steady flow: a moving body frame (hasSteadyFlow) with a
/// forward-speed free surface (not FreeSurfaceLinearisation::EncounterFrequency, whose free surface is the
/// zero-speed one at omega_e: no convective terms, no Kelvin waves, the grid values of a body at rest).
bool hasConvectedFreeSurface(const TimeDomainOptions& options);

/// With TimeDomainOptions::variableSlowState the automatic time step is chosen for the largest convective
/// rate over an envelope of slow states: the initial surge u0 with sway v in {0, +-kSlowStateSwayFraction u0}
/// and yaw rate r in {0, +-kSlowStateYawRateFactor u0 / L} (a 35 deg turn of the S-175 reaches v = 0.2 u0
/// and r = 0.9 u0 / L at half its speed), times kSlowStateConvectiveMargin [-].
inline constexpr double kSlowStateSwayFraction = 0.3;
inline constexpr double kSlowStateYawRateFactor = 1.2;
inline constexpr double kSlowStateConvectiveMargin = 1.5;

/// A body prepared for seakeeping: wetted surface, waterline, inertia and restoring.
struct SeakeepingBody {
  /// Mean wetted surface and waterline(s) (the first waterline is used for the free-surface grid) [m].
  mesh::WettedSurface wetted;
  /// Characteristic length (Lpp, or diameter) [m].
  double length = 1.0;
  /// Reference point of the rotational modes (the centre of gravity for motions) [m].
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  /// Mass matrix about the reference point [kg, kg m^2].
  Matrix6d mass = Matrix6d::Zero();
  /// Hydrostatic restoring matrix about the reference point [SI].
  Matrix6d restoring = Matrix6d::Zero();
  /// Linear roll damping as a fraction of critical [-] (added to the potential damping in motions).
  double rollDampingFraction = 0.0;
};

/// Summary of the discretisation actually used (for reports and the CLI).
struct DiscretisationReport {
  Eigen::Index hullPanels = 0;
  Eigen::Index freeSurfacePanels = 0;
  double timeStep = 0.0;
  double stableTimeStep = 0.0;
  /// The free-surface resolution, extent and beach used (automatic values resolved) [-].
  double panelsPerWavelength = 0.0;
  double domainWavelengths = 0.0;
  /// The beach's width as used, in radiated wave lengths (wider than the option when
  /// FreeSurfaceGridOptions::minimumBeachLengths widened it) [-].
  double beachWavelengths = 0.0;
  /// The beach strength alpha used (automaticBeachStrength when none was given) [-].
  double beachStrength = 0.0;
  double domainSize = 0.0;
  double beachStart = 0.0;
  /// Radial width of the free-surface ring at the waterline [m] (FreeSurfaceGridOptions::firstSpacing, or
  /// the automatic choice).
  double firstSpacing = 0.0;
  double setupSeconds = 0.0;
  /// Mean wall-clock time of one step [s]; of runs stepped together (WaveStepper::stepTogether) the group's
  /// step time divided by the runs in it.
  double stepSeconds = 0.0;
  int steps = 0;
  /// Runs that shared this run's set-up (WaveStepper::sibling; setupSeconds is then the set-up they shared)
  /// [-].
  int runsSharingSetUp = 1;
  std::size_t matrixBytes = 0;
  /// The estimate made before assembly (resource_estimate.hpp).
  ResourceEstimate estimate;
  std::string linearisation;
  std::string convectiveForce;
  std::string solvePrecision;  ///< "single" or "double"
};

/// Result of a forced-oscillation radiation run of one mode j.
struct RadiationResult {
  int mode = 2;
  double omega = 0.0;
  double amplitude = 0.0;
  /// A_ij and B_ij for i = 0..5 (force on mode i due to motion of mode j) [SI].
  Vector6d addedMass = Vector6d::Zero();
  Vector6d damping = Vector6d::Zero();
  /// Whole periods in the final fit, and whether the transient was detected as over.
  int periodsUsed = 0;
  bool settled = false;
  double steadyStartTime = 0.0;
  /// Whole periods simulated: TimeDomainOptions::periods, or more when the record was extended to settle
  /// (TimeDomainOptions::periodLimit).
  int periodsSimulated = 0;
  DiscretisationReport discretisation;
  /// Time series: t [s], xi_j [m or rad], hydrodynamic force on each mode [N, N m].
  std::vector<double> times;
  std::vector<double> motion;
  std::vector<Vector6d> forces;
};

/// The band, output frequencies, pulse and record of a broadband run (radiation or wave packet).
struct CurveBandOptions {
  /// Requested band [rad/s] (encounter frequencies of a radiation run, wave frequencies of a wave-packet
  /// run), 0 < omegaMin < omegaMax, and the number of equally spaced output frequencies (>= 2).
  double omegaMin = 0.0;
  double omegaMax = 0.0;
  int count = 30;
  /// Output frequencies [rad/s] instead of the equal spacing (each within [omegaMin, omegaMax]); empty: the
  /// count equally spaced ones.
  std::vector<double> outputOmegas;
  /// The excitation is a Gaussian wave packet (GaussianPulse, frequency_response.hpp) with its carrier at
  /// the band centre (in encounter frequency) and width sigma = pulseWidthFactor / half-band [s]: 1 puts the
  /// ends of the band at exp(-1/4) of the envelope's peak with a short record (hemisphere radiation, K a
  /// 0.2-3: 6.2 s; factor 2: 9.1 s, the same curve within 0.2 %); larger factors radiate less below the band
  /// but need longer records.
  double pulseWidthFactor = 1.0;
  /// The grid keeps the panel size of the shortest wave (panelsPerWavelength per lambda(omegaMax)) out to
  /// this many of those wave lengths from the waterline, then grows to lambda(omegaMin) /
  /// panelsPerWavelength; domain and beach follow lambda(omegaMin) (FreeSurfaceGridOptions). [-]
  double fineZoneWavelengths = 3.0;
  /// The record ends once the force has stayed below tailTolerance of its largest value for tailPeriods
  /// periods of omegaMin after the pulse [-]; at the latest after TimeDomainOptions::periods (radiation) or 4
  /// (wave packet) periods of omegaMin (the result is then flagged as not settled).
  double tailTolerance = 2e-3;
  double tailPeriods = 0.5;

  /// InputError naming the command unless the band, count, output frequencies and factors are valid.
  void validate(const char* command) const;
  /// The output frequencies: outputOmegas, or count equally spaced over the band.
  std::vector<double> frequencies() const;
};

/// Band and pulse of a broadband radiation run (runRadiationCurve).
struct RadiationCurveOptions : CurveBandOptions {};

/// Added mass and damping curves of one forced mode j from one broadband run.
struct RadiationCurveResult {
  int mode = 2;
  /// Output frequencies [rad/s] and, per frequency, A_ij and B_ij for i = 0..5 [SI].
  std::vector<double> omegas;
  std::vector<Vector6d> addedMass;
  std::vector<Vector6d> damping;
  /// A_ij(infinity) (the psi_j potential of the motion equation) [SI].
  Vector6d infiniteFrequencyAddedMass = Vector6d::Zero();
  /// Frequencies [rad/s] within which the curve is trustworthy (free-surface resolution, beach width, pulse
  /// spectrum, steps per period, record length) and the limit that set each end.
  UsableRange usable;
  /// Whether the forced-mode force had decayed (tail criterion) before the record ended, and the ratio of
  /// its largest value over the last tail window to its overall largest value [-].
  bool settled = false;
  double tailRatio = 0.0;
  /// When the force grew again after the pulse had passed (a slow free-surface instability), the time [s]
  /// at which the growth was detected; the record was then cut where it had been quietest (settled stays
  /// false). 0 when no growth was seen.
  double growthDetectedAt = 0.0;
  double pulseWidth = 0.0;
  DiscretisationReport discretisation;
  /// Time series: t [s], xi_j [m or rad], hydrodynamic force on each mode [N, N m].
  std::vector<double> times;
  std::vector<double> motion;
  std::vector<Vector6d> forces;
};

/// Broadband forced motion of mode j (0..5): a Gaussian displacement pulse of the given peak amplitude; the
/// force records are Fourier transformed at options.count frequencies of [omegaMin, omegaMax] (encounter
/// frequencies at forward speed), F_i(omega) = -(i omega A_ij + B_ij) V_j(omega). One grid, one matrix
/// factorisation, one record for the whole band. Throws InputError, SolverDivergenceError, CancelledError.
RadiationCurveResult runRadiationCurve(const SeakeepingBody& body, int mode,
                                       const RadiationCurveOptions& band, double amplitude,
                                       const TimeDomainOptions& options, ProgressSink* progress = nullptr);

/// The same for several forced modes at once: one grid, one factorisation and one time loop, the modes'
/// free surfaces stepped side by side with one multi-right-hand-side back-substitution per step (a run of
/// six modes costs far less than six runs). amplitudes[m] is the pulse amplitude of modes[m] [m or rad].
std::vector<RadiationCurveResult> runRadiationCurves(const SeakeepingBody& body,
                                                     const std::vector<int>& modes,
                                                     const RadiationCurveOptions& band,
                                                     const std::vector<double>& amplitudes,
                                                     const TimeDomainOptions& options,
                                                     ProgressSink* progress = nullptr);

/// Band and packet of a broadband diffraction run (runWaveCurve): the body is held fixed in an incident
/// wave packet, a sum of regular waves whose amplitudes follow a Gaussian in encounter frequency.
struct WaveCurveOptions : CurveBandOptions {
  WaveCurveOptions() { pulseWidthFactor = 2.0; }
  /// Heading of the waves chi [rad] (pi = head seas, regular_wave.hpp).
  double heading = kPi;
};

/// Exciting-force curves (Froude-Krylov + diffraction, body fixed) from one packet run.
struct WaveCurveResult {
  /// Output wave frequencies and their encounter frequencies [rad/s].
  std::vector<double> omegas;
  std::vector<double> omegasE;
  /// Complex exciting force and moment per unit wave amplitude [N/m, N m/m], phase relative to the incident
  /// crest at the origin (as WaveResult::force of a fixed body).
  std::vector<std::array<std::complex<double>, 6>> force;
  /// Usable band of wave frequencies [rad/s] and the limits that set its ends.
  UsableRange usable;
  bool settled = false;
  double tailRatio = 0.0;
  /// When the force grew again after the packet had passed (a slow free-surface instability; it grew
  /// 6000-fold within 70 s on the 246 m MSS tanker at zero speed), the time [s] at which the growth was
  /// detected, and the record was cut where it had been quietest (settled stays false). 0 when no growth was
  /// seen.
  double growthDetectedAt = 0.0;
  /// Regular components of the packet.
  int components = 0;
  DiscretisationReport discretisation;
  /// Time series: t [s], incident elevation at the origin [m], force on each mode [N, N m].
  std::vector<double> times;
  std::vector<double> incidentElevation;
  std::vector<Vector6d> forces;
};

/// The exciting forces over a band of wave frequencies from one run with the body fixed in a wave packet
/// (encounter frequencies at forward speed; following seas only below the encounter-frequency maximum
/// g / (4 U cos chi)). Throws InputError, SolverDivergenceError, CancelledError.
WaveCurveResult runWaveCurve(const SeakeepingBody& body, const WaveCurveOptions& band,
                             const TimeDomainOptions& options, ProgressSink* progress = nullptr);

/// Which modes move in a wave run.
struct MotionModes {
  std::array<bool, 6> free{{false, false, false, false, false, false}};
};

/// First-harmonic amplitudes (conventions.hpp time factor: q = Re{Q exp(i omega_e t)}) of the fields of a
/// wave run, over its steady window, for post-processing that is quadratic in the first-order solution (the
/// mean drift loads of core/drift) or needs the flow away from the panels (SourceField). Absolute values
/// for the wave amplitude of the run, not per unit amplitude.
struct FirstOrderFields {
  /// Encounter frequency the amplitudes refer to [rad/s].
  double omegaE = 0.0;
  /// Amplitude of the source strengths of the disturbance potential phi (scattered + radiated, the
  /// infinite-frequency part xi'_j psi_j included) [m/s] (#hull + #free surface, RankineProblem order).
  Eigen::VectorXcd sourceStrengths;
  /// One-period amplitudes of the same, one column per period of the steady window (for the spread of a
  /// quadratic mean from period to period).
  Eigen::MatrixXcd sourceStrengthPeriods;
  /// Amplitudes of the body motions xi_1..xi_6 over the window [m, rad], fitted with a linear trend so that
  /// the steady drift a free mode without restoring keeps from the start-up does not leak into them.
  Eigen::Matrix<std::complex<double>, 6, 1> motions = Eigen::Matrix<std::complex<double>, 6, 1>::Zero();
  /// One-period amplitudes of the body motions (the same fit per period) (6 x periods of the window).
  Eigen::MatrixXcd motionPeriods;
  /// One-period amplitudes of the first-order hydrodynamic force and moment on the body (forcesTime:
  /// incident + disturbance pressure, without the restoring) [N, N m] (6 x periods of the window).
  Eigen::MatrixXcd forcePeriods;
  /// Amplitude of the disturbance wave elevation at the free-surface panel centroids [m] (#free surface), at
  /// the instants of the source strengths (the step samples it half a step earlier; that lag is removed).
  Eigen::VectorXcd freeSurfaceElevation;
  /// One-period amplitudes of the disturbance elevation on the first two free-surface rings (the waterline
  /// ones) [m] (2 around x periods of the window), likewise at the instants of the source strengths.
  Eigen::MatrixXcd waterlineRingElevationPeriods;
  /// Steady relative velocity W the run was linearised about, at the hull collocation points (#hull x 3,
  /// body frame) [m/s]: (-U, 0, 0) for Neumann-Kelvin, grad Phi_B - (U, 0, 0) for the double body.
  Eigen::MatrixX3d hullRelativeVelocity;
  /// Whether the run used the double-body linearisation at forward speed (W and its gradient from
  /// core/basic_flow).
  bool doubleBody = false;
  /// Panels around the free-surface grid (FreeSurfaceGrid::around(): ring k, panel i has index k around + i;
  /// ring 0 starts on the waterline).
  int freeSurfaceAround = 0;
};

/// Result of a wave run (diffraction when no mode is free, motions otherwise).
struct WaveResult {
  double omega = 0.0;
  double omegaE = 0.0;
  double waveAmplitude = 0.0;
  /// Complex motion amplitudes per unit wave amplitude (translations m/m, rotations rad/m); zero for fixed
  /// modes.
  std::array<std::complex<double>, 6> rao{};
  /// Complex exciting/hydrodynamic force amplitudes per unit wave amplitude on the body [N/m, N m/m]
  /// (with the body fixed: the exciting force, Froude-Krylov + diffraction).
  std::array<std::complex<double>, 6> force{};
  MotionModes modes;
  int periodsUsed = 0;
  /// Whole periods simulated: TimeDomainOptions::periods, or more when the record was extended to settle
  /// (TimeDomainOptions::periodLimit).
  int periodsSimulated = 0;
  bool settled = false;
  double steadyStartTime = 0.0;
  /// A_inf used in the motion equation [SI].
  Matrix6d infiniteFrequencyAddedMass = Matrix6d::Zero();
  DiscretisationReport discretisation;
  std::vector<double> times;
  std::vector<Vector6d> motions;
  std::vector<Vector6d> forcesTime;
  std::vector<double> incidentElevation;
  /// Snapshots over the last period for rendering: hull pressure per panel [Pa] and free-surface elevation
  /// per panel [m], at snapshotTimes [s].
  std::vector<double> snapshotTimes;
  std::vector<Eigen::VectorXd> hullPressure;
  std::vector<Eigen::VectorXd> freeSurfaceElevation;
  /// The free-surface grid used (for rendering the fields).
  mesh::PanelMesh freeSurfaceMesh;
  /// First-harmonic fields over the steady window (empty before the run has a window).
  FirstOrderFields firstOrder;
};

/// Forced oscillation xi_j(t) = amplitude * ramp(t) * sin(omega t) of mode j (0..5) at frequency omega
/// [rad/s] (the encounter frequency at forward speed). Throws InputError for bad options,
/// SolverDivergenceError on NaN/divergence, CancelledError.
RadiationResult runRadiation(const SeakeepingBody& body, int mode, double omega, double amplitude,
                             const TimeDomainOptions& options, ProgressSink* progress = nullptr);

/// Regular incident wave; modes.free selects the free modes (none: fixed body, diffraction only).
WaveResult runWave(const SeakeepingBody& body, const waves::RegularWaveParameters& wave,
                   const MotionModes& modes, const TimeDomainOptions& options,
                   ProgressSink* progress = nullptr);

/// Regular-wave runs in several incident waves on one set-up (WaveStepper::sibling: the same frequency,
/// amplitude, depth and encounter frequency, e.g. the headings of a drift table at zero speed), stepped
/// together with one multi-right-hand-side solve per step (WaveStepper::stepTogether). Result w is runWave's
/// for waves[w] to the rounding of the solve's storage precision; a run leaves the group when its record ends
/// (settled, or at its period limit). discretisation.stepSeconds is the group's step time divided by the
/// runs stepped, runsSharingSetUp the group's size. Throws as runWave, and InputError for waves that cannot
/// share one set-up.
std::vector<WaveResult> runWaves(const SeakeepingBody& body,
                                 const std::vector<waves::RegularWaveParameters>& waves,
                                 const MotionModes& modes, const TimeDomainOptions& options,
                                 ProgressSink* progress = nullptr);

/// Stable time step [s] of the emplicit-Euler free-surface update with explicit upwind convection:
/// dt <= 2 / (sqrt(g lambdaMax) + 2 R), lambdaMax [1/m] the largest eigenvalue of the discrete
/// Dirichlet-to-Neumann operator phi -> d phi/dz, R [1/s] the largest diagonal of the upwind operator W.grad
/// (FreeSurfaceGrid::convectiveOperator; about U / smallest spacing). At zero speed this is the emplicit
/// Euler limit 2 / sqrt(g lambdaMax); with convection the two limits do not simply combine as a minimum:
/// a Courant number of 0.6 alone halves the allowed gravity-wave step (docs/seakeeping.md).
double stableTimeStep(double lambdaMax, double maximumConvectiveRate);

}  // namespace helmwave::seakeeping
