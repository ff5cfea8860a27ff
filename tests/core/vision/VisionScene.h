#pragma once
// Test helpers of the vision tests: landmarks seen by exact pinhole cameras on the floor plane.
// Frame: the waypoint (reference) camera's, x right, y down, z forward; a camera pose is its
// centre (x, z) and its yaw (> 0 turned right), as in the paper's Fig. 2 and Fig. 3.
#include <cmath>
#include <numbers>
#include <opencv2/core/types.hpp>
#include <optional>
#include <random>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::test {

struct ScenePose {
  double x_m = 0.0;
  double z_m = 0.0;
  double yaw_deg = 0.0;
};

inline double toRad(double deg) { return deg * std::numbers::pi / 180.0; }
inline double toDeg(double rad) { return rad * 180.0 / std::numbers::pi; }

/// The landmark in the coordinates of a camera at `pose` (Eq. 7 for a pure rotation).
inline cv::Point3d toCamera(const cv::Point3d& p, const ScenePose& pose) {
  const double h = toRad(pose.yaw_deg);
  const double dx = p.x - pose.x_m;
  const double dz = p.z - pose.z_m;
  return {dx * std::cos(h) - dz * std::sin(h), p.y, dx * std::sin(h) + dz * std::cos(h)};
}

/// Pixel of a camera-frame point (Eq. 5 plus the principal point); nothing when it lies behind
/// the camera or outside the image.
inline std::optional<cv::Point2d> project(const CameraModel& c, const cv::Point3d& q) {
  if (q.z <= 1e-6) return std::nullopt;
  const cv::Point2d uv(c.fx_px * q.x / q.z + c.cx_px, c.fy_px * q.y / q.z + c.cy_px);
  if (uv.x < 0.0 || uv.y < 0.0 || uv.x > c.width - 1.0 || uv.y > c.height - 1.0) {
    return std::nullopt;
  }
  return uv;
}

/// `count` landmarks inside `fraction` of the field of view of a camera at `pose`, at depths
/// [zNear, zFar] from it.
inline std::vector<cv::Point3d> landmarksInView(const CameraModel& c, const ScenePose& pose,
                                                int count, double zNear, double zFar, unsigned seed,
                                                double fraction = 0.95) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double tanA = fraction * (c.width - 1) / 2.0 / c.fx_px;
  const double tanE = fraction * (c.height - 1) / 2.0 / c.fy_px;
  const double h = toRad(pose.yaw_deg);
  std::vector<cv::Point3d> points;
  while (int(points.size()) < count) {
    const double z = zNear + (zFar - zNear) * unit(rng);
    const double x = (2.0 * unit(rng) - 1.0) * tanA * z;
    const double y = (2.0 * unit(rng) - 1.0) * tanE * z;
    // Camera frame back to the scene frame (inverse of toCamera).
    points.emplace_back(pose.x_m + x * std::cos(h) + z * std::sin(h), y,
                        pose.z_m - x * std::sin(h) + z * std::cos(h));
  }
  return points;
}

/// Correspondences (current ↔ reference) of the landmarks both cameras see, optionally with
/// Gaussian pixel noise.
struct Correspondences {
  std::vector<cv::Point2f> current, reference;
  std::vector<cv::Point2d> currentExact, referenceExact;
};

inline Correspondences correspond(const CameraModel& c, const std::vector<cv::Point3d>& landmarks,
                                  const ScenePose& current, const ScenePose& reference,
                                  double noise_px = 0.0, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px > 0.0 ? noise_px : 1.0);
  auto jitter = [&]() { return noise_px > 0.0 ? noise(rng) : 0.0; };
  Correspondences out;
  for (const cv::Point3d& p : landmarks) {
    const auto a = project(c, toCamera(p, current));
    const auto b = project(c, toCamera(p, reference));
    if (!a || !b) continue;
    out.currentExact.push_back(*a);
    out.referenceExact.push_back(*b);
    out.current.emplace_back(float(a->x + jitter()), float(a->y + jitter()));
    out.reference.emplace_back(float(b->x + jitter()), float(b->y + jitter()));
  }
  return out;
}

/// The reference camera's centre direction and relative yaw as seen from the current camera.
inline double expectedPhiDeg(const ScenePose& current, const ScenePose& reference) {
  const cv::Point3d c = toCamera({reference.x_m, 0.0, reference.z_m}, current);
  return toDeg(std::atan2(c.x, c.z));
}

}  // namespace retrace::test
