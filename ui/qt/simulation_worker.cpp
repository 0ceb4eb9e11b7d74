#include "ui/qt/simulation_worker.hpp"

#include <QMetaObject>
#include <exception>
#include <mutex>
#include <utility>

#include "core/common/errors.hpp"

namespace helmwave::gui {

void RunWarnings::add(const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  texts_.push_back(text);
}

std::vector<std::string> RunWarnings::take() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(texts_, {});
}

WorkerProgressSink::WorkerProgressSink(std::shared_ptr<std::atomic<bool>> cancelFlag, ReportFunction forward,
                                       int reportIntervalMs)
    : cancelFlag_(std::move(cancelFlag)), forward_(std::move(forward)), reportIntervalMs_(reportIntervalMs) {
  sinceLastReport_.start();
}

void WorkerProgressSink::report(double fraction, const std::string& stage) {
  // Always forward the first report and the completion; in between at most one per interval.
  const bool first = lastFraction_ < 0.0;
  const bool done = fraction >= 1.0 && lastFraction_ < 1.0;
  if (first || done || sinceLastReport_.elapsed() >= reportIntervalMs_) {
    sinceLastReport_.restart();
    lastFraction_ = fraction;
    forward_(fraction, stage);
  }
}

bool WorkerProgressSink::cancelRequested() const {
  return cancelFlag_ && cancelFlag_->load();
}

SimulationWorker::SimulationWorker(QObject* parent) : QObject(parent) {}

namespace {

/// A short name of the error type, shown next to the message ("Input error: ...").
QString errorKind(const std::exception& error) {
  if (dynamic_cast<const InputError*>(&error))
    return QStringLiteral("input");
  if (dynamic_cast<const FileError*>(&error))
    return QStringLiteral("file");
  if (dynamic_cast<const MeshError*>(&error))
    return QStringLiteral("mesh");
  if (dynamic_cast<const SolverDivergenceError*>(&error))
    return QStringLiteral("solver");
  if (dynamic_cast<const Error*>(&error))
    return QStringLiteral("helmwave");
  return QStringLiteral("internal");
}

double estimateRemaining(double fraction, double elapsed) {
  // Too early for a meaningful linear extrapolation below 2 % or 0.2 s.
  if (fraction < 0.02 || elapsed < 0.2 || fraction >= 1.0)
    return fraction >= 1.0 ? 0.0 : -1.0;
  return elapsed * (1.0 - fraction) / fraction;
}

}  // namespace

void SimulationWorker::run(std::shared_ptr<const SimulationJob> job,
                           std::shared_ptr<std::atomic<bool>> cancelFlag) {
  QElapsedTimer clock;
  clock.start();
  auto seconds = [&clock] { return static_cast<double>(clock.nsecsElapsed()) * 1e-9; };

  // A report whose fraction falls below the previous one starts a new phase (e.g. the maneuver after the
  // drift table made on demand): the time left is extrapolated from that phase alone.
  double phaseStart = 0.0;
  double lastFraction = 0.0;
  WorkerProgressSink sink(
      cancelFlag,
      [this, &seconds, &phaseStart, &lastFraction](double fraction, const std::string& stage) {
        const double elapsed = seconds();
        if (fraction < lastFraction)
          phaseStart = elapsed;
        lastFraction = fraction;
        emit progress(fraction, QString::fromStdString(stage), elapsed,
                      estimateRemaining(fraction, elapsed - phaseStart));
      },
      kProgressIntervalMs);

  QElapsedTimer sincePartial;
  sincePartial.start();
  bool firstPartial = true;
  PartialResultCallback partial = [this, &sincePartial, &firstPartial](const RunResult& soFar) {
    if (firstPartial || sincePartial.elapsed() >= kPartialIntervalMs) {
      firstPartial = false;
      sincePartial.restart();
      emit partialResult(std::make_shared<const RunResult>(soFar));
    }
  };

  try {
    if (!job || !job->compute)
      throw InputError("internal: a run was started without a computation");
    throwIfCancelled(&sink);
    auto result = std::make_shared<const RunResult>(job->compute(sink, partial));
    // A computation that finished despite a late cancel request still delivers its complete result.
    emit finished(std::move(result), seconds());
  } catch (const CancelledError&) {
    emit cancelled(seconds());
  } catch (const std::exception& error) {
    emit failed(QString::fromStdString(error.what()), errorKind(error), seconds());
  } catch (...) {
    emit failed(QStringLiteral("unknown error in the computation"), QStringLiteral("internal"), seconds());
  }
}

void registerSimulationMetaTypes() {
  static std::once_flag once;
  std::call_once(once, [] {
    qRegisterMetaType<SharedManeuverResult>("helmwave::gui::SharedManeuverResult");
    qRegisterMetaType<std::shared_ptr<const SimulationJob>>(
        "std::shared_ptr<const helmwave::gui::SimulationJob>");
    qRegisterMetaType<std::shared_ptr<std::atomic<bool>>>("std::shared_ptr<std::atomic<bool>>");
    qRegisterMetaType<RunOutcome>("helmwave::gui::RunOutcome");
  });
}

SimulationRunner::SimulationRunner(QObject* parent) : QObject(parent) {
  registerSimulationMetaTypes();
  thread_.setObjectName(QStringLiteral("helmwave-solver"));
  worker_ = new SimulationWorker;  // no parent: it moves to thread_ and is deleted when thread_ finishes
  worker_->moveToThread(&thread_);
  connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);

  // Worker -> runner: queued, so every slot below runs on the GUI thread.
  connect(worker_, &SimulationWorker::progress, this, &SimulationRunner::progress, Qt::QueuedConnection);
  connect(
      worker_, &SimulationWorker::partialResult, this,
      [this](SharedManeuverResult soFar) {
        if (running_)
          emit partialResult(std::move(soFar));
      },
      Qt::QueuedConnection);
  connect(
      worker_, &SimulationWorker::finished, this,
      [this](SharedManeuverResult result, double elapsed) {
        running_ = false;
        emit finished(std::move(result), elapsed);
        emit idle(RunOutcome::Finished);
      },
      Qt::QueuedConnection);
  connect(
      worker_, &SimulationWorker::cancelled, this,
      [this](double elapsed) {
        running_ = false;
        emit cancelled(elapsed);
        emit idle(RunOutcome::Cancelled);
      },
      Qt::QueuedConnection);
  connect(
      worker_, &SimulationWorker::failed, this,
      [this](const QString& message, const QString& kind, double elapsed) {
        running_ = false;
        emit failed(message, kind, elapsed);
        emit idle(RunOutcome::Failed);
      },
      Qt::QueuedConnection);
  thread_.start();
}

SimulationRunner::~SimulationRunner() {
  cancel();
  thread_.quit();
  thread_.wait();
}

bool SimulationRunner::start(std::shared_ptr<const SimulationJob> job) {
  if (running_)
    return false;
  running_ = true;
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  emit started(job ? job->title : QString());
  SimulationWorker* worker = worker_;
  QMetaObject::invokeMethod(
      worker_, [worker, job = std::move(job), flag = cancelFlag_] { worker->run(job, flag); },
      Qt::QueuedConnection);
  return true;
}

void SimulationRunner::cancel() {
  if (cancelFlag_)
    cancelFlag_->store(true);
}

}  // namespace helmwave::gui
