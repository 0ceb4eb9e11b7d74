// The GUI's run set-up without a display: a run in waves goes through the CLI's wave-load code path
// (scenario::makeWaveLoadModel) and carries the wave loads in its series; a ship without a hull mesh or a
// set-up without a drift table runs in calm water with the reason; scenario files keep the waves and
// coupling sections through a save and load.

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/common/errors.hpp"
#include "core/common/progress.hpp"
#include "core/coupling/earth_wave.hpp"
#include "core/maneuvering/maneuver.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/wave_loads.hpp"
#include "ui/qt/run_builder.hpp"
#include "ui/qt/scenario_file.hpp"
#include "ui/render/disturbance_history.hpp"

using namespace helmwave;
using namespace helmwave::gui;

namespace {

const QString kWaveScenario =
    QStringLiteral(HELMWAVE_RESOURCE_DIR "/scenarios/s175_turning_35_waves_head.json");

maneuvering::ManeuverResult runJob(const GuiScenario& scenario,
                                   std::vector<std::string>* warnings = nullptr) {
  const auto job = makeManeuverJob(scenario);
  NullProgress progress;
  maneuvering::ManeuverResult result = job->compute(progress, {});
  if (warnings && job->warnings)
    *warnings = job->warnings->take();
  return result;
}

/// Records the reports; cancels once a stage names `cancelAt`.
struct RecordingProgress final : ProgressSink {
  std::vector<std::pair<double, std::string>> reports;
  std::string cancelAt;
  bool cancel = false;
  void report(double fraction, const std::string& stage) override {
    reports.emplace_back(fraction, stage);
    if (!cancelAt.empty() && stage.find(cancelAt) != std::string::npos)
      cancel = true;
  }
  bool cancelRequested() const override { return cancel; }
  bool anyStage(const std::string& text) const {
    return std::any_of(reports.begin(), reports.end(),
                       [&text](const auto& entry) { return entry.second.find(text) != std::string::npos; });
  }
};

/// Runs the job with a progress sink that cancels once a stage names cancelAt; true when it stopped with
/// CancelledError. The reports go to progress.
bool stopsWhenCancelled(const SimulationJob& job, RecordingProgress& progress, const std::string& cancelAt) {
  progress.cancelAt = cancelAt;
  try {
    job.compute(progress, {});
  } catch (const CancelledError&) {
    return true;
  }
  return false;
}

bool anyNonZero(const std::vector<double>& values) {
  return std::any_of(values.begin(), values.end(), [](double value) { return value != 0.0; });
}

}  // namespace

class RunBuilderTest : public QObject {
  Q_OBJECT
 private slots:
  // The example scenario in the GUI: table-coupled, wave loads in the series, the same loads as the CLI's
  // code path at every sample.
  void waveRunIsTableCoupled() {
    GuiScenario scenario = readScenarioFile(kWaveScenario);
    QVERIFY(!scenario.calmWater);
    QCOMPARE(scenario.waveAmplitude, 1.75);
    QVERIFY(scenario.waveLengthInput == WaveLengthInput::LambdaOverL);
    QCOMPARE(scenario.waveLengthValue, 1.0);
    QCOMPARE(scenario.waveDirectionDeg, 180.0);
    QVERIFY(scenario.waveCoupling == WaveCoupling::Table);
    QVERIFY2(QFile::exists(QString::fromStdString(scenario.driftTable)), scenario.driftTable.c_str());
    const maneuvering::MmgShip ship = maneuvering::loadShip(scenario.ship);
    QVERIFY(!calmWaterReason(scenario, ship).has_value());

    std::vector<std::string> warnings;
    scenario.duration = 300.0;
    const maneuvering::ManeuverResult result = runJob(scenario, &warnings);
    const auto& s = result.series;
    QVERIFY(s.size() > 100);
    QVERIFY(anyNonZero(s.waveSurgeForce));
    QVERIFY(anyNonZero(s.waveSwayForce));
    QVERIFY(anyNonZero(s.waveYawMoment));
    QCOMPARE(s.relativeWaveHeading.size(), s.size());
    QCOMPARE(s.encounterFrequency.size(), s.size());
    // Head seas at the start: chi = 180 deg and an added resistance (X_W < 0).
    QVERIFY(std::abs(s.relativeWaveHeading.front() - M_PI) < 1e-9);
    QVERIFY(s.waveSurgeForce.front() < 0.0);
    // The recorded loads are the CLI's load model evaluated at the recorded states.
    const auto model = scenario::makeWaveLoadModel(waveFields(scenario), couplingFields(scenario), ship, {});
    QVERIFY(model.has_value());
    for (std::size_t i = 0; i < s.size(); i += 97) {
      maneuvering::BodyFrameState state;
      state.time = s.time[i];
      state.psi = s.psi[i];
      state.u = s.u[i];
      state.v = s.v[i];
      state.r = s.r[i];
      const auto loads = (*model->loads)(state);
      QVERIFY(std::abs(loads.X - s.waveSurgeForce[i]) <= 1e-6 * std::abs(loads.X) + 1e-6);
      QVERIFY(std::abs(loads.N - s.waveYawMoment[i]) <= 1e-6 * std::abs(loads.N) + 1e-6);
    }
    const bool unsettledWarned = std::any_of(warnings.begin(), warnings.end(), [](const std::string& text) {
      return text.find("did not settle") != std::string::npos;
    });
    QVERIFY(unsettledWarned);
  }

  // Calm-water fallbacks say why; calm water chosen says nothing.
  void calmWaterFallbacksNameTheReason() {
    GuiScenario scenario = readScenarioFile(kWaveScenario);
    scenario.duration = 200.0;
    const maneuvering::MmgShip s175 = maneuvering::loadShip("s175");
    // Without a drift table the table is made on demand (onDemandTableIsMadeCancelledResumedAndReused).
    GuiScenario noTable = scenario;
    noTable.driftTable.clear();
    QVERIFY(!calmWaterReason(noTable, s175).has_value());

    GuiScenario kvlcc2 = scenario;
    kvlcc2.ship = "kvlcc2_l7";
    const maneuvering::MmgShip model = maneuvering::loadShip("kvlcc2_l7");
    const auto noHull = calmWaterReason(kvlcc2, model);
    QVERIFY(noHull.has_value());
    QVERIFY2(noHull->find("no hull mesh") != std::string::npos, noHull->c_str());
    QVERIFY(!anyNonZero(runJob(kvlcc2).series.waveSurgeForce));

    GuiScenario calm = scenario;
    calm.calmWater = true;
    QVERIFY(!calmWaterReason(calm, s175).has_value());
  }

  // Save and load through the core reader: waves, coupling mode and drift table survive; the table path is
  // written relative to the scenario's folder and resolves to the same file.
  void scenarioFileKeepsWavesAndCoupling() {
    QTemporaryDir directory;
    QVERIFY(directory.isValid());
    GuiScenario scenario = readScenarioFile(kWaveScenario);
    scenario.waveAmplitude = 1.25;
    scenario.waveDirectionDeg = 90.0;
    scenario.waveLengthInput = WaveLengthInput::Period;
    scenario.waveLengthValue = 9.0;
    const QString path = directory.filePath(QStringLiteral("sub/saved.json"));
    QVERIFY(QDir().mkpath(directory.filePath(QStringLiteral("sub"))));
    writeScenarioFile(scenario, path, 175.0, 6.2);

    std::ifstream in(path.toStdString());
    const nlohmann::json document = nlohmann::json::parse(in);
    QCOMPARE(QString::fromStdString(document.at("coupling").at("mode").get<std::string>()),
             QStringLiteral("table"));
    const std::string written = document.at("coupling").at("drift_table").get<std::string>();
    QVERIFY2(!written.empty() && written.front() != '/', written.c_str());  // relative to the file

    const GuiScenario reread = readScenarioFile(path);
    QVERIFY(!reread.calmWater);
    QCOMPARE(reread.waveAmplitude, 1.25);
    QCOMPARE(reread.waveDirectionDeg, 90.0);
    QVERIFY(reread.waveLengthInput == WaveLengthInput::Period);
    QCOMPARE(reread.waveLengthValue, 9.0);
    QVERIFY(reread.waveCoupling == WaveCoupling::Table);
    QCOMPARE(QFileInfo(QString::fromStdString(reread.driftTable)).canonicalFilePath(),
             QFileInfo(QString::fromStdString(scenario.driftTable)).canonicalFilePath());
    // The CLI's reader sees a run in waves with that table.
    const scenario::Scenario core = scenario::loadScenario(path.toStdString());
    QVERIFY(scenario::isWaveRun(scenario::readWaveFields(core)));

    GuiScenario calm = scenario;
    calm.calmWater = true;
    writeScenarioFile(calm, path, 175.0, 6.2);
    QVERIFY(readScenarioFile(path).calmWater);

    // Without a table file: the wave problem and grid of the table made on demand survive too.
    GuiScenario onDemand = scenario;
    onDemand.driftTable.clear();
    onDemand.waveProblem.panels = 300;
    onDemand.waveProblem.fsDomain = 1.5;
    onDemand.onDemandTable.headingsDeg = std::vector<double>{0, 90, 180};
    onDemand.onDemandTable.slowState = "maneuvering";
    writeScenarioFile(onDemand, path, 175.0, 6.2);
    const GuiScenario back = readScenarioFile(path);
    QVERIFY(back.driftTable.empty());
    QCOMPARE(back.waveProblem.panels, std::optional<int>(300));
    QCOMPARE(back.waveProblem.fsDomain, std::optional<double>(1.5));
    QVERIFY(!back.waveProblem.fsBeach);
    QVERIFY(back.onDemandTable.headingsDeg == onDemand.onDemandTable.headingsDeg);
    QCOMPARE(back.onDemandTable.slowState, std::optional<std::string>("maneuvering"));
    const scenario::CouplingFields fields =
        scenario::readCouplingFields(scenario::loadScenario(path.toStdString()));
    QCOMPARE(fields.waveProblem.panels, std::optional<int>(300));
    // With a table file they do not apply and are not written (the reader would refuse them).
    GuiScenario withTable = onDemand;
    withTable.driftTable = scenario.driftTable;
    writeScenarioFile(withTable, path, 175.0, 6.2);
    QVERIFY(readScenarioFile(path).waveProblem.empty());
  }

  // A scenario in waves without a drift table: the job makes the table on demand (tiny grid, coarse wave
  // problem, cache in a scratch HELMWAVE_CACHE_DIR) with progress per row; a cancel during the second row
  // leaves the first cached; the next run computes only the missing row and runs the maneuver with the loads;
  // a third run reuses the cached table without computing a row, with the same loads.
  void onDemandTableIsMadeCancelledResumedAndReused() {
    QTemporaryDir cache;
    QVERIFY(cache.isValid());
    qputenv("HELMWAVE_CACHE_DIR", cache.path().toLocal8Bit());
    GuiScenario scenario = readScenarioFile(kWaveScenario);
    scenario.driftTable.clear();
    scenario.duration = 60.0;
    scenario.waveProblem.panels = 300;
    scenario.waveProblem.fsPanelsPerWavelength = 6.0;
    scenario.waveProblem.fsDomain = 1.5;
    scenario.waveProblem.fsBeach = 0.75;
    scenario.onDemandTable.speedsMS = std::vector<double>{6.2};
    scenario.onDemandTable.headingsDeg = std::vector<double>{0, 180};

    const auto notesOf = [](const SimulationJob& job) {
      std::string text;
      for (const std::string& note : job.notes->take())
        text += note + "\n";
      return text;
    };

    // The Waves dock's cache status (onDemandTableCacheStatus) follows the cache: none, one row, both rows.
    const maneuvering::MmgShip ship = maneuvering::loadShip(scenario.ship);
    const auto cachedRows = [&]() { return onDemandTableCacheStatus(scenario, ship).value().rowsCached; };
    QCOMPARE(onDemandTableCacheStatus(scenario, ship)->rows, std::size_t{2});
    QCOMPARE(cachedRows(), std::size_t{0});
    GuiScenario withTable = scenario;
    withTable.driftTable = "table.csv";
    QVERIFY(!onDemandTableCacheStatus(withTable, ship).has_value());
    GuiScenario direct = scenario;
    direct.waveCoupling = WaveCoupling::Direct;
    QVERIFY(!onDemandTableCacheStatus(direct, ship).has_value());

    const auto interrupted = makeManeuverJob(scenario);
    RecordingProgress first;
    QVERIFY(stopsWhenCancelled(*interrupted, first, "row 2/2"));
    QVERIFY(first.anyStage("drift table made on demand, row 1/2 (U 6.2 m/s, heading 0 deg)"));
    const std::string interruptedNotes = notesOf(*interrupted);
    QVERIFY2(interruptedNotes.find("interrupted with 1 of 2 rows") != std::string::npos,
             interruptedNotes.c_str());
    QCOMPARE(cachedRows(), std::size_t{1});
    // The table phase's fraction is monotonic (the worker extrapolates the time left from it).
    for (std::size_t i = 1; i < first.reports.size(); ++i)
      QVERIFY(first.reports[i].first >= first.reports[i - 1].first);

    const auto resumed = makeManeuverJob(scenario);
    RecordingProgress second;
    const maneuvering::ManeuverResult a = resumed->compute(second, {});
    const std::string resumedNotes = notesOf(*resumed);
    QVERIFY2(
        resumedNotes.find("drift table: made on demand, 2 rows (1 computed in this run, 1 from an "
                          "earlier run), cached in " +
                          cache.path().toStdString() + "/drift-tables/drift-table-") != std::string::npos,
        resumedNotes.c_str());
    QVERIFY(!second.anyStage("row 1/2"));
    QCOMPARE(cachedRows(), std::size_t{2});
    QVERIFY(second.anyStage("row 2/2"));
    QVERIFY(anyNonZero(a.series.waveSurgeForce));
    QVERIFY(a.series.waveSurgeForce.front() < 0.0);  // head seas at the start: added resistance

    const auto reused = makeManeuverJob(scenario);
    RecordingProgress third;
    const maneuvering::ManeuverResult b = reused->compute(third, {});
    const std::string reusedNotes = notesOf(*reused);
    QVERIFY2(reusedNotes.find("drift table: cached table reused (2 rows, ") != std::string::npos,
             reusedNotes.c_str());
    QVERIFY(!third.anyStage("row "));
    QVERIFY(a.series.waveSurgeForce == b.series.waveSurgeForce);
    QVERIFY(a.series.x == b.series.x);
    qunsetenv("HELMWAVE_CACHE_DIR");
  }

  // Direct coupling in the GUI (coarse wave problem): the job builds the ship's wave problem as helmwave-cli
  // maneuver --coupling direct does, warms it up with progress, advances it with the maneuver and records the
  // loads (head seas at the start: added resistance), with a note naming the wave problem; a drift table in
  // the scenario is not used; a cancel during the warm-up stops the run.
  void directCouplingRunsInTheGui() {
    GuiScenario scenario = readScenarioFile(kWaveScenario);
    scenario.waveCoupling = WaveCoupling::Direct;  // the scenario's drift table stays set and is not read
    scenario.duration = 40.0;
    scenario.waveProblem.panels = 300;
    scenario.waveProblem.fsPanelsPerWavelength = 6.0;
    scenario.waveProblem.fsDomain = 1.5;
    scenario.waveProblem.fsBeach = 0.75;
    const maneuvering::MmgShip ship = maneuvering::loadShip(scenario.ship);
    QVERIFY(!calmWaterReason(scenario, ship).has_value());
    QVERIFY(!couplingFields(scenario).driftTable.has_value());

    const auto job = makeManeuverJob(scenario);
    RecordingProgress progress;
    // The live preview carries the disturbance snapshots so far.
    std::size_t partials = 0, partialsWithSnapshots = 0, lastPartialSnapshots = 0;
    bool snapshotsGrow = true, snapshotAtTheLastSample = true;
    const PartialResultCallback partial = [&](const RunResult& soFar) {
      ++partials;
      if (!soFar.disturbance.empty()) {
        ++partialsWithSnapshots;
        snapshotsGrow = snapshotsGrow && soFar.disturbance.snapshots.size() >= lastPartialSnapshots;
        lastPartialSnapshots = soFar.disturbance.snapshots.size();
        snapshotAtTheLastSample =
            snapshotAtTheLastSample && soFar.disturbance.snapshots.back()->time == soFar.series.time.back();
      }
    };
    const RunResult result = job->compute(progress, partial);
    const auto& s = result.series;
    QVERIFY(s.size() > 10);
    QVERIFY(partials > 10);
    QCOMPARE(partialsWithSnapshots, partials);
    QVERIFY(snapshotsGrow);
    QVERIFY(snapshotAtTheLastSample);

    // The wave problem's disturbance was captured at the preview's cadence (one per 0.02 L/U0, here 0.56 s,
    // well under the cap), with the free-surface grid once and the ship's pose at each snapshot.
    const render::DisturbanceHistory& history = result.disturbance;
    QVERIFY(!history.empty());
    QVERIFY(history.grid && history.grid->panelCount() > 100);
    QVERIFY(history.wave.has_value());
    QCOMPARE(history.wave->amplitude, scenario.waveAmplitude);
    const double spacing = 0.02 * ship.lpp / scenario.approachSpeed.value_or(ship.approachSpeed);
    QVERIFY2(
        history.snapshots.size() >= static_cast<std::size_t>(0.8 * scenario.duration.value_or(0.0) / spacing),
        qPrintable(QString::number(history.snapshots.size())));
    QVERIFY(history.snapshots.size() <= render::kMaxDisturbanceSnapshots);
    QCOMPARE(history.snapshots.size(), lastPartialSnapshots);
    double largest = 0.0;
    for (std::size_t i = 0; i < history.snapshots.size(); ++i) {
      const render::DisturbanceSnapshot& snapshot = *history.snapshots[i];
      QCOMPARE(snapshot.elevation.size(), history.grid->panelCount());
      if (i > 0)
        QVERIFY(snapshot.time >= history.snapshots[i - 1]->time + spacing * (1.0 - 1e-9));
      const std::size_t sample = static_cast<std::size_t>(
          std::lower_bound(s.time.begin(), s.time.end(), snapshot.time - 1e-9) - s.time.begin());
      QVERIFY(sample < s.size());
      QVERIFY(std::abs(s.time[sample] - snapshot.time) < 1e-9);
      QVERIFY(std::abs(snapshot.pose.x - s.x[sample]) < 1e-6 &&
              std::abs(snapshot.pose.y - s.y[sample]) < 1e-6);
      largest = std::max(largest, snapshot.elevation.cwiseAbs().maxCoeff());
    }
    QVERIFY2(largest > 0.05 * scenario.waveAmplitude, qPrintable(QString::number(largest)));
    QVERIFY(anyNonZero(s.waveSwayForce) || anyNonZero(s.waveYawMoment));
    QVERIFY(s.waveSurgeForce.front() < 0.0);  // head seas at the start: added resistance
    QCOMPARE(s.encounterFrequency.size(), s.size());
    QVERIFY(progress.anyStage("direct coupling: loading the seakeeping hull"));
    std::string notes;
    for (const std::string& note : job->notes->take())
      notes += note + "\n";
    QVERIFY2(notes.find("direct coupling: 342 hull + ") != std::string::npos, notes.c_str());
    std::string warnings;
    for (const std::string& warning : job->warnings->take())
      warnings += warning + "\n";
    QVERIFY2(warnings.find("direct coupling: the forward-speed drift loads are not yet validated") !=
                 std::string::npos,
             warnings.c_str());

    RecordingProgress cancelling;
    QVERIFY(stopsWhenCancelled(*makeManeuverJob(scenario), cancelling, "direct coupling: loading"));
  }
};

QTEST_GUILESS_MAIN(RunBuilderTest)
#include "test_run_builder.moc"
