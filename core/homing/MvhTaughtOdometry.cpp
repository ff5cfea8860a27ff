// MVH on the taught odometry (issue 17): the taught poses placed in the replay's odometry, the
// legs driven on it, and the way back to where the view last matched.
#include "core/homing/MvhStateMachine.h"

#include <algorithm>
#include <cmath>

#include "core/Logging.h"
#include "core/Pose.h"
#include "core/homing/MvhStepMath.h"

namespace retrace::homing {

using namespace mvh_detail;

bool MvhStateMachine::poorView(int i) const {
  return p_.odometry_poor_features > 0 && i >= 0 && i < int(hints_.poorViews.size()) &&
         hints_.poorViews[size_t(i)];
}

std::optional<Pose2D> MvhStateMachine::predicted(int i) const {
  if (!frameKnown_ || i < 0 || i >= int(hints_.taughtPoses.size())) return std::nullopt;
  const Pose2D& t = hints_.taughtPoses[size_t(i)];
  const double turn_deg = anchorOdom_.heading_deg - anchorTaught_.heading_deg;
  const double c = std::cos(turn_deg * kDegToRad), s = std::sin(turn_deg * kDegToRad);
  const double dx = t.x_m - anchorTaught_.x_m, dz = t.z_m - anchorTaught_.z_m;
  // A heading turn (clockwise seen from above) takes +z to (sin, cos).
  return Pose2D{anchorOdom_.x_m + dx * c + dz * s, anchorOdom_.z_m - dx * s + dz * c,
                wrapDeg(t.heading_deg + turn_deg)};
}

void MvhStateMachine::anchorAt(int i, const vision::MotionEstimate& e) {
  if (!odo_ || i < 0 || i >= int(hints_.taughtPoses.size())) return;
  const Pose2D& o = odo_->pose;
  // The reference's heading: the yaw track's, else this frame's yaw, else the robot's own.
  double heading = o.heading_deg;
  if (odo_->targetHeading_deg) {
    heading = *odo_->targetHeading_deg;
  } else if (e.geometryValid && !e.phiUnknown) {
    heading = o.heading_deg + e.yaw_deg;
  }
  anchorTaught_ = hints_.taughtPoses[size_t(i)];
  anchorOdom_ = {o.x_m, o.z_m, wrapDeg(heading)};
  frameKnown_ = true;
  blind_m_ = 0.0;
}

std::optional<Pose2D> MvhStateMachine::reachableTarget() const {
  const auto goal = predicted(target_);
  if (!goal || !odo_ || blind_m_ + distance(*goal, odo_->pose) > p_.odometry_max_m) {
    return std::nullopt;
  }
  return goal;
}

std::optional<Pose2D> MvhStateMachine::reliablePrediction() const {
  if (!odo_ || target_ < 0 || target_ >= int(hints_.taughtPoses.size())) return std::nullopt;
  const Pose2D& t = hints_.taughtPoses[size_t(target_)];
  // Reliable as far from where it was placed as the robot may drive on it blind.
  if (std::hypot(t.x_m - anchorTaught_.x_m, t.z_m - anchorTaught_.z_m) + blind_m_ >
      p_.odometry_max_m) {
    return std::nullopt;
  }
  return targetInRobotFrame();
}

std::optional<Pose2D> MvhStateMachine::targetInRobotFrame() const {
  const auto goal = predicted(target_);
  if (!goal || !odo_) return std::nullopt;
  return poseInFrameOf({goal->x_m, goal->z_m, 0.0}, odo_->pose);
}

void MvhStateMachine::enterOdometry(const Pose2D& goal, bool alignOnly) {
  state_ = HomingState::Odometry;
  goal_ = goal;
  drivePhase_ = alignOnly ? DrivePhase::Align : DrivePhase::Turn;
}

bool MvhStateMachine::tryRecover() {
  if (!p_.recover_last_match || recoverUsed_ || !lastMatch_ || !odo_) return false;
  const double dist = distance(*lastMatch_, odo_->pose);
  if (dist > p_.recover_max_m) return false;
  recoverUsed_ = true;
  goal_ = *lastMatch_;
  state_ = HomingState::Recover;
  drivePhase_ = DrivePhase::Turn;
  qCInfo(lcHoming) << "going back" << dist << "m to where waypoint" << target_ << "last matched";
  return true;
}

HomingDecision MvhStateMachine::odometryStep(double t_s, const vision::MotionEstimate& e) {
  if (!odo_) {
    state_ = HomingState::Lost;
    return decision({}, "the odometry stopped while driving on it");
  }
  const Pose2D& o = odo_->pose;
  if (drivePhase_ == DrivePhase::Align) {
    const double error = wrapDeg(goal_.heading_deg - o.heading_deg);
    if (std::abs(error) <= kOdometryAligned_deg) {
      qCInfo(lcHoming) << "aligned at waypoint" << target_ << "on the taught odometry";
      state_ = HomingState::Finished;
      return decision({});
    }
    return decision({0.0, turnTowards(error, p_.align_turn_dps)});
  }
  const Pose2D rel = poseInFrameOf({goal_.x_m, goal_.z_m, 0.0}, o);
  if (drivePhase_ == DrivePhase::Turn && rel.z_m < -kOdometryReached_m &&
      std::abs(rel.x_m) < std::abs(rel.z_m)) {
    drivePhase_ = DrivePhase::Reverse;  // the robot has passed it: back up to it
  }
  const bool reached = drivePhase_ == DrivePhase::Reverse ? rel.z_m >= -kOdometryReached_m
                                                          : rel.z_m <= kOdometryReached_m;
  if (reached) {
    HomingDecision d;
    if (target_ + 1 >= waypointCount_) {
      // The final waypoint: reached; its heading is aligned on odometry next.
      qCInfo(lcHoming) << "arrived at waypoint" << target_ << "at t =" << t_s
                       << "s on the taught odometry";
      drivePhase_ = DrivePhase::Align;
      d = odometryStep(t_s, e);
      d.arrived = true;
      d.arrivedWaypoint = target_;
      return d;
    }
    qCInfo(lcHoming) << "arrived at waypoint" << target_ << "at t =" << t_s
                     << "s on the taught odometry";
    return arrive(t_s, e, 0.0);
  }
  if (drivePhase_ == DrivePhase::Reverse) {
    const double v =
        std::clamp(-rel.z_m / kOdometryApproach_s, p_.min_speed_mps, p_.odometry_speed_mps);
    return decision({-v, 0.0});
  }
  const double bearing = std::atan2(rel.x_m, rel.z_m) / kDegToRad;
  if (drivePhase_ == DrivePhase::Turn) {
    if (std::abs(bearing) > kReturnTolerance_deg) {
      return decision({0.0, turnTowards(bearing, p_.max_steer_dps)});
    }
    drivePhase_ = DrivePhase::Drive;
  }
  // Close to the goal the bearing of a centimetre aside swings: hold the heading there.
  const double w = std::hypot(rel.x_m, rel.z_m) > 0.1
                       ? clampAbs(p_.steer_gain_per_s * bearing, p_.max_steer_dps)
                       : 0.0;
  const double v =
      std::clamp(rel.z_m / kOdometryApproach_s, p_.min_speed_mps, p_.odometry_speed_mps);
  return decision({v, w});
}

HomingDecision MvhStateMachine::recoverStep(double t_s, const vision::MotionEstimate& e) {
  if (!odo_) {
    state_ = HomingState::Lost;
    return decision({}, "the odometry stopped while going back");
  }
  const Pose2D& o = odo_->pose;
  if (drivePhase_ == DrivePhase::Turn) {
    // Face as the robot did where the view last matched, then go straight back (or on) to it.
    const double error = wrapDeg(goal_.heading_deg - o.heading_deg);
    if (std::abs(error) > kReturnTolerance_deg) {
      return decision({0.0, turnTowards(error, p_.search_turn_dps)});
    }
    drivePhase_ = DrivePhase::Drive;
  }
  if (drivePhase_ == DrivePhase::Drive) {
    const double along = poseInFrameOf({goal_.x_m, goal_.z_m, 0.0}, o).z_m;
    if (std::abs(along) > 0.01) {
      const double v = std::clamp(std::abs(along) / kOdometryApproach_s, p_.min_speed_mps,
                                  p_.odometry_speed_mps);
      return decision({std::copysign(v, along), 0.0});
    }
    drivePhase_ = DrivePhase::Align;
    settleUntil_s_ = t_s + p_.search_settle_s;
  }
  if (t_s < settleUntil_s_) return decision({});
  if (e.geometryValid && e.inliers >= p_.geometry_min_matches) {
    qCInfo(lcHoming) << "waypoint" << target_ << "found again where it last matched (" << e.inliers
                     << "inliers)";
    enterApproach();
    lastGood_s_ = t_s;
    return approachStep(t_s, e);
  }
  state_ = HomingState::Lost;
  return decision({}, "the target image was not found in a full turn, nor where it last matched");
}

}  // namespace retrace::homing
