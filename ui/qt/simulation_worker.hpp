#pragma once
/// @file simulation_worker.hpp
/// @brief Running a core computation on a worker thread: immutable job in, progress, partial results and
/// the final result (or the error) out over queued signals. The core stays Qt-free: it sees only a
/// helmwave::ProgressSink (core/common/progress.hpp) and a partial-result callback.

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QThread>
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/common/progress.hpp"
#include "core/maneuvering/maneuver_result.hpp"
#include "ui/render/disturbance_history.hpp"

namespace helmwave::gui {

/// The result of a run as the GUI shows it: the core's maneuver result and, with direct coupling, the wave
/// problem's disturbance snapshots recorded during the run (empty otherwise), which the 3D view adds to the
/// incident wave live and in replay. A core result converts implicitly (no snapshots).
struct RunResult : maneuvering::ManeuverResult {
  RunResult() = default;
  /// Implicit: a core result is a run result without snapshots.
  RunResult(maneuvering::ManeuverResult maneuver) : maneuvering::ManeuverResult(std::move(maneuver)) {}
  render::DisturbanceHistory disturbance;
};

/// A result shared between the worker and the GUI; immutable once published.
using SharedManeuverResult = std::shared_ptr<const RunResult>;

/// Callback through which a computation streams a copy of what it has computed so far. It is called on the
/// worker thread; the worker throttles what it forwards to the GUI (the snapshots are shared, not copied).
using PartialResultCallback = std::function<void(const RunResult& soFar)>;

/// The computation of one run, called on the worker thread. It must call progress.report() and
/// throwIfCancelled(&progress) at safe points, may call partial() with the result so far, and returns the
/// final result or throws a helmwave::Error (any other std::exception is reported too).
using SimulationFunction =
    std::function<RunResult(ProgressSink& progress, const PartialResultCallback& partial)>;

/// Warnings (or information lines) a computation collects on the worker thread for the GUI to show when the
/// run ends (thread-safe).
class RunWarnings {
 public:
  void add(const std::string& text);
  /// The warnings so far, in order; the list is emptied.
  std::vector<std::string> take();

 private:
  std::mutex mutex_;
  std::vector<std::string> texts_;
};

/// One run: a title for the status bar and the computation, which captures an immutable snapshot of its
/// inputs (never references to GUI state), and where it leaves its warnings (may be null).
struct SimulationJob {
  QString title;
  SimulationFunction compute;
  std::shared_ptr<RunWarnings> warnings;
  /// Information lines of the run (e.g. "drift table: cached table reused (...)"), shown when it ends (may be
  /// null).
  std::shared_ptr<RunWarnings> notes;
};

/// How a run ended.
enum class RunOutcome { Finished, Cancelled, Failed };

/// The ProgressSink handed to the core by the worker: forwards reports to the GUI at most every
/// reportInterval (so that a core calling report() per time step cannot flood the event loop) and
/// answers cancelRequested() from an atomic flag that the GUI thread sets.
class WorkerProgressSink final : public ProgressSink {
 public:
  using ReportFunction = std::function<void(double fraction, const std::string& stage)>;
  WorkerProgressSink(std::shared_ptr<std::atomic<bool>> cancelFlag, ReportFunction forward,
                     int reportIntervalMs);
  void report(double fraction, const std::string& stage) override;
  bool cancelRequested() const override;

 private:
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  ReportFunction forward_;
  int reportIntervalMs_;
  QElapsedTimer sinceLastReport_;
  double lastFraction_ = -1.0;
};

/// Lives on the worker thread; run() executes one job and emits exactly one of finished / cancelled /
/// failed. Use SimulationRunner from the GUI thread rather than this class directly.
class SimulationWorker : public QObject {
  Q_OBJECT
 public:
  explicit SimulationWorker(QObject* parent = nullptr);

 public slots:
  /// Runs job (on the thread this object lives in); cancelFlag is read at the computation's safe points.
  void run(std::shared_ptr<const helmwave::gui::SimulationJob> job,
           std::shared_ptr<std::atomic<bool>> cancelFlag);

 signals:
  /// fraction in [0, 1]; elapsedSeconds since the start; remainingSeconds estimated (< 0 when unknown).
  void progress(double fraction, QString stage, double elapsedSeconds, double remainingSeconds);
  /// The result so far (at most one every partialIntervalMs).
  void partialResult(helmwave::gui::SharedManeuverResult soFar);
  void finished(helmwave::gui::SharedManeuverResult result, double elapsedSeconds);
  void cancelled(double elapsedSeconds);
  /// message is the one-line text of the error; kind names its type ("input", "file", "solver", ...).
  void failed(QString message, QString kind, double elapsedSeconds);

 private:
  static constexpr int kProgressIntervalMs = 50;
  static constexpr int kPartialIntervalMs = 200;
};

/// Owns the worker thread and starts, cancels and reports runs. All its signals arrive on the GUI thread.
class SimulationRunner : public QObject {
  Q_OBJECT
 public:
  explicit SimulationRunner(QObject* parent = nullptr);
  ~SimulationRunner() override;

  /// Starts job; returns false (and does nothing) when a run is already going.
  bool start(std::shared_ptr<const SimulationJob> job);
  /// Asks the running job to stop at its next safe point; harmless when idle.
  void cancel();
  bool isRunning() const { return running_; }

 signals:
  void started(QString title);
  void progress(double fraction, QString stage, double elapsedSeconds, double remainingSeconds);
  void partialResult(helmwave::gui::SharedManeuverResult soFar);
  void finished(helmwave::gui::SharedManeuverResult result, double elapsedSeconds);
  void cancelled(double elapsedSeconds);
  void failed(QString message, QString kind, double elapsedSeconds);
  /// After finished, cancelled or failed: the runner accepts a new job.
  void idle(helmwave::gui::RunOutcome outcome);

 private:
  QThread thread_;
  SimulationWorker* worker_ = nullptr;  // owned by thread_ (deleted on its finish)
  std::shared_ptr<std::atomic<bool>> cancelFlag_;
  bool running_ = false;
};

/// Registers the metatypes used in the queued signals above (idempotent; SimulationRunner calls it).
void registerSimulationMetaTypes();

}  // namespace helmwave::gui

Q_DECLARE_METATYPE(helmwave::gui::SharedManeuverResult)
Q_DECLARE_METATYPE(std::shared_ptr<const helmwave::gui::SimulationJob>)
Q_DECLARE_METATYPE(std::shared_ptr<std::atomic<bool>>)
Q_DECLARE_METATYPE(helmwave::gui::RunOutcome)
