#include "core/homing/MvhStateMachine.h"

#include <algorithm>
#include <cmath>

#include "core/Logging.h"
#include "core/Pose.h"
#include "core/homing/MvhStepMath.h"

namespace retrace::homing {

using namespace mvh_detail;

MvhStateMachine::MvhStateMachine(const MvhParameters& parameters, double pixelScale,
                                 int waypointCount, MvhRouteHints hints)
    : p_(parameters),
      scale_(pixelScale > 0.0 ? pixelScale : 1.0),
      waypointCount_(waypointCount),
      hints_(std::move(hints)),
      arrival_(minimumSettings(parameters.arrival_dv_px)),
      alignment_(alignmentSettings()) {
  if (waypointCount_ <= 0) state_ = HomingState::Finished;
}

LocalMinimumDetector::Settings MvhStateMachine::minimumSettings(double threshold_px) const {
  LocalMinimumDetector::Settings s;
  s.threshold = threshold_px * scale_;
  s.medianWindow = p_.minimum_median_window;
  s.confirmFrames = p_.minimum_confirm_frames;
  s.rise = p_.minimum_rise_px * scale_;
  s.riseFraction = p_.minimum_rise_fraction;
  return s;
}

LocalMinimumDetector::Settings MvhStateMachine::alignmentSettings() const {
  LocalMinimumDetector::Settings s = minimumSettings(p_.align_du_px);
  s.medianWindow = p_.align_median_window;
  s.confirmFrames = p_.align_confirm_frames;
  return s;
}

bool MvhStateMachine::arrivalGateOpen() const {
  if (p_.arrival_min_travel_fraction <= 0.0 || target_ >= int(hints_.legLengths_m.size())) {
    return true;
  }
  const double leg = hints_.legLengths_m[target_];
  return leg <= 0.0 || travelled_m_ >= p_.arrival_min_travel_fraction * leg;
}

MvhStateMachine::StepMotion MvhStateMachine::motionSinceMinimum(
    const LocalMinimumDetector& detector, int medianWindow) const {
  // The smoothed minimum lags the frame it stands for by half the median window.
  const size_t steps = size_t(detector.samplesSinceMinimum() + std::max(0, medianWindow - 1) / 2);
  StepMotion sum;
  const size_t n = std::min(steps, recentMotion_.size());
  for (size_t i = recentMotion_.size() - n; i < recentMotion_.size(); ++i) {
    sum.moved_m += recentMotion_[i].moved_m;
    sum.turned_deg += recentMotion_[i].turned_deg;
  }
  return sum;
}

double MvhStateMachine::steeringBearing(double phi_deg, double yaw_deg, bool fresh) {
  if (fresh) {
    bearings_deg_.push_back(phi_deg - yaw_deg);
    while (int(bearings_deg_.size()) > std::max(1, p_.steer_median_window)) {
      bearings_deg_.pop_front();
    }
  }
  if (bearings_deg_.empty()) return phi_deg;
  return median({bearings_deg_.begin(), bearings_deg_.end()}) + yaw_deg;
}

double MvhStateMachine::dvSignal(const vision::MotionEstimate& e) const {
  return p_.arrival_derotate && e.mean_dv_derotated_px >= 0.0 ? e.mean_dv_derotated_px
                                                              : e.mean_dv_px;
}

double MvhStateMachine::approachSignal(const vision::MotionEstimate& e) const {
  return p_.arrival_signal == ArrivalSignal::MeanAbsDuv ? e.mean_duv_px : dvSignal(e);
}

HomingDecision MvhStateMachine::decision(DriveCommand command, const char* reason) const {
  HomingDecision d;
  d.command = command;
  d.state = state_;
  d.waypoint = target_;
  d.reason = reason;
  return d;
}

void MvhStateMachine::stop() { state_ = HomingState::Stopped; }

void MvhStateMachine::enterApproach() {
  state_ = HomingState::Approach;
  arrival_.reset();
  moving_ = false;
  behindFrames_ = 0;
  lastGood_s_ = lastStep_s_;
  lastFresh_s_ = lastStep_s_;
  bearings_deg_.clear();
}

void MvhStateMachine::enterAlign(const vision::MotionEstimate& estimate, double backtrack_m) {
  state_ = HomingState::Align;
  alignment_.reset();
  alignTurned_deg_ = 0.0;
  alignDirection_ = estimate.median_du_px >= 0.0 ? 1 : -1;
  backtrackLeft_m_ = p_.final_backtrack ? backtrack_m : 0.0;
  alignPhase_ = backtrackLeft_m_ > 0.0 ? AlignPhase::Backtrack : AlignPhase::Rotate;
}

HomingDecision MvhStateMachine::step(double t_s, const vision::MotionEstimate& e,
                                     const std::optional<OdometryInput>& odometry) {
  odo_ = odometry;
  if (lastStep_s_ < 0.0 && odo_ && hints_.taughtStart) {
    // The replay starts where the teaching did: the taught poses lie as taught from here.
    anchorTaught_ = *hints_.taughtStart;
    anchorOdom_ = odo_->pose;
    frameKnown_ = true;
  }
  const double dt = lastStep_s_ < 0.0 ? 0.0 : std::max(0.0, t_s - lastStep_s_);
  lastStep_s_ = t_s;
  // Dead reckoning from the commands: how far the last command moved the robot.
  const double moved_m = lastCommand_.v_mps * dt;
  travelled_m_ += std::abs(moved_m);
  recentMotion_.push_back({moved_m, lastCommand_.w_dps * dt});
  while (recentMotion_.size() > kRecentSteps) recentMotion_.pop_front();
  if (state_ == HomingState::Odometry || state_ == HomingState::Recover) {
    blind_m_ += std::abs(moved_m);
  }

  HomingDecision d = decision({});
  switch (state_) {
    case HomingState::Search:
      searchAngle_deg_ += lastCommand_.w_dps * dt;
      searchBacktrack_m_ -= std::abs(moved_m);
      d = searchStep(t_s, e);
      break;
    case HomingState::Approach:
      d = approachStep(t_s, e);
      break;
    case HomingState::Align:
      if (alignPhase_ == AlignPhase::Rotate) {
        alignTurned_deg_ += dt * p_.align_turn_dps;
      } else if (alignPhase_ == AlignPhase::Backtrack) {
        backtrackLeft_m_ -= std::abs(moved_m);
      } else {
        turnBackLeft_deg_ -= std::abs(lastCommand_.w_dps * dt);
      }
      d = alignStep(t_s, e);
      break;
    case HomingState::Odometry:
      d = odometryStep(t_s, e);
      break;
    case HomingState::Recover:
      d = recoverStep(t_s, e);
      break;
    case HomingState::Finished:
    case HomingState::Lost:
    case HomingState::Stopped:
      break;
  }
  lastCommand_ = d.command;
  return d;
}

HomingDecision MvhStateMachine::approachStep(double t_s, const vision::MotionEstimate& e) {
  if (e.matches < p_.geometry_min_matches || !e.geometryValid) {
    return viewLost(t_s, e, t_s - lastGood_s_);
  }
  lastGood_s_ = t_s;
  if (odo_) lastMatch_ = odo_->pose;

  const double signal = approachSignal(e);
  if (moving_ && !e.phiUnknown) {
    behindFrames_ = std::abs(e.phi_deg) > p_.arrival_passed_phi_deg ? behindFrames_ + 1 : 0;
  }
  const auto ahead = reliablePrediction();
  // The taught odometry says the target is still well ahead: a dip here is not the waypoint.
  const bool odometryGate =
      p_.arrival_odometry_gate_m <= 0.0 || !ahead || ahead->z_m <= p_.arrival_odometry_gate_m;
  const bool gate = moving_ && arrivalGateOpen() && odometryGate;
  const bool minimum = gate && arrival_.add(signal);
  // Passing needs the signal to have come down near the waypoint: far from it, in a long
  // corridor, φ can flip to behind for a few frames (the forward-backward ambiguity).
  // The taught odometry can confirm it too: the robot is within kPassedNear_m of (or past) where
  // the target should be.
  const bool nearByOdometry = ahead && ahead->z_m <= kPassedNear_m;
  const bool passed = gate && p_.arrival_passed_frames > 0 &&
                      behindFrames_ >= p_.arrival_passed_frames &&
                      (arrival_.minimum() <= p_.arrival_dv_px * scale_ || nearByOdometry);
  if (minimum || passed) {
    qCInfo(lcHoming) << "arrived at waypoint" << target_ << "at t =" << t_s << "s, min"
                     << arrival_.minimum() << "px" << (minimum ? "" : "(passed: target behind)");
    // Driven since the arrival signal's minimum: what a backtrack undoes.
    const double overshoot_m = std::clamp(
        motionSinceMinimum(arrival_, p_.minimum_median_window).moved_m, 0.0, kMaxBacktrack_m);
    // The arrival pose, overshoot and all: the overshoot estimate (driven since the smoothed
    // minimum) runs 10 cm long where Δv's minimum lies short of the waypoint, and an anchor
    // placed short puts every waypoint driven on odometry after it short.
    anchorAt(target_, e);
    HomingDecision d = arrive(t_s, e, overshoot_m);
    d.signal_px = signal;
    return d;
  }

  double phi_deg = e.phi_deg;
  bool phiUsable = std::abs(e.phi_deg) <= p_.max_steer_phi_deg && !e.phiUnknown;
  const double dv = dvSignal(e);
  // φ is trusted while the baseline is long enough; below that the last bearings are held.
  bool fresh = phiUsable && (!moving_ || dv > p_.hold_heading_dv_px * scale_);
  // Where the taught odometry is reliable, a φ far from the bearing it predicts (a poor view
  // trading yaw for sideways travel, or no φ at all) is replaced by that bearing. At the
  // departure the robot stands at the prediction's anchor (the waypoint it just reached), so
  // even a target too far to drive to blind is about where the taught odometry puts it: a view
  // that matches but gives no φ (a flat wall far ahead) sets off that way, instead of turning at
  // the search rate until the view is gone.
  std::optional<Pose2D> guide = ahead;
  if (!guide && !moving_ && !phiUsable && blind_m_ < p_.odometry_max_m) {
    guide = targetInRobotFrame();
  }
  if (guide && p_.odometry_bearing_check_deg > 0.0 && std::hypot(guide->x_m, guide->z_m) > 0.3) {
    const double predicted_deg = std::atan2(guide->x_m, guide->z_m) / kDegToRad;
    if (!phiUsable ||
        std::abs(wrapDeg(e.phi_deg - predicted_deg)) > p_.odometry_bearing_check_deg) {
      phi_deg = predicted_deg;
      phiUsable = true;
      fresh = true;
    }
  }
  const bool known = fresh || !bearings_deg_.empty();
  const double bearing = steeringBearing(phi_deg, e.yaw_deg, fresh);
  // A median of fewer than three bearings rejects no bad one: the first frames after a search
  // see the target at the edge of the view, and one of them had a yaw 50° off.
  const bool steady = bearings_deg_.size() >= size_t(std::clamp(p_.steer_median_window, 1, 3));
  if (fresh) lastFresh_s_ = t_s;
  // A view that matches but never gives a usable direction (φ behind, or unknown) before the
  // robot has set off is as good as lost.
  if (!moving_ && !fresh && t_s - lastFresh_s_ > p_.lost_after_s) {
    return viewLost(t_s, e, t_s - lastFresh_s_);
  }
  if (!moving_ && (!known || !steady || std::abs(bearing) > p_.turn_in_place_deg)) {
    // Rotate at the departing waypoint to face the target, then drive straight at it. A target
    // that is not ahead (or whose direction is unknown, or known from too few frames) is not
    // driven to: keep turning.
    const double w = known ? clampAbs(p_.steer_gain_per_s * bearing, p_.max_steer_dps)
                           : searchDirection() * p_.search_turn_dps;
    HomingDecision d = decision({0.0, w});
    d.signal_px = signal;
    return d;
  }
  moving_ = true;
  const double w = known ? clampAbs(p_.steer_gain_per_s * bearing, p_.max_steer_dps) : 0.0;
  const double v =
      std::clamp(p_.speed_gain_mps_per_px * dv / scale_, p_.min_speed_mps, p_.max_speed_mps);
  HomingDecision d = decision({v, w});
  d.signal_px = signal;
  return d;
}

HomingDecision MvhStateMachine::arrive(double t_s, const vision::MotionEstimate& e,
                                       double overshoot_m) {
  HomingDecision d;
  d.arrived = true;
  d.arrivedWaypoint = target_;
  if (target_ + 1 >= waypointCount_) {
    enterAlign(e, overshoot_m);
  } else {
    const bool stop = size_t(target_) < hints_.stops.size() && hints_.stops[size_t(target_)];
    ++target_;
    travelled_m_ = 0.0;
    searchesAfterLoss_ = 0;
    returnUsed_ = false;
    recoverUsed_ = false;
    lastMatch_.reset();
    beginTarget(t_s, false);
    if (state_ == HomingState::Search) {
      searchBacktrack_m_ = p_.stop_backtrack && stop ? overshoot_m : 0.0;
    }
  }
  d.state = state_;
  d.waypoint = target_;
  return d;
}

HomingDecision MvhStateMachine::alignStep(double t_s, const vision::MotionEstimate& e) {
  if (alignPhase_ == AlignPhase::Backtrack) {
    // Undo the overshoot of the late-confirmed minimum, then align from there.
    if (backtrackLeft_m_ > 1e-4) return decision({-p_.backtrack_speed_mps, 0.0});
    alignPhase_ = AlignPhase::Rotate;
    alignDirection_ = e.median_du_px >= 0.0 ? 1 : -1;
  }
  // Too few matches to align on (a blank final view): turn to the taught heading on odometry.
  if (e.matches < p_.geometry_min_matches && p_.odometry_finish && odo_ &&
      alignPhase_ == AlignPhase::Rotate) {
    std::optional<double> heading = odo_->targetHeading_deg;
    if (!heading) {
      if (const auto goal = predicted(target_)) heading = goal->heading_deg;
    }
    if (heading) {
      qCInfo(lcHoming) << "too few matches to align at waypoint" << target_
                       << ": turning to its taught heading on odometry";
      enterOdometry({odo_->pose.x_m, odo_->pose.z_m, *heading}, true);
      return odometryStep(t_s, e);
    }
  }
  if (alignTurned_deg_ > p_.align_max_deg) {
    state_ = HomingState::Lost;
    return decision({}, "the final heading could not be aligned");
  }
  if (e.matches < p_.geometry_min_matches) {
    return decision({0.0, alignDirection_ * p_.align_turn_dps});
  }
  if (alignPhase_ == AlignPhase::TurnBack) {
    // Undo the rotation past the minimum of mean |Δu|, then stop there.
    if (turnBackLeft_deg_ > 0.05) return decision({0.0, -alignDirection_ * p_.align_turn_dps});
    state_ = HomingState::Finished;
    return decision({});
  }
  HomingDecision d;
  if (alignment_.add(e.mean_du_px)) {
    turnBackLeft_deg_ =
        p_.final_backtrack
            ? std::abs(motionSinceMinimum(alignment_, p_.align_median_window).turned_deg)
            : 0.0;
    if (turnBackLeft_deg_ > 0.05) {
      alignPhase_ = AlignPhase::TurnBack;
      d = decision({0.0, -alignDirection_ * p_.align_turn_dps});
    } else {
      state_ = HomingState::Finished;
      d = decision({});
    }
  } else {
    d = decision({0.0, alignDirection_ * p_.align_turn_dps});
  }
  d.signal_px = e.mean_du_px;
  return d;
}

}  // namespace retrace::homing
