#include "hardware/sim/QvnTeachRun.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/baselines/QvnTeacher.h"
#include "core/run/TeachRun.h"
#include "hardware/Logging.h"
#include "hardware/sim/SimulatedRig.h"

namespace retrace::sim {

namespace {
constexpr double kRad = std::numbers::pi / 180.0;

// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(QvnTeach)
};

double bearingDeg(const Vec2& from, const Vec2& to) {
  return std::atan2(to.x - from.x, to.z - from.z) / kRad;  // heading 0 faces +z, > 0 right
}

/// Drives a polyline, rounding each corner on an arc of radius r at the teaching turn rate.
class ArcOperator {
 public:
  ArcOperator(const RouteSpec& route, const baselines::QvnParameters& p) : p_(p) {
    points_.push_back({route.start.x_m, route.start.z_m});
    for (const Vec2& w : route.waypoints) points_.push_back(w);
  }

  /// v, w for this step; false once the last point is passed.
  bool step(const Pose2D& pose, double* v, double* w) {
    if (leg_ + 1 >= int(points_.size())) return false;
    const Vec2& a = points_[size_t(leg_)];
    const Vec2& b = points_[size_t(leg_) + 1];
    const double legHeading = bearingDeg(a, b);
    const double length = std::hypot(b.x - a.x, b.z - a.z);
    const double ux = (b.x - a.x) / length, uz = (b.z - a.z) / length;
    const double along = (pose.x_m - a.x) * ux + (pose.z_m - a.z) * uz;
    const double across = (pose.x_m - a.x) * uz - (pose.z_m - a.z) * ux;  // > 0: right of the leg
    const bool last = leg_ + 2 >= int(points_.size());
    if (turning_) {
      const double remaining = wrapDeg(turnTo_deg_ - pose.heading_deg);
      if (std::abs(remaining) < 0.5) {
        turning_ = false;
      } else {
        const double rate = std::min(p_.teach_turn_dps, std::abs(remaining) / 0.1);
        *w = std::copysign(rate, remaining);
        *v = p_.corner_radius_m * std::abs(*w) * kRad;
        return true;
      }
    }
    double tangent = 0.0, turn = 0.0;
    if (!last) {
      turn = wrapDeg(bearingDeg(b, points_[size_t(leg_) + 2]) - legHeading);
      tangent = p_.corner_radius_m * std::tan(std::abs(turn) * kRad / 2.0);
    }
    if (along >= length - tangent) {
      if (last) return false;
      ++leg_;
      if (std::abs(turn) > 1.0) {
        turning_ = true;
        turnTo_deg_ = legHeading + turn;
      }
      return step(pose, v, w);
    }
    // Follow the leg: steer back onto it, within the teaching turn rate.
    const double wanted = legHeading - std::clamp(across * 40.0, -20.0, 20.0);
    *w =
        std::clamp(wrapDeg(wanted - pose.heading_deg) * 1.0, -p_.teach_turn_dps, p_.teach_turn_dps);
    *v = p_.teach_speed_mps;
    return true;
  }

 private:
  baselines::QvnParameters p_;
  std::vector<Vec2> points_;
  int leg_ = 0;
  bool turning_ = false;
  double turnTo_deg_ = 0.0;
};
}  // namespace

std::optional<route::Route> runQvnTeach(const World& world, const QvnTeachSettings& settings,
                                        const QString& routeName, QString* error) {
  const auto fail = [&](const QString& why) -> std::optional<route::Route> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (!world.route || world.route->waypoints.empty()) {
    return fail(Tr::tr("%1: the world has no route to teach").arg(world.sourcePath));
  }
  SimRobotSettings robotSettings;
  robotSettings.odometry_seed = settings.seed;
  SimulatedRig rig(world, robotSettings);
  QString cameraError;
  if (!rig.placeRobot(world.route->start, &cameraError)) {
    return fail(Tr::tr("the camera did not open: %1").arg(cameraError));
  }

  baselines::QvnTeacher teacher(settings.qvn, rig.cameraModel(), routeName);
  run::QvnRecorder recorder(teacher);
  run::TeachRun teaching(rig, recorder, settings.timing);
  ArcOperator person(*world.route, settings.qvn);
  const double timeout_s =
      settings.timeout_s > 0 ? settings.timeout_s
                             : 60.0 + 3.0 * world.route->length_m() / settings.qvn.teach_speed_mps;
  bool stopping = false;
  while (rig.time_s() < timeout_s && !teaching.finished()) {
    double v = 0, w = 0;
    stopping = stopping || !person.step(*rig.groundTruth(), &v, &w);
    const run::TeachStep step =
        teaching.step({Twist{v, w}, teach::TeachMotion::Driving, false, /*finish=*/stopping});
    if (!step.frame) return fail(Tr::tr("the camera gave no frame"));
    if (!step.fault.isEmpty()) return fail(Tr::tr("teaching stopped: %1").arg(step.fault));
  }
  route::Route route = teacher.route();
  if (route.waypoints.empty() || route.waypoints.back().kind != route::WaypointKind::Final) {
    return fail(Tr::tr("teaching did not finish within %1 s of simulated time").arg(timeout_s));
  }
  route.world = world.sourcePath;
  route.teaching.insert("speed_mps", settings.qvn.teach_speed_mps);
  route.teaching.insert("turn_dps", settings.qvn.teach_turn_dps);
  route.teaching.insert("corner_radius_m", settings.qvn.corner_radius_m);
  route.teaching.insert("start_x_m", world.route->start.x_m);
  route.teaching.insert("start_z_m", world.route->start.z_m);
  route.teaching.insert("start_heading_deg", world.route->start.heading_deg);
  route.teaching.insert("duration_s", rig.time_s());
  qCInfo(lcSim) << "QVN taught" << route.waypoints.size() << "milestones in" << rig.time_s()
                << "s of simulated time";
  return route;
}

}  // namespace retrace::sim
