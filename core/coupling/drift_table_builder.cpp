#include "core/coupling/drift_table_builder.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/drift/mean_drift.hpp"
#include "core/seakeeping/rigid_body.hpp"
#include "core/waves/dispersion.hpp"
#include "core/waves/regular_wave.hpp"

namespace helmwave::coupling {

bool DriftTableGrid::maneuvering() const {
  const auto onlyZero = [](const std::vector<double>& values) {
    return values.size() == 1 && values.front() == 0.0;
  };
  return !onlyZero(driftAnglesDeg) || !onlyZero(yawRates);
}

std::vector<DriftTableRowRequest> DriftTableGrid::rows() const {
  std::vector<DriftTableRowRequest> requests;
  requests.reserve(speeds.size() * waveLengths.size() * driftAnglesDeg.size() * yawRates.size() *
                   headingsDeg.size());
  for (const double speed : speeds)
    for (const double waveLength : waveLengths)
      for (const double driftAngle : driftAnglesDeg)
        for (const double yawRate : yawRates)
          for (const double heading : headingsDeg)
            requests.push_back({speed, heading, waveLength, driftAngle, yawRate});
  return requests;
}

std::vector<std::string> driftTableTermColumns() {
  return {"C_XW_waterline", "C_XW_velocity_squared", "C_XW_motion", "C_XW_rotation", "sharp_edge_share"};
}

std::size_t rowsWithSharpEdgeShare(const DriftTable& table) {
  const auto column = std::find(table.extraColumns.begin(), table.extraColumns.end(), "sharp_edge_share");
  if (column == table.extraColumns.end())
    return 0;
  const auto index = static_cast<std::size_t>(column - table.extraColumns.begin());
  return static_cast<std::size_t>(
      std::count_if(table.rows.begin(), table.rows.end(), [index](const auto& row) {
        return index < row.extras.size() && row.extras[index] >= drift::kSharpEdgeShareWarning;
      }));
}

seakeeping::ConvectiveForceForm tableConvectiveForce(const DriftTableRunSettings& settings,
                                                     bool maneuvering) {
  return seakeeping::resolvedConvectiveForceForm(settings.numerics.convectiveForce,
                                                 settings.numerics.linearisation, maneuvering);
}

DriftTable emptyDriftTable(const std::string& hullSpec, const seakeeping::SeakeepingBody& body,
                           const DriftTableRunSettings& settings, bool maneuvering,
                           const std::string& createdBy) {
  std::string dofs;
  for (int mode = 0; mode < 6; ++mode) {
    if (settings.modes.free[static_cast<std::size_t>(mode)])
      dofs += (dofs.empty() ? "" : ",") + seakeeping::modeNames()[static_cast<std::size_t>(mode)];
  }
  DriftTable table;
  table.metadata.hull = hullSpec;
  table.metadata.length = settings.length;
  table.metadata.beam = settings.beam;
  table.metadata.density = settings.numerics.rho;
  table.metadata.gravity = kGravity;
  table.metadata.other = {
      {"created_by", createdBy},
      {"dofs", dofs.empty() ? "none" : dofs},
      {"hull_panels", std::to_string(body.wetted.mesh.panelCount())},
      {"near_field", "Pinkster; forward speed: double body, not yet validated (docs/drift.md)"},
      {"convective_force", seakeeping::convectiveForceFormName(tableConvectiveForce(settings, maneuvering))},
      {"yaw_moment_about", "midship on the waterline (x = 0, the MMG origin)"}};
  table.hasDriftAngle = maneuvering;
  table.hasYawRate = maneuvering;
  table.extraColumns = driftTableTermColumns();
  return table;
}

namespace {

/// The incident wave and the numerics of a row's run (its slow state: midship moves at U with the drift
/// angle beta = atan2(-v, u)).
struct RowRun {
  waves::RegularWaveParameters wave;
  seakeeping::TimeDomainOptions numerics;
};

RowRun rowRun(const DriftTableRunSettings& settings, const DriftTableRowRequest& request) {
  const double beta = degreesToRadians(request.driftAngleDeg);
  const double u = request.speed * std::cos(beta);
  const double v = -request.speed * std::sin(beta);
  RowRun run;
  run.wave.amplitude = settings.amplitude;
  run.wave.omega = waves::frequencyFromWaveLength(request.waveLength);
  run.wave.heading = degreesToRadians(request.headingDeg);
  run.wave.speed = u;
  run.wave.sway = v;
  run.numerics = settings.numerics;
  run.numerics.speed = u;
  run.numerics.sway = v;
  run.numerics.yawRate = request.yawRate;
  return run;
}

/// The row of a finished run: its mean near-field loads, C_NW about midship.
DriftTableRow rowOfResult(const seakeeping::SeakeepingBody& body, const DriftTableRunSettings& settings,
                          const DriftTableRowRequest& request, const RowRun& run,
                          const seakeeping::WaveResult& result) {
  drift::MeanDriftOptions driftOptions;
  driftOptions.rho = run.numerics.rho;
  driftOptions.yawRate = request.yawRate;
  const drift::MeanDriftLoads loads = drift::computeMeanDrift(body, result, run.wave, driftOptions);
  const seakeeping::Vector6d total = loads.nearField.total();
  // The yaw moment about midship on the waterline, the MMG model's origin (the run's moments are about the
  // centre of gravity).
  const drift::DriftCoefficients c =
      drift::driftCoefficients(total(0), total(1), drift::yawMomentAboutOrigin(total, body.reference),
                               run.numerics.rho, settings.amplitude, settings.beam, settings.length);
  DriftTableRow row;
  row.speed = request.speed;
  row.headingDeg = request.headingDeg;
  row.waveLength = request.waveLength;
  row.driftAngleDeg = request.driftAngleDeg;
  row.yawRate = request.yawRate;
  row.omega = run.wave.omega;
  row.omegaE = result.omegaE;
  row.amplitude = settings.amplitude;
  row.cxw = c.surge;
  row.cyw = c.sway;
  row.cnw = c.yaw;
  row.settled = result.settled;
  row.periodSpread = loads.periodSpread;
  const double forceScale = run.numerics.rho * kGravity * settings.amplitude * settings.amplitude *
                            settings.beam * settings.beam / settings.length;
  row.extras = {loads.nearField.waterline(0) / forceScale, loads.nearField.velocitySquared(0) / forceScale,
                loads.nearField.motion(0) / forceScale, loads.nearField.rotation(0) / forceScale,
                loads.sharpEdgeShare};
  return row;
}

}  // namespace

DriftTableRow computeDriftTableRow(const seakeeping::SeakeepingBody& body,
                                   const DriftTableRunSettings& settings, const DriftTableRowRequest& request,
                                   ProgressSink* progress) {
  const RowRun run = rowRun(settings, request);
  const seakeeping::WaveResult result =
      seakeeping::runWave(body, run.wave, settings.modes, run.numerics, progress);
  return rowOfResult(body, settings, request, run, result);
}

bool rowsShareSetUp(const DriftTableRowRequest& first, const DriftTableRowRequest& second) {
  const auto same = [](double a, double b) {
    return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b));
  };
  if (!same(first.speed, second.speed) || !same(first.waveLength, second.waveLength) ||
      !same(first.driftAngleDeg, second.driftAngleDeg) || !same(first.yawRate, second.yawRate))
    return false;
  DriftTableRunSettings settings;
  settings.amplitude = 1.0;
  const RowRun a = rowRun(settings, first);
  const RowRun b = rowRun(settings, second);
  const double omegaE = waves::RegularWave(a.wave).encounterFrequency();
  return std::abs(waves::RegularWave(b.wave).encounterFrequency() - omegaE) <= 1e-12 * std::abs(omegaE);
}

std::vector<DriftTableRow> computeDriftTableRows(const seakeeping::SeakeepingBody& body,
                                                 const DriftTableRunSettings& settings,
                                                 const std::vector<DriftTableRowRequest>& requests,
                                                 ProgressSink* progress,
                                                 seakeeping::DiscretisationReport* discretisation) {
  if (requests.empty())
    return {};
  for (const DriftTableRowRequest& request : requests) {
    if (!rowsShareSetUp(requests.front(), request))
      throw InputError("drift table: rows computed together must share one set-up (rowsShareSetUp)");
  }
  std::vector<RowRun> runs;
  std::vector<waves::RegularWaveParameters> waves;
  for (const DriftTableRowRequest& request : requests) {
    runs.push_back(rowRun(settings, request));
    waves.push_back(runs.back().wave);
  }
  // One wave is runWave's run (runWaves then steps it alone, with step()'s solve).
  const std::vector<seakeeping::WaveResult> results =
      seakeeping::runWaves(body, waves, settings.modes, runs.front().numerics, progress);
  if (discretisation != nullptr)
    *discretisation = results.front().discretisation;
  std::vector<DriftTableRow> rows;
  for (std::size_t k = 0; k < requests.size(); ++k)
    rows.push_back(rowOfResult(body, settings, requests[k], runs[k], results[k]));
  return rows;
}

bool mirrorSymmetricBody(const seakeeping::SeakeepingBody& body) {
  const mesh::PanelMesh& mesh = body.wetted.mesh;
  const Eigen::MatrixX3d& centroids = mesh.centroids();
  const Eigen::Index n = mesh.panelCount();
  if (n == 0)
    return false;
  const double size = (centroids.colwise().maxCoeff() - centroids.colwise().minCoeff()).maxCoeff();
  const double tolerance = 1e-9 * std::max(size, 1e-300);
  if (std::abs(body.reference.y()) > tolerance)
    return false;
  // Centroids sorted by x, so that each mirror point is looked for among the few of nearly the same x.
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  for (Eigen::Index p = 0; p < n; ++p)
    order[static_cast<std::size_t>(p)] = p;
  std::sort(order.begin(), order.end(),
            [&centroids](Eigen::Index a, Eigen::Index b) { return centroids(a, 0) < centroids(b, 0); });
  for (Eigen::Index p = 0; p < n; ++p) {
    const Eigen::Vector3d mirror(centroids(p, 0), -centroids(p, 1), centroids(p, 2));
    auto first = std::lower_bound(order.begin(), order.end(), mirror.x() - tolerance,
                                  [&centroids](Eigen::Index q, double x) { return centroids(q, 0) < x; });
    bool found = false;
    for (auto it = first; it != order.end() && centroids(*it, 0) <= mirror.x() + tolerance; ++it) {
      if ((centroids.row(*it).transpose() - mirror).norm() <= tolerance &&
          std::abs(mesh.areas()(*it) - mesh.areas()(p)) <= tolerance * size) {
        found = true;
        break;
      }
    }
    if (!found)
      return false;
  }
  // Symmetric modes 0, 2, 4 against antisymmetric 1, 3, 5.
  for (const seakeeping::Matrix6d* matrix : {&body.mass, &body.restoring}) {
    const double scale = matrix->cwiseAbs().maxCoeff();
    for (int i : {0, 2, 4})
      for (int j : {1, 3, 5})
        if (std::abs((*matrix)(i, j)) > 1e-9 * scale || std::abs((*matrix)(j, i)) > 1e-9 * scale)
          return false;
  }
  return true;
}

namespace {

/// The same grid point to 1e-9 relative (the yaw rate to 1e-12 rad/s).
template <typename Point>
bool sameGridPoint(const Point& point, const DriftTableRowRequest& request) {
  const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); };
  return close(point.speed, request.speed) && close(point.headingDeg, request.headingDeg) &&
         close(point.waveLength, request.waveLength) && close(point.driftAngleDeg, request.driftAngleDeg) &&
         std::abs(point.yawRate - request.yawRate) <= 1e-12;
}

/// The mirror image of a grid point: chi -> 360 - chi, beta -> -beta, r -> -r.
DriftTableRowRequest mirrorImage(const DriftTableRowRequest& request) {
  DriftTableRowRequest mirror = request;
  mirror.headingDeg = 360.0 - request.headingDeg;
  mirror.driftAngleDeg = -request.driftAngleDeg;
  mirror.yawRate = -request.yawRate;
  return mirror;
}

}  // namespace

bool containsRow(const DriftTable& table, const DriftTableRowRequest& request) {
  return std::any_of(table.rows.begin(), table.rows.end(),
                     [&](const DriftTableRow& row) { return sameGridPoint(row, request); });
}

void fillDriftTable(DriftTable& table, const seakeeping::SeakeepingBody& body,
                    const DriftTableRunSettings& settings, const DriftTableGrid& grid,
                    const DriftTableFillEvents& events) {
  const std::vector<DriftTableRowRequest> requests = grid.rows();
  // One force form for every row, the straight-course rows of a maneuvering table included, so that the
  // interpolation between them does not jump from one form to the other.
  // A table being resumed keeps the form its metadata records.
  DriftTableRunSettings rowSettings = settings;
  rowSettings.numerics.convectiveForce = tableConvectiveForce(settings, grid.maneuvering());
  for (const auto& [key, value] : table.metadata.other) {
    if (key == "convective_force" &&
        settings.numerics.convectiveForce == seakeeping::ConvectiveForceForm::Automatic)
      rowSettings.numerics.convectiveForce = value == "tuck-m-terms"
                                                 ? seakeeping::ConvectiveForceForm::TuckMTerms
                                                 : seakeeping::ConvectiveForceForm::PressureIntegral;
  }
  if (events.filling) {
    const auto missing = std::count_if(requests.begin(), requests.end(), [&table](const auto& request) {
      return !containsRow(table, request);
    });
    events.filling(static_cast<std::size_t>(missing), requests.size());
  }
  // Rows at headings over 180 deg whose mirror image is a grid row are taken from it (mirrorHeadings).
  // A row at 360 deg is the row at 0 deg itself (the same heading), not its mirror image.
  const bool mirrorRows = settings.mirrorHeadings && mirrorSymmetricBody(body);
  const auto periodic = [](const DriftTableRowRequest& request) {
    return std::abs(request.headingDeg - 360.0) <= 1e-9 * 360.0;
  };
  const auto imageOf = [&](const DriftTableRowRequest& request) {
    if (!periodic(request))
      return mirrorImage(request);
    DriftTableRowRequest same = request;
    same.headingDeg = 0.0;
    return same;
  };
  const auto mirroredFromGrid = [&](const DriftTableRowRequest& request) {
    if (!mirrorRows || !(request.headingDeg > 180.0 + 1e-9) || request.headingDeg > 360.0 + 1e-9)
      return false;
    const DriftTableRowRequest mirror = imageOf(request);
    return std::any_of(requests.begin(), requests.end(),
                       [&](const DriftTableRowRequest& other) { return sameGridPoint(other, mirror); });
  };
  // Pass 0: the rows that are computed; pass 1: those taken from their mirror image.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t index = 0; index < requests.size(); ++index) {
      const DriftTableRowRequest& request = requests[index];
      const bool mirrored = mirroredFromGrid(request);
      if (mirrored != (pass == 1) || containsRow(table, request))
        continue;
      if (mirrored) {
        const DriftTableRowRequest mirror = imageOf(request);
        const auto source = std::find_if(table.rows.begin(), table.rows.end(), [&](const DriftTableRow& row) {
          return sameGridPoint(row, mirror);
        });
        if (source != table.rows.end()) {
          if (std::none_of(table.metadata.other.begin(), table.metadata.other.end(),
                           [](const auto& entry) { return entry.first == "mirrored_rows"; }))
            table.metadata.other.emplace_back(
                "mirrored_rows",
                "rows at headings over 180 deg are the mirror images of those at 360 - chi (beta and r "
                "reversed, C_YW and C_NW negated): the body is mirror-symmetric");
          if (events.rowMirrored)
            events.rowMirrored(request, mirror, index + 1, requests.size());
          DriftTableRow row = *source;
          row.headingDeg = request.headingDeg;
          row.driftAngleDeg = request.driftAngleDeg;
          row.yawRate = request.yawRate;
          if (!periodic(request)) {
            row.cyw = -row.cyw;
            row.cnw = -row.cnw;
          }
          row.extras.resize(table.extraColumns.size(), 0.0);  // surge terms and share: the same in the mirror
          table.rows.push_back(std::move(row));
          if (events.rowAdded)
            events.rowAdded(table, table.rows.back());
          continue;
        }
      }
      // The rows still to compute that can share this row's set-up are computed with it (one set-up and
      // one multi-right-hand-side solve per step for all: at zero speed every heading of a wave length).
      std::vector<std::size_t> group{index};
      if (settings.shareSetUps) {
        for (std::size_t other = index + 1; other < requests.size() && group.size() < kRowsSharingSetUpLimit;
             ++other) {
          if (!mirroredFromGrid(requests[other]) && !containsRow(table, requests[other]) &&
              rowsShareSetUp(request, requests[other]))
            group.push_back(other);
        }
      }
      if (group.size() > 1 && events.rowsSharingSetUp)
        events.rowsSharingSetUp(group.size());
      std::vector<DriftTableRowRequest> members;
      for (const std::size_t member : group) {
        members.push_back(requests[member]);
        if (events.rowStarting)
          events.rowStarting(requests[member], member + 1, requests.size());
      }
      seakeeping::DiscretisationReport discretisation;
      std::vector<DriftTableRow> rows = computeDriftTableRows(
          body, rowSettings, members, events.rowProgress ? events.rowProgress() : nullptr, &discretisation);
      for (DriftTableRow& row : rows) {
        row.extras.resize(table.extraColumns.size(), 0.0);
        table.rows.push_back(std::move(row));
        if (events.rowAdded)
          events.rowAdded(table, table.rows.back());
      }
      if (events.rowsComputed)
        events.rowsComputed(discretisation, rows.size());
    }
  }
}

}  // namespace helmwave::coupling
