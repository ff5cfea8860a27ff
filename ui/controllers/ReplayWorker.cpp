#include "ui/controllers/ReplayWorker.h"
#include "core/run/ReplayMethods.h"

#include <QCoreApplication>
#include <QDir>
#include <algorithm>
#include <cmath>

#include "core/homing/CachedReferences.h"
#include "core/run/ReplayRun.h"
#include "core/run/Rig.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/MatchDrawing.h"
#include "core/vision/MotionEstimator.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimulatedRig.h"
#include "hardware/sim/Simulation.h"
#include "ui/ImageConversion.h"
#include "ui/Logging.h"

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ReplayRoute)
};
}  // namespace

QStringList replayMethods() { return run::replayMethodNames(); }

QString replayRouteProblem(const QString& method, const route::Route& route,
                           const QString& routeName) {
  if (!replayMethods().contains(method)) {
    return Tr::tr("unknown replay method '%1'").arg(method);
  }
  if (route.waypoints.empty()) {
    return Tr::tr("The route %1 has no waypoints.").arg(routeName);
  }
  const bool qvnRoute = route.teaching.value("method").toString() == QLatin1String("qvn");
  if (run::replayMethodInfo(method)->needsQvnRoute) {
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

ReplayWorker::ReplayWorker(RigSettings settings, route::Route route, ReplayOptions options,
                           QObject* parent)
    : RigWorker(std::move(settings), parent),
      route_(std::move(route)),
      options_(std::move(options)) {}

ReplayWorker::~ReplayWorker() = default;

QString ReplayWorker::operatorStopText() { return run::ReplayRun::operatorStopText(); }

bool ReplayWorker::setUp(QString* error) {
  const QString problem = replayRouteProblem(options_.method, route_, route_.name);
  if (!problem.isEmpty()) {
    *error = problem;
    return false;
  }
  run::ReplayRunSettings settings;
  settings.method = options_.method;
  settings.timing = this->settings().timing;
  settings.outputFolder = options_.outputFolder;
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
  if (run::replayMethodInfo(options_.method)->usesReferenceFeatures) {
    settings.references = references_;  // MVH's: extracted once, shared with the pictures
  }
  // In the simulator the robot is put at the replay's start; a real robot starts where it stands.
  if (auto* simulated = dynamic_cast<sim::SimulatedRig*>(&rig())) {
    settings.start =
        options_.start.value_or(sim::defaultReplayStart(simulated->simulation().world(), route_));
  }
  run_ = std::make_unique<run::ReplayRun>(rig(), route_, std::move(settings));
  if (!run_->ready()) {
    *error = run_->error();
    run_.reset();
    return false;
  }
  vision::MotionEstimatorSettings vision = run_->settings().engine.vision;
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
  if (!hasRig() || !run_ || state_ != RunState::Idle) return;
  run_->start();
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
  if (state_ == RunState::EmergencyStopped || rig().robot().status().fault != run::RobotFault::None)
    clearEmergencyStop();
  if (state_ == RunState::Paused || state_ == RunState::EmergencyStopped) {
    setState(RunState::Running);
  }
}

void ReplayWorker::stop() {
  if (state_ == RunState::Idle || state_ == RunState::Finished || !run_) return;
  run_->method().stop();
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
  run_.reset();
}

void ReplayWorker::controlStep() {
  if (!run_ || state_ == RunState::Idle || state_ == RunState::Finished) return;
  if (state_ == RunState::EmergencyStopped) {
    run_->hold(false);
    return;
  }
  if (state_ == RunState::Paused) {
    run_->hold(true);
    return;
  }
  const run::ReplayStep step = run_->step();
  if (!step.fault.isEmpty()) {
    // A pulled cable or a dropped wheel: the robot stopped; wait for the operator.
    setState(RunState::Paused);
    emit pausedByFault(step.fault);
    return;
  }
  if (step.telemetry) {
    emit telemetry(*step.telemetry);
    if (options_.drawEvery > 0 && ++sinceDraw_ >= options_.drawEvery && step.frame) {
      sinceDraw_ = 0;
      emitMatchPicture(step.frame->image, step.target);
    }
  }
  if (step.ended) complete(run_->report().failure);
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
  if (!run_->ended()) run_->end(failure);
  const homing::ReplayReport& report = run_->report();
  setState(RunState::Finished);
  qCInfo(lcUi) << "replay" << (report.success ? "succeeded" : "failed") << report.failure;
  emit finished(report, options_.outputFolder);
}

}  // namespace retrace::ui
