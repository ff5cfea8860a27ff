#pragma once

#include <deque>
#include <optional>

namespace retrace::homing {

/// The target waypoint's heading in the odometry's frame, from the yaw that each frame measures
/// against the waypoint's reference image and the odometry's heading at that frame. It stays put
/// while the robot homes to that waypoint (the reference does not move, and odometry drifts
/// little over a leg), so the median of the last frames' readings predicts the next frame's yaw
/// from the odometry alone (MvhParameters::track_yaw). Angles in degrees, as
/// vision::MotionEstimate::yaw_deg (the reference's heading minus the current one).
class YawTracker {
 public:
  /// Readings before a prediction is made, and the most that are kept (the newest).
  static constexpr int kMinReadings = 5;
  static constexpr int kWindow = 15;

  void reset() { headings_deg_.clear(); }
  void add(double odometryHeading_deg, double yaw_deg);
  /// The yaw a frame taken at this odometry heading should measure; none before kMinReadings.
  std::optional<double> predictYaw_deg(double odometryHeading_deg) const;
  int readings() const { return int(headings_deg_.size()); }

 private:
  std::deque<double> headings_deg_;  ///< the waypoint's heading, unwrapped around the first
};

}  // namespace retrace::homing
