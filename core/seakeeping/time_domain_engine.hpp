#pragma once
/// @file time_domain_engine.hpp
/// @brief Internal to core/seakeeping, not a public API: the set-up of one time-domain Rankine panel run,
/// shared by WaveStepper and RadiationStepper (time_domain_stepper.hpp) and the broadband loops of
/// time_domain_solver.cpp (radiation curves, wave-packet curves). It builds the free-surface grid, the steady
/// flow, the factored RankineProblem, the upwind operator, the beach and the time step, and holds the
/// free-surface state with its explicit update. Formulation, frames and units: time_domain_solver.hpp.
///
/// It owns copies of what it needs (the options without their estimateReady callback, the hull mesh, the
/// grid), so it does not depend on the caller's objects after construction. Its members are public for the
/// loops of this module.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/basic_flow/basic_flow.hpp"
#include "core/common/conventions.hpp"
#include "core/common/progress.hpp"
#include "core/mesh/panel_mesh.hpp"
#include "core/seakeeping/free_surface_grid.hpp"
#include "core/seakeeping/rankine_problem.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::seakeeping::detail {

using Clock = std::chrono::steady_clock;

/// Wall-clock seconds since start [s].
double secondsSince(Clock::time_point start);

/// Smooth start-up ramp 0.5 (1 - cos(pi t / T_r)) and its time derivative.
struct Ramp {
  double length = 0.0;
  double value(double t) const { return t >= length ? 1.0 : 0.5 * (1.0 - std::cos(kPi * t / length)); }
  double rate(double t) const { return t >= length ? 0.0 : 0.5 * kPi / length * std::sin(kPi * t / length); }
};

/// The band of a broadband (curve) run: the grid resolves the waves of omegaMax within fineZoneDistance of
/// the waterline, and its domain and beach are sized for the waves of omegaMin.
struct FrequencyBand {
  double omegaMin = 0.0;
  double omegaMax = 0.0;
  double fineZoneDistance = 0.0;
};

/// Everything set up once per run: grid, factored problem, operators, time step. omegaE sets the time step
/// (steps per period of omegaE); without a band it also sets the domain, beach and resolved wave length.
class TimeDomainEngine {
 public:
  /// Throws InputError for bad options, MeshError for a hull without waterline, CancelledError. transferForm:
  /// the caller will switch the problem to the transfer form (for the resource estimate).
  TimeDomainEngine(const SeakeepingBody& body, double omegaE, double shortestWaveLength,
                   const TimeDomainOptions& options, ProgressSink* progress,
                   const FrequencyBand* band = nullptr, bool transferForm = false);
  /// A copy for a sibling run (WaveStepper::sibling): it shares the free-surface grid and the factored
  /// problem, which do not change after the set-up (apart from the problem's direction weights, which follow
  /// the slow state: applySlowState refuses while the problem is shared), and copies everything else, the
  /// free-surface state included.
  TimeDomainEngine(const TimeDomainEngine&) = default;
  TimeDomainEngine& operator=(const TimeDomainEngine&) = delete;
  /// Whether another engine shares this one's grid and factored problem.
  bool sharesProblem() const { return problem_.use_count() > 1; }

  /// One emplicit-Euler step of the free surface from time to time + dt given d phi/dz at time.
  /// kinematicForcing (at time) and dynamicForcing (at time + dt/2, the instant on which the dynamic update
  /// is centred) [m/s, m^2/s^2] (#free surface, may be empty) are the double-body terms of the incident wave,
  /// which satisfies the Neumann-Kelvin conditions only. Throws SolverDivergenceError (checkFinite).
  void advanceFreeSurface(const Eigen::VectorXd& verticalVelocity, double time,
                          const Eigen::VectorXd& kinematicForcing = Eigen::VectorXd(),
                          const Eigen::VectorXd& dynamicForcing = Eigen::VectorXd());

  /// Convective force term int (W.grad phi) n_i dS [m^4/s^2 per unit rho] for the hull potential and its
  /// directional derivative W.grad phi from one solve (ConvectiveForceForm).
  Vector6d convectiveIntegral(const Eigen::VectorXd& hullPotential,
                              const Eigen::VectorXd& hullPotentialConvected) const;

  /// SolverDivergenceError when the free-surface elevation is not finite or exceeds divergenceLimit_.
  void checkFinite(double time) const;

  /// Sets the slow state (u, v, r) [m/s, m/s, rad/s] of a run prepared with variableSlowState: the steady
  /// flow fields, m-terms, upwind operator and hull direction weights become the superposition of the unit
  /// flows (O(N), no assembly). Throws InputError without variableSlowState, for a non-finite state, or when
  /// the new relative flow makes the run's time step unstable (naming the state and the limit).
  void applySlowState(double u, double v, double r);

  /// The steady flow of one slow state, or of one unit motion (u, v, r) = (1, 0, 0), (0, 1, 0), (0, 0, 1):
  /// all its fields are linear in the motion.
  struct SteadyFlowFields {
    /// W on the free surface (#free surface x 2) and on the hull (#hull x 3) [m/s].
    Eigen::MatrixX2d surfaceRelativeVelocity;
    Eigen::MatrixX3d hullRelativeVelocity;
    /// Horizontal grad Phi_B on the free surface (#free surface x 2) [m/s]; zero for Neumann-Kelvin.
    Eigen::MatrixX2d basicFlowSurfaceVelocity;
    /// d^2 Phi_B / dz^2 on the free surface [1/s]; zero for Neumann-Kelvin.
    Eigen::VectorXd surfaceStrain;
    /// m-terms on the hull (#hull x 6) about the reference point.
    Eigen::MatrixXd mTerms;
  };

  /// Copy of the caller's options (estimateReady cleared).
  TimeDomainOptions options_;
  std::shared_ptr<const FreeSurfaceGrid> grid_;
  /// The grid options used (automatic values resolved).
  FreeSurfaceGridOptions gridOptions_;
  /// Shared with the engines of sibling runs (the copy constructor).
  std::shared_ptr<RankineProblem> problem_;
  /// Copy of the mean wetted hull mesh (body frame) [m].
  mesh::PanelMesh hull_;
  Eigen::Index nH_ = 0;
  Eigen::Index nF_ = 0;
  Eigen::SparseMatrix<double> convective_;
  /// Steady relative velocity W on the free surface (#free surface x 2) and on the hull (#hull x 3) [m/s].
  Eigen::MatrixX2d surfaceRelativeVelocity_;
  Eigen::MatrixX3d hullRelativeVelocity_;
  /// grad Phi_B (horizontal) on the free surface [m/s] (double body only).
  Eigen::MatrixX2d basicFlowSurfaceVelocity_;
  /// d^2 Phi_B / dz^2 on the free surface [1/s] (double body only; zero otherwise).
  Eigen::VectorXd surfaceStrain_;
  /// m-terms on the hull (#hull x 6) about the reference point.
  Eigen::MatrixXd mTerms_;
  bool doubleBody_ = false;
  /// Whether the body frame moves (hasSteadyFlow): steady flow, m-terms and convective terms present.
  bool moving_ = false;
  /// The current slow state (u, v, r) [m/s, m/s, rad/s].
  Eigen::Vector3d slowState_ = Eigen::Vector3d::Zero();
  /// With variableSlowState: the unit flows of u, v, r (superposed by applySlowState).
  std::vector<SteadyFlowFields> unitFlows_;
  /// Largest eigenvalue of the discrete Dirichlet-to-Neumann map [1/m] (stability of a new slow state).
  double dirichletToNeumannMaximum_ = 0.0;
  ConvectiveForceForm convectiveForce_ = ConvectiveForceForm::PressureIntegral;
  Eigen::MatrixXd normals_;
  Eigen::MatrixXd weightedNormals_;
  /// Panel areas times m-terms (#hull x 6) [m^2/s, m^3/s].
  Eigen::MatrixXd weightedMTerms_;
  Eigen::VectorXd nu_;
  Eigen::VectorXd elevation_;
  Eigen::VectorXd potential_;
  double dt_ = 0.0;
  double stableDt_ = 0.0;
  int stepsPerPeriod_ = 0;
  double divergenceLimit_ = 1e6;
  /// Extra text for the divergence message.
  std::string hint_;
  DiscretisationReport report_;

 private:
  /// The steady flow the free-surface and body conditions are linearised about, in the body frame: the
  /// uniform stream W = (-U, 0, 0) (Neumann-Kelvin) or the double-body flow W = grad Phi_B - (U, 0, 0)
  /// (core/basic_flow, straight course: no lift, no trailing sheet), with its m-terms on the hull and
  /// d^2 Phi_B / dz^2 = -(Phi_xx + Phi_yy) on z = 0.
  void prepareSteadyFlow(const SeakeepingBody& body, ProgressSink* progress);
  /// The steady flow of the motion (u, v, r): the uniform (rotating) stream -V(x), plus the double body
  /// when flow is given.
  SteadyFlowFields steadyFlowOf(const SeakeepingBody& body, const basic_flow::BasicFlow* flow, double u,
                                double v, double r) const;
  /// sum_k state_k (unit flow k), state = (u, v, r) (variableSlowState).
  SteadyFlowFields superposedFlow(const Eigen::Vector3d& state) const;
  /// Largest convective rate [1/s] over the envelope of maneuvering slow states about the initial surge
  /// (kSlowStateSwayFraction, kSlowStateYawRateFactor), times kSlowStateConvectiveMargin; body length L [m].
  double slowStateEnvelopeRate(double length) const;
  /// Copies the fields into the members the time loop uses.
  void useSteadyFlow(const SteadyFlowFields& fields);
};

}  // namespace helmwave::seakeeping::detail
