#include "ui/qt/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QToolBar>
#include <QUrl>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <cmath>
#include <fstream>
#include <iomanip>

#include "core/common/atomic_file.hpp"
#include "core/common/conventions.hpp"
#include "core/common/errors.hpp"
#include "core/hydrostatics/hydrostatics.hpp"
#include "core/maneuvering/ship_parameters.hpp"
#include "ui/qt/panels.hpp"
#include "ui/qt/run_builder.hpp"
#include "ui/qt/scenario_file.hpp"
#include "ui/qt/scene_view.hpp"
#include "ui/qt/time_history_view.hpp"
#include "ui/render/image_io.hpp"

#include <vtkGenericOpenGLRenderWindow.h>

namespace helmwave::gui {

namespace {

constexpr int kMaxRecentFiles = 8;
/// Refresh period of the window while a run streams results [ms].
constexpr int kRunRefreshIntervalMs = 250;
/// Period of 3D view renders while a run streams results [ms].
constexpr int kRunSceneIntervalMs = 500;

QString formatSeconds(double seconds) {
  if (seconds < 0.0)
    return QStringLiteral("--");
  if (seconds < 60.0)
    return QStringLiteral("%1 s").arg(seconds, 0, 'f', seconds < 10.0 ? 1 : 0);
  return QStringLiteral("%1 min %2 s")
      .arg(static_cast<int>(seconds) / 60)
      .arg(static_cast<int>(seconds) % 60);
}

QString row(const QString& name, const QString& value) {
  return QStringLiteral("<tr><td>%1</td><td align='right'>&nbsp;&nbsp;<b>%2</b></td></tr>").arg(name, value);
}

QString num(double value, int decimals) {
  return QString::number(value, 'f', decimals);
}

/// Loads and floats the hull and computes its statistics: runs on a pool thread (no Qt widgets, no VTK).
LoadedHullInfo loadHullInBackground(const GuiScenario& scenario) {
  LoadedHullInfo info;
  try {
    if (scenario.hullSpec.empty())
      throw InputError("no hull given: choose a built-in hull or a mesh file");
    io::HullLoadOptions options;
    options.draft = scenario.draft;
    options.targetPanels = scenario.hullPanels;
    options.scale = scenario.meshScale;
    auto hull = std::make_shared<io::LoadedHull>(io::loadHull(scenario.hullSpec, options));
    const auto& wetted = hull->wetted.mesh;
    const auto bounds = wetted.bounds();
    double smallest = wetted.areas().size() > 0 ? wetted.areas().minCoeff() : 0.0;
    QString mesh =
        QStringLiteral("<b>%1</b><table>").arg(QString::fromStdString(hull->description).toHtmlEscaped());
    mesh += row(QObject::tr("Wetted panels"), QString::number(wetted.panelCount()));
    mesh += row(QObject::tr("Vertices"), QString::number(wetted.vertexCount()));
    if (!hull->closedHull.empty())
      mesh += row(QObject::tr("Closed hull panels"), QString::number(hull->closedHull.panelCount()));
    mesh += row(QObject::tr("Wetted area"), num(wetted.totalArea(), 1) + QStringLiteral(" m²"));
    mesh += row(QObject::tr("Smallest panel"), QString::number(smallest, 'g', 3) + QStringLiteral(" m²"));
    mesh += row(QObject::tr("Waterline length"),
                num(hydrostatics::waterlineLength(hull->wetted.waterlines), 1) + QStringLiteral(" m"));
    mesh += row(QObject::tr("L × B × T"),
                QStringLiteral("%1 × %2 × %3 m")
                    .arg(num(hull->length > 0 ? hull->length : bounds.second.x() - bounds.first.x(), 2),
                         num(hull->beam > 0 ? hull->beam : bounds.second.y() - bounds.first.y(), 2),
                         num(hull->draft > 0 ? hull->draft : -bounds.first.z(), 2)));
    mesh += QStringLiteral("</table>");
    for (const auto& note : hull->notes)
      mesh += QStringLiteral("<br><i>%1</i>").arg(QString::fromStdString(note).toHtmlEscaped());
    info.meshHtml = mesh;
    try {
      hydrostatics::HydrostaticOptions hydroOptions;
      if (hull->draft > 0.0)
        hydroOptions.draft = hull->draft;
      const auto h = hydrostatics::computeHydrostatics(hull->wetted, hydroOptions);
      QString hydro = QStringLiteral("<table>");
      hydro += row(QObject::tr("Volume ∇"), num(h.volume, 1) + QStringLiteral(" m³"));
      hydro += row(QObject::tr("Displacement Δ"), num(h.displacementMass / 1000.0, 1) + QStringLiteral(" t"));
      hydro += row(QObject::tr("KB"), num(h.kb, 3) + QStringLiteral(" m"));
      hydro += row(QObject::tr("LCB (from midship)"), num(h.centerOfBuoyancy.x(), 3) + QStringLiteral(" m"));
      hydro += row(QObject::tr("Waterplane area"), num(h.waterplaneArea, 1) + QStringLiteral(" m²"));
      hydro += row(QObject::tr("LCF (from midship)"), num(h.centerOfFlotation.x(), 3) + QStringLiteral(" m"));
      hydro += row(QObject::tr("BMt"), num(h.bmt, 3) + QStringLiteral(" m"));
      hydro += row(QObject::tr("BMl"), num(h.bml, 1) + QStringLiteral(" m"));
      if (hull->length > 0.0 && hull->beam > 0.0 && hull->draft > 0.0)
        hydro += row(QObject::tr("Block coefficient Cb"),
                     num(h.volume / (hull->length * hull->beam * hull->draft), 4));
      hydro += QStringLiteral("</table><i>ρ = %1 kg/m³, about midship on the waterline</i>")
                   .arg(hydroOptions.density);
      info.hydrostaticsHtml = hydro;
    } catch (const std::exception& error) {
      info.hydrostaticsHtml = QObject::tr("<i>Hydrostatics not available: %1</i>")
                                  .arg(QString::fromStdString(error.what()).toHtmlEscaped());
    }
    info.hull = std::move(hull);
  } catch (const std::exception& error) {
    info.error = QString::fromStdString(error.what());
  }
  return info;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("Helmwave — ship maneuvering in waves"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/helmwave.svg")));
  setAcceptDrops(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  runner_ = new SimulationRunner(this);
  cacheWatcher_ = new QFutureWatcher<std::pair<int, QString>>(this);
  connect(cacheWatcher_, &QFutureWatcher<std::pair<int, QString>>::finished, this, [this] {
    const auto [generation, cacheText] = cacheWatcher_->result();
    if (generation == cacheGeneration_ && !cacheText.isEmpty())
      wavesPanel_->showCouplingStatus(onDemandStatus_ + QStringLiteral(" ") + cacheText);
  });
  hullWatcher_ = new QFutureWatcher<LoadedHullInfo>(this);
  connect(hullWatcher_, &QFutureWatcher<LoadedHullInfo>::finished, this, &MainWindow::onHullLoaded);

  createCentral();
  createDocks();
  createActions();

  progressBar_ = new QProgressBar;
  progressBar_->setRange(0, 1000);
  progressBar_->setMaximumWidth(260);
  progressBar_->setTextVisible(true);
  progressBar_->setFormat(QStringLiteral("%p%"));
  progressBar_->setVisible(false);
  progressLabel_ = new QLabel;
  statusHull_ = new QLabel;
  statusBar()->addPermanentWidget(statusHull_);
  statusBar()->addPermanentWidget(progressLabel_);
  statusBar()->addPermanentWidget(progressBar_);

  connect(runner_, &SimulationRunner::started, this, [this](const QString& title) {
    progressBar_->setValue(0);
    progressBar_->setVisible(true);
    progressLabel_->setText(tr("starting..."));
    refreshTimer_->start();
    showMessage(Severity::Info, tr("Run started: %1").arg(title));
    updateActions();
  });
  // During a run the window refreshes at a fixed rate: progress and partial results are stored as they
  // arrive and applied together by one timer, so that each refresh costs one composed frame (with a
  // QOpenGLWidget in the window every widget repaint is an OpenGL composition of the whole window).
  refreshTimer_ = new QTimer(this);
  refreshTimer_->setInterval(kRunRefreshIntervalMs);
  connect(refreshTimer_, &QTimer::timeout, this, &MainWindow::applyPendingUpdates);
  connect(runner_, &SimulationRunner::progress, this,
          [this](double fraction, const QString& stage, double elapsed, double remaining) {
            pendingProgress_ = true;
            pendingFraction_ = fraction;
            pendingProgressText_ =
                tr("%1 — %2 elapsed, %3 left").arg(stage, formatSeconds(elapsed), formatSeconds(remaining));
          });
  connect(runner_, &SimulationRunner::partialResult, this,
          [this](SharedManeuverResult soFar) { pendingPartial_ = std::move(soFar); });
  connect(runner_, &SimulationRunner::finished, this, [this](SharedManeuverResult result, double elapsed) {
    lastGoodResult_ = result;
    showResult(result, true);
    showMessage(Severity::Info,
                tr("Run finished in %1: %2 samples, %3 s simulated")
                    .arg(formatSeconds(elapsed))
                    .arg(result->series.size())
                    .arg(result->series.time.empty() ? 0.0 : result->series.time.back(), 0, 'f', 1));
  });
  connect(runner_, &SimulationRunner::cancelled, this, [this](double elapsed) {
    showMessage(Severity::Warning,
                tr("Run cancelled after %1; the previous result is kept.").arg(formatSeconds(elapsed)));
    showResult(lastGoodResult_, true);
  });
  connect(runner_, &SimulationRunner::failed, this,
          [this](const QString& message, const QString& kind, double) {
            showMessage(Severity::Error, tr("Run failed (%1 error): %2").arg(kind, message));
            showResult(lastGoodResult_, true);
          });
  connect(runner_, &SimulationRunner::idle, this, [this](RunOutcome outcome) {
    if (runWarnings_) {
      for (const std::string& text : runWarnings_->take())
        showMessage(Severity::Warning, QString::fromStdString(text));
      runWarnings_.reset();
    }
    if (runNotes_) {
      for (const std::string& text : runNotes_->take()) {
        showMessage(Severity::Info, QString::fromStdString(text));
        if (text.rfind("drift table:", 0) == 0)
          wavesPanel_->showCouplingStatus(QString::fromStdString(text).toHtmlEscaped());
      }
      runNotes_.reset();
    }
    refreshTimer_->stop();
    pendingPartial_.reset();
    pendingProgress_ = false;
    progressBar_->setVisible(false);
    progressLabel_->setText(outcome == RunOutcome::Finished ? tr("ready")
                                                            : tr("ready (last run did not finish)"));
    updateActions();
    emit runEnded(outcome);
  });

  readSettings();
  setScenario(scenario_);
  updateActions();
  showMessage(Severity::Info,
              tr("Welcome to Helmwave. Set up the hull, ship and maneuver on the left, then Run (F5)."));
}

MainWindow::~MainWindow() {
  runner_->cancel();
  hullWatcher_->waitForFinished();
  cacheWatcher_->waitForFinished();
}

// ----------------------------------------------------------------------------------------------- layout
void MainWindow::createCentral() {
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  banner_ = new QLabel;
  banner_->setWordWrap(true);
  banner_->setVisible(false);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->setStyleSheet(
      QStringLiteral("QLabel { background: #fbe3e1; color: #7a1410; border-bottom: 1px solid #e0a8a3;"
                     " padding: 6px 10px; }"));
  layout->addWidget(banner_);
  sceneView_ = new SceneView;
  sceneView_->setMinimumSize(480, 320);
  connect(sceneView_, &SceneView::fileDropped, this, &MainWindow::importMesh);
  layout->addWidget(sceneView_, 1);

  auto* timelineBar = new QWidget;
  auto* timelineLayout = new QHBoxLayout(timelineBar);
  timelineLayout->setContentsMargins(8, 4, 8, 4);
  playButton_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Replay"));
  playButton_->setCheckable(true);
  timeline_ = new QSlider(Qt::Horizontal);
  timeline_->setRange(0, 0);
  timeline_->setToolTip(tr("Timeline: drag to replay the run (ship pose on the trajectory)"));
  timeLabel_ = new QLabel(tr("t = -- s"));
  timeLabel_->setMinimumWidth(180);
  timelineLayout->addWidget(playButton_);
  timelineLayout->addWidget(timeline_, 1);
  timelineLayout->addWidget(timeLabel_);
  layout->addWidget(timelineBar);
  setCentralWidget(central);

  playTimer_ = new QTimer(this);
  playTimer_->setInterval(40);
  connect(playTimer_, &QTimer::timeout, this, [this] {
    if (timeline_->value() >= timeline_->maximum()) {
      playButton_->setChecked(false);
      return;
    }
    timeline_->setValue(
        std::min(timeline_->maximum(), timeline_->value() + std::max(1, timeline_->maximum() / 250)));
  });
  connect(playButton_, &QPushButton::toggled, this, [this](bool on) {
    if (on) {
      if (timeline_->value() >= timeline_->maximum())
        timeline_->setValue(0);
      playTimer_->start();
    } else {
      playTimer_->stop();
    }
  });
  connect(timeline_, &QSlider::valueChanged, this, &MainWindow::setTimelineIndex);
}

void MainWindow::createDocks() {
  auto makeDock = [this](const QString& title, const QString& name, QWidget* panel, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    auto* scroll = new QScrollArea;
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    // Wide enough for every row of the panel: labels and "default" check boxes are never clipped.
    scroll->setMinimumWidth(std::min(panel->sizeHint().width(), 330) +
                            scroll->verticalScrollBar()->sizeHint().width() + 4);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    return dock;
  };
  hullPanel_ = new HullPanel;
  shipPanel_ = new ShipPanel;
  wavesPanel_ = new WavesPanel;
  maneuverPanel_ = new ManeuverPanel;
  numericsPanel_ = new NumericsPanel;
  auto* hullDock = makeDock(tr("Hull"), QStringLiteral("dock-hull"), hullPanel_, Qt::LeftDockWidgetArea);
  auto* shipDock = makeDock(tr("Ship"), QStringLiteral("dock-ship"), shipPanel_, Qt::LeftDockWidgetArea);
  auto* wavesDock = makeDock(tr("Waves"), QStringLiteral("dock-waves"), wavesPanel_, Qt::LeftDockWidgetArea);
  auto* maneuverDock =
      makeDock(tr("Maneuver"), QStringLiteral("dock-maneuver"), maneuverPanel_, Qt::RightDockWidgetArea);
  auto* numericsDock =
      makeDock(tr("Numerics"), QStringLiteral("dock-numerics"), numericsPanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(hullDock, shipDock);
  tabifyDockWidget(shipDock, wavesDock);
  hullDock->raise();
  tabifyDockWidget(maneuverDock, numericsDock);
  maneuverDock->raise();

  resultTabs_ = new QTabWidget;
  historyView_ = new TimeHistoryView;
  indicesTable_ = new QTableWidget(0, 2);
  indicesTable_->setHorizontalHeaderLabels({tr("Index"), tr("Value")});
  indicesTable_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  indicesTable_->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  indicesTable_->verticalHeader()->setVisible(false);
  indicesTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  indicesTable_->setAlternatingRowColors(true);
  messageList_ = new QListWidget;
  messageList_->setWordWrap(true);
  messageList_->setAlternatingRowColors(true);
  auto* resultsSplit = new QWidget;
  auto* resultsLayout = new QHBoxLayout(resultsSplit);
  resultsLayout->setContentsMargins(0, 0, 0, 0);
  resultsLayout->addWidget(historyView_, 3);
  resultsLayout->addWidget(indicesTable_, 1);
  indicesTable_->setMinimumWidth(260);
  resultTabs_->addTab(resultsSplit, tr("Time histories and indices"));
  resultTabs_->addTab(messageList_, tr("Messages"));
  auto* resultsDock = new QDockWidget(tr("Results"), this);
  resultsDock->setObjectName(QStringLiteral("dock-results"));
  resultsDock->setWidget(resultTabs_);
  addDockWidget(Qt::BottomDockWidgetArea, resultsDock);
  resizeDocks({resultsDock}, {300}, Qt::Vertical);
  resizeDocks({hullDock, maneuverDock}, {330, 300}, Qt::Horizontal);

  connect(hullPanel_, &HullPanel::applyRequested, this, &MainWindow::loadHull);
  connect(hullPanel_, &HullPanel::browseRequested, this, [this] {
    QSettings settings;
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Import hull mesh"), settings.value(QStringLiteral("paths/mesh")).toString(),
        tr("Hull meshes (*.stl *.obj *.ply *.off *.gdf *.dat);;All files (*)"));
    if (file.isEmpty())
      return;
    settings.setValue(QStringLiteral("paths/mesh"), QFileInfo(file).absolutePath());
    importMesh(file);
  });
  connect(shipPanel_, &ShipPanel::shipChanged, this, [this] {
    scenario_ = currentScenario();
    updateShipInfo();
  });
  connect(wavesPanel_, &WavesPanel::changed, this, [this] {
    scenario_ = currentScenario();
    updateWaveView();
    updateCouplingStatus();
  });
  // The approach speed and the wave problem's numerics are inputs of the table made on demand.
  const auto inputsOfTheTableChanged = [this] {
    scenario_ = currentScenario();
    updateCouplingStatus();
  };
  connect(maneuverPanel_, &ManeuverPanel::changed, this, inputsOfTheTableChanged);
  connect(numericsPanel_, &NumericsPanel::changed, this, inputsOfTheTableChanged);

  viewMenu_ = new QMenu(tr("&View"), this);
  for (auto* dock : {hullDock, shipDock, wavesDock, maneuverDock, numericsDock, resultsDock})
    viewMenu_->addAction(dock->toggleViewAction());
}

void MainWindow::createActions() {
  auto* fileMenu = menuBar()->addMenu(tr("&File"));
  auto* open = fileMenu->addAction(
      style()->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open scenario..."), this, [this] {
        QSettings settings;
        const QString file = QFileDialog::getOpenFileName(
            this, tr("Open scenario"), settings.value(QStringLiteral("paths/scenario")).toString(),
            tr("Scenarios (*.json);;All files (*)"));
        if (!file.isEmpty())
          openScenario(file);
      });
  open->setShortcut(QKeySequence::Open);
  recentMenu_ = fileMenu->addMenu(tr("Open &recent"));
  auto* save = fileMenu->addAction(
      style()->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save scenario"), this, [this] {
        if (scenarioPath_.isEmpty()) {
          const QString file =
              QFileDialog::getSaveFileName(this, tr("Save scenario"), QString(), tr("Scenarios (*.json)"));
          if (!file.isEmpty())
            saveScenario(file);
        } else {
          saveScenario(scenarioPath_);
        }
      });
  save->setShortcut(QKeySequence::Save);
  fileMenu->addAction(tr("Save scenario &as..."), this, [this] {
    const QString file =
        QFileDialog::getSaveFileName(this, tr("Save scenario as"), scenarioPath_, tr("Scenarios (*.json)"));
    if (!file.isEmpty())
      saveScenario(file);
  });
  fileMenu->addSeparator();
  fileMenu->addAction(tr("&Import hull mesh..."), hullPanel_, &HullPanel::browseRequested);
  exportPngAction_ = fileMenu->addAction(tr("Export &PNG (3D view)..."), this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export PNG"), QStringLiteral("helmwave.png"),
                                                      tr("PNG (*.png)"));
    if (!file.isEmpty())
      exportScreenshot(file, true);
  });
  fileMenu->addAction(tr("Export &window screenshot..."), this, [this] {
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Export window"), QStringLiteral("helmwave-window.png"), tr("PNG (*.png)"));
    if (!file.isEmpty())
      exportScreenshot(file, false);
  });
  fileMenu->addAction(tr("Export report &figures (headless renderer)..."), this, [this] {
    const QString directory = QFileDialog::getExistingDirectory(this, tr("Directory for the report figures"));
    if (!directory.isEmpty())
      exportReportFigures(directory);
  });
  exportCsvAction_ = fileMenu->addAction(tr("Export time series &CSV..."), this, [this] {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export CSV"), QStringLiteral("maneuver.csv"),
                                                      tr("CSV (*.csv)"));
    if (!file.isEmpty())
      exportCsv(file);
  });
  fileMenu->addSeparator();
  fileMenu->addAction(tr("&Quit"), this, &QWidget::close)->setShortcut(QKeySequence::Quit);

  auto* runMenu = menuBar()->addMenu(tr("&Run"));
  runAction_ = runMenu->addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("&Run maneuver"), this,
                                  [this] { startRun(); });
  runAction_->setShortcut(Qt::Key_F5);
  cancelAction_ = runMenu->addAction(style()->standardIcon(QStyle::SP_MediaStop), tr("&Cancel"), this,
                                     &MainWindow::cancelRun);
  cancelAction_->setShortcut(Qt::Key_Escape);
  runMenu->addAction(tr("Re&load hull"), this, &MainWindow::loadHull);

  menuBar()->addMenu(viewMenu_);
  viewMenu_->addSeparator();
  viewMenu_->addAction(tr("Isometric view"), sceneView_, &SceneView::viewIsometric);
  viewMenu_->addAction(tr("Top view"), sceneView_, &SceneView::viewTop);
  viewMenu_->addAction(tr("Side view"), sceneView_, &SceneView::viewSide);
  viewMenu_->addAction(tr("Follow the ship (wave field around the hull)"), sceneView_,
                       [this] { sceneView_->viewShip(true); });

  auto* helpMenu = menuBar()->addMenu(tr("&Help"));
  helpMenu->addAction(tr("&About Helmwave"), this, [this] {
    QMessageBox::about(this, tr("About Helmwave"),
                       tr("<b>Helmwave %1</b><p>Ship maneuvering in regular waves: MMG slow motion with "
                          "time-domain Rankine panel wave loads (Zhang, Zou &amp; Deng 2017).</p>")
                           .arg(QStringLiteral(HELMWAVE_VERSION)));
  });

  auto* toolbar = addToolBar(tr("Main"));
  toolbar->setObjectName(QStringLiteral("toolbar-main"));
  toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toolbar->addAction(open);
  toolbar->addAction(save);
  toolbar->addSeparator();
  toolbar->addAction(runAction_);
  toolbar->addAction(cancelAction_);
  toolbar->addSeparator();
  toolbar->addAction(exportPngAction_);
  toolbar->addAction(exportCsvAction_);
}

// ----------------------------------------------------------------------------------------------- messages
void MainWindow::showMessage(Severity severity, const QString& text) {
  const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("HH:mm:ss"));
  auto* item = new QListWidgetItem(QStringLiteral("%1  %2").arg(stamp, text));
  switch (severity) {
    case Severity::Info:
      item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxInformation));
      break;
    case Severity::Warning:
      item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxWarning));
      break;
    case Severity::Error:
      item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxCritical));
      break;
  }
  messageList_->addItem(item);
  messageList_->scrollToBottom();
  statusBar()->showMessage(text, severity == Severity::Info ? 6000 : 15000);
  if (severity == Severity::Error) {
    banner_->setText(QStringLiteral("<b>%1</b> %2").arg(tr("Error:"), text.toHtmlEscaped()));
    banner_->setVisible(true);
    resultTabs_->setCurrentWidget(messageList_);
  } else if (severity == Severity::Info) {
    banner_->setVisible(false);
  }
}

QStringList MainWindow::messages() const {
  QStringList all;
  for (int i = 0; i < messageList_->count(); ++i)
    all << messageList_->item(i)->text();
  return all;
}

// ----------------------------------------------------------------------------------------------- scenario
GuiScenario MainWindow::currentScenario() const {
  GuiScenario s = scenario_;
  hullPanel_->read(s);
  shipPanel_->read(s);
  wavesPanel_->read(s);
  maneuverPanel_->read(s);
  numericsPanel_->read(s);
  return s;
}

void MainWindow::setScenario(const GuiScenario& scenario) {
  scenario_ = scenario;
  hullPanel_->write(scenario);
  shipPanel_->write(scenario);
  wavesPanel_->write(scenario);
  maneuverPanel_->write(scenario);
  numericsPanel_->write(scenario);
  updateShipInfo();
  updateWaveView();
  loadHull();
}

bool MainWindow::openScenario(const QString& path) {
  try {
    const GuiScenario loaded = readScenarioFile(path);
    scenarioPath_ = QFileInfo(path).absoluteFilePath();
    setScenario(loaded);
    addRecentFile(scenarioPath_);
    QSettings().setValue(QStringLiteral("paths/scenario"), QFileInfo(path).absolutePath());
    setWindowTitle(tr("Helmwave — %1").arg(QFileInfo(path).fileName()));
    showMessage(Severity::Info, tr("Opened scenario %1").arg(path));
    return true;
  } catch (const std::exception& error) {
    showMessage(Severity::Error, tr("Cannot open scenario: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

bool MainWindow::saveScenario(const QString& path) {
  try {
    scenario_ = currentScenario();
    double lpp = shipLength_, speed = 0.0;
    try {
      const auto ship = maneuvering::loadShip(scenario_.ship);
      lpp = ship.lpp;
      speed = ship.approachSpeed;
    } catch (const std::exception&) {
      // Saved without time_step_s conversion; the message below is only for the ship panel.
    }
    writeScenarioFile(scenario_, path, lpp, speed);
    scenarioPath_ = QFileInfo(path).absoluteFilePath();
    addRecentFile(scenarioPath_);
    setWindowTitle(tr("Helmwave — %1").arg(QFileInfo(path).fileName()));
    showMessage(Severity::Info, tr("Saved scenario %1").arg(path));
    return true;
  } catch (const std::exception& error) {
    showMessage(Severity::Error, tr("Cannot save scenario: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

void MainWindow::addRecentFile(const QString& path) {
  recentFiles_.removeAll(path);
  recentFiles_.prepend(path);
  while (recentFiles_.size() > kMaxRecentFiles)
    recentFiles_.removeLast();
  QSettings().setValue(QStringLiteral("recentFiles"), recentFiles_);
  updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
  recentMenu_->clear();
  for (const QString& file : recentFiles_)
    recentMenu_->addAction(QFileInfo(file).fileName() + QStringLiteral("  (") +
                               QFileInfo(file).absolutePath() + QStringLiteral(")"),
                           this, [this, file] { openScenario(file); });
  recentMenu_->setEnabled(!recentFiles_.isEmpty());
}

void MainWindow::readSettings() {
  QSettings settings;
  recentFiles_ = settings.value(QStringLiteral("recentFiles")).toStringList();
  updateRecentMenu();
  if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
    resize(1280, 860);
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::writeSettings() {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
  settings.setValue(QStringLiteral("recentFiles"), recentFiles_);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  writeSettings();
  runner_->cancel();
  event->accept();
}

// ----------------------------------------------------------------------------------------------- hull
void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile())
    return;
  event->acceptProposedAction();
  const QString path = urls.front().toLocalFile();
  if (path.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) {
    openScenario(path);
  } else {
    importMesh(path);
  }
}

void MainWindow::importMesh(const QString& path) {
  hullPanel_->setMeshFile(path);
  loadHull();
}

bool MainWindow::isLoadingHull() const {
  return hullWatcher_->isRunning() || hullReloadPending_;
}

void MainWindow::loadHull() {
  scenario_ = currentScenario();
  if (hullWatcher_->isRunning()) {
    hullReloadPending_ = true;  // load again with the newest settings when this one ends
    return;
  }
  hullPanel_->setLoading(true);
  statusHull_->setText(tr("loading hull..."));
  const GuiScenario snapshot = scenario_;
  hullWatcher_->setFuture(QtConcurrent::run([snapshot] { return loadHullInBackground(snapshot); }));
}

void MainWindow::onHullLoaded() {
  const LoadedHullInfo info = hullWatcher_->result();
  hullPanel_->setLoading(false);
  if (hullReloadPending_) {
    hullReloadPending_ = false;
    loadHull();
    return;
  }
  if (!info.error.isEmpty()) {
    statusHull_->setText(hull_ ? tr("hull: %1 (kept)").arg(QString::fromStdString(hull_->description))
                               : tr("no hull"));
    showMessage(Severity::Error, tr("Cannot load hull: %1").arg(info.error));
    emit hullLoaded(false);
    return;
  }
  hull_ = info.hull;
  hullPanel_->showStatistics(info.meshHtml, info.hydrostaticsHtml);
  sceneView_->setHull(hull_->wetted, hull_->closedHull, hull_->length);
  statusHull_->setText(tr("hull: %1, %2 panels")
                           .arg(QString::fromStdString(hull_->description))
                           .arg(hull_->wetted.mesh.panelCount()));
  // The caption must fit the view's corner (vtkCornerAnnotation hides text it cannot fit): the hull's name
  // without its parenthesised details.
  const QString shortName =
      QString::fromStdString(hull_->description).section(QLatin1Char('('), 0, 0).trimmed();
  sceneView_->setCaption(tr("%1 — %2 wetted panels").arg(shortName).arg(hull_->wetted.mesh.panelCount()));
  showMessage(Severity::Info, tr("Loaded hull %1 (%2 wetted panels)")
                                  .arg(QString::fromStdString(hull_->description))
                                  .arg(hull_->wetted.mesh.panelCount()));
  for (const auto& note : hull_->notes)
    showMessage(Severity::Warning, QString::fromStdString(note));
  emit hullLoaded(true);
}

void MainWindow::updateShipInfo() {
  try {
    const auto ship = maneuvering::loadShip(scenario_.ship);
    shipLength_ = ship.lpp;
    ship_ = ship;
    QString html = QStringLiteral("<b>%1</b><br><i>%2</i><table>")
                       .arg(QString::fromStdString(ship.description).toHtmlEscaped(),
                            QString::fromStdString(ship.status).toHtmlEscaped());
    html += row(tr("Lpp"), num(ship.lpp, 2) + QStringLiteral(" m"));
    html += row(tr("Beam B"), num(ship.beam, 2) + QStringLiteral(" m"));
    html += row(tr("Draught d"), num(ship.draft, 2) + QStringLiteral(" m"));
    html += row(tr("Displacement ∇"), num(ship.displacement, 1) + QStringLiteral(" m³"));
    html += row(tr("Mass m"), QString::number(ship.mass / 1000.0, 'f', 1) + QStringLiteral(" t"));
    html += row(tr("x_G (fwd of midship)"), num(ship.xG, 3) + QStringLiteral(" m"));
    html += row(tr("Yaw radius of gyration k_zz"), num(ship.yawRadiusOfGyration, 2) + QStringLiteral(" m"));
    html += row(tr("I_zG"), QString::number(ship.yawInertia(), 'e', 3) + QStringLiteral(" kg m²"));
    html += row(tr("Added masses m'_x, m'_y, J'_z"),
                QStringLiteral("%1, %2, %3").arg(num(ship.mx, 4), num(ship.my, 4), num(ship.Jz, 4)));
    html += row(tr("Approach speed U0"), num(ship.approachSpeed, 3) + QStringLiteral(" m/s"));
    html += row(tr("Propeller D_P"), num(ship.propeller.diameter, 3) + QStringLiteral(" m"));
    html += row(tr("Rudder area A_R"), num(ship.rudder.area, 3) + QStringLiteral(" m²"));
    html += row(tr("Rudder limit / rate"), QStringLiteral("%1 deg, %2 deg/s")
                                               .arg(num(radiansToDegrees(ship.rudder.maxAngle), 1),
                                                    num(radiansToDegrees(ship.rudder.rate), 2)));
    html +=
        QStringLiteral("</table><small>%1</small>").arg(QString::fromStdString(ship.source).toHtmlEscaped());
    shipPanel_->showProperties(html);
    wavesPanel_->setShipLength(ship.lpp);
  } catch (const std::exception& error) {
    ship_.reset();
    shipPanel_->showProperties(tr("<i>No ship data.</i>"));
    showMessage(Severity::Error, tr("Cannot read ship data: %1").arg(QString::fromStdString(error.what())));
  }
  updateCouplingStatus();
}

void MainWindow::updateCouplingStatus() {
  if (scenario_.calmWater) {
    wavesPanel_->showCouplingStatus(QString());
    return;
  }
  if (!ship_) {
    wavesPanel_->showCouplingStatus(tr("<i>No ship data: choose a ship in the Ship dock.</i>"));
    return;
  }
  if (const auto reason = calmWaterReason(scenario_, *ship_)) {
    wavesPanel_->showCouplingStatus(
        tr("<b>Calm-water run:</b> %1.").arg(QString::fromStdString(*reason).toHtmlEscaped()));
    return;
  }
  if (scenario_.waveCoupling == WaveCoupling::Direct) {
    wavesPanel_->showCouplingStatus(tr(
        "<b>Wave loads coupled (direct):</b> the seakeeping solver runs with the maneuver on the ship's "
        "seakeeping hull, with its speed, drift angle and yaw rate (docs/coupling.md). Slow: minutes on "
        "coarse wave-problem numerics, up to an hour at the defaults; progress and Cancel as for any run."));
    return;
  }
  if (scenario_.driftTable.empty()) {
    onDemandStatus_ = tr(
        "<b>Wave loads coupled (table):</b> drift table made on demand (cached): the first run computes it "
        "from the ship's seakeeping hull (minutes; progress per row, Cancel keeps the finished rows), later "
        "runs with the same ship, wave length and numerics reuse it at once.");
    wavesPanel_->showCouplingStatus(onDemandStatus_);
    // What the cache holds now, read off the GUI thread (the hull is loaded for the table's key).
    const int generation = ++cacheGeneration_;
    cacheWatcher_->setFuture(QtConcurrent::run([generation, scenario = scenario_, ship = *ship_] {
      QString text;
      try {
        if (const auto status = onDemandTableCacheStatus(scenario, ship)) {
          if (status->rowsCached == status->rows)
            text = QObject::tr(
                       "<b>Cached:</b> all %1 rows are in the cache; the next run reads the table at "
                       "once.")
                       .arg(status->rows);
          else if (status->rowsCached > 0)
            text = QObject::tr("<b>Partly cached:</b> %1 of %2 rows; the next run computes the other %3.")
                       .arg(status->rowsCached)
                       .arg(status->rows)
                       .arg(status->rows - status->rowsCached);
          else
            text = QObject::tr("<b>Not cached yet:</b> the next run computes its %1 rows.").arg(status->rows);
        }
      } catch (const std::exception& error) {
        text = QObject::tr("(cache status unknown: %1)")
                   .arg(QString::fromStdString(error.what()).toHtmlEscaped());
      }
      return std::make_pair(generation, text);
    }));
    return;
  }
  const QFileInfo table(QString::fromStdString(scenario_.driftTable));
  if (!table.isFile()) {
    wavesPanel_->showCouplingStatus(tr("<b>Drift table not found:</b> %1 (a run stops with a message).")
                                        .arg(table.filePath().toHtmlEscaped()));
    return;
  }
  wavesPanel_->showCouplingStatus(
      tr("<b>Wave loads coupled (table):</b> X_W, Y_W, N_W interpolated from %1 at every Runge-Kutta stage "
         "(docs/coupling.md).")
          .arg(table.fileName().toHtmlEscaped()));
}

void MainWindow::updateWaveView() {
  if (scenario_.calmWater || shipLength_ <= 0.0) {
    sceneView_->setIncidentWave(std::nullopt);
    return;
  }
  const double lambda = waveLength(scenario_, shipLength_);
  if (lambda <= 0.0)
    return;
  IncidentWaveView wave;
  wave.amplitude = scenario_.waveAmplitude;
  wave.wavenumber = 2.0 * kPi / lambda;
  wave.omega = std::sqrt(kGravity * wave.wavenumber);
  wave.direction = degreesToRadians(scenario_.waveDirectionDeg);
  sceneView_->setIncidentWave(wave);
}

// ----------------------------------------------------------------------------------------------- runs
bool MainWindow::isRunning() const {
  return runner_->isRunning();
}

bool MainWindow::startRun() {
  if (runner_->isRunning())
    return false;
  scenario_ = currentScenario();
  updateCouplingStatus();
  if (!scenario_.calmWater && ship_) {
    if (const auto reason = calmWaterReason(scenario_, *ship_))
      showMessage(Severity::Warning, tr("Waves not coupled: %1.").arg(QString::fromStdString(*reason)));
    else if (scenario_.waveCoupling == WaveCoupling::Table)
      showMessage(Severity::Info,
                  tr("Run in waves: table coupling, drift table %1")
                      .arg(scenario_.driftTable.empty() ? tr("made on demand (cached)")
                                                        : QString::fromStdString(scenario_.driftTable)));
  }
  auto job = makeManeuverJob(scenario_);
  runWarnings_ = job->warnings;
  runNotes_ = job->notes;
  sceneView_->clearResult();
  historyView_->setResult(nullptr);
  result_.reset();
  return runner_->start(std::move(job));
}

void MainWindow::applyPendingUpdates() {
  if (pendingProgress_) {
    pendingProgress_ = false;
    progressBar_->setValue(static_cast<int>(std::lround(1000.0 * pendingFraction_)));
    progressLabel_->setText(pendingProgressText_);
  }
  if (pendingPartial_) {
    showResult(std::move(pendingPartial_), false);
    // The 3D view (the costly part of a frame on software OpenGL) follows at a lower rate than the plots.
    if (!sinceSceneRender_.isValid() || sinceSceneRender_.elapsed() >= kRunSceneIntervalMs) {
      sceneView_->renderNow();  // in this refresh, not in a separate frame
      sinceSceneRender_.start();
    }
  }
  pendingPartial_.reset();
}

void MainWindow::cancelRun() {
  if (!runner_->isRunning())
    return;
  progressLabel_->setText(tr("cancelling..."));
  runner_->cancel();
}

void MainWindow::updateActions() {
  const bool running = runner_->isRunning();
  runAction_->setEnabled(!running);
  cancelAction_->setEnabled(running);
  exportCsvAction_->setEnabled(!running && result_ != nullptr);
  timeline_->setEnabled(!running && result_ != nullptr);
  playButton_->setEnabled(!running && result_ != nullptr);
}

void MainWindow::showResult(SharedManeuverResult result, bool final) {
  QElapsedTimer clock;
  clock.start();
  result_ = std::move(result);
  sceneView_->setResult(result_, final);
  historyView_->setResult(result_);
  if (final) {
    const int last = result_ ? static_cast<int>(result_->series.size()) - 1 : 0;
    timeline_->blockSignals(true);
    timeline_->setRange(0, std::max(0, last));
    timeline_->setValue(std::max(0, last));
    timeline_->blockSignals(false);
    if (result_) {
      fillIndices(*result_);
      setTimelineIndex(last);
      if (!result_->description.empty() && hull_)
        sceneView_->setCaption(QString::fromStdString(result_->description) + tr(" — ") +
                               QString::fromStdString(result_->shipName));
    } else {
      indicesTable_->setRowCount(0);
    }
  } else if (result_ && !result_->series.time.empty()) {
    timeLabel_->setText(tr("computing: t = %1 s").arg(result_->series.time.back(), 0, 'f', 1));
  }
  updateActions();
  qCDebug(guiTiming, "%s result update: %lld ms (%zu samples)", final ? "final" : "partial", clock.elapsed(),
          result_ ? result_->series.size() : std::size_t{0});
}

void MainWindow::fillIndices(const maneuvering::ManeuverResult& result) {
  std::vector<std::pair<QString, QString>> rows;
  const double lpp = result.lpp > 0.0 ? result.lpp : 1.0;
  auto length = [&](const QString& name, const std::optional<double>& value) {
    if (value)
      rows.push_back({name, QStringLiteral("%1 m  (%2 L)").arg(num(*value, 1), num(*value / lpp, 2))});
  };
  rows.push_back({tr("Maneuver"), QString::fromStdString(result.description)});
  rows.push_back({tr("Ship"), QString::fromStdString(result.shipName)});
  rows.push_back({tr("Approach speed U0"), num(result.approachSpeed, 3) + QStringLiteral(" m/s")});
  rows.push_back({tr("Propeller rps n"), num(result.propellerRps, 3) + QStringLiteral(" 1/s")});
  length(tr("Advance"), result.indices.advance);
  length(tr("Transfer"), result.indices.transfer);
  length(tr("Tactical diameter"), result.indices.tacticalDiameter);
  length(tr("Steady turning diameter"), result.indices.steadyTurningDiameter);
  if (result.indices.steadySpeedRatio)
    rows.push_back({tr("Steady speed ratio U/U0"), num(*result.indices.steadySpeedRatio, 3)});
  if (result.indices.firstOvershoot)
    rows.push_back({tr("1st overshoot angle"),
                    num(radiansToDegrees(*result.indices.firstOvershoot), 2) + QStringLiteral(" deg")});
  if (result.indices.secondOvershoot)
    rows.push_back({tr("2nd overshoot angle"),
                    num(radiansToDegrees(*result.indices.secondOvershoot), 2) + QStringLiteral(" deg")});
  if (!result.indices.rudderReversalTimes.empty()) {
    QStringList times;
    for (double t : result.indices.rudderReversalTimes)
      times << num(t, 1);
    rows.push_back({tr("Rudder reversals"), times.join(QStringLiteral(", ")) + QStringLiteral(" s")});
  }
  indicesTable_->setRowCount(static_cast<int>(rows.size()));
  for (int i = 0; i < static_cast<int>(rows.size()); ++i) {
    indicesTable_->setItem(i, 0, new QTableWidgetItem(rows[static_cast<std::size_t>(i)].first));
    auto* value = new QTableWidgetItem(rows[static_cast<std::size_t>(i)].second);
    value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    indicesTable_->setItem(i, 1, value);
  }
}

void MainWindow::setTimelineIndex(int index) {
  if (!result_ || result_->series.size() == 0)
    return;
  const std::size_t i =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(index, 0)), result_->series.size() - 1);
  if (timeline_->value() != static_cast<int>(i)) {
    timeline_->blockSignals(true);
    timeline_->setValue(static_cast<int>(i));
    timeline_->blockSignals(false);
  }
  sceneView_->setTimeIndex(i);
  const auto& s = result_->series;
  historyView_->setCursorTime(s.time[i]);
  const double speed = std::hypot(s.u[i], s.v[i]);
  timeLabel_->setText(tr("t = %1 s   ψ = %2°   U = %3 m/s")
                          .arg(s.time[i], 0, 'f', 1)
                          .arg(radiansToDegrees(s.psi[i]), 0, 'f', 1)
                          .arg(speed, 0, 'f', 2));
}

// ----------------------------------------------------------------------------------------------- export
bool MainWindow::exportScreenshot(const QString& path, bool viewOnly) {
  try {
    if (viewOnly) {
      // The 3D view through ui/render's capture and atomic PNG writer: the headless figures' code path.
      sceneView_->renderNow();
      auto image = render::captureImage(sceneView_->renderWindowHandle());
      render::writePng(image, path.toStdString());
    } else {
      sceneView_->renderNow();
      const QImage image = grab().toImage();
      if (image.isNull())
        throw FileError(path.toStdString() + ": the window could not be captured");
      writeFileAtomicallyViaPath(path.toStdString(), [&image](const std::filesystem::path& temporary) {
        if (!image.save(QString::fromStdString(temporary.string()), "PNG"))
          throw FileError(temporary.string() + ": cannot write PNG");
      });
    }
    showMessage(Severity::Info, tr("Wrote %1").arg(path));
    return true;
  } catch (const std::exception& error) {
    showMessage(Severity::Error, tr("Cannot export PNG: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

bool MainWindow::exportReportFigures(const QString& directory) {
  const QString cli = QCoreApplication::applicationDirPath() + QStringLiteral("/helmwave-cli");
  if (!QFileInfo(cli).isExecutable()) {
    showMessage(Severity::Error, tr("Cannot export figures: %1 not found (build helmwave-cli)").arg(cli));
    return false;
  }
  if (!QDir().mkpath(directory)) {
    showMessage(Severity::Error, tr("Cannot export figures: cannot create directory %1").arg(directory));
    return false;
  }
  const QString scenarioFile = QDir(directory).filePath(QStringLiteral("helmwave-scenario.json"));
  scenario_ = currentScenario();
  if (!scenario_.calmWater && ship_ && calmWaterReason(scenario_, *ship_)) {
    // The GUI runs this set-up in calm water (the Waves dock says why); the figures must show that run, not
    // stop at the CLI's "needs a drift table".
    GuiScenario calm = scenario_;
    calm.calmWater = true;
    try {
      writeScenarioFile(calm, scenarioFile, ship_->lpp, ship_->approachSpeed);
    } catch (const std::exception& error) {
      showMessage(Severity::Error, tr("Cannot export figures: %1").arg(QString::fromStdString(error.what())));
      return false;
    }
  } else if (!saveScenario(scenarioFile)) {
    return false;
  }
  auto* process = new QProcess(this);
  process->setProcessChannelMode(QProcess::SeparateChannels);
  connect(process, QOverload<int, QProcess::ExitStatus>::of(&QProcess::finished), this,
          [this, process, directory](int code, QProcess::ExitStatus status) {
            const QString errors = QString::fromUtf8(process->readAllStandardError()).trimmed();
            process->deleteLater();
            const bool ok = status == QProcess::NormalExit && code == 0;
            if (ok) {
              showMessage(Severity::Info, tr("Wrote the report figures to %1").arg(directory));
            } else {
              showMessage(
                  Severity::Error,
                  tr("Cannot export figures: %1").arg(errors.isEmpty() ? tr("helmwave-cli failed") : errors));
            }
            emit figuresExported(ok);
          });
  connect(process, &QProcess::errorOccurred, this, [this, process](QProcess::ProcessError error) {
    if (error != QProcess::FailedToStart)
      return;
    process->deleteLater();
    showMessage(Severity::Error, tr("Cannot export figures: helmwave-cli did not start"));
    emit figuresExported(false);
  });
  showMessage(Severity::Info, tr("Rendering report figures with helmwave-cli..."));
  process->start(cli, {QStringLiteral("maneuver"), scenarioFile, QStringLiteral("--figures"), directory});
  return true;
}

bool MainWindow::exportCsv(const QString& path) {
  if (!result_) {
    showMessage(Severity::Error, tr("Nothing to export: run a maneuver first."));
    return false;
  }
  try {
    const auto result = result_;
    writeFileAtomically(path.toStdString(), [&result](std::ostream& out) {
      const auto& s = result->series;
      out << "t_s,x_m,y_m,psi_rad,u_m_s,v_m_s,r_rad_s,delta_rad,n_rps,X_W_N,Y_W_N,N_W_Nm\n";
      out << std::setprecision(10);
      auto at = [](const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : 0.0; };
      for (std::size_t i = 0; i < s.size(); ++i)
        out << s.time[i] << ',' << at(s.x, i) << ',' << at(s.y, i) << ',' << at(s.psi, i) << ',' << at(s.u, i)
            << ',' << at(s.v, i) << ',' << at(s.r, i) << ',' << at(s.rudderAngle, i) << ','
            << at(s.propellerRps, i) << ',' << at(s.waveSurgeForce, i) << ',' << at(s.waveSwayForce, i) << ','
            << at(s.waveYawMoment, i) << '\n';
    });
    showMessage(Severity::Info, tr("Wrote %1 (%2 rows)").arg(path).arg(result->series.size()));
    return true;
  } catch (const std::exception& error) {
    showMessage(Severity::Error, tr("Cannot export CSV: %1").arg(QString::fromStdString(error.what())));
    return false;
  }
}

}  // namespace helmwave::gui
