#pragma once
// Where a camera's pixels point in the robot's level frame: the lens model and the mount undone.

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::vision {

/// The rotation from camera to robot coordinates, X_robot = R · X_camera: R_x(−pitch) · R_z(roll)
/// (x right, y down, z forward in both).
cv::Matx33d robotFromCamera(const CameraMount& mount);

/// The pitch and roll of a camera that sees the robot's down direction (the floor normal,
/// pointing down) along `down_camera`, a vector in camera coordinates (any length).
CameraMount mountFromDown(const cv::Vec3d& down_camera);

/// OpenCV's (k1, k2, p1, p2, k3).
cv::Vec<double, 5> distortionOf(const CameraModel& camera);

/// The pixels an ideal, level pinhole camera with the same fx, fy, cx, cy at the same place would
/// see: the lens model removed (cv::undistortPoints), the bearing rotated by the mount, projected
/// again. For a level camera without distortion the points come back unchanged.
std::vector<cv::Point2f> levelledPixels(const std::vector<cv::Point2f>& pixels,
                                        const CameraModel& camera);

/// The inverse of levelledPixels() for one point: where the level pinhole pixel falls in the
/// camera's real (tilted, distorted) image.
cv::Point2d cameraPixelOfLevelled(const cv::Point2d& levelled, const CameraModel& camera);

}  // namespace retrace::vision
