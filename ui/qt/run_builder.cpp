#include "ui/qt/run_builder.hpp"

#include <QString>
#include <algorithm>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/coupling/direct_coupling.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/scenario/drift_table_cache.hpp"
#include "core/scenario/ship_wave_problem.hpp"
#include "core/scenario/wave_loads.hpp"
#include "ui/render/disturbance_history.hpp"

namespace helmwave::gui {

maneuvering::ManeuverSettings makeManeuverSettings(const GuiScenario& scenario,
                                                   const maneuvering::MmgShip& ship) {
  maneuvering::ManeuverSettings settings;
  settings.kind = scenario.zigzag ? maneuvering::ManeuverKind::ZigZag : maneuvering::ManeuverKind::Turning;
  settings.side = scenario.starboard ? maneuvering::TurnSide::Starboard : maneuvering::TurnSide::Port;
  settings.rudderAngle =
      degreesToRadians(scenario.zigzag ? scenario.zigzagRudderDeg : scenario.rudderAngleDeg);
  settings.zigzagHeading = scenario.zigzag ? degreesToRadians(scenario.zigzagHeadingDeg) : 0.0;
  settings.approachSpeed = scenario.approachSpeed.value_or(ship.approachSpeed);
  settings.rps = scenario.rps;
  if (scenario.rudderRateDegPerSecond)
    settings.rudderRate = degreesToRadians(*scenario.rudderRateDegPerSecond);
  settings.duration = scenario.duration;
  if (settings.approachSpeed > 0.0 && ship.lpp > 0.0)
    settings.timeStep = scenario.timeStepFactor * ship.lpp / settings.approachSpeed;
  maneuvering::validateManeuver(ship, settings);
  return settings;
}

double waveLength(const GuiScenario& scenario, double lpp) {
  switch (scenario.waveLengthInput) {
    case WaveLengthInput::Wavelength:
      return scenario.waveLengthValue;
    case WaveLengthInput::LambdaOverL:
      return scenario.waveLengthValue * lpp;
    case WaveLengthInput::Period:
      return kGravity * scenario.waveLengthValue * scenario.waveLengthValue / (2.0 * kPi);
  }
  return 0.0;
}

scenario::WaveFields waveFields(const GuiScenario& scenario) {
  scenario::WaveFields fields;
  fields.calm = scenario.calmWater;
  fields.amplitudeM = scenario.waveAmplitude;
  fields.directionDeg = scenario.waveDirectionDeg;
  switch (scenario.waveLengthInput) {
    case WaveLengthInput::Wavelength:
      fields.lengthKey = scenario::WaveLengthKey::Wavelength;
      break;
    case WaveLengthInput::LambdaOverL:
      fields.lengthKey = scenario::WaveLengthKey::LambdaOverL;
      break;
    case WaveLengthInput::Period:
      fields.lengthKey = scenario::WaveLengthKey::Period;
      break;
  }
  fields.lengthValue = scenario.waveLengthValue;
  return fields;
}

scenario::CouplingFields couplingFields(const GuiScenario& scenario) {
  scenario::CouplingFields fields;
  fields.mode = scenario.waveCoupling == WaveCoupling::Direct ? "direct" : "table";
  if (scenario.waveCoupling == WaveCoupling::Table && !scenario.driftTable.empty()) {
    fields.driftTable = scenario.driftTable;
    return fields;
  }
  fields.waveProblem = scenario.waveProblem;
  if (scenario.waveCoupling == WaveCoupling::Table)
    fields.table = scenario.onDemandTable;
  return fields;
}

std::optional<std::string> calmWaterReason(const GuiScenario& scenario, const maneuvering::MmgShip& ship) {
  if (scenario.calmWater)
    return std::nullopt;
  if (!ship.seakeeping || ship.seakeeping->hull.empty())
    return "ship '" + ship.name +
           "' has no hull mesh linked (its ship file has no \"seakeeping\" section), so " +
           (scenario.waveCoupling == WaveCoupling::Direct
                ? std::string("no wave problem can be solved for it")
                : std::string("no drift table exists for it")) +
           ": the run is the calm-water maneuver; the wave field is drawn for orientation only";
  return std::nullopt;
}

namespace {

/// A field of the slow state and the time-series column that records it. Both are in Helmwave's frames
/// already (the integrator converts in core/maneuvering/mmg_frame.hpp), so the preview copies, never
/// converts.
struct PreviewColumn {
  double maneuvering::BodyFrameState::*state;
  std::vector<double> maneuvering::ManeuverTimeSeries::*series;
};

/// Every column of the live preview except time (the propeller and the wave loads are not previewed).
constexpr PreviewColumn kPreviewColumns[] = {
    {&maneuvering::BodyFrameState::x, &maneuvering::ManeuverTimeSeries::x},
    {&maneuvering::BodyFrameState::y, &maneuvering::ManeuverTimeSeries::y},
    {&maneuvering::BodyFrameState::psi, &maneuvering::ManeuverTimeSeries::psi},
    {&maneuvering::BodyFrameState::u, &maneuvering::ManeuverTimeSeries::u},
    {&maneuvering::BodyFrameState::v, &maneuvering::ManeuverTimeSeries::v},
    {&maneuvering::BodyFrameState::r, &maneuvering::ManeuverTimeSeries::r},
    {&maneuvering::BodyFrameState::rudderAngle, &maneuvering::ManeuverTimeSeries::rudderAngle},
};

/// Collects the integrator's accepted samples (ManeuverSettings::onAcceptedStep: once each, in time order)
/// for the live preview, thinned to one per minimumSpacing seconds. With direct coupling it also captures the
/// wave problem's disturbance elevation (render::captureDisturbance, as helmwave-cli's wavefield.png and
/// --frames do) for the 3D view: at most one snapshot per preview sample, at most
/// render::kMaxDisturbanceSnapshots (4096) snapshots and render::kMaxDisturbanceBytes (100 MB) of elevations,
/// thinned evenly over the run when full (render::DisturbanceRecorder: every other one dropped, the cadence
/// doubled). The free-surface grid is copied once; each snapshot keeps the sample's pose.
class PreviewRecorder {
 public:
  PreviewRecorder(maneuvering::ManeuverResult header, double minimumSpacing,
                  const PartialResultCallback& partial, const coupling::DirectWaveLoads* direct,
                  const std::optional<coupling::EarthWave>& wave)
      : preview_(std::move(header)), spacing_(minimumSpacing), partial_(partial), direct_(direct) {
    if (direct_) {
      std::optional<render::IncidentWave> incident;
      if (wave)
        incident = render::IncidentWave{wave->amplitude, wave->waveNumber, wave->omega, wave->direction};
      disturbance_.emplace(render::disturbanceGrid(*direct_), incident, minimumSpacing);
    }
  }

  void record(const maneuvering::BodyFrameState& state) {
    auto& s = preview_.series;
    if (!s.time.empty() && state.time < s.time.back() + spacing_)
      return;
    s.time.push_back(state.time);
    for (const PreviewColumn& column : kPreviewColumns)
      (s.*column.series).push_back(state.*column.state);
    // The wave problem has been advanced to this sample already (onAcceptedStep below).
    if (disturbance_ && disturbance_->due(state.time) &&
        disturbance_->add(render::captureDisturbance(*direct_, state)))
      preview_.disturbance = disturbance_->history();  // shares the snapshots (pointers)
    if (partial_)
      partial_(preview_);  // the worker throttles what it forwards
  }

  /// The snapshots of the run (empty without direct coupling).
  render::DisturbanceHistory disturbance() const {
    return disturbance_ ? disturbance_->history() : render::DisturbanceHistory{};
  }

 private:
  RunResult preview_;
  double spacing_;
  const PartialResultCallback& partial_;
  const coupling::DirectWaveLoads* direct_;
  std::optional<render::DisturbanceRecorder> disturbance_;
};

/// The row progress of the drift table made on demand as the run's progress: the fraction over the rows this
/// run computes (so that the worker's time-left estimate holds for a resumed table too), kept monotonic
/// (a wave run's stages do not report in order), and the row in the stage text; cancel is the run's.
class TableRowProgress final : public ProgressSink {
 public:
  explicit TableRowProgress(ProgressSink& run) : run_(run) {}

  /// The next `rows` rows share one set-up and are computed together (startRow follows for each): their
  /// run's fraction counts for all of them.
  void startGroup(std::size_t rows) {
    groupRows_ = std::max<std::size_t>(rows, 1);
    groupStarted_ = 0;
  }
  void startRow(const coupling::DriftTableRowRequest& row, std::size_t position, std::size_t total) {
    if (groupStarted_ == 0) {
      firstPosition_ = position;
      firstHeading_ = row.headingDeg;
    }
    ++groupStarted_;
    std::ostringstream text;
    if (groupRows_ > 1) {
      text << "drift table made on demand, rows " << firstPosition_ << "-" << position << "/" << total
           << " on one set-up (U " << row.speed << " m/s, headings " << firstHeading_ << "-" << row.headingDeg
           << " deg";
    } else {
      text << "drift table made on demand, row " << position << "/" << total << " (U " << row.speed
           << " m/s, heading " << row.headingDeg << " deg";
    }
    if (row.driftAngleDeg != 0.0 || row.yawRate != 0.0)
      text << ", drift angle " << row.driftAngleDeg << " deg, yaw rate " << row.yawRate << " rad/s";
    text << ")";
    row_ = text.str();
    rowFraction_ = 0.0;
    if (groupStarted_ < groupRows_)
      return;  // the group's label is complete at its last row
    report(0.0, "");
    throwIfCancelled(this);  // a cancel between rows stops before the next row's set-up
  }
  /// A row was added: the fraction of its group's run now counts in done_.
  void rowDone() {
    ++done_;
    rowFraction_ = 0.0;
    groupRows_ = 1;
    groupStarted_ = 0;
  }
  void setMissing(std::size_t missing) { missing_ = std::max<std::size_t>(missing, 1); }

  void report(double fraction, const std::string& stage) override {
    rowFraction_ = std::max(rowFraction_, std::clamp(fraction, 0.0, 1.0));
    run_.report((static_cast<double>(done_) + static_cast<double>(groupRows_) * rowFraction_) /
                    static_cast<double>(missing_),
                stage.empty() ? row_ : row_ + ": " + stage);
  }
  bool cancelRequested() const override { return run_.cancelRequested(); }

 private:
  ProgressSink& run_;
  std::string row_;
  double rowFraction_ = 0.0;
  std::size_t done_ = 0;
  /// Rows of the run in progress (1, or a group sharing a set-up), how many of them startRow has seen, and
  /// the first one's position and heading (for the label).
  std::size_t groupRows_ = 1;
  std::size_t groupStarted_ = 0;
  std::size_t firstPosition_ = 0;
  double firstHeading_ = 0.0;
  std::size_t missing_ = 1;
};

/// The drift table made on demand for a table-coupled run without a table file, as helmwave-cli makes it
/// (scenario::onDemandDriftTableInputs, cached in scenario::driftTableCacheDirectory): computed row by row
/// with progress, or the cached table at once. What happened goes to notes ("drift table: ..."); a cancel
/// leaves the finished rows cached (the next run resumes).
std::filesystem::path onDemandDriftTable(const maneuvering::MmgShip& ship, double approachSpeed,
                                         double waveLength, const scenario::CouplingFields& section,
                                         ProgressSink& progress, RunWarnings& notes, RunWarnings& warnings) {
  progress.report(0.0, "drift table made on demand: loading the seakeeping hull");
  const scenario::OnDemandDriftTableInputs inputs =
      scenario::onDemandDriftTableInputs(ship, approachSpeed, waveLength, section.waveProblem, section.table,
                                         "table coupling without a drift table");
  if (inputs.grid.maneuvering())
    warnings.add(std::string("warning: drift table made on demand with the maneuvering slow state: ") +
                 coupling::kManeuveringDriftLoadsWarning);
  const std::filesystem::path directory = scenario::driftTableCacheDirectory(std::nullopt);
  TableRowProgress rows(progress);
  std::size_t total = 0;
  std::size_t missing = 0;
  std::size_t computed = 0;
  coupling::DriftTableFillEvents events;
  events.filling = [&](std::size_t missingRows, std::size_t totalRows) {
    missing = missingRows;
    total = totalRows;
    rows.setMissing(missingRows);
  };
  events.rowsSharingSetUp = [&rows](std::size_t count) { rows.startGroup(count); };
  events.rowStarting = [&rows](const coupling::DriftTableRowRequest& row, std::size_t position,
                               std::size_t size) { rows.startRow(row, position, size); };
  events.rowProgress = [&rows]() -> ProgressSink* { return &rows; };
  events.rowAdded = [&](const coupling::DriftTable&, const coupling::DriftTableRow&) {
    rows.rowDone();
    ++computed;
  };
  try {
    const scenario::CachedDriftTable cached = scenario::cachedDriftTable(
        directory, inputs.hullSpec, inputs.ship.body, inputs.settings, inputs.grid, events);
    std::ostringstream note;
    if (cached.rowsComputed == 0) {
      note << "drift table: cached table reused (" << cached.rows << " rows, " << cached.file.string() << ")";
    } else {
      note << "drift table: made on demand, " << cached.rows << " rows";
      if (cached.rowsReused > 0)
        note << " (" << cached.rowsComputed << " computed in this run, " << cached.rowsReused
             << " from an earlier run)";
      note << ", cached in " << cached.file.string();
    }
    notes.add(note.str());
    return cached.file;
  } catch (const CancelledError&) {
    std::ostringstream note;
    note << "drift table: made on demand, interrupted with " << total - missing + computed << " of " << total
         << " rows cached in " << directory.string() << "; the next run resumes";
    notes.add(note.str());
    throw;
  }
}

/// The direct coupling of a run in waves, as helmwave-cli maneuver --coupling direct builds it (the ship's
/// wave problem, scenario::shipDirectCouplingOptions, warmed up on the approach course with progress and
/// cancel). The warning on the unvalidated forward-speed loads goes to warnings.
std::unique_ptr<coupling::DirectWaveLoads> makeDirectCoupling(const maneuvering::MmgShip& ship,
                                                              double approachSpeed,
                                                              const coupling::EarthWave& wave,
                                                              const scenario::CouplingFields& section,
                                                              ProgressSink& progress, RunWarnings& warnings) {
  progress.report(0.0, "direct coupling: loading the seakeeping hull");
  const scenario::ShipWaveBody body =
      scenario::shipWaveProblemBody(ship, section.waveProblem.panels, "direct coupling");
  const coupling::DirectCouplingOptions options =
      scenario::shipDirectCouplingOptions(section.waveProblem, ship.density, std::nullopt,
                                          coupling::DirectCouplingOptions{}.straightCourseWaveProblem);
  auto direct =
      std::make_unique<coupling::DirectWaveLoads>(body.body, wave, approachSpeed, options, &progress);
  warnings.add(
      "warning: direct coupling: the forward-speed drift loads are not yet validated (docs/drift.md); the "
      "maneuver's loads are the near-field mean over the last encounter period");
  return direct;
}

}  // namespace

std::optional<scenario::DriftTableCacheStatus> onDemandTableCacheStatus(const GuiScenario& scenario,
                                                                        const maneuvering::MmgShip& ship) {
  if (scenario.calmWater || scenario.waveAmplitude <= 0.0 || scenario.waveCoupling != WaveCoupling::Table ||
      !scenario.driftTable.empty() || calmWaterReason(scenario, ship))
    return std::nullopt;
  const scenario::CouplingFields section = couplingFields(scenario);
  const scenario::OnDemandDriftTableInputs inputs = scenario::onDemandDriftTableInputs(
      ship, scenario.approachSpeed.value_or(ship.approachSpeed), waveLength(scenario, ship.lpp),
      section.waveProblem, section.table, "table coupling without a drift table");
  return scenario::driftTableCacheStatus(scenario::driftTableCacheDirectory(std::nullopt), inputs.hullSpec,
                                         inputs.ship.body, inputs.settings, inputs.grid);
}

std::shared_ptr<const SimulationJob> makeManeuverJob(const GuiScenario& scenario) {
  auto job = std::make_shared<SimulationJob>();
  job->title = QStringLiteral("%1 %2 of %3")
                   .arg(scenario.zigzag ? QStringLiteral("%1/%2 zig-zag")
                                              .arg(scenario.zigzagRudderDeg)
                                              .arg(scenario.zigzagHeadingDeg)
                                        : QStringLiteral("%1 deg turning").arg(scenario.rudderAngleDeg))
                   .arg(scenario.starboard ? QStringLiteral("to starboard") : QStringLiteral("to port"))
                   .arg(QString::fromStdString(scenario.ship));
  job->warnings = std::make_shared<RunWarnings>();
  job->notes = std::make_shared<RunWarnings>();
  const GuiScenario snapshot = scenario;  // the worker computes from this copy only
  job->compute = [snapshot, warnings = job->warnings, notes = job->notes](
                     ProgressSink& progress, const PartialResultCallback& partial) {
    progress.report(0.0, "reading ship data");
    const maneuvering::MmgShip ship = maneuvering::loadShip(snapshot.ship);
    maneuvering::ManeuverSettings settings = makeManeuverSettings(snapshot, ship);
    // In waves: the CLI's wave and table-coupled or direct loads (alive until simulateManeuver returns).
    std::optional<scenario::WaveLoadModel> waves;
    std::optional<coupling::EarthWave> directWave;
    std::unique_ptr<coupling::DirectWaveLoads> direct;
    if (!snapshot.calmWater && !calmWaterReason(snapshot, ship)) {
      const scenario::WaveFields wave = waveFields(snapshot);
      scenario::CouplingFields section = couplingFields(snapshot);
      // The wave's checks before a table is made; zero amplitude is exactly the calm-water maneuver.
      const std::optional<coupling::EarthWave> earthWave = scenario::makeScenarioWave(wave, ship);
      const bool onDemand = section.mode.value_or("table") == "table" && !section.driftTable;
      if (earthWave && earthWave->amplitude > 0.0 && section.mode == "direct") {
        direct = makeDirectCoupling(ship, settings.approachSpeed, *earthWave, section, progress, *warnings);
        directWave = earthWave;
        settings.externalLoads = coupling::externalLoadFunction(*direct);
      } else if (earthWave && earthWave->amplitude > 0.0) {
        if (onDemand)
          section.driftTable = onDemandDriftTable(ship, settings.approachSpeed, earthWave->waveLength,
                                                  section, progress, *notes, *warnings);
        progress.report(0.0, "reading the drift table");
        waves = scenario::makeWaveLoadModel(wave, section, ship,
                                            [warnings](const std::string& text) { warnings->add(text); });
        if (waves)
          waves->attachTo(settings);
      }
    }
    const maneuvering::MmgModel model(ship);

    maneuvering::ManeuverResult header;
    header.shipName = ship.name;
    header.lpp = ship.lpp;
    header.beam = ship.beam;
    header.approachSpeed = settings.approachSpeed;
    header.maneuverKind = snapshot.zigzag ? "zigzag" : "turning";
    // One preview point per 2 % of L/U0 keeps the copies the worker makes small.
    const double spacing = 0.02 * ship.lpp / std::max(settings.approachSpeed, 1e-6);
    PreviewRecorder recorder(header, spacing, partial, direct.get(), directWave);
    // The direct coupling's wave problem advances with every accepted sample, before the preview sees it.
    const maneuvering::AcceptedStepFunction advanceWaveProblem =
        direct ? coupling::acceptedStepFunction(*direct) : maneuvering::AcceptedStepFunction{};
    settings.onAcceptedStep = [&recorder, &advanceWaveProblem](const maneuvering::BodyFrameState& state) {
      if (advanceWaveProblem)
        advanceWaveProblem(state);
      recorder.record(state);
    };
    RunResult result = maneuvering::simulateManeuver(model, settings, &progress);
    if (waves)
      coupling::fillWaveColumns(waves->wave, result.series);
    if (direct) {
      coupling::fillWaveColumns(*directWave, result.series);
      std::ostringstream note;
      note << "direct coupling: " << direct->hullPanels() << " hull + " << direct->freeSurfacePanels()
           << " free-surface panels, " << direct->steps() << " seakeeping steps of " << direct->timeStep()
           << " s (" << 1e3 * direct->secondsPerStep() << " ms a step), " << direct->records().size()
           << " load refits";
      notes->add(note.str());
      result.disturbance = recorder.disturbance();
    }
    return result;
  };
  return job;
}

}  // namespace helmwave::gui
