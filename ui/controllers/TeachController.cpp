#include "ui/controllers/TeachController.h"

#include <QDir>
#include <cmath>

#include "core/route/RouteJournal.h"
#include "core/route/RouteStorage.h"
#include "ui/controllers/TeachWorker.h"
#include "ui/controllers/WorkerThread.h"

namespace retrace::ui {

TeachController::TeachController(QString journalFolder, QObject* parent)
    : QObject(parent),
      journalFolder_(std::move(journalFolder)),
      thread_(std::make_unique<WorkerThread>()) {
  registerRigMetaTypes();
}

TeachController::~TeachController() { shutdown(); }

void TeachController::connectRig(const RigSettings& rig) {
  shutdown();
  auto worker = std::make_unique<TeachWorker>(rig);
  worker_ = worker.get();
  connect(worker_, &RigWorker::ready, this, &TeachController::ready);
  connect(worker_, &RigWorker::failed, this, &TeachController::failed);
  connect(worker_, &RigWorker::snapshot, this, [this](const RobotSnapshot& s) {
    lastSnapshot_ = s;
    emit snapshot(s);
  });
  connect(worker_, &TeachWorker::frame, this, &TeachController::frame);
  connect(worker_, &TeachWorker::referenceChanged, this, &TeachController::referenceChanged);
  connect(worker_, &TeachWorker::waypointCaptured, this,
          [this](int index, const QImage& image, const QString& kind) {
            waypoints_ = index + 1;
            emit waypointCaptured(index, image, kind);
          });
  connect(worker_, &TeachWorker::viewWarning, this, &TeachController::viewWarning);
  connect(worker_, &TeachWorker::teachingChanged, this, [this](bool teaching) {
    teaching_ = teaching;
    if (teaching) waypoints_ = 0;
    emit teachingChanged(teaching);
  });
  connect(worker_, &TeachWorker::saved, this, &TeachController::saved);
  connect(worker_, &TeachWorker::saveFailed, this, &TeachController::saveFailed);
  thread_->start(std::move(worker));
}

bool TeachController::isConnected() const { return worker_ != nullptr; }

bool TeachController::isDriving() const {
  if (!worker_) return false;
  const RobotSnapshot& s = lastSnapshot_;
  return drive_v_mps_ != 0.0 || drive_w_dps_ != 0.0 || std::abs(s.actual_v_mps) > 1e-3 ||
         std::abs(s.actual_w_dps) > 0.1;
}

void TeachController::setDrive(double v_mps, double w_dps) {
  drive_v_mps_ = v_mps;
  drive_w_dps_ = w_dps;
  if (!worker_) return;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, v_mps, w_dps] { w->setDrive(v_mps, w_dps); }, Qt::QueuedConnection);
}

void TeachController::startTeaching(const QString& routeName) {
  if (!worker_) return;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, routeName, j = journalFolder_] { w->startTeaching(routeName, j); },
      Qt::QueuedConnection);
}

void TeachController::markWaypoint() {
  if (worker_) QMetaObject::invokeMethod(worker_, &TeachWorker::markWaypoint, Qt::QueuedConnection);
}

void TeachController::finish(const QString& destination) {
  if (!worker_) return;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, destination] { w->finish(destination); }, Qt::QueuedConnection);
}

void TeachController::discard() {
  if (worker_) QMetaObject::invokeMethod(worker_, &TeachWorker::discard, Qt::QueuedConnection);
}

void TeachController::emergencyStop() {
  drive_v_mps_ = 0.0;
  drive_w_dps_ = 0.0;
  if (!worker_) return;
  QMetaObject::invokeMethod(
      worker_,
      [w = worker_] {
        w->setDrive(0.0, 0.0);
        w->emergencyStop();
      },
      Qt::QueuedConnection);
}

void TeachController::clearEmergencyStop() {
  if (worker_) {
    QMetaObject::invokeMethod(worker_, &RigWorker::clearEmergencyStop, Qt::QueuedConnection);
  }
}

void TeachController::advance(int steps) {
  if (!worker_) return;
  QMetaObject::invokeMethod(
      worker_, [w = worker_, steps] { w->advance(steps); }, Qt::QueuedConnection);
}

bool TeachController::shutdown(int timeout_ms) {
  if (!worker_) return true;
  worker_ = nullptr;
  teaching_ = false;
  return thread_->shutdown(timeout_ms);
}

bool TeachController::hasRecoverableRoute() const {
  return route::RouteJournal::hasRecoverableRoute(journalFolder_);
}

bool TeachController::recoverRoute(const QString& destination, QString* error) {
  const route::LoadResult loaded = route::RouteJournal::recover(journalFolder_);
  if (!loaded.ok()) {
    if (error) *error = loaded.error->toString();
    return false;
  }
  route::Route route = *loaded.route;
  if (!route.waypoints.empty()) route.waypoints.back().kind = route::WaypointKind::Final;
  const route::SaveResult saved = route::RouteStorage::save(route, destination);
  if (!saved.ok()) {
    if (error) *error = saved.error->toString();
    return false;
  }
  dropRecoverableRoute();
  return true;
}

void TeachController::dropRecoverableRoute() { QDir(journalFolder_).removeRecursively(); }

}  // namespace retrace::ui
