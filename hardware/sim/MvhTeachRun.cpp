#include "hardware/sim/MvhTeachRun.h"

#include <QCoreApplication>
#include <cmath>

#include "core/run/TeachRun.h"
#include "hardware/Logging.h"
#include "hardware/sim/SimulatedRig.h"

namespace retrace::sim {

namespace {
double defaultTimeout(const World& world, const MvhTeachSettings& s) {
  const RouteSpec& r = *world.route;
  const double turns_s = 180.0 / s.driving.turn_dps + s.driving.pause_s;
  return 60.0 + 2.0 * r.length_m() / s.driving.speed_mps + double(r.waypoints.size()) * turns_s;
}
}  // namespace

std::optional<route::Route> runMvhTeach(const World& world, const MvhTeachSettings& settings,
                                        const QString& routeName, QString* error) {
  const auto fail = [&](const QString& why) -> std::optional<route::Route> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (!world.route || world.route->waypoints.empty()) {
    return fail(QCoreApplication::translate("SimTeach", "%1: the world has no route to teach")
                    .arg(world.sourcePath));
  }
  SimRobotSettings robotSettings;
  robotSettings.odometry_seed = settings.seed;
  SimulatedRig rig(world, robotSettings);
  QString cameraError;
  if (!rig.placeRobot(world.route->start, &cameraError)) {
    return fail(
        QCoreApplication::translate("SimTeach", "the camera did not open: %1").arg(cameraError));
  }

  teach::TeachSession session(rig.cameraModel(), settings.session, routeName);
  run::SessionRecorder recorder(session);
  run::TeachRun teaching(rig, recorder, settings.timing);
  ScriptedOperator person(*world.route, settings.driving);
  const double timeout_s =
      settings.timeout_s > 0 ? settings.timeout_s : defaultTimeout(world, settings);
  int reported = 0;

  while (rig.time_s() < timeout_s && !teaching.finished()) {
    const OperatorAction action = person.step(*rig.groundTruth(), rig.time_s());
    if (settings.progress && person.nextWaypoint() != reported) {
      reported = person.nextWaypoint();
      settings.progress(reported, int(world.route->waypoints.size()));
    }
    const run::TeachStep step = teaching.step(
        {Twist{action.v_mps, action.w_dps}, action.motion, action.markStop, action.finish});
    if (!step.frame) {
      return fail(QCoreApplication::translate("SimTeach", "the camera gave no frame"));
    }
    if (!step.fault.isEmpty()) {
      return fail(QCoreApplication::translate("SimTeach", "teaching stopped: %1").arg(step.fault));
    }
  }
  if (!session.finished()) {
    return fail(QCoreApplication::translate("SimTeach",
                                            "teaching did not finish within %1 s of simulated time")
                    .arg(timeout_s));
  }
  route::Route route = session.route();
  route.world = world.sourcePath;
  route.teaching = QJsonObject{{"method", "mvh"},
                               {"speed_mps", settings.driving.speed_mps},
                               {"turn_dps", settings.driving.turn_dps},
                               {"start_x_m", world.route->start.x_m},
                               {"start_z_m", world.route->start.z_m},
                               {"start_heading_deg", world.route->start.heading_deg},
                               {"duration_s", rig.time_s()}};
  qCInfo(lcSim) << "taught" << route.waypoints.size() << "waypoints in" << rig.time_s()
                << "s of simulated time";
  return route;
}

}  // namespace retrace::sim
