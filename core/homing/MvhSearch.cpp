// MVH's search for a target's view: at the taught heading first, then the full turn; and what
// happens when the view is lost.
#include "core/homing/MvhStateMachine.h"

#include <algorithm>
#include <cmath>

#include "core/Logging.h"
#include "core/Pose.h"
#include "core/homing/MvhStepMath.h"

namespace retrace::homing {

using namespace mvh_detail;

int MvhStateMachine::searchDirection() const {
  if (target_ < int(hints_.searchDirections.size()) && hints_.searchDirections[target_] < 0) {
    return -1;
  }
  return 1;
}

void MvhStateMachine::enterSearch(double t_s, bool afterLoss) {
  state_ = HomingState::Search;
  searchPhase_ = SearchPhase::Evaluate;
  phaseUntil_s_ = t_s;
  searchTurned_deg_ = 0.0;
  searchAngle_deg_ = 0.0;
  bestInliers_ = 0;
  bestAngle_deg_ = 0.0;
  returnedToBest_ = false;
  searchBacktrack_m_ = 0.0;
  window_deg_.clear();
  windowBest_ = false;
  inWindow_ = false;
  if (afterLoss) qCInfo(lcHoming) << "lost the view of waypoint" << target_ << "- searching";
}

void MvhStateMachine::beginTarget(double t_s, bool afterLoss) {
  enterSearch(t_s, afterLoss);
  const auto goal = predicted(target_);
  if (!goal || !odo_) return;
  if (poorView(target_) && reachableTarget()) {
    qCInfo(lcHoming) << "waypoint" << target_ << "has too few features to home on: driving"
                     << distance(*goal, odo_->pose) << "m to it on the taught odometry";
    enterOdometry(*goal, false);
    return;
  }
  if (p_.search_taught_heading && p_.search_step_deg > 0.0) {
    // Look at the taught heading first, then ever wider on both sides (the last entry is next).
    std::vector<double> order{goal->heading_deg};
    for (double off = p_.search_step_deg; off <= p_.taught_window_deg + 1e-9;
         off += p_.search_step_deg) {
      order.push_back(goal->heading_deg + searchDirection() * off);
      order.push_back(goal->heading_deg - searchDirection() * off);
    }
    window_deg_.assign(order.rbegin(), order.rend());
    windowGoal_deg_ = window_deg_.back();
    window_deg_.pop_back();
    searchPhase_ = SearchPhase::Window;
  }
}

HomingDecision MvhStateMachine::searchStep(double t_s, const vision::MotionEstimate& e) {
  // Undo the overshoot at a stop waypoint first, straight back along the leg.
  if (searchBacktrack_m_ > 1e-4) return decision({-p_.backtrack_speed_mps, 0.0});
  if (searchBacktrack_m_ != 0.0) {
    searchBacktrack_m_ = 0.0;
    travelled_m_ = 0.0;  // backing up was no progress along the next leg
    HomingDecision d = searchStep(t_s, e);
    d.settledWaypoint = target_ - 1;
    return d;
  }
  // Any frame that matches well enough ends the search, even mid-rotation.
  if (e.matches >= p_.search_min_matches) {
    enterApproach();
    lastGood_s_ = t_s;
    return approachStep(t_s, e);
  }
  // Remember the direction of the best view short of a match, to come back to after a full turn.
  if (e.geometryValid && e.inliers >= p_.geometry_min_matches && e.inliers > bestInliers_) {
    bestInliers_ = e.inliers;
    bestAngle_deg_ = searchAngle_deg_;
    if (odo_) bestHeading_deg_ = odo_->pose.heading_deg;
  }
  if (searchPhase_ == SearchPhase::Window) {
    // Turn to the next heading of the taught window (on odometry), then settle and look.
    if (!odo_) {
      searchPhase_ = SearchPhase::Evaluate;
      window_deg_.clear();
      windowBest_ = false;
    } else {
      const double remaining = wrapDeg(windowGoal_deg_ - odo_->pose.heading_deg);
      if (std::abs(remaining) > kReturnTolerance_deg) {
        return decision({0.0, turnTowards(remaining, p_.search_turn_dps)});
      }
      searchPhase_ = SearchPhase::Settle;
      phaseUntil_s_ = t_s + p_.search_settle_s;
      inWindow_ = true;
    }
  }
  if (searchPhase_ == SearchPhase::ReturnToBest) {
    const double remaining = wrapDeg(bestAngle_deg_ - searchAngle_deg_);
    if (std::abs(remaining) > kReturnTolerance_deg) {
      const double w = std::clamp(2.0 * remaining, -p_.search_turn_dps, p_.search_turn_dps);
      return decision({0.0, std::abs(w) < 2.0 ? std::copysign(2.0, remaining) : w});
    }
    searchPhase_ = SearchPhase::Settle;
    phaseUntil_s_ = t_s + p_.search_settle_s;
    returnedToBest_ = true;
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
  if (inWindow_) {
    // A look in the taught window did not match: the next heading, then its best view, then
    // the full turn.
    inWindow_ = false;
    if (windowBest_ && e.geometryValid && e.inliers >= p_.geometry_min_matches) {
      qCInfo(lcHoming) << "waypoint" << target_
                       << "found at the best view around its taught heading (" << e.inliers
                       << "inliers)";
      enterApproach();
      lastGood_s_ = t_s;
      return approachStep(t_s, e);
    }
    if (!window_deg_.empty()) {
      windowGoal_deg_ = window_deg_.back();
      window_deg_.pop_back();
      searchPhase_ = SearchPhase::Window;
      return searchStep(t_s, e);
    }
    if (!windowBest_ && bestInliers_ > 0 && odo_) {
      windowBest_ = true;
      windowGoal_deg_ = bestHeading_deg_;
      searchPhase_ = SearchPhase::Window;
      return searchStep(t_s, e);
    }
    windowBest_ = false;
    // Not seen around its taught heading, but near: drive there on the taught odometry.
    if (const auto goal = p_.odometry_finish ? reachableTarget() : std::nullopt) {
      qCInfo(lcHoming) << "waypoint" << target_ << "was not seen around its taught heading: driving"
                       << distance(*goal, odo_->pose) << "m to it on the taught odometry";
      enterOdometry(*goal, false);
      return odometryStep(t_s, e);
    }
  }
  if (returnedToBest_) {
    // Back at the best view of the turn: approach when it still gives a geometry, else lost.
    if (e.geometryValid && e.inliers >= p_.geometry_min_matches) {
      qCInfo(lcHoming) << "waypoint" << target_ << "found again at its best view (" << e.inliers
                       << "inliers)";
      enterApproach();
      lastGood_s_ = t_s;
      return approachStep(t_s, e);
    }
    if (tryRecover()) return recoverStep(t_s, e);
    state_ = HomingState::Lost;
    return decision({}, "the target image was not found in a full turn");
  }
  // Evaluate: this frame did not match; turn one more step, or give up after a full turn.
  if (searchTurned_deg_ >= p_.search_full_turn_deg) {
    if (p_.search_return_to_best && bestInliers_ > 0 && !returnUsed_) {
      returnUsed_ = true;  // once per waypoint: a second full turn without a match is lost
      searchPhase_ = SearchPhase::ReturnToBest;
      return searchStep(t_s, e);
    }
    if (tryRecover()) return recoverStep(t_s, e);
    state_ = HomingState::Lost;
    return decision({}, "the target image was not found in a full turn");
  }
  searchPhase_ = SearchPhase::Rotate;
  const double step_s = p_.search_step_deg / std::max(1e-6, p_.search_turn_dps);
  phaseUntil_s_ = t_s + step_s;
  searchTurned_deg_ += p_.search_step_deg;
  return decision({0.0, searchDirection() * p_.search_turn_dps});
}

HomingDecision MvhStateMachine::viewLost(double t_s, const vision::MotionEstimate& e,
                                         double lostFor_s) {
  // The view ran out near the end of the leg (a blank wall filling it): finish on odometry
  // where the paper would search. A frame or two without a geometry is not a view that ran out.
  if (auto goal =
          p_.odometry_finish && lostFor_s > p_.lost_after_s ? reachableTarget() : std::nullopt) {
    qCInfo(lcHoming) << "the view of waypoint" << target_ << "ran out"
                     << distance(*goal, odo_->pose)
                     << "m before it: finishing the leg on the taught odometry";
    goal->heading_deg = odo_->targetHeading_deg.value_or(goal->heading_deg);
    enterOdometry(*goal, false);
    return odometryStep(t_s, e);
  }
  // Never drive blind: stop, and search again when the view does not come back.
  if (lostFor_s > p_.lost_after_s) {
    // A view that keeps coming and going must not make the robot search forever.
    if (++searchesAfterLoss_ > p_.max_searches_after_loss) {
      state_ = HomingState::Lost;
      return decision({}, "the view of the target kept getting lost");
    }
    beginTarget(t_s, true);
  }
  return decision({});
}

}  // namespace retrace::homing
