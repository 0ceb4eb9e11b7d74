// Qt Test of the main window in waves under a (virtual) X display: the example scenario
// resources/scenarios/s175_turning_35_waves_head.json (S-175, 35 deg starboard turning, head seas at the
// start, lambda/L 1, zeta_a 1.75 m, table coupling) runs in the real GUI with the mean wave loads, the
// incident wave surface changes between two replay instants, and a screenshot of the ship in its wave field
// is written (<build>/screenshots/, or $HELMWAVE_SCREENSHOT_DIR: scripts/screenshots-gui sets it to
// screenshots/). Run through run_with_display.sh (xvfb-run); without a display it reports SKIPPED (exit 77).

#include <QVTKOpenGLNativeWidget.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <QApplication>
#include <QDir>
#include <QImage>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/common/conventions.hpp"
#include "ui/qt/main_window.hpp"
#include "ui/qt/panels.hpp"
#include "ui/qt/run_builder.hpp"
#include "ui/qt/scene_view.hpp"

using namespace helmwave::gui;

namespace {

const QString kScenario = QStringLiteral(HELMWAVE_RESOURCE_DIR "/scenarios/s175_turning_35_waves_head.json");
constexpr double kAmplitude = 1.75;  // zeta_a of the scenario [m]

bool anyMessageContains(const MainWindow& window, const QString& text) {
  const QStringList all = window.messages();
  return std::any_of(all.begin(), all.end(),
                     [&text](const QString& message) { return message.contains(text); });
}

/// The z of every point of the drawn water surface [m].
std::vector<double> surfaceElevations(const SceneView& view) {
  std::vector<double> z;
  vtkPoints* points = view.waterSurface()->GetPoints();
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
    z.push_back(points->GetPoint(i)[2]);
  return z;
}

/// The drawn surface's elevations less the incident wave of scenario at time t [s] (zero where only the
/// incident wave is drawn).
std::vector<double> drawnLessIncident(const SceneView& view, const GuiScenario& scenario, double lpp,
                                      double t) {
  const double k = 2.0 * helmwave::kPi / waveLength(scenario, lpp);
  const double omega = std::sqrt(helmwave::kGravity * k);
  const double chi0 = helmwave::degreesToRadians(scenario.waveDirectionDeg);
  std::vector<double> difference;
  vtkPoints* points = view.waterSurface()->GetPoints();
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i) {
    const double* p = points->GetPoint(i);
    const double incident =
        scenario.waveAmplitude * std::cos(omega * t - k * (p[0] * std::cos(chi0) + p[1] * std::sin(chi0)));
    difference.push_back(p[2] - incident);
  }
  return difference;
}

double largestMagnitude(const std::vector<double>& values) {
  double largest = 0.0;
  for (const double value : values)
    largest = std::max(largest, std::abs(value));
  return largest;
}

/// The sample whose time is closest to t [s].
int sampleAt(const helmwave::maneuvering::ManeuverTimeSeries& series, double t) {
  const auto nearest = std::min_element(series.time.begin(), series.time.end(), [t](double a, double b) {
    return std::abs(a - t) < std::abs(b - t);
  });
  return static_cast<int>(nearest - series.time.begin());
}

QString screenshotDirectory() {
  const QString overridden = qEnvironmentVariable("HELMWAVE_SCREENSHOT_DIR");
  return overridden.isEmpty() ? QStringLiteral(HELMWAVE_BINARY_DIR "/screenshots") : overridden;
}

}  // namespace

class WavesWindowTest : public QObject {
  Q_OBJECT
 private:
  std::unique_ptr<MainWindow> window_;

  void waitForHull() {
    QSignalSpy loaded(window_.get(), &MainWindow::hullLoaded);
    if (window_->isLoadingHull())
      QVERIFY(loaded.wait(60000));
  }

 private slots:
  void initTestCase() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1440, 900);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    waitForHull();
  }

  void cleanupTestCase() { window_.reset(); }

  // Without a drift table file the Waves dock says what the cache holds of the table the next run would make
  // (read off the GUI thread): an empty scratch cache gives "Not cached yet" with the default grid's 28 rows;
  // direct coupling says it computes the loads itself.
  void wavesDockTellsWhetherTheTableIsCached() {
    QTemporaryDir cache;
    QVERIFY(cache.isValid());
    qputenv("HELMWAVE_CACHE_DIR", cache.path().toLocal8Bit());
    QVERIFY(window_->openScenario(kScenario));
    GuiScenario scenario = window_->currentScenario();
    scenario.driftTable.clear();
    window_->setScenario(scenario);
    QTRY_VERIFY_WITH_TIMEOUT(window_->wavesPanel()->couplingStatus().contains(
                                 QStringLiteral("Not cached yet:</b> the next run computes its 28 rows")),
                             20000);
    scenario.waveCoupling = WaveCoupling::Direct;
    window_->setScenario(scenario);
    QVERIFY2(window_->wavesPanel()->couplingStatus().contains(QStringLiteral("coupled (direct)")),
             qPrintable(window_->wavesPanel()->couplingStatus()));
    qunsetenv("HELMWAVE_CACHE_DIR");
  }

  // Acceptance (issue 14): the table-coupled S-175 turning in waves runs in the real GUI, the wave field
  // changes between two replay instants, and a screenshot of the ship in its wave field is saved.
  void s175TurningInHeadWaves() {
    QVERIFY(window_->openScenario(kScenario));
    waitForHull();
    const GuiScenario scenario = window_->currentScenario();
    QVERIFY(!scenario.calmWater);
    QVERIFY(scenario.waveCoupling == WaveCoupling::Table);
    const QString status = window_->wavesPanel()->couplingStatus();
    QVERIFY2(status.contains(QStringLiteral("coupled (table)")), qPrintable(status));

    QSignalSpy ended(window_.get(), &MainWindow::runEnded);
    QVERIFY(window_->startRun());
    QVERIFY(ended.wait(60000));
    QCOMPARE(ended.at(0).at(0).value<RunOutcome>(), RunOutcome::Finished);
    const auto result = window_->result();
    QVERIFY(result);
    const auto& series = result->series;
    QVERIFY(series.size() > 100);
    // The wave loads are in the result the time histories draw: head seas at the start give an added
    // resistance, the turn brings side forces and yaw moments.
    QVERIFY(series.waveSurgeForce.size() == series.size() && series.waveSurgeForce.front() < 0.0);
    QVERIFY(std::any_of(series.waveYawMoment.begin(), series.waveYawMoment.end(),
                        [](double n) { return std::abs(n) > 1e5; }));
    QCOMPARE(series.relativeWaveHeading.size(), series.size());
    QVERIFY(anyMessageContains(*window_, QStringLiteral("Run in waves: table coupling")));
    QVERIFY(!anyMessageContains(*window_, QStringLiteral("calm-water MMG maneuver")));
    QVERIFY(!anyMessageContains(*window_, QStringLiteral("Waves not coupled")));

    // Two replay instants half a wave period apart (T = 10.59 s at lambda = 175 m) in the turn: the drawn
    // surface is the incident wave at each instant, so its elevations change sign point by point.
    const double period = 2.0 * helmwave::kPi / std::sqrt(helmwave::kGravity * 2.0 * helmwave::kPi / 175.0);
    const int first = sampleAt(series, 300.0);
    const int second = sampleAt(series, series.time[static_cast<std::size_t>(first)] + 0.5 * period);
    const double elapsed =
        series.time[static_cast<std::size_t>(second)] - series.time[static_cast<std::size_t>(first)];
    QVERIFY2(std::abs(elapsed - 0.5 * period) < 0.05 * period, qPrintable(QString::number(elapsed)));
    window_->setTimelineIndex(first);
    const std::vector<double> before = surfaceElevations(*window_->sceneView());
    window_->setTimelineIndex(second);
    const std::vector<double> after = surfaceElevations(*window_->sceneView());
    QVERIFY(before.size() > 1000);
    QCOMPARE(after.size(), before.size());
    double largest = 0.0, change = 0.0, sum = 0.0;
    for (std::size_t i = 0; i < before.size(); ++i) {
      largest = std::max(largest, std::abs(before[i]));
      change = std::max(change, std::abs(after[i] - before[i]));
      sum += before[i] + after[i];  // zeta(t + T/2) ~ -zeta(t) for a regular wave
    }
    QVERIFY2(largest > 0.9 * kAmplitude && largest <= kAmplitude + 1e-9,
             qPrintable(QString::number(largest)));
    QVERIFY2(change > 1.5 * kAmplitude, qPrintable(QString::number(change)));
    const double meanOfSum = sum / static_cast<double>(before.size());
    QVERIFY2(std::abs(meanOfSum) < 0.2 * kAmplitude, qPrintable(QString::number(meanOfSum)));

    // The ship in its wave field, camera on the ship, mid-turn.
    window_->setTimelineIndex(sampleAt(series, 300.0));
    window_->sceneView()->viewShip(true);
    QVERIFY(window_->sceneView()->followsShip());
    QTest::qWait(300);
    const QString directory = screenshotDirectory();
    QVERIFY(QDir().mkpath(directory));
    const QString png = QDir(directory).filePath(QStringLiteral("gui-s175-turning-waves-head.png"));
    QVERIFY(window_->exportScreenshot(png, false));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.width(), window_->width());
    std::printf("wrote %s\n", qPrintable(png));
  }

  // Issue 14, item 6: with Direct coupling (coarse wave problem, 30 s of maneuver) the run records the wave
  // problem's disturbance and the 3D view draws incident wave plus disturbance, live during the run and in
  // replay: the drawn surface less the incident wave is non-zero at the last sample of a partial result and
  // at two replay instants, and differs between them. Fails when the disturbance is not added (checked).
  void directCouplingDrawsTheDisturbance() {
    QVERIFY(window_->openScenario(kScenario));
    waitForHull();
    GuiScenario scenario = window_->currentScenario();
    scenario.waveCoupling = WaveCoupling::Direct;
    scenario.duration = 30.0;
    scenario.waveProblem.panels = 300;
    scenario.waveProblem.fsPanelsPerWavelength = 6.0;
    scenario.waveProblem.fsDomain = 1.5;
    scenario.waveProblem.fsBeach = 0.75;
    window_->setScenario(scenario);
    waitForHull();
    scenario = window_->currentScenario();
    QVERIFY(scenario.waveCoupling == WaveCoupling::Direct);
    QCOMPARE(scenario.waveProblem.panels.value_or(0), 300);

    QSignalSpy ended(window_.get(), &MainWindow::runEnded);
    QVERIFY(window_->startRun());
    // Live: a partial result with snapshots is drawn with its disturbance at its last sample.
    QTRY_VERIFY_WITH_TIMEOUT(
        ended.count() > 0 || (window_->result() && window_->result()->series.size() > 5 &&
                              !window_->result()->disturbance.empty()),
        120000);
    if (ended.count() == 0 && window_->isRunning()) {
      const auto partial = window_->result();
      const double live = largestMagnitude(
          drawnLessIncident(*window_->sceneView(), scenario, partial->lpp, partial->series.time.back()));
      QVERIFY2(live > 0.02 * kAmplitude, qPrintable(QString::number(live)));
    } else {
      std::printf("live check skipped: the run ended before a partial result was seen\n");
    }
    QVERIFY(ended.count() > 0 || ended.wait(120000));
    QCOMPARE(ended.at(0).at(0).value<RunOutcome>(), RunOutcome::Finished);
    const auto result = window_->result();
    QVERIFY(result);
    QVERIFY(!result->disturbance.empty());
    QVERIFY(result->disturbance.snapshots.size() > 20);
    QVERIFY(anyMessageContains(*window_, QStringLiteral("direct coupling: 342 hull + ")));

    // Replay at two instants 8 s apart (about three quarters of an encounter period in head seas).
    const auto& series = result->series;
    const int first = sampleAt(series, 12.0);
    const int second = sampleAt(series, 20.0);
    window_->setTimelineIndex(first);
    const std::vector<double> before = drawnLessIncident(*window_->sceneView(), scenario, result->lpp,
                                                         series.time[static_cast<std::size_t>(first)]);
    window_->setTimelineIndex(second);
    const std::vector<double> after = drawnLessIncident(*window_->sceneView(), scenario, result->lpp,
                                                        series.time[static_cast<std::size_t>(second)]);
    QVERIFY(before.size() > 1000);
    QCOMPARE(after.size(), before.size());
    std::vector<double> change(before.size());
    for (std::size_t i = 0; i < before.size(); ++i)
      change[i] = after[i] - before[i];
    const double a = largestMagnitude(before), b = largestMagnitude(after), c = largestMagnitude(change);
    std::printf("largest disturbance drawn: %.3f m at t = %.1f s, %.3f m at t = %.1f s, change %.3f m\n", a,
                series.time[static_cast<std::size_t>(first)], b,
                series.time[static_cast<std::size_t>(second)], c);
    QVERIFY2(a > 0.05 * kAmplitude && b > 0.05 * kAmplitude,
             qPrintable(QStringLiteral("%1 %2").arg(a).arg(b)));
    QVERIFY2(c > 0.05 * kAmplitude, qPrintable(QString::number(c)));
    // A disturbance, not a different wave: bounded by a few amplitudes.
    QVERIFY2(a < 5.0 * kAmplitude && b < 5.0 * kAmplitude, qPrintable(QStringLiteral("%1 %2").arg(a).arg(b)));

    window_->setTimelineIndex(sampleAt(series, 20.0));
    window_->sceneView()->viewShip(true);
    QTest::qWait(300);
    const QString directory = screenshotDirectory();
    QVERIFY(QDir().mkpath(directory));
    const QString png = QDir(directory).filePath(QStringLiteral("gui-s175-direct-coupling-wavefield.png"));
    QVERIFY(window_->exportScreenshot(png, false));
    std::printf("wrote %s\n", qPrintable(png));
  }
};

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariable("QT_QPA_PLATFORM") != QLatin1String("offscreen")) {
    std::fprintf(stderr, "skipped: no display (run through tests/ui/run_with_display.sh)\n");
    return 77;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  // The test's own settings, never the user's.
  QTemporaryDir settingsDir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settingsDir.path());
  QApplication::setOrganizationName(QStringLiteral("HelmwaveTest"));
  WavesWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "test_waves_window.moc"
