#include "core/homing/YawTracker.h"

#include <algorithm>
#include <vector>

#include "core/Pose.h"

namespace retrace::homing {

void YawTracker::add(double odometryHeading_deg, double yaw_deg) {
  double heading = odometryHeading_deg + yaw_deg;
  if (!headings_deg_.empty()) {
    heading = headings_deg_.front() + wrapDeg(heading - headings_deg_.front());
  }
  headings_deg_.push_back(heading);
  while (int(headings_deg_.size()) > kWindow) headings_deg_.pop_front();
}

std::optional<double> YawTracker::predictYaw_deg(double odometryHeading_deg) const {
  if (int(headings_deg_.size()) < kMinReadings) return std::nullopt;
  std::vector<double> sorted(headings_deg_.begin(), headings_deg_.end());
  const auto mid = sorted.begin() + std::ptrdiff_t(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  return wrapDeg(*mid - odometryHeading_deg);
}

}  // namespace retrace::homing
