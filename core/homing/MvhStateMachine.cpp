#include "core/homing/MvhStateMachine.h"

#include <algorithm>
#include <cmath>

#include "core/Logging.h"

namespace retrace::homing {

namespace {
double clampAbs(double value, double limit) { return std::clamp(value, -limit, limit); }
}  // namespace

MvhStateMachine::MvhStateMachine(const MvhParameters& parameters, double pixelScale,
                                 int waypointCount, std::vector<int> searchDirections)
    : p_(parameters),
      scale_(pixelScale > 0.0 ? pixelScale : 1.0),
      waypointCount_(waypointCount),
      searchDirections_(std::move(searchDirections)),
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

int MvhStateMachine::searchDirection() const {
  if (target_ < int(searchDirections_.size()) && searchDirections_[target_] < 0) return -1;
  return 1;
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

void MvhStateMachine::enterSearch(double t_s, bool afterLoss) {
  state_ = HomingState::Search;
  searchPhase_ = SearchPhase::Evaluate;
  phaseUntil_s_ = t_s;
  searchTurned_deg_ = 0.0;
  if (afterLoss) qCInfo(lcHoming) << "lost the view of waypoint" << target_ << "- searching";
}

void MvhStateMachine::enterApproach() {
  state_ = HomingState::Approach;
  arrival_.reset();
  moving_ = false;
  lastGood_s_ = lastStep_s_;
  lastPhiHeld_deg_ = 0.0;
}

void MvhStateMachine::enterAlign(const vision::MotionEstimate& estimate) {
  state_ = HomingState::Align;
  alignment_.reset();
  alignTurned_deg_ = 0.0;
  alignDirection_ = estimate.median_du_px >= 0.0 ? 1 : -1;
}

HomingDecision MvhStateMachine::step(double t_s, const vision::MotionEstimate& e) {
  const double dt = lastStep_s_ < 0.0 ? 0.0 : std::max(0.0, t_s - lastStep_s_);
  lastStep_s_ = t_s;
  switch (state_) {
    case HomingState::Search:
      return searchStep(t_s, e);
    case HomingState::Approach:
      return approachStep(t_s, e);
    case HomingState::Align:
      alignTurned_deg_ += dt * p_.align_turn_dps;
      return alignStep(t_s, e);
    case HomingState::Finished:
    case HomingState::Lost:
    case HomingState::Stopped:
      break;
  }
  return decision({});
}

HomingDecision MvhStateMachine::searchStep(double t_s, const vision::MotionEstimate& e) {
  // Any frame that matches well enough ends the search, even mid-rotation.
  if (e.matches >= p_.search_min_matches) {
    enterApproach();
    lastGood_s_ = t_s;
    return approachStep(t_s, e);
  }
  if (searchPhase_ == SearchPhase::Rotate) {
    if (t_s < phaseUntil_s_) return decision({0.0, searchDirection() * p_.search_turn_dps});
    searchPhase_ = SearchPhase::Settle;
    phaseUntil_s_ = t_s + p_.search_settle_s;
  }
  if (searchPhase_ == SearchPhase::Settle) {
    if (t_s < phaseUntil_s_) return decision({});
    searchPhase_ = SearchPhase::Evaluate;
  }
  // Evaluate: this frame did not match; turn one more step, or give up after a full turn.
  if (searchTurned_deg_ >= p_.search_full_turn_deg) {
    state_ = HomingState::Lost;
    return decision({}, "the target image was not found in a full turn");
  }
  searchPhase_ = SearchPhase::Rotate;
  const double step_s = p_.search_step_deg / std::max(1e-6, p_.search_turn_dps);
  phaseUntil_s_ = t_s + step_s;
  searchTurned_deg_ += p_.search_step_deg;
  return decision({0.0, searchDirection() * p_.search_turn_dps});
}

HomingDecision MvhStateMachine::approachStep(double t_s, const vision::MotionEstimate& e) {
  if (e.matches < p_.geometry_min_matches || !e.geometryValid) {
    // Never drive blind: stop, and search again when the view does not come back.
    if (t_s - lastGood_s_ > p_.lost_after_s) {
      enterSearch(t_s, true);
      return decision({});
    }
    return decision({});
  }
  lastGood_s_ = t_s;

  const double signal = approachSignal(e);
  if (moving_ && arrival_.add(signal)) {
    HomingDecision d;
    d.arrived = true;
    d.arrivedWaypoint = target_;
    qCInfo(lcHoming) << "arrived at waypoint" << target_ << "at t =" << t_s << "s, min"
                     << arrival_.minimum() << "px";
    if (target_ + 1 >= waypointCount_) {
      enterAlign(e);
    } else {
      ++target_;
      enterSearch(t_s, false);
    }
    d.state = state_;
    d.waypoint = target_;
    return d;
  }

  const bool phiUsable = std::abs(e.phi_deg) <= p_.max_steer_phi_deg && !e.shortBaseline;
  if (!moving_) {
    // Rotate at the departing waypoint to face the target, then drive straight at it. A target
    // that is not ahead (or whose direction is unknown) is not driven to: keep turning.
    if (!phiUsable) return decision({0.0, searchDirection() * p_.search_turn_dps});
    if (std::abs(e.phi_deg) > p_.turn_in_place_deg) {
      return decision({0.0, clampAbs(p_.steer_gain_per_s * e.phi_deg, p_.max_steer_dps)});
    }
  }
  moving_ = true;
  double w = 0.0;
  const double dv = dvSignal(e);
  if (phiUsable && dv > p_.hold_heading_dv_px * scale_) {
    w = clampAbs(p_.steer_gain_per_s * e.phi_deg, p_.max_steer_dps);
    lastPhiHeld_deg_ = e.phi_deg;
  }
  const double v =
      std::clamp(p_.speed_gain_mps_per_px * dv / scale_, p_.min_speed_mps, p_.max_speed_mps);
  return decision({v, w});
}

HomingDecision MvhStateMachine::alignStep(double t_s, const vision::MotionEstimate& e) {
  (void)t_s;
  if (alignTurned_deg_ > p_.align_max_deg) {
    state_ = HomingState::Lost;
    return decision({}, "the final heading could not be aligned");
  }
  if (e.matches < p_.geometry_min_matches) {
    return decision({0.0, alignDirection_ * p_.align_turn_dps});
  }
  if (alignment_.add(e.mean_du_px)) {
    state_ = HomingState::Finished;
    HomingDecision d = decision({});
    return d;
  }
  return decision({0.0, alignDirection_ * p_.align_turn_dps});
}

}  // namespace retrace::homing
