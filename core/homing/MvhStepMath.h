#pragma once

// Small helpers and constants shared by the MvhStateMachine's source files (MvhStateMachine.cpp,
// MvhSearch.cpp, MvhTaughtOdometry.cpp). Internal to core/homing.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/Pose.h"

namespace retrace::homing::mvh_detail {

inline double clampAbs(double value, double limit) { return std::clamp(value, -limit, limit); }

inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

constexpr size_t kRecentSteps = 200;  ///< steps of motion history kept for the backtrack
constexpr double kMaxBacktrack_m = 0.3;
constexpr double kReturnTolerance_deg = 1.5;
constexpr double kDegToRad = M_PI / 180.0;
/// Driving on odometry: the goal is reached when it is this little ahead, and the speed is the
/// distance left over this time (so the robot slows down over the last few centimetres).
constexpr double kOdometryReached_m = 0.005;
constexpr double kOdometryApproach_s = 0.5;
constexpr double kOdometryAligned_deg = 0.3;
constexpr double kPassedNear_m = 0.3;

inline double distance(const Pose2D& a, const Pose2D& b) {
  return std::hypot(a.x_m - b.x_m, a.z_m - b.z_m);
}

/// A turn towards `error_deg` at most `limit_dps`, and at least 2°/s so that it ends.
inline double turnTowards(double error_deg, double limit_dps) {
  const double w = std::clamp(2.0 * error_deg, -limit_dps, limit_dps);
  return std::abs(w) < 2.0 ? std::copysign(2.0, error_deg) : w;
}

}  // namespace retrace::homing::mvh_detail
