#include "ui/controllers/TeachWorker.h"

#include <QCoreApplication>
#include <QDir>
#include <cmath>

#include "core/route/RouteJournal.h"
#include "core/route/RouteStorage.h"
#include "core/run/Rig.h"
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
  journaled_ = 0;
  pending_ = Pending::None;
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
  if (session_ && session_->started() && pending_ == Pending::None) pending_ = Pending::Stop;
}

void TeachWorker::finish(const QString& destination) {
  if (!session_ || !session_->started()) {
    emit saveFailed(tr("nothing taught yet: drive the robot first"));
    return;
  }
  destination_ = destination;
  pending_ = Pending::Final;
}

void TeachWorker::discard() {
  if (journal_) journal_->discard();
  journal_.reset();
  session_.reset();
  pending_ = Pending::None;
  emit teachingChanged(false);
}

void TeachWorker::tearDown() {
  // The journal stays on disk after a quit while teaching: the next start offers to recover it.
  journal_.reset();
  session_.reset();
}

void TeachWorker::controlStep() {
  run::Rig& r = rig();
  const double t = r.time_s();
  const auto grabbed = r.grab();
  if (!grabbed) {
    run::finishStep(r, settings().timing, t, Twist{});
    return;
  }
  const cv::Mat& image = grabbed->image;
  const Pose2D odometry = r.robot().odometry().pose;
  const std::optional<Pose2D> truth = r.groundTruth();
  if (session_) {
    if (pending_ != Pending::None && r.atRest()) {
      if (pending_ == Pending::Stop) {
        session_->markStop(image, t, odometry, truth);
        pending_ = Pending::None;
      } else {
        completeFinish(image, t);
      }
    } else if (pending_ == Pending::None) {
      session_->onFrame(image, t, motionOf(v_mps_, w_dps_), odometry, truth);
    }
    if (session_) syncJournal();
  }
  emit frame(matToQImage(image), session_ ? session_->lastMatches() : -1);
  const bool stopping = pending_ != Pending::None;
  run::finishStep(r, settings().timing, t, stopping ? Twist{} : Twist{v_mps_, w_dps_});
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
  }
  journaled_ = count;
  const cv::Mat& reference = session_->currentReference();
  const QString key = QStringLiteral("%1:%2").arg(quintptr(reference.data)).arg(count);
  if (!reference.empty() && key != lastReferenceKey_) {
    lastReferenceKey_ = key;
    emit referenceChanged(matToQImage(reference));
  }
}

void TeachWorker::completeFinish(const cv::Mat& image, double t_s) {
  session_->finish(image, t_s, rig().robot().odometry().pose, rig().groundTruth());
  pending_ = Pending::None;
  route::Route route = session_->route();
  route.world = rig().worldPath();
  route.teaching = QJsonObject{{"method", "gui"}, {"duration_s", t_s}};
  const route::SaveResult result = route::RouteStorage::save(route, destination_);
  if (!result.ok()) {
    emit saveFailed(result.error->toString());
    return;  // the session and its journal stay, so nothing is lost
  }
  if (journal_) journal_->discard();
  journal_.reset();
  const int count = int(route.waypoints.size());
  session_.reset();
  emit saved(destination_, count);
  emit teachingChanged(false);
}

}  // namespace retrace::ui
