#include "ui/controllers/ReplayController.h"

#include "ui/controllers/WorkerThread.h"

namespace retrace::ui {

ReplayController::ReplayController(QObject* parent)
    : QObject(parent), thread_(std::make_unique<WorkerThread>()) {
  registerRigMetaTypes();
}

ReplayController::~ReplayController() { shutdown(); }

template <typename Slot>
void ReplayController::queue(Slot slot) {
  if (worker_) QMetaObject::invokeMethod(worker_, slot, Qt::QueuedConnection);
}

void ReplayController::load(const RigSettings& rig, const route::Route& route,
                            const ReplayOptions& options) {
  shutdown();
  route_ = route;
  options_ = options;
  state_ = RunState::Idle;
  lastTarget_ = 0;
  lastSnapshot_ = {};  // the new worker counts its steps from 0
  auto worker = std::make_unique<ReplayWorker>(rig, route, options);
  worker_ = worker.get();
  connect(worker_, &RigWorker::ready, this, &ReplayController::ready);
  connect(worker_, &RigWorker::failed, this, &ReplayController::failed);
  connect(worker_, &RigWorker::snapshot, this, [this](const RobotSnapshot& s) {
    lastSnapshot_ = s;
    emit snapshot(s);
  });
  connect(worker_, &ReplayWorker::stateChanged, this, [this](RunState s) {
    state_ = s;
    emit stateChanged(s);
  });
  connect(worker_, &ReplayWorker::telemetry, this, [this](const homing::TelemetryRow& row) {
    lastTarget_ = row.record.waypoint;
    emit telemetry(row);
  });
  connect(worker_, &ReplayWorker::matchPicture, this, &ReplayController::matchPicture);
  connect(worker_, &ReplayWorker::pausedByFault, this, &ReplayController::pausedByFault);
  connect(worker_, &ReplayWorker::finished, this, &ReplayController::finished);
  thread_->start(std::move(worker));
}

bool ReplayController::isLoaded() const { return worker_ != nullptr; }

void ReplayController::start() { queue(&ReplayWorker::start); }
void ReplayController::pause() { queue(&ReplayWorker::pause); }
void ReplayController::resume() { queue(&ReplayWorker::resume); }
void ReplayController::stop() { queue(&ReplayWorker::stop); }
void ReplayController::emergencyStop() { queue(&RigWorker::emergencyStop); }
void ReplayController::clearEmergencyStop() { queue(&RigWorker::clearEmergencyStop); }

void ReplayController::advance(int steps) {
  if (worker_) {
    QMetaObject::invokeMethod(worker_, "advance", Qt::QueuedConnection, Q_ARG(int, steps));
  }
}

void ReplayController::setRate(double rate) {
  if (worker_) {
    QMetaObject::invokeMethod(worker_, "setRate", Qt::QueuedConnection, Q_ARG(double, rate));
  }
}

bool ReplayController::shutdown(int timeout_ms) {
  if (!worker_) return true;
  worker_ = nullptr;
  return thread_->shutdown(timeout_ms);
}

}  // namespace retrace::ui
