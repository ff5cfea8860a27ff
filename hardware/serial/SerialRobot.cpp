#include "hardware/serial/SerialRobot.h"

#include <QCoreApplication>
#include <QMutexLocker>
#include <QThread>
#include <cmath>
#include <condition_variable>
#include <mutex>

#include "hardware/Logging.h"
#include "hardware/serial/SerialRobotWorker.h"

namespace retrace::hw::serial {

namespace {

/// Runs `f` on the worker's thread and waits until it has run, as a blocking queued call does, but
/// hands over on a std::mutex and condition variable. Qt's own wait is a semaphore on a futex
/// inside Debian's uninstrumented Qt, so ThreadSanitizer saw no hand-over and reported every
/// result the worker wrote (open()'s `ok`) as a race. The caller holds the mutex from before the
/// post until its wait releases it, and the worker takes it before `f`: what the caller wrote
/// before the call (`f` itself) happens before `f` runs, and what `f` writes before the caller
/// reads it.
template <class F>
void runOnWorker(QObject* worker, F f) {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::unique_lock lock(m);
  QMetaObject::invokeMethod(
      worker,
      [&] {
        std::lock_guard workerLock(m);  // notified under the lock: the caller's cv outlives it
        f();
        done = true;
        cv.notify_one();
      },
      Qt::QueuedConnection);
  cv.wait(lock, [&] { return done; });
}

}  // namespace

SerialRobot::SerialRobot(std::unique_ptr<SerialDialect> dialect, SerialRobotSettings settings,
                         QObject* parent)
    : Robot(parent), settings_(std::move(settings)), shared_(std::make_shared<Shared>()) {
  shared_->status.protocol = dialect->protocol();
  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("serial:") + settings_.portName);
  worker_ = new Worker(std::move(dialect), settings_, shared_, this);
  worker_->moveToThread(thread_);
  connect(thread_, &QThread::finished, worker_, &QObject::deleteLater);
  thread_->start();
}

SerialRobot::~SerialRobot() {
  close();
  thread_->quit();
  if (!thread_->wait(5000)) qCCritical(lcSerial) << "the serial worker did not finish";
}

bool SerialRobot::open(QString* error) {
  if (open_) return true;
  bool ok = false;
  QString message;
  runOnWorker(worker_, [&] { ok = worker_->start(&message); });
  if (!ok) {
    if (error) *error = message;
    return false;
  }
  open_ = true;
  return true;
}

void SerialRobot::close() {
  if (!open_) return;
  open_ = false;
  runOnWorker(worker_, [w = worker_] { w->shutdown(); });
}

void SerialRobot::command(double v_mps, double w_dps) {
  if (!std::isfinite(v_mps) || !std::isfinite(w_dps)) {
    v_mps = 0.0;
    w_dps = 0.0;
  }
  {
    QMutexLocker lock(&shared_->mutex);
    shared_->v_mps = v_mps;
    shared_->w_dps = w_dps;
    shared_->commandAt_s = now_s(settings_);
  }
  if (open_ && !shared_->sendPending.exchange(true)) {
    QMetaObject::invokeMethod(
        worker_, [w = worker_] { w->sendMotionNow(); }, Qt::QueuedConnection);
  }
}

void SerialRobot::step() {
  if (!open_) return;
  runOnWorker(worker_, [w = worker_] { w->tick(); });
}

void SerialRobot::emergencyStop() {
  shared_->emergency = true;
  {
    QMutexLocker lock(&shared_->mutex);
    shared_->v_mps = 0.0;
    shared_->w_dps = 0.0;
    shared_->status.emergencyStopped = true;
  }
  QCoreApplication::postEvent(worker_, new QEvent(kEmergencyStopEvent), Qt::HighEventPriority);
}

void SerialRobot::clearEmergencyStop() {
  shared_->emergency = false;
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->clearFault(true); }, Qt::QueuedConnection);
}

void SerialRobot::clearFault() {
  QMetaObject::invokeMethod(
      worker_, [w = worker_] { w->clearFault(false); }, Qt::QueuedConnection);
}

OdometrySample SerialRobot::odometry() const {
  QMutexLocker lock(&shared_->mutex);
  return shared_->odometry;
}

RobotStatus SerialRobot::status() const {
  QMutexLocker lock(&shared_->mutex);
  return shared_->status;
}

SerialCounters SerialRobot::counters() const {
  QMutexLocker lock(&shared_->mutex);
  return shared_->counters;
}

}  // namespace retrace::hw::serial
