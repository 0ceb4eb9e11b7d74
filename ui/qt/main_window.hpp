#pragma once
/// @file main_window.hpp
/// @brief The Helmwave main window: 3D view in the centre, set-up docks (Hull, Ship, Waves, Maneuver,
/// Numerics) on the left, results (time histories, indices, messages) below, a timeline that replays the
/// run. Runs go to a SimulationRunner (worker thread); hull loading to a background future. Every error is
/// shown in the message area and the status bar; nothing is modal in automation mode.

#include <QElapsedTimer>
#include <QMainWindow>
#include <QPointer>
#include <memory>
#include <optional>

#include "core/io/hull_loader.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "ui/qt/gui_scenario.hpp"
#include "ui/qt/simulation_worker.hpp"

class QAction;
class QLabel;
class QListWidget;
class QMenu;
class QProgressBar;
class QPushButton;
class QSlider;
class QTableWidget;
class QTimer;
class QTabWidget;
template <typename T>
class QFutureWatcher;

namespace helmwave::gui {

class HullPanel;
class ManeuverPanel;
class NumericsPanel;
class SceneView;
class ShipPanel;
class TimeHistoryView;
class WavesPanel;

/// A loaded hull with its statistics, produced off the GUI thread.
struct LoadedHullInfo {
  std::shared_ptr<const io::LoadedHull> hull;
  QString meshHtml;
  QString hydrostaticsHtml;
  QString error;  ///< non-empty when loading failed
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Opens a scenario file; false (and a message) when it cannot be read.
  bool openScenario(const QString& path);
  /// Saves the current set-up; false (and a message) on failure.
  bool saveScenario(const QString& path);
  /// Starts a run with the current set-up; false when one is running or the inputs are invalid.
  bool startRun();
  void cancelRun();
  /// Loads the hull of the current set-up in the background.
  void loadHull();
  /// Writes the window (or only the 3D view) as PNG; false (and a message) on failure.
  bool exportScreenshot(const QString& path, bool viewOnly = false);
  /// Writes the time series CSV; false (and a message) on failure.
  bool exportCsv(const QString& path);
  /// Writes the report figures (trajectory.png, timeseries.png) and the scenario into directory with
  /// `helmwave-cli maneuver SCENARIO --figures DIR`, i.e. the headless (OSMesa) renderer of the CLI, which
  /// must not be linked into this process. Asynchronous: figuresExported() reports the outcome. Returns
  /// false (and a message) when it cannot be started.
  bool exportReportFigures(const QString& directory);

  const GuiScenario& scenario() const { return scenario_; }
  GuiScenario currentScenario() const;
  void setScenario(const GuiScenario& scenario);
  SharedManeuverResult result() const { return result_; }
  bool isRunning() const;
  bool isLoadingHull() const;
  /// Messages shown so far (tests check that errors reach the user).
  QStringList messages() const;
  SimulationRunner* runner() const { return runner_; }
  SceneView* sceneView() const { return sceneView_; }
  TimeHistoryView* timeHistoryView() const { return historyView_; }
  QTableWidget* indicesTable() const { return indicesTable_; }
  WavesPanel* wavesPanel() const { return wavesPanel_; }
  /// Sets the timeline to sample index of the current result.
  void setTimelineIndex(int index);

 signals:
  /// A run ended (finished, cancelled or failed) and the window is ready for the next one.
  void runEnded(helmwave::gui::RunOutcome outcome);
  /// Hull loading ended (ok = loaded and shown).
  void hullLoaded(bool ok);
  /// exportReportFigures() ended.
  void figuresExported(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  enum class Severity { Info, Warning, Error };
  void showMessage(Severity severity, const QString& text);
  void createActions();
  void createDocks();
  void createCentral();
  void readSettings();
  void writeSettings();
  void addRecentFile(const QString& path);
  void updateRecentMenu();
  void updateActions();
  void updateShipInfo();
  void updateWaveView();
  /// Tells the Waves dock how the next run uses the wave (coupled through which table, or why not).
  void updateCouplingStatus();
  void showResult(SharedManeuverResult result, bool final);
  void fillIndices(const maneuvering::ManeuverResult& result);
  void onHullLoaded();
  void applyPendingUpdates();
  void importMesh(const QString& path);

  GuiScenario scenario_;
  QString scenarioPath_;
  SharedManeuverResult result_;
  SharedManeuverResult lastGoodResult_;
  std::shared_ptr<const io::LoadedHull> hull_;
  double shipLength_ = 0.0;
  std::optional<maneuvering::MmgShip> ship_;  ///< the ship of scenario_ (empty when it cannot be read)
  std::shared_ptr<RunWarnings> runWarnings_;  ///< warnings of the running job, shown when it ends
  std::shared_ptr<RunWarnings>
      runNotes_;  ///< information lines of the running job (drift table made on demand)

  SimulationRunner* runner_ = nullptr;
  QFutureWatcher<LoadedHullInfo>* hullWatcher_ = nullptr;
  /// The cache status of the drift table made on demand (onDemandTableCacheStatus), read off the GUI thread:
  /// the request's generation and the sentence for the Waves dock.
  QFutureWatcher<std::pair<int, QString>>* cacheWatcher_ = nullptr;
  int cacheGeneration_ = 0;
  QString onDemandStatus_;  ///< the Waves dock's on-demand sentence the cache status is appended to
  bool hullReloadPending_ = false;

  SceneView* sceneView_ = nullptr;
  TimeHistoryView* historyView_ = nullptr;
  QTableWidget* indicesTable_ = nullptr;
  QListWidget* messageList_ = nullptr;
  QTabWidget* resultTabs_ = nullptr;
  QLabel* banner_ = nullptr;
  QSlider* timeline_ = nullptr;
  QLabel* timeLabel_ = nullptr;
  QPushButton* playButton_ = nullptr;
  QTimer* playTimer_ = nullptr;
  QTimer* refreshTimer_ = nullptr;
  bool pendingProgress_ = false;
  double pendingFraction_ = 0.0;
  QString pendingProgressText_;
  SharedManeuverResult pendingPartial_;
  QElapsedTimer sinceSceneRender_;
  QProgressBar* progressBar_ = nullptr;
  QLabel* progressLabel_ = nullptr;
  QLabel* statusHull_ = nullptr;

  HullPanel* hullPanel_ = nullptr;
  ShipPanel* shipPanel_ = nullptr;
  WavesPanel* wavesPanel_ = nullptr;
  ManeuverPanel* maneuverPanel_ = nullptr;
  NumericsPanel* numericsPanel_ = nullptr;

  QAction* runAction_ = nullptr;
  QAction* cancelAction_ = nullptr;
  QAction* exportPngAction_ = nullptr;
  QAction* exportCsvAction_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  QStringList recentFiles_;
};

}  // namespace helmwave::gui
