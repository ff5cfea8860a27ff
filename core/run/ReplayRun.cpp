#include "core/run/ReplayRun.h"
#include "core/run/ReplayMethods.h"

#include <QCoreApplication>
#include <QDir>
#include <QJsonDocument>
#include <cmath>

#include "core/AtomicFile.h"
#include "core/Logging.h"
#include "core/dataset/DatasetRecorder.h"
#include "core/route/Route.h"
#include "core/run/Rig.h"

namespace retrace::run {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ReplayRun)
};
}  // namespace

void runToEnd(ReplayRun& run, const std::function<void(const homing::TelemetryRow&)>& sink) {
  if (!run.ready()) return;
  run.start();
  while (!run.ended()) {
    const ReplayStep step = run.step();
    if (step.telemetry && sink) sink(*step.telemetry);
    if (!step.fault.isEmpty()) run.end(Tr::tr("stopped by a fault: %1").arg(step.fault));
  }
}

QString ReplayRun::operatorStopText() { return Tr::tr("stopped by the operator"); }

ReplayRun::ReplayRun(Rig& rig, const route::Route& route, ReplayRunSettings settings)
    : rig_(rig), route_(route), settings_(std::move(settings)) {
  report_.world = settings_.world.isEmpty() ? rig_.worldPath() : settings_.world;
  report_.route = settings_.routeName.isEmpty() ? route_.name : settings_.routeName;
  report_.method = settings_.method;
  for (size_t i = 0; i < route_.waypoints.size(); ++i) {
    homing::WaypointResult w;
    w.index = int(i);
    w.kind = route::waypointKindName(route_.waypoints[i].kind);
    report_.waypoints.push_back(w);
  }
  timeout_s_ = settings_.timeout_s > 0 ? settings_.timeout_s
                                       : 120.0 + 60.0 * double(route_.waypoints.size()) +
                                             20.0 * route_.taughtLength_m();
  // Put where the teaching started (the simulator's default start), MVH may place the taught
  // poses from the start on.
  if (const auto taught = route::teachingStart(route_); taught && settings_.start) {
    settings_.engine.startsAtTeachingStart =
        std::hypot(settings_.start->x_m - taught->x_m, settings_.start->z_m - taught->z_m) < 0.01 &&
        std::abs(wrapDeg(settings_.start->heading_deg - taught->heading_deg)) < 0.5;
  }
  QString why;
  std::unique_ptr<homing::ReplayMethod> method =
      makeReplayMethod(settings_.method, route_, settings_, &why);
  if (!method) {
    error_ = report_.failure = why;
    return;
  }
  if (settings_.start && !rig_.placeRobot(*settings_.start, &why)) {
    error_ = report_.failure = Tr::tr("the camera did not open: %1").arg(why);
    return;
  }
  method_ = std::move(method);
  last_ = where();
}

ReplayRun::~ReplayRun() {
  if (started_ && !ended_) end(Tr::tr("the replay was abandoned"));
}

Pose2D ReplayRun::where() const {
  return rig_.groundTruth().value_or(rig_.robot().odometry().pose);
}

double ReplayRun::elapsed_s() const { return started_ ? rig_.time_s() - start_s_ : 0.0; }

void ReplayRun::start() {
  if (!ready() || started_) return;
  started_ = true;
  start_s_ = rig_.time_s();
  last_ = where();
  if (!settings_.outputFolder.isEmpty()) {
    csv_ = std::make_unique<homing::TelemetryCsvWriter>();
    if (!QDir().mkpath(settings_.outputFolder)) {
      outputError_ = Tr::tr("%1: the folder cannot be created").arg(settings_.outputFolder);
      csv_.reset();
    } else if (!csv_->open(QDir(settings_.outputFolder).filePath(QStringLiteral("telemetry.csv")),
                           &outputError_)) {
      csv_.reset();
    }
    if (!outputError_.isEmpty()) qCWarning(lcHoming).noquote() << "replay output:" << outputError_;
  }
}

void ReplayRun::hold(bool sendStop) {
  if (ended_) return;
  finishStep(rig_, settings_.timing, rig_.time_s(),
             sendStop ? std::optional<Twist>(Twist{}) : std::nullopt);
}

ReplayStep ReplayRun::step() {
  ReplayStep out;
  if (!ready() || ended_) {
    out.ended = ended_;
    return out;
  }
  if (!started_) start();
  const double t = rig_.time_s();
  if (measurePending_ >= 0 && rig_.atRest()) {
    measure(measurePending_, rig_.groundTruth());
    measurePending_ = -1;
    if (homingFinished_) {
      end({});
      out.ended = true;
      return out;
    }
  }
  if (homingFinished_) {  // aligned: at rest before the final measurement
    finishStep(rig_, settings_.timing, t, Twist{});
    return out;
  }
  const RobotStatus status = rig_.robot().status();
  if (status.fault != RobotFault::None && status.fault != RobotFault::Collision) {
    // A pulled cable or a dropped wheel: stop, on the same target, until stepped again.
    rig_.command(0.0, 0.0);
    finishStep(rig_, settings_.timing, t, std::nullopt);
    out.fault = status.faultMessage;
    return out;
  }
  std::optional<Frame> frame = rig_.grab();
  if (!frame) {
    if (rig_.simulated()) {
      end(Tr::tr("the camera gave no frame"));
      out.ended = true;
    } else if (rig_.cameraStalled()) {  // a live camera stopped delivering: the robot waits
      rig_.command(0.0, 0.0);
      finishStep(rig_, settings_.timing, t, std::nullopt);
      out.fault = Tr::tr("the camera delivers no frames");
    } else {  // no new frame yet: the command in force stays for one more period
      finishStep(rig_, settings_.timing, t, std::nullopt);
    }
    return out;
  }

  out.target = method_->target();
  const Pose2D odometry = rig_.robot().odometry().pose;
  const homing::ReplayMethodStep step = method_->step(frame->image, t, odometry);
  homing::TelemetryRow row;
  row.record = step.record;
  row.groundTruth = rig_.groundTruth();
  row.odometry = odometry;
  if (csv_) csv_->write(row);
  if (settings_.recorder) record(t, *frame, row, step.decision.command);
  out.telemetry = row;
  out.frame = std::move(frame);

  noteArrival(step, row.groundTruth);
  if (step.decision.state == homing::HomingState::Finished) {
    // Aligned: measure the final waypoint again, heading included, once at rest.
    homingFinished_ = true;
    measurePending_ = int(route_.waypoints.size()) - 1;
  } else if (step.decision.state == homing::HomingState::Lost) {
    end(Tr::tr("lost at waypoint %1: %2")
            .arg(step.decision.waypoint + 1)
            .arg(QString::fromUtf8(step.decision.reason)));
    out.ended = true;
    return out;
  }
  finishStep(rig_, settings_.timing, t,
             Twist{step.decision.command.v_mps, step.decision.command.w_dps});
  const Pose2D now = where();
  report_.distance_m += std::hypot(now.x_m - last_.x_m, now.z_m - last_.z_m);
  last_ = now;
  if (rig_.robot().status().fault == RobotFault::Collision) {
    end(Tr::tr("collision: %1").arg(rig_.robot().status().faultMessage));
  } else if (elapsed_s() > timeout_s_) {
    end(Tr::tr("timed out after %1 s at waypoint %2").arg(timeout_s_).arg(method_->target() + 1));
  }
  out.ended = ended_;
  return out;
}

void ReplayRun::noteArrival(const homing::ReplayMethodStep& step,
                            const std::optional<Pose2D>& truth) {
  // A stop waypoint is measured again where the robot settled after backing up its overshoot.
  measure(step.decision.settledWaypoint, truth);
  if (!step.decision.arrived) return;
  const int i = step.decision.arrivedWaypoint;
  if (i < 0 || i >= int(report_.waypoints.size())) return;
  homing::WaypointResult& w = report_.waypoints[size_t(i)];
  w.reached = true;
  w.arrival_time_s = elapsed_s();
  measure(i, truth);
}

void ReplayRun::measure(int i, const std::optional<Pose2D>& truth) {
  if (i < 0 || i >= int(report_.waypoints.size()) || !truth) return;
  const route::Waypoint& taught = route_.waypoints[size_t(i)];
  if (taught.groundTruth) {
    homing::measureWaypointError(report_.waypoints[size_t(i)], *truth, *taught.groundTruth);
  }
}

void ReplayRun::record(double t_s, const Frame& frame, const homing::TelemetryRow& row,
                       const homing::DriveCommand& command) {
  dataset::DatasetRecorder& recorder = *settings_.recorder;
  if (!recorder.recording()) return;
  recorder.addFrame(frame.image, t_s, frame.seq);
  if (row.odometry) recorder.addOdometry(t_s, *row.odometry);
  if (row.groundTruth) recorder.addGroundTruth(t_s, *row.groundTruth);
  recorder.addTelemetry(row);
  recorder.addCommand(t_s, command.v_mps, command.w_dps);
}

void ReplayRun::end(const QString& failure) {
  if (ended_ || !ready()) return;
  ended_ = true;
  rig_.command(0.0, 0.0);
  rig_.robot().stop();
  if (!started_) start_s_ = rig_.time_s();
  started_ = true;
  report_.failure = failure;
  report_.duration_s = rig_.time_s() - start_s_;
  report_.collisions = rig_.collisionCount();
  bool all = true;
  for (const auto& w : report_.waypoints) all = all && w.reached;
  report_.success = failure.isEmpty() && homingFinished_ && all;
  if (report_.failure.isEmpty() && !report_.success) {
    report_.failure = Tr::tr("not every waypoint was reached");
  }
  QString error;
  if (csv_ && !csv_->close(&error)) outputError_ = error;
  csv_.reset();
  if (!settings_.outputFolder.isEmpty() && QDir(settings_.outputFolder).exists()) {
    if (!writeFileAtomically(QDir(settings_.outputFolder).filePath(QStringLiteral("report.json")),
                             QJsonDocument(report_.toJson()).toJson(), &error)) {
      outputError_ = error;
    }
  }
  if (!outputError_.isEmpty()) qCWarning(lcHoming).noquote() << "replay output:" << outputError_;
  qCInfo(lcHoming) << "replay" << (report_.success ? "succeeded" : "failed") << "after"
                   << report_.duration_s << "s" << report_.failure;
}

}  // namespace retrace::run
