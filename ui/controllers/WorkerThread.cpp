#include "ui/controllers/WorkerThread.h"

#include <QThread>

#include "ui/Logging.h"
#include "ui/controllers/RigWorker.h"

namespace retrace::ui {

WorkerThread::WorkerThread() = default;

WorkerThread::~WorkerThread() { shutdown(); }

void WorkerThread::start(std::unique_ptr<RigWorker> worker) {
  shutdown();
  registerRigMetaTypes();
  thread_ = std::make_unique<QThread>();
  thread_->setObjectName(QStringLiteral("RigWorker"));
  worker_ = worker.release();
  worker_->moveToThread(thread_.get());
  thread_->start();
  QMetaObject::invokeMethod(worker_, &RigWorker::initialize, Qt::QueuedConnection);
}

bool WorkerThread::shutdown(int timeout_ms) {
  if (!thread_) return true;
  RigWorker* worker = worker_;
  QThread* home = QThread::currentThread();
  QThread* thread = thread_.get();
  // The worker stops the robot, releases the rig, moves itself here, then ends its thread.
  QMetaObject::invokeMethod(
      worker,
      [worker, home, thread] {
        worker->shutdown(home);
        thread->quit();
      },
      Qt::QueuedConnection);
  if (!thread_->wait(timeout_ms)) {
    qCWarning(lcUi) << "the worker thread did not end within" << timeout_ms << "ms; left running";
    (void)thread_.release();
    worker_ = nullptr;
    return false;
  }
  delete worker;
  worker_ = nullptr;
  thread_.reset();
  return true;
}

}  // namespace retrace::ui
