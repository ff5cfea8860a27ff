#include "core/Pose.h"

#include <cmath>
#include <numbers>

namespace retrace {

double wrapDeg(double angle_deg) {
  double a = std::fmod(angle_deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

Pose2D poseInFrameOf(const Pose2D& pose, const Pose2D& reference) {
  const double h = reference.heading_deg * std::numbers::pi / 180.0;
  const double dx = pose.x_m - reference.x_m;
  const double dz = pose.z_m - reference.z_m;
  // Right of heading h is (cos h, -sin h); forward is (sin h, cos h).
  return Pose2D{dx * std::cos(h) - dz * std::sin(h), dx * std::sin(h) + dz * std::cos(h),
                wrapDeg(pose.heading_deg - reference.heading_deg)};
}

}  // namespace retrace
