#include "core/baselines/QvnFunnelLane.h"

#include <algorithm>
#include <cmath>

namespace retrace::baselines {

FunnelVote funnelLaneVote(const std::vector<cv::Point2f>& current,
                          const std::vector<cv::Point2f>& milestone, float centreU_px) {
  FunnelVote vote;
  const size_t n = std::min(current.size(), milestone.size());
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double uC = current[i].x - centreU_px;
    const double uD = milestone[i].x - centreU_px;
    if (uC > std::max(0.0, uD)) {
      ++vote.right;
      sum += uC - std::max(0.0, uD);
    } else if (uC < std::min(0.0, uD)) {
      ++vote.left;
      sum += uC - std::min(0.0, uD);
    } else {
      ++vote.straight;
    }
  }
  vote.mean_violation_px = n > 0 ? sum / double(n) : 0.0;
  return vote;
}

double reachedFraction(const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& milestone, float centreV_px,
                       float minOffset_px) {
  const size_t n = std::min(current.size(), milestone.size());
  int counted = 0, reached = 0;
  for (size_t i = 0; i < n; ++i) {
    const double vD = milestone[i].y - centreV_px;
    if (std::abs(vD) < minOffset_px) continue;
    ++counted;
    const double vC = current[i].y - centreV_px;
    if (vC * vD > 0 && std::abs(vC) >= std::abs(vD)) ++reached;
  }
  return counted > 0 ? double(reached) / counted : 0.0;
}

double milestoneError(const std::vector<cv::Point2f>& current,
                      const std::vector<cv::Point2f>& milestone) {
  const size_t n = std::min(current.size(), milestone.size());
  if (n == 0) return 0.0;
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i)
    sum += std::hypot(current[i].x - milestone[i].x, current[i].y - milestone[i].y);
  return sum / double(n);
}

void QvnMilestoneSwitch::reset() {
  minimum_ = 1e300;
  risen_ = 0;
  reason_ = "";
}

bool QvnMilestoneSwitch::add(const std::vector<cv::Point2f>& current,
                             const std::vector<cv::Point2f>& milestone, cv::Point2f centre_px) {
  if (int(std::min(current.size(), milestone.size())) < s_.minFeatures) {
    reason_ = "few-features";
    return true;
  }
  if (reachedFraction(current, milestone, centre_px.y, s_.minOffset_px) >= s_.reachFraction) {
    reason_ = "reached";
    return true;
  }
  const double e = milestoneError(current, milestone);
  if (e < minimum_) {
    minimum_ = e;
    risen_ = 0;
  } else if (e > minimum_ + s_.rise_px) {
    if (++risen_ >= s_.confirmFrames) {
      reason_ = "error-minimum";
      return true;
    }
  } else {
    risen_ = 0;
  }
  return false;
}

}  // namespace retrace::baselines
