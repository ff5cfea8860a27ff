#include "hardware/sim/SimReplayRun.h"
#include "hardware/Camera.h"

#include <QCoreApplication>
#include <cmath>

#include "core/dataset/DatasetRecorder.h"
#include "core/route/Route.h"
#include "hardware/Logging.h"
#include "hardware/sim/Simulation.h"

namespace retrace::sim {

namespace {
bool atRest(const SimRobot& robot) {
  const auto twist = robot.actualTwist();
  return std::abs(twist.v_mps) < 1e-4 && std::abs(twist.w_dps) < 1e-3;
}

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are SimReplay::tr("...").
struct SimReplay {
  Q_DECLARE_TR_FUNCTIONS(SimReplay)
};

/// One step into the dataset; queued only, the recorder writes on its own thread.
void record(dataset::DatasetRecorder& recorder, double t, const hw::Frame& frame,
            const homing::TelemetryRow& row, const homing::DriveCommand& command) {
  if (!recorder.recording()) return;
  recorder.addFrame(frame.image, t, frame.seq);
  if (row.odometry) recorder.addOdometry(t, *row.odometry);
  if (row.groundTruth) recorder.addGroundTruth(t, *row.groundTruth);
  recorder.addTelemetry(row);
  recorder.addCommand(t, command.v_mps, command.w_dps);
}
}  // namespace

Pose2D defaultReplayStart(const World& world, const route::Route& route) {
  const QJsonObject& t = route.teaching;
  if (t.contains("start_x_m") && t.contains("start_z_m") && t.contains("start_heading_deg")) {
    return {t["start_x_m"].toDouble(), t["start_z_m"].toDouble(),
            t["start_heading_deg"].toDouble()};
  }
  if (world.route) return world.route->start;
  if (!route.waypoints.empty()) {
    return route.waypoints.front().groundTruth.value_or(route.waypoints.front().odometry);
  }
  return {};
}

SimReplaySetUp setUpReplay(const QString& worldPath, const route::Route& route,
                           const QString& methodName, const homing::ReplayMethodSettings& settings,
                           double timeout_s) {
  SimReplaySetUp s;
  homing::ReplayReport& report = s.report;
  report.world = worldPath;
  report.route = route.name;
  report.method = methodName;
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    homing::WaypointResult w;
    w.index = int(i);
    w.kind = route::waypointKindName(route.waypoints[i].kind);
    report.waypoints.push_back(w);
  }
  s.timeout_s = timeout_s > 0
                    ? timeout_s
                    : 120.0 + 60.0 * double(route.waypoints.size()) + 20.0 * route.taughtLength_m();
  QString methodError;
  s.method = homing::makeReplayMethod(methodName, route, settings, &methodError);
  if (!s.method) report.failure = methodError;
  return s;
}

SimReplaySetUp setUpSimReplay(Simulation& sim, const route::Route& route, const QString& methodName,
                              const homing::ReplayMethodSettings& settings,
                              const std::optional<Pose2D>& start, double timeout_s) {
  SimReplaySetUp s = setUpReplay(sim.world().sourcePath, route, methodName, settings, timeout_s);
  if (!s.method) return s;
  s.start = start.value_or(defaultReplayStart(sim.world(), route));
  QString cameraError;
  s.camera = sim.startAt(s.start, &cameraError);
  if (!s.camera) {
    s.method.reset();
    s.report.failure = SimReplay::tr("the camera did not open: %1").arg(cameraError);
  }
  return s;
}

void noteReplayStep(homing::ReplayReport& report, const route::Route& route,
                    const homing::ReplayMethodStep& step, const std::optional<Pose2D>& groundTruth,
                    double elapsed_s) {
  if (!step.decision.arrived) return;
  const int i = step.decision.arrivedWaypoint;
  if (i < 0 || i >= int(report.waypoints.size()) || i >= int(route.waypoints.size())) return;
  homing::WaypointResult& w = report.waypoints[size_t(i)];
  w.reached = true;
  w.arrival_time_s = elapsed_s;
  const route::Waypoint& taught = route.waypoints[size_t(i)];
  if (taught.groundTruth && groundTruth) {
    homing::measureWaypointError(w, *groundTruth, *taught.groundTruth);
  }
}

homing::ReplayReport runSimReplay(const World& world, const route::Route& route,
                                  const SimReplaySettings& settings, const TelemetrySink& sink) {
  SimRobotSettings robotSettings;
  robotSettings.odometry_seed = settings.seed;
  Simulation sim(world, robotSettings);
  SimRobot& robot = sim.robot();
  SimReplaySetUp setUp =
      setUpSimReplay(sim, route, settings.method, settings, settings.start, settings.timeout_s);
  homing::ReplayReport& report = setUp.report;
  if (!setUp.method) return report;
  hw::Camera& camera = *setUp.camera;
  const std::unique_ptr<homing::ReplayMethod>& method = setUp.method;

  const double period = settings.timing.control_period_s;
  const double latency = std::min(settings.timing.processing_latency_s, period);
  const double timeout_s = setUp.timeout_s;

  int measurePending = -1;  // waypoint whose error is measured once the robot is at rest
  bool finished = false;
  Pose2D last = robot.groundTruth();
  while (sim.time_s() < timeout_s) {
    const double t = sim.time_s();
    const auto frame = camera.grab();
    if (!frame) {
      report.failure = SimReplay::tr("the camera gave no frame");
      break;
    }
    if (measurePending >= 0 && atRest(robot)) {
      const route::Waypoint& w = route.waypoints[measurePending];
      if (w.groundTruth) {
        homing::measureWaypointError(report.waypoints[measurePending], robot.groundTruth(),
                                     *w.groundTruth);
      }
      measurePending = -1;
      if (finished) break;
    }
    if (finished) {
      robot.command(0.0, 0.0);
      sim.runUntil(t + period);
      continue;
    }

    const homing::ReplayMethodStep step = method->step(frame->image, t);
    homing::TelemetryRow row;
    row.record = step.record;
    row.groundTruth = robot.groundTruth();
    row.odometry = robot.odometry().pose;
    if (sink) sink(row);
    if (settings.recorder) record(*settings.recorder, t, *frame, row, step.decision.command);

    noteReplayStep(report, route, step, row.groundTruth, t);
    if (step.decision.state == homing::HomingState::Finished) {
      // Aligned: measure the final waypoint again, heading included, once at rest.
      finished = true;
      measurePending = int(route.waypoints.size()) - 1;
    } else if (step.decision.state == homing::HomingState::Lost) {
      report.failure = SimReplay::tr("lost at waypoint %1: %2")
                           .arg(step.decision.waypoint + 1)
                           .arg(QString::fromUtf8(step.decision.reason));
      break;
    }

    sim.runUntil(t + latency);
    robot.command(step.decision.command.v_mps, step.decision.command.w_dps);
    sim.runUntil(t + period);
    const Pose2D now = robot.groundTruth();
    report.distance_m += std::hypot(now.x_m - last.x_m, now.z_m - last.z_m);
    last = now;
    if (robot.status().fault == hw::RobotFault::Collision) {
      report.failure = SimReplay::tr("collision: %1").arg(robot.status().faultMessage);
      break;
    }
  }
  robot.emergencyStop();
  report.duration_s = sim.time_s();
  report.collisions = robot.collisionCount();
  if (report.failure.isEmpty() && !finished) {
    report.failure = SimReplay::tr("timed out after %1 s at waypoint %2")
                         .arg(timeout_s)
                         .arg(method->target() + 1);
  }
  bool all = true;
  for (const auto& w : report.waypoints) all = all && w.reached;
  report.success = report.failure.isEmpty() && finished && all;
  qCInfo(lcSim) << "replay" << (report.success ? "succeeded" : "failed") << "after"
                << report.duration_s << "s" << report.failure;
  return report;
}

}  // namespace retrace::sim
