#pragma once
/// @file direct_coupling.hpp
/// @brief Direct coupling of the mean second-order wave loads into the MMG maneuver (method.md section 6,
/// issue 14): the time-domain Rankine panel solver runs inside the maneuver, on one hull mesh and one
/// free-surface grid moving with the ship and one factorisation per run. Over each maneuvering step the slow
/// state (u, v, r) and the relative wave heading chi = chi0 - psi are frozen in the basic flow (superposed
/// unit flows), the m-terms and the incident wave; the loads X_W, Y_W, N_W handed to the MMG equations are
/// the near-field mean drift loads (core/drift) of the first-order fields fitted over the last encounter
/// period. See docs/coupling.md, "Direct coupling".
///
/// Frames: Helmwave's (docs/conventions.md). Body frame x forward, y to port, z up; earth X, Y with psi from
/// X towards Y; the wave travels towards chi0 (earth frame). Loads: X forward [N], Y to port [N], N about z
/// up about the midship point on the waterline [N m] (the MMG model's origin).

#include <Eigen/Core>
#include <array>
#include <complex>
#include <cstddef>
#include <deque>
#include <memory>
#include <vector>

#include "core/common/progress.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/maneuvering/maneuver.hpp"
#include "core/maneuvering/mmg_frame.hpp"
#include "core/seakeeping/time_domain_solver.hpp"
#include "core/seakeeping/time_domain_stepper.hpp"

namespace helmwave::coupling {

/// Settings of the direct coupling.
struct DirectCouplingOptions {
  /// Numerics of the wave problem (grid, time step, linearisation, density). Its speed, sway, yaw rate and
  /// variableSlowState are set by the coupling.
  seakeeping::TimeDomainOptions numerics;
  /// Free first-order modes. Default heave, roll and pitch: surge, sway and yaw are the maneuvering model's.
  seakeeping::MotionModes modes = defaultModes();
  /// Encounter periods run on the approach course before the maneuver starts (t = 0), so that the
  /// first-order response has settled and the loads of the first maneuvering step are the straight-course
  /// ones [-].
  double warmUpPeriods = 10.0;
  /// The loads are refitted at the first accepted maneuvering sample after this fraction of the current
  /// encounter period has passed since the last fit [-] (0: at every accepted sample).
  double updateFraction = 0.25;
  /// true (the default since 24 Dec): the wave problem sees only the speed U = sqrt(u^2 + v^2) and the
  /// relative heading of the ship, on a straight course (v = r = 0 in the basic flow, the m-terms and the
  /// drift), which is what a drift table without drift-angle and yaw-rate columns tabulates (the table made
  /// on demand). false: the full slow state (u, v, r), whose drift loads are not yet converged with the
  /// hull mesh (docs/coupling.md, "The convective force of a maneuvering ship").
  bool straightCourseWaveProblem = true;
  /// Options of the drift evaluation (its density, yaw rate and far field are set by the coupling).
  drift::MeanDriftOptions drift;

  static seakeeping::MotionModes defaultModes() {
    seakeeping::MotionModes modes;
    modes.free[2] = modes.free[3] = modes.free[4] = true;
    return modes;
  }
};

/// One refit of the loads (for the time series of a maneuver).
struct DirectCouplingRecord {
  double time = 0.0;                ///< maneuver time [s]
  double encounterFrequency = 0.0;  ///< omega_e of the frozen state [rad/s]
  double relativeHeading = 0.0;     ///< chi = chi0 - psi [rad]
  maneuvering::BodyFrameLoads loads;
  /// First-order heave, roll, pitch amplitudes over the fitted period [m, rad, rad].
  double heaveAmplitude = 0.0;
  double rollAmplitude = 0.0;
  double pitchAmplitude = 0.0;
  /// drift::MeanDriftLoads::sharpEdgeShare of the refit [-] (0 at zero speed): from
  /// drift::kSharpEdgeShareWarning on, the loads are not converged with the hull mesh (docs/drift.md).
  double sharpEdgeShare = 0.0;
};

/// Refits whose sharpEdgeShare is drift::kSharpEdgeShareWarning or more: their loads are not converged with
/// the hull mesh (docs/drift.md, "Sharp edges at forward speed"); the direct coupling's counterpart of
/// rowsWithSharpEdgeShare for drift tables.
std::size_t recordsWithSharpEdgeShare(const std::vector<DirectCouplingRecord>& records);

/// The largest sharpEdgeShare of the refits (0 for none) [-].
double largestSharpEdgeShare(const std::vector<DirectCouplingRecord>& records);

/// Consecutive samples first .. first + count - 1 of one harmonic q_n = Re{Q e^{i omega t_n}} (one frozen
/// interval of the direct coupling) [-, -, rad/s].
struct HarmonicRun {
  std::size_t first = 0;
  std::size_t count = 0;
  double omega = 0.0;
};
/// A weighted sum of samples that come in runs of one harmonic each, sum_n w_n q_n = sum_runs (alpha Q +
/// beta conj(Q)), without the samples: returns {alpha, beta} per run, alpha = sum_n w_n e^{i omega t_n} / 2,
/// beta = sum_n w_n e^{-i omega t_n} / 2 over the run's samples (times [s], weights w_n).
std::vector<std::array<std::complex<double>, 2>> harmonicRunCoefficients(
    const std::vector<double>& times, const Eigen::VectorXcd& weights, const std::vector<HarmonicRun>& runs);

/// The seakeeping solver advanced with the maneuver. Construction sets up the wave problem (grid, factored
/// Rankine problem, unit flows of u, v, r) and runs the warm-up on the approach course; then every accepted
/// maneuvering sample advance()s it. Not thread-safe; the maneuver must call advance() once per accepted
/// sample in time order (maneuvering::ManeuverSettings::onAcceptedStep does).
class DirectWaveLoads {
 public:
  /// body: the floating ship (mean wetted hull, mass about the centre of gravity, restoring); wave: the
  /// earth-fixed wave (amplitude > 0); approachSpeed: U0 [m/s] (>= 0) on the initial heading psi = 0.
  /// Throws InputError (zero amplitude, an encounter frequency that a heading of the turn would make zero
  /// or negative, bad numerics), MeshError, SolverDivergenceError, CancelledError (through progress).
  DirectWaveLoads(const seakeeping::SeakeepingBody& body, const EarthWave& wave, double approachSpeed,
                  const DirectCouplingOptions& options, ProgressSink* progress = nullptr);
  ~DirectWaveLoads();
  DirectWaveLoads(const DirectWaveLoads&) = delete;
  DirectWaveLoads& operator=(const DirectWaveLoads&) = delete;

  /// Advances the wave problem to the sample's time with the slow state and relative heading of the
  /// previous sample frozen, refits the loads when due, then freezes this sample's state for the next
  /// interval. Throws SolverDivergenceError, InputError (a sample earlier than the last one, or a state that
  /// makes the time step unstable).
  void advance(const maneuvering::BodyFrameState& state);

  /// The loads of the last fit (Helmwave body frame, N about midship) [N, N, N m].
  const maneuvering::BodyFrameLoads& loads() const { return loads_; }
  /// Every refit so far (the first at t = 0, after the warm-up).
  const std::vector<DirectCouplingRecord>& records() const { return records_; }
  /// Seakeeping time step [s] and steps per encounter period at the start [-].
  double timeStep() const;
  /// Hull and free-surface panels of the wave problem.
  Eigen::Index hullPanels() const;
  Eigen::Index freeSurfacePanels() const;
  /// Seakeeping steps taken so far (warm-up included) and the mean wall-clock time per step [s].
  int steps() const;
  double secondsPerStep() const;
  /// The stepper (fields for figures: free-surface elevation, hull pressure at the current instant).
  const seakeeping::WaveStepper& stepper() const { return *stepper_; }

 private:
  /// The incident wave's drift terms over one frozen interval. There the body-frame wave is one harmonic of
  /// omega_e, so each term is q(t) = Re{Q e^{i omega_e t}}: grad phi_I and (W.grad) grad phi_I at the hull
  /// collocation points (#hull x 3 each), zeta_I at the grid's waterline midpoints (#around), as complex
  /// amplitudes Q = q(0) - i q(T_e/4) (drift::incidentDriftAmplitudes). A sample's values are
  /// then known without evaluating the wave at every step, and a fit over the samples is a sum over
  /// intervals.
  struct IncidentInterval {
    double omegaE = 0.0;  ///< [rad/s]
    drift::IncidentDriftAmplitudes amplitudes;
  };
  struct Sample {
    double time = 0.0;  ///< seakeeping time [s]
    /// The right-hand side of phi~ (seakeeping::WaveStepper::rightHandSide; the column of
    /// rightHandSideHistory_ that holds it) and the body velocities: the source strengths are linear in them
    /// and are solved for once per fit (refit).
    Eigen::Index rightHandSideColumn = 0;
    seakeeping::Vector6d velocities;
    Eigen::VectorXd waterlineElevation;  ///< the first two free-surface rings
    seakeeping::Vector6d motions;
    seakeeping::Vector6d forces;
    /// The frozen interval the sample belongs to (its incident wave).
    std::shared_ptr<const IncidentInterval> incident;
  };

  /// Freezes (u, v, r) and chi of the state for the next steps (pose at seakeeping time t).
  void freeze(const maneuvering::BodyFrameState& state, double seakeepingTime);
  /// One seakeeping step, recorded.
  void stepOnce();
  void record();
  /// Fits the last encounter period and evaluates the drift loads.
  void refit(double maneuverTime);

  seakeeping::SeakeepingBody body_;
  EarthWave wave_;
  DirectCouplingOptions options_;
  std::unique_ptr<seakeeping::WaveStepper> stepper_;
  /// The frozen incident wave and slow state of the current interval.
  waves::RegularWaveParameters frozenWave_;
  Eigen::Vector3d frozenState_ = Eigen::Vector3d::Zero();
  /// Seakeeping time of maneuver time 0 [s].
  double warmUpTime_ = 0.0;
  std::deque<Sample> history_;
  /// The samples' right-hand sides, one column each, used as a ring (N x historyLength_ + 1): the fit over
  /// them is one matrix product.
  Eigen::MatrixXd rightHandSideHistory_;
  Eigen::Index nextRightHandSideColumn_ = 0;
  /// The incident interval of the current frozen state (freeze sets it, record() refers to it).
  std::shared_ptr<const IncidentInterval> currentIncident_;
  std::size_t historyLength_ = 0;
  double lastFitTime_ = -1e300;
  maneuvering::BodyFrameLoads loads_;
  std::vector<DirectCouplingRecord> records_;
  /// grad Phi_B and (grad grad Phi_B) n on the hull for the unit motions u, v, r (the drift's basic flow,
  /// superposed at each refit).
  /// Where the drift evaluates the incident wave: the hull collocation points and the midpoints of the grid's
  /// waterline segments [m] (body frame).
  Eigen::MatrixX3d hullPoints_;
  Eigen::MatrixX3d waterlinePoints_;
  /// The source field's influences at the drift's evaluation points, built at the first refit (the grid
  /// and the hull do not change): each refit is then a matrix product instead of #points x N exact
  /// influences.
  seakeeping::SourceFieldOperator driftField_;
  std::array<Eigen::MatrixX3d, 3> unitBasicVelocity_;
  std::array<Eigen::MatrixX3d, 3> unitBasicNormalDerivative_;
};

/// An ExternalLoadFunction returning loads.loads() (which must outlive the maneuver), and the
/// AcceptedStepFunction that advances it.
maneuvering::ExternalLoadFunction externalLoadFunction(const DirectWaveLoads& loads);
maneuvering::AcceptedStepFunction acceptedStepFunction(DirectWaveLoads& loads);

}  // namespace helmwave::coupling
