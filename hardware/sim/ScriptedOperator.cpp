#include "hardware/sim/ScriptedOperator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace retrace::sim {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

double bearingDeg(const Pose2D& from, const Vec2& to) {
  // Heading 0 looks along +z, +90 along +x.
  return std::atan2(to.x - from.x_m, to.z - from.z_m) * kDeg;
}
}  // namespace

ScriptedOperator::ScriptedOperator(RouteSpec route, ScriptedOperatorSettings settings)
    : route_(std::move(route)), s_(settings), legStart_{route_.start.x_m, route_.start.z_m} {
  if (route_.waypoints.empty()) phase_ = Phase::Done;
}

OperatorAction ScriptedOperator::turnTowards(const Pose2D& pose, const Vec2& target, double t_s) {
  (void)t_s;
  const double error = wrapDeg(bearingDeg(pose, target) - pose.heading_deg);
  OperatorAction a;
  if (std::abs(error) <= s_.heading_tolerance_deg) {
    phase_ = Phase::Drive;
    legStart_ = {pose.x_m, pose.z_m};
    a.motion = teach::TeachMotion::Halted;
    return a;
  }
  // Slow down over the last degrees, as a careful person would, to stop on the heading.
  a.w_dps = std::clamp(2.0 * error, -s_.turn_dps, s_.turn_dps);
  a.motion = teach::TeachMotion::Rotating;
  return a;
}

OperatorAction ScriptedOperator::step(const Pose2D& pose, double t_s) {
  OperatorAction a;
  switch (phase_) {
    case Phase::Done:
      a.done = true;
      return a;
    case Phase::Pause:
      if (t_s < pauseUntil_s_) return a;
      phase_ = Phase::Turn;
      [[fallthrough]];
    case Phase::Turn:
      return turnTowards(pose, route_.waypoints[next_], t_s);
    case Phase::Drive:
      break;
  }

  const Vec2& target = route_.waypoints[next_];
  // Distance left along the leg (projection on the leg direction), so that a small lateral
  // offset does not make the operator circle the waypoint.
  const double lx = target.x - legStart_.x;
  const double lz = target.z - legStart_.z;
  const double legLength = std::hypot(lx, lz);
  const double remaining =
      legLength > 0.0 ? ((target.x - pose.x_m) * lx + (target.z - pose.z_m) * lz) / legLength : 0.0;
  if (remaining <= s_.position_tolerance_m) {
    const bool last = next_ + 1 >= int(route_.waypoints.size());
    if (last) {
      a.finish = true;
      phase_ = Phase::Done;
    } else {
      a.markStop = true;
      ++next_;
      phase_ = Phase::Pause;
      pauseUntil_s_ = t_s + s_.pause_s;
    }
    a.motion = teach::TeachMotion::Halted;
    return a;
  }
  const double error = wrapDeg(bearingDeg(pose, target) - pose.heading_deg);
  // Decelerate over the last 5 cm so the robot stops on the waypoint.
  a.v_mps = std::min(s_.speed_mps, std::max(0.01, remaining * 2.0));
  a.w_dps =
      remaining > 0.1 ? std::clamp(s_.steer_gain_per_s * error, -s_.turn_dps, s_.turn_dps) : 0.0;
  a.motion = teach::TeachMotion::Driving;
  return a;
}

}  // namespace retrace::sim
