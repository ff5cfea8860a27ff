#include "ui/controllers/ReplayWorker.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>
#include <cmath>

#include "core/homing/CachedReferences.h"
#include "core/homing/TelemetryCsv.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/MatchDrawing.h"
#include "core/vision/MotionEstimator.h"
#include "hardware/Robot.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimRobot.h"
#include "hardware/sim/Simulation.h"
#include "ui/ImageConversion.h"
#include "ui/Logging.h"
#include "ui/controllers/SimRig.h"

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ReplayRoute)
};
}  // namespace

QStringList replayMethods() { return homing::replayMethodNames(); }

QString replayRouteProblem(const QString& method, const route::Route& route,
                           const QString& routeName) {
  if (!replayMethods().contains(method)) {
    return Tr::tr("unknown replay method '%1'").arg(method);
  }
  if (route.waypoints.empty()) {
    return Tr::tr("The route %1 has no waypoints.").arg(routeName);
  }
  const bool qvnRoute = route.teaching.value("method").toString() == QLatin1String("qvn");
  if (homing::replayMethodNeedsQvnRoute(method)) {
    if (!qvnRoute || !route.teaching.contains("qvn_segments")) {
      return Tr::tr(
                 "The route %1 has no QVN milestones, which %2 needs. Teach a route for QVN with "
                 "'retrace teach --method qvn', or choose mvh, mvh-disp or evh.")
          .arg(routeName, method);
    }
  } else if (qvnRoute) {
    return Tr::tr(
               "The route %1 was taught for QVN (milestones, no waypoints to home to), which %2 "
               "cannot replay. Choose qvn, or teach a route in Teach mode or with 'retrace teach'.")
        .arg(routeName, method);
  }
  return {};
}

TelemetryFields telemetryFieldsOf(const QString& method) {
  TelemetryFields f;
  if (method == QLatin1String("qvn")) {
    f.inliers = false;
    f.phi = false;
    f.arrivalThreshold = false;
  } else if (method == QLatin1String("evh")) {
    f.arrivalThreshold = false;  // EVH arrives on mean |Δu,Δv|, not on mean |Δv|
  }
  return f;
}

ReplayWorker::ReplayWorker(RigSettings settings, route::Route route, ReplayOptions options,
                           QObject* parent)
    : RigWorker(std::move(settings), parent),
      route_(std::move(route)),
      options_(std::move(options)) {}

ReplayWorker::~ReplayWorker() = default;

QString ReplayWorker::operatorStopText() { return tr("stopped by the operator"); }

bool ReplayWorker::setUp(QString* error) {
  const QString problem = replayRouteProblem(options_.method, route_, route_.name);
  if (!problem.isEmpty()) {
    *error = problem;
    return false;
  }
  homing::ReplayMethodSettings settings;
  // The maximum speed caps each method's own speed: MVH's and EVH's maximum, QVN's fixed speed
  // (which must stay near the teaching speed, its milestones are taken in time).
  const double cap = options_.max_speed_mps;
  settings.engine.mvh.max_speed_mps = std::min(settings.engine.mvh.max_speed_mps, cap);
  settings.evh.max_speed_mps = std::min(settings.evh.max_speed_mps, cap);
  settings.qvn.speed_mps = std::min(settings.qvn.speed_mps, cap);
  vision::FeatureExtractorParams features = settings.engine.vision.features;
  if (!options_.routeFolder.isEmpty()) {
    references_ = homing::cachedReferences(options_.routeFolder, route_, features);
  } else {
    features.type = route_.features;
    vision::FeatureExtractor extractor(features);
    for (const route::Waypoint& w : route_.waypoints) {
      references_.push_back(vision::ReferenceFeatures::fromImage(w.image, extractor));
    }
  }
  if (!homing::replayMethodNeedsQvnRoute(options_.method) && options_.method != "evh") {
    settings.references = references_;  // MVH's: extracted once, shared with the pictures
  }
  // In the simulator the robot is put at the replay's start; a real robot starts where it stands.
  sim::SimReplaySetUp s = rig().simulated()
                              ? sim::setUpSimReplay(rig().simulation(), route_, options_.method,
                                                    settings, options_.start)
                              : sim::setUpReplay(QString(), route_, options_.method, settings);
  if (!s.method) {
    *error = s.report.failure;
    return false;
  }
  method_ = std::move(s.method);
  report_ = std::move(s.report);
  timeout_s_ = s.timeout_s;
  last_ = rig().groundTruth().value_or(rig().robot().odometry().pose);
  vision::MotionEstimatorSettings vision = settings.engine.vision;
  vision.features.type = route_.features;
  drawEstimator_ = std::make_unique<vision::MotionEstimator>(route_.camera, vision);
  return true;
}

void ReplayWorker::setState(RunState state) {
  if (state == state_) return;
  state_ = state;
  emit stateChanged(state);
}

void ReplayWorker::start() {
  if (!hasRig() || state_ != RunState::Idle) return;
  if (!options_.outputFolder.isEmpty()) {
    QString error;
    csv_ = std::make_unique<homing::TelemetryCsvWriter>();
    if (!QDir().mkpath(options_.outputFolder) ||
        !csv_->open(QDir(options_.outputFolder).filePath(QStringLiteral("telemetry.csv")),
                    &error)) {
      qCWarning(lcUi) << "telemetry not saved:" << options_.outputFolder << error;
      csv_.reset();
    }
  }
  start_s_ = rig().time_s();
  setState(RunState::Running);
  resumeStepping();
}

bool ReplayWorker::wantsSteps() const {
  // Time starts with the replay and stops at its end, so that runs are repeatable.
  return state_ != RunState::Idle && state_ != RunState::Finished;
}

void ReplayWorker::pause() {
  if (state_ != RunState::Running || !hasRig()) return;
  rig().command(0.0, 0.0);
  setState(RunState::Paused);
}

void ReplayWorker::resume() {
  if (!hasRig()) return;
  // Also clears a latched fault (a lost link once the robot answers again); a fault that
  // persists pauses the replay again at the next step.
  if (state_ == RunState::EmergencyStopped || rig().robot().status().fault != hw::RobotFault::None)
    clearEmergencyStop();
  if (state_ == RunState::Paused || state_ == RunState::EmergencyStopped) {
    setState(RunState::Running);
  }
}

void ReplayWorker::stop() {
  if (state_ == RunState::Idle || state_ == RunState::Finished || !hasRig()) return;
  method_->stop();
  complete(operatorStopText());
}

void ReplayWorker::onEmergencyStop() {
  if (state_ == RunState::Running || state_ == RunState::Paused) {
    setState(RunState::EmergencyStopped);
  }
}

void ReplayWorker::tearDown() {
  if (state_ != RunState::Idle && state_ != RunState::Finished) {
    complete(tr("the application quit during the replay"));
  }
}

void ReplayWorker::controlStep() {
  SimRig& r = rig();
  const double t = r.time_s();
  if (state_ == RunState::Idle || state_ == RunState::Finished) return;
  if (state_ == RunState::EmergencyStopped) {
    r.finishStep(t, std::nullopt);
    return;
  }
  if (state_ == RunState::Paused) {
    r.finishStep(t, sim::Twist{});
    return;
  }
  const hw::RobotStatus status = r.robot().status();
  if (status.fault != hw::RobotFault::None && status.fault != hw::RobotFault::Collision) {
    // A pulled cable or a dropped wheel: stop and wait for the operator, on the same target.
    r.command(0.0, 0.0);
    setState(RunState::Paused);
    emit pausedByFault(status.faultMessage);
    r.finishStep(t, std::nullopt);
    return;
  }
  const auto frame = r.grab();
  if (!frame) {
    complete(tr("the camera gave no frame"));
    return;
  }
  if (measurePending_ >= 0 && r.atRest()) {
    const route::Waypoint& w = route_.waypoints[measurePending_];
    if (w.groundTruth && r.groundTruth()) {
      homing::measureWaypointError(report_.waypoints[measurePending_], *r.groundTruth(),
                                   *w.groundTruth);
    }
    measurePending_ = -1;
    if (homingFinished_) {
      complete({});
      return;
    }
  }
  if (homingFinished_) {
    r.finishStep(t, sim::Twist{});
    return;
  }

  const int target = method_->target();
  const homing::ReplayMethodStep step = method_->step(frame->image, t);
  homing::TelemetryRow row;
  row.record = step.record;
  row.groundTruth = r.groundTruth();
  row.odometry = r.robot().odometry().pose;
  if (csv_) csv_->write(row);
  emit telemetry(row);
  if (options_.drawEvery > 0 && ++sinceDraw_ >= options_.drawEvery) {
    sinceDraw_ = 0;
    emitMatchPicture(frame->image, target);
  }

  sim::noteReplayStep(report_, route_, step, row.groundTruth, t - start_s_);
  if (step.decision.state == homing::HomingState::Finished) {
    homingFinished_ = true;
    measurePending_ = int(route_.waypoints.size()) - 1;
  } else if (step.decision.state == homing::HomingState::Lost) {
    complete(tr("lost at waypoint %1: %2")
                 .arg(step.decision.waypoint + 1)
                 .arg(QString::fromUtf8(step.decision.reason)));
    return;
  }
  r.finishStep(t, sim::Twist{step.decision.command.v_mps, step.decision.command.w_dps});
  const Pose2D now = r.groundTruth().value_or(r.robot().odometry().pose);
  report_.distance_m += std::hypot(now.x_m - last_.x_m, now.z_m - last_.z_m);
  last_ = now;
  if (r.robot().status().fault == hw::RobotFault::Collision) {
    complete(tr("collision: %1").arg(r.robot().status().faultMessage));
  } else if (r.time_s() - start_s_ > timeout_s_) {
    complete(tr("timed out after %1 s at waypoint %2").arg(timeout_s_).arg(method_->target() + 1));
  }
}

void ReplayWorker::emitMatchPicture(const cv::Mat& frame, int target) {
  if (target < 0 || target >= int(references_.size())) return;
  const vision::ReferenceFeatures& reference = references_[size_t(target)];
  const vision::FeatureSet current = drawEstimator_->extract(frame);
  const vision::MotionResult m = drawEstimator_->estimate(current, frame.size(), reference);
  std::vector<cv::Point2f> a, b;
  std::vector<unsigned char> mask;
  const auto& refPoints = reference.points();
  for (size_t i = 0; i < m.matches.size(); ++i) {
    const cv::DMatch& d = m.matches[i];
    if (d.queryIdx < 0 || d.queryIdx >= int(current.keypoints.size()) || d.trainIdx < 0 ||
        d.trainIdx >= int(refPoints.size())) {
      continue;
    }
    a.push_back(current.keypoints[d.queryIdx].pt);
    b.push_back(refPoints[d.trainIdx]);
    mask.push_back(i < m.inlierMask.size() ? m.inlierMask[i] : 0);
  }
  const cv::Mat picture =
      vision::drawMatchPicture(frame, route_.waypoints[target].image, a, b, mask);
  emit matchPicture(matToQImage(picture), target);
}

void ReplayWorker::complete(const QString& failure) {
  SimRig& r = rig();
  r.command(0.0, 0.0);
  r.robot().stop();
  report_.failure = failure;
  report_.duration_s = r.time_s() - start_s_;
  report_.collisions = r.collisionCount();
  bool all = true;
  for (const auto& w : report_.waypoints) all = all && w.reached;
  report_.success = failure.isEmpty() && homingFinished_ && all;
  if (report_.failure.isEmpty() && !report_.success)
    report_.failure = tr("not every waypoint was reached");
  QString error;
  if (csv_ && !csv_->close(&error)) qCWarning(lcUi) << "telemetry:" << error;
  csv_.reset();
  if (!options_.outputFolder.isEmpty()) {
    QSaveFile file(QDir(options_.outputFolder).filePath(QStringLiteral("report.json")));
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(QJsonDocument(report_.toJson()).toJson()) < 0 || !file.commit()) {
      qCWarning(lcUi) << "report not saved:" << file.fileName() << file.errorString();
    }
  }
  setState(RunState::Finished);
  qCInfo(lcUi) << "replay" << (report_.success ? "succeeded" : "failed") << report_.failure;
  emit finished(report_, options_.outputFolder);
}

}  // namespace retrace::ui
