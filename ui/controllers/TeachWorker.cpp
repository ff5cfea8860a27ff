#include "ui/controllers/TeachWorker.h"

#include <QCoreApplication>
#include <QDir>
#include <cmath>

#include "core/route/RouteJournal.h"
#include "core/route/RouteStorage.h"
#include "core/run/Rig.h"
#include "core/run/TeachRun.h"
#include "core/teach/TeachSession.h"
#include "ui/ImageConversion.h"
#include "ui/Logging.h"

namespace retrace::ui {

namespace {

teach::TeachMotion motionOf(double v_mps, double w_dps) {
  if (std::abs(v_mps) > 0.005) return teach::TeachMotion::Driving;
  if (std::abs(w_dps) > 0.05) return teach::TeachMotion::Rotating;
  return teach::TeachMotion::Halted;
}
}  // namespace

TeachWorker::TeachWorker(RigSettings settings, QObject* parent)
    : RigWorker(std::move(settings), parent) {}

TeachWorker::~TeachWorker() = default;

void TeachWorker::setDrive(double v_mps, double w_dps) {
  v_mps_ = v_mps;
  w_dps_ = w_dps;
}

void TeachWorker::startTeaching(const QString& routeName, const QString& journalFolder) {
  if (!hasRig() || session_) return;
  teach::TeachSessionSettings settings;
  settings.drop_close_intermediate = false;  // the operator saw every capture in the strip
  session_ = std::make_unique<teach::TeachSession>(rig().cameraModel(), settings, routeName);
  recorder_ = std::make_unique<run::SessionRecorder>(*session_);
  run_ = std::make_unique<run::TeachRun>(rig(), *recorder_, this->settings().timing);
  journaled_ = 0;
  request_ = Request::None;
  lastReferenceKey_.clear();
  if (!journalFolder.isEmpty()) {
    if (QDir(journalFolder).exists()) QDir(journalFolder).removeRecursively();
    journal_ = std::make_unique<route::RouteJournal>(journalFolder);
    route::Route header = session_->route();
    header.world = rig().worldPath();
    if (const auto error = journal_->begin(header)) {
      qCWarning(lcUi) << "no autosave while teaching:" << error->toString();
      journal_.reset();
    }
  }
  emit teachingChanged(true);
}

void TeachWorker::markWaypoint() {
  if (session_ && session_->started() && !run_->pending()) request_ = Request::Stop;
}

void TeachWorker::finish(const QString& destination) {
  if (!session_ || !session_->started()) {
    emit saveFailed(tr("nothing taught yet: drive the robot first"));
    return;
  }
  destination_ = destination;
  if (session_->finished()) {  // captured, but the last save failed: save again
    completeFinish(session_->route().waypoints.back().t_s);
    return;
  }
  request_ = Request::Final;
}

void TeachWorker::discard() {
  if (journal_) journal_->discard();
  journal_.reset();
  endSession();
  emit teachingChanged(false);
}

void TeachWorker::endSession() {
  run_.reset();
  recorder_.reset();
  session_.reset();
  request_ = Request::None;
}

void TeachWorker::tearDown() {
  // The journal stays on disk after a quit while teaching: the next start offers to recover it.
  journal_.reset();
  endSession();
}

void TeachWorker::controlStep() {
  run::Rig& r = rig();
  const run::TeachInput input{Twist{v_mps_, w_dps_}, motionOf(v_mps_, w_dps_),
                              request_ == Request::Stop, request_ == Request::Final};
  if (!run_ || run_->finished()) {  // driving without teaching: the same pace, nothing recorded
    const double t = r.time_s();
    const auto grabbed = r.grab();
    r.command(grabbed ? input.twist : Twist{});
    r.advanceTo(t + settings().timing.control_period_s);
    if (grabbed) emit frame(matToQImage(grabbed->image), -1);
    return;
  }
  const bool wasPending = run_->pending();
  const double t = r.time_s();
  const run::TeachStep step = run_->step(input);
  if (!wasPending && step.frame) request_ = Request::None;  // the run took it
  if (step.finished) {
    completeFinish(t);
  } else {
    syncJournal();
  }
  if (step.frame) {
    emit frame(matToQImage(step.frame->image), session_ ? session_->lastMatches() : -1);
  }
}

void TeachWorker::syncJournal() {
  const route::Route& route = session_->route();
  const int count = int(route.waypoints.size());
  if (count < journaled_) journaled_ = count;  // the session replaced its last waypoint
  for (int i = journaled_; i < count; ++i) {
    const route::Waypoint& w = route.waypoints[i];
    if (journal_) {
      if (const auto error = journal_->append(w)) {
        qCWarning(lcUi) << "autosave:" << error->toString();
      }
    }
    emit waypointCaptured(i, matToQImage(w.image), route::waypointKindName(w.kind));
    for (const teach::ViewWarning& warning : session_->warnings()) {
      if (warning.waypoint == i) emit viewWarning(i, teach::viewWarningText(warning));
    }
  }
  journaled_ = count;
  const cv::Mat& reference = session_->currentReference();
  const QString key = QStringLiteral("%1:%2").arg(quintptr(reference.data)).arg(count);
  if (!reference.empty() && key != lastReferenceKey_) {
    lastReferenceKey_ = key;
    emit referenceChanged(matToQImage(reference));
  }
}

void TeachWorker::completeFinish(double t_s) {
  route::Route route = session_->route();
  route.world = rig().worldPath();
  route.teaching = QJsonObject{{"method", "gui"}, {"duration_s", t_s}};
  const route::SaveResult result = route::RouteStorage::save(route, destination_);
  if (!result.ok()) {
    emit saveFailed(result.error->toString());
    return;  // the session and its journal stay, so nothing is lost; Finish tries again
  }
  if (journal_) journal_->discard();
  journal_.reset();
  const int count = int(route.waypoints.size());
  endSession();
  emit saved(destination_, count);
  emit teachingChanged(false);
}

}  // namespace retrace::ui
