#include "core/vision/CameraGeometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

namespace retrace::vision {

namespace {
constexpr double kToRad = std::numbers::pi / 180.0;
constexpr double kToDeg = 180.0 / std::numbers::pi;
/// Bearings closer to the camera plane than this (z) are kept in front of it.
constexpr double kMinDepth = 1e-6;
const cv::TermCriteria kUndistortCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50,
                                          1e-10);

cv::Matx33d intrinsics(const CameraModel& c) {
  return {c.fx_px, 0.0, c.cx_px, 0.0, c.fy_px, c.cy_px, 0.0, 0.0, 1.0};
}
}  // namespace

cv::Matx33d robotFromCamera(const CameraMount& mount) {
  const double p = -mount.pitch_deg * kToRad, r = mount.roll_deg * kToRad;
  const cv::Matx33d Rx(1, 0, 0, 0, std::cos(p), -std::sin(p), 0, std::sin(p), std::cos(p));
  const cv::Matx33d Rz(std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r), 0, 0, 0, 1);
  return Rx * Rz;
}

CameraMount mountFromDown(const cv::Vec3d& down_camera) {
  // robotFromCamera() · d = (0, 1, 0) for the camera's d. With R = R_x(−p) R_z(r):
  // R_z(r) · d = R_x(p) · (0, 1, 0) = (0, cos p, sin p), so d_z = sin p and
  // (d_x, d_y) = R_z(−r) · (0, cos p) = (cos p · sin r, cos p · cos r).
  const cv::Vec3d d = down_camera / cv::norm(down_camera);
  CameraMount mount;
  mount.pitch_deg = std::asin(std::clamp(d[2], -1.0, 1.0)) * kToDeg;
  mount.roll_deg = std::atan2(d[0], d[1]) * kToDeg;
  return mount;
}

cv::Vec<double, 5> distortionOf(const CameraModel& c) { return {c.k1, c.k2, c.p1, c.p2, c.k3}; }

std::vector<cv::Point2f> levelledPixels(const std::vector<cv::Point2f>& pixels,
                                        const CameraModel& camera) {
  if (pixels.empty() || (!camera.distorted() && camera.mount.isLevel())) return pixels;
  const cv::Matx33d K = intrinsics(camera);
  std::vector<cv::Point2f> normalized;
  if (camera.distorted()) {
    // OpenCV's default of 5 fixed-point iterations leaves pixels near the corners of a strongly
    // distorting lens off by a pixel or more.
    cv::undistortPoints(pixels, normalized, K, distortionOf(camera), cv::noArray(), cv::noArray(),
                        kUndistortCriteria);
  } else {
    normalized.resize(pixels.size());
    for (size_t i = 0; i < pixels.size(); ++i) {
      normalized[i] = {float((pixels[i].x - camera.cx_px) / camera.fx_px),
                       float((pixels[i].y - camera.cy_px) / camera.fy_px)};
    }
  }
  const cv::Matx33d R = robotFromCamera(camera.mount);
  const bool level = camera.mount.isLevel();
  std::vector<cv::Point2f> out(pixels.size());
  for (size_t i = 0; i < pixels.size(); ++i) {
    cv::Vec3d b(normalized[i].x, normalized[i].y, 1.0);
    if (!level) b = R * b;
    const double z = std::max(b[2], kMinDepth);
    out[i] = {float(camera.fx_px * b[0] / z + camera.cx_px),
              float(camera.fy_px * b[1] / z + camera.cy_px)};
  }
  return out;
}

cv::Point2d cameraPixelOfLevelled(const cv::Point2d& levelled, const CameraModel& camera) {
  const cv::Vec3d robot((levelled.x - camera.cx_px) / camera.fx_px,
                        (levelled.y - camera.cy_px) / camera.fy_px, 1.0);
  const cv::Vec3d b = robotFromCamera(camera.mount).t() * robot;
  const std::vector<cv::Point3d> object{cv::Point3d(b[0], b[1], std::max(b[2], kMinDepth))};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), intrinsics(camera),
                    distortionOf(camera), image);
  return image.front();
}

}  // namespace retrace::vision
