#pragma once
/// @file drift_table_builder.hpp
/// @brief Computing drift-table rows: one time-domain wave run about the row's slow state (u, v, r) and its
/// near-field mean second-order loads (core/drift), non-dimensionalised as the drift-table file stores them
/// (docs/coupling.md, docs/drift.md). Shared by `helmwave-cli drift-table` and the drift tables that
/// `maneuver` makes on demand (core/scenario/drift_table_cache.hpp).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/common/progress.hpp"
#include "core/coupling/drift_table.hpp"
#include "core/seakeeping/time_domain_solver.hpp"

namespace helmwave::coupling {

/// The grid point of one row.
struct DriftTableRowRequest {
  double speed = 0.0;          ///< U of midship [m/s]
  double headingDeg = 0.0;     ///< relative wave heading chi [deg], 180 = head seas
  double waveLength = 0.0;     ///< lambda [m]
  double driftAngleDeg = 0.0;  ///< beta = atan2(-v, u) [deg]
  double yawRate = 0.0;        ///< r [rad/s], counter-clockwise from above
};

/// A tensor grid of rows. Rows are listed speed-major: speed, wave length, drift angle, yaw rate, heading
/// (the heading varies fastest).
struct DriftTableGrid {
  std::vector<double> speeds;               ///< [m/s]
  std::vector<double> headingsDeg;          ///< [deg]
  std::vector<double> waveLengths;          ///< [m]
  std::vector<double> driftAnglesDeg{0.0};  ///< [deg]
  std::vector<double> yawRates{0.0};        ///< [rad/s]

  /// True when drift angle or yaw rate is tabulated (more than the straight course).
  bool maneuvering() const;
  /// Every grid point, in the order above.
  std::vector<DriftTableRowRequest> rows() const;
};

/// Start-up ramp of a drift-table row [encounter periods] (TimeDomainOptions::rampPeriods; the solver's
/// own default is 2). The rows have roll free with 5 % of critical damping, and a 2-period ramp excites a
/// roll transient that does not decay within the 14 periods: on the S-175 13 x 3 table at Fn 0.15 (docs/
/// drift.md) 8 of 38 rows settled with 2 periods, 22 with 4, the settled values within 0.3 % of each other
/// and of a 42-period run, at the same cost.
inline constexpr double kDriftTableRampPeriods = 4.0;

/// What every row of a table shares: the free modes, the numerics (their rho is the table's density; speed,
/// sway and yaw rate are set per row), the wave amplitude and the normalisation lengths.
struct DriftTableRunSettings {
  seakeeping::MotionModes modes;
  seakeeping::TimeDomainOptions numerics;
  double amplitude = 0.0;  ///< zeta_a of the runs [m] (the coefficients do not depend on it: linear runs)
  double length = 0.0;     ///< L of the normalisation [m]
  double beam = 0.0;       ///< B of the normalisation [m]
  /// Take a row at heading chi in (180, 360] deg from its mirror image (360 - chi, -beta, -r) when the body
  /// is mirror-symmetric (mirrorSymmetricBody) and the grid holds that row: C_XW and the surge terms the
  /// same, C_YW and C_NW with the opposite sign. Halves a 0-360 deg table. False computes every row (to
  /// check the solver's own symmetry: docs/drift.md).
  bool mirrorHeadings = true;
  /// Compute the rows that can share one set-up together (rowsShareSetUp: at zero speed every heading of a
  /// wave length; at speed the headings chi and -chi of a straight course with yaw rate): one assembly and
  /// factorisation, and one multi-right-hand-side solve per step for all of them
  /// (seakeeping::runWaves). The rows equal those computed one by one to the rounding of the solve's
  /// storage precision. False computes every row with its own set-up (to time the two).
  bool shareSetUps = true;
};

/// Most rows computed together on one set-up (their state is O(N) each; the step's product reads the
/// factored block once for all).
inline constexpr std::size_t kRowsSharingSetUpLimit = 16;

/// Whether two rows' runs can share one set-up (seakeeping::WaveStepper::sibling): the same speed, drift
/// angle, yaw rate and wave length, and the same encounter frequency (to 1e-12 relative).
bool rowsShareSetUp(const DriftTableRowRequest& first, const DriftTableRowRequest& second);

/// Whether the floating body is its own mirror image in y = 0: every wetted panel has a mirror panel
/// (centroid and area within 1e-9 of the hull's size), the centre of gravity is on y = 0, and the mass and
/// restoring matrices do not couple the symmetric modes (surge, heave, pitch) with the antisymmetric ones
/// (sway, roll, yaw).
bool mirrorSymmetricBody(const seakeeping::SeakeepingBody& body);

/// The extra columns the rows carry: the surge components of the near-field terms, as coefficients, and
/// sharp_edge_share (drift::MeanDriftLoads::sharpEdgeShare; 0 at zero speed).
std::vector<std::string> driftTableTermColumns();

/// Rows of table whose sharp_edge_share column is drift::kSharpEdgeShareWarning or more: their drift at
/// forward speed is not converged with the hull mesh (docs/drift.md, "Sharp edges at forward speed"). 0 when
/// the table has no such column (tables made before it, or by other tools).
std::size_t rowsWithSharpEdgeShare(const DriftTable& table);

/// A table with no rows and the metadata and columns of rows made with these settings: hull spec, L, B,
/// density, g, and "created_by", "dofs", "hull_panels", "near_field", "convective_force"
/// (tableConvectiveForce), "yaw_moment_about" (the yaw moment is about midship on the waterline, the MMG
/// origin).
DriftTable emptyDriftTable(const std::string& hullSpec, const seakeeping::SeakeepingBody& body,
                           const DriftTableRunSettings& settings, bool maneuvering,
                           const std::string& createdBy);

/// The warning of every table with drift angle or yaw rate, and of the direct coupling's full slow state:
/// their drift loads are not converged with the hull mesh (docs/coupling.md, "The convective force of a
/// maneuvering ship").
inline constexpr const char* kManeuveringDriftLoadsWarning =
    "the drift loads with drift angle and yaw rate are not converged with the hull mesh (the trailing "
    "sheet's "
    "vortex lines at the keel; docs/coupling.md, \"The convective force of a maneuvering ship\")";

/// The convective force form of every row of a table (seakeeping::resolvedConvectiveForceForm): the pressure
/// integral for a maneuvering table (drift angle or yaw rate tabulated) unless the settings name a form.
seakeeping::ConvectiveForceForm tableConvectiveForce(const DriftTableRunSettings& settings, bool maneuvering);

/// One row: the wave run (body floating in the modes of settings, slow state of the request) and its mean
/// near-field loads, C_NW about midship. Throws what runWave and computeMeanDrift throw (InputError,
/// MeshError, SolverDivergenceError, CancelledError through progress).
DriftTableRow computeDriftTableRow(const seakeeping::SeakeepingBody& body,
                                   const DriftTableRunSettings& settings, const DriftTableRowRequest& request,
                                   ProgressSink* progress = nullptr);

/// Rows that share one set-up (rowsShareSetUp; InputError otherwise), computed together: one set-up and one
/// multi-right-hand-side solve per step (seakeeping::runWaves). Row k equals computeDriftTableRow of
/// requests[k] to the rounding of the solve's storage precision. Throws as computeDriftTableRow.
/// discretisation (may be null) receives the first run's report: panels, set-up time (shared by the rows),
/// steps, and a row's share of the step time (seakeeping::runWaves).
std::vector<DriftTableRow> computeDriftTableRows(const seakeeping::SeakeepingBody& body,
                                                 const DriftTableRunSettings& settings,
                                                 const std::vector<DriftTableRowRequest>& requests,
                                                 ProgressSink* progress = nullptr,
                                                 seakeeping::DiscretisationReport* discretisation = nullptr);

/// True when the table already holds the row (same grid point to 1e-9 relative).
bool containsRow(const DriftTable& table, const DriftTableRowRequest& request);

/// What fillDriftTable tells its caller.
struct DriftTableFillEvents {
  /// Once, before the first row is computed (also when none is missing): how many rows of the grid the
  /// table does not hold yet, and the grid's size (e.g. to estimate the time left of a resumed table).
  std::function<void(std::size_t missing, std::size_t total)> filling;
  /// Before a row is computed: its request, its 1-based position in the grid and the grid's size. Rows
  /// computed together (DriftTableRunSettings::shareSetUps) are announced one after the other before their
  /// common run, and added one after the other after it.
  std::function<void(const DriftTableRowRequest&, std::size_t position, std::size_t total)> rowStarting;
  /// Before rows that share one set-up are computed together (2 or more; rowStarting follows for each).
  std::function<void(std::size_t rows)> rowsSharingSetUp;
  /// After the rows of one run (one row, or rows sharing a set-up) were added: the run's discretisation
  /// (computeDriftTableRows) and the number of rows, e.g. to report set-up and step times.
  std::function<void(const seakeeping::DiscretisationReport&, std::size_t rows)> rowsComputed;
  /// After a row was added to the table (e.g. to write the table, so that an interruption keeps it).
  std::function<void(const DriftTable&, const DriftTableRow&)> rowAdded;
  /// Instead of rowStarting, for a row taken from its mirror image (DriftTableRunSettings::mirrorHeadings):
  /// the row, its mirror's request, its position and the grid's size. rowAdded follows.
  std::function<void(const DriftTableRowRequest& row, const DriftTableRowRequest& mirror,
                     std::size_t position, std::size_t total)>
      rowMirrored;
  /// The progress sink of each row's run (may return null).
  std::function<ProgressSink*()> rowProgress;
};

/// Computes every grid row the table does not hold yet and appends it (rows already present are kept:
/// resuming). With DriftTableRunSettings::mirrorHeadings on a mirror-symmetric body the rows at headings
/// 0-180 deg (and those without a mirror in the grid) come first, then the others are mirrored. Throws as
/// computeDriftTableRow; the rows added before the throw stay in the table.
void fillDriftTable(DriftTable& table, const seakeeping::SeakeepingBody& body,
                    const DriftTableRunSettings& settings, const DriftTableGrid& grid,
                    const DriftTableFillEvents& events = {});

}  // namespace helmwave::coupling
