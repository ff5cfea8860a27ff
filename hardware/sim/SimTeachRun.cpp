#include "hardware/sim/SimTeachRun.h"
#include "hardware/Camera.h"

#include <QCoreApplication>
#include <cmath>

#include "hardware/Logging.h"
#include "hardware/sim/Simulation.h"

namespace retrace::sim {

namespace {
bool atRest(const SimRobot& robot) {
  const auto twist = robot.actualTwist();
  return std::abs(twist.v_mps) < 1e-4 && std::abs(twist.w_dps) < 1e-3;
}

double defaultTimeout(const World& world, const SimTeachSettings& s) {
  const RouteSpec& r = *world.route;
  const double turns_s = 180.0 / s.driving.turn_dps + s.driving.pause_s;
  return 60.0 + 2.0 * r.length_m() / s.driving.speed_mps + double(r.waypoints.size()) * turns_s;
}
}  // namespace

std::optional<route::Route> runSimTeach(const World& world, const SimTeachSettings& settings,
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
  Simulation sim(world, robotSettings);
  SimRobot& robot = sim.robot();
  QString cameraError;
  hw::Camera* mounted = sim.startAt(world.route->start, &cameraError);
  if (!mounted) {
    return fail(
        QCoreApplication::translate("SimTeach", "the camera did not open: %1").arg(cameraError));
  }
  hw::Camera& camera = *mounted;

  teach::TeachSession session(camera.model(), settings.session, routeName);
  ScriptedOperator person(*world.route, settings.driving);
  enum class Pending { None, Stop, Final } pending = Pending::None;
  const double timeout_s =
      settings.timeout_s > 0 ? settings.timeout_s : defaultTimeout(world, settings);
  const double period = settings.timing.control_period_s;
  int reported = 0;

  while (sim.time_s() < timeout_s) {
    const double t = sim.time_s();
    const auto frame = camera.grab();
    if (!frame) return fail(QCoreApplication::translate("SimTeach", "the camera gave no frame"));
    const Pose2D truth = robot.groundTruth();
    const Pose2D odometry = robot.odometry().pose;
    const OperatorAction action = person.step(truth, t);
    if (settings.progress && person.nextWaypoint() != reported) {
      reported = person.nextWaypoint();
      settings.progress(reported, int(world.route->waypoints.size()));
    }

    if (pending != Pending::None && atRest(robot)) {
      if (pending == Pending::Stop) {
        session.markStop(frame->image, t, odometry, truth);
      } else {
        session.finish(frame->image, t, odometry, truth);
        break;
      }
      pending = Pending::None;
    } else if (action.markStop) {
      pending = Pending::Stop;
    } else if (action.finish) {
      pending = Pending::Final;
    } else if (pending == Pending::None) {
      session.onFrame(frame->image, t, action.motion, odometry, truth);
    }
    if (robot.status().fault != hw::RobotFault::None) {
      return fail(QCoreApplication::translate("SimTeach", "teaching stopped: %1")
                      .arg(robot.status().faultMessage));
    }
    robot.command(action.v_mps, action.w_dps);
    sim.runUntil(t + period);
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
                               {"duration_s", sim.time_s()}};
  qCInfo(lcSim) << "taught" << route.waypoints.size() << "waypoints in" << sim.time_s()
                << "s of simulated time";
  return route;
}

}  // namespace retrace::sim
