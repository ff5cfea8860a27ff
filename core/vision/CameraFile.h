#pragma once

#include <QString>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::vision {

/// A camera calibration as OpenCV's calibration sample stores it.
struct CameraCalibration {
  /// Intrinsics and resolution; k1, k2, p1, p2, k3 copied from the distortion coefficients; the
  /// mount from `camera_pitch_deg` and `camera_roll_deg` when the file has them.
  CameraModel camera;
  /// All distortion coefficients in OpenCV's order (k1, k2, p1, p2[, k3[, k4, k5, k6[, ...]]]);
  /// empty when the file has none.
  std::vector<double> distortion;

  /// True when a coefficient beyond OpenCV's first five (k4…k6, s1…s4, τx, τy) is non-zero, so
  /// CameraModel alone does not describe the lens: undistort with undistortPixels() first.
  bool needsFullDistortion() const;
};

/// Reads an OpenCV calibration file (YAML, XML or JSON through cv::FileStorage) with the keys
/// `camera_matrix` (3×3), `distortion_coefficients` (optional: 4, 5, 8, 12 or 14 values),
/// `image_width` and `image_height`, and optionally Retrace's `camera_pitch_deg` and
/// `camera_roll_deg` (the mount, within ±kMaxMountAngle_deg). On failure returns nothing and sets
/// `error` to one line naming the file, the key and the problem.
std::optional<CameraCalibration> readCameraFile(const QString& path, QString* error = nullptr);

/// Writes those keys (atomically); false and `error` on failure.
bool writeCameraFile(const QString& path, const CameraCalibration& calibration,
                     QString* error = nullptr);

/// The pixel positions of an ideal pinhole camera with the same intrinsics (all distortion
/// coefficients removed), or with the intrinsics of `into` (fx, fy, cx, cy) when given: the second
/// camera of a stereo pair seen through the first one's K.
std::vector<cv::Point2f> undistortPixels(const std::vector<cv::Point2f>& points,
                                         const CameraCalibration& calibration,
                                         const CameraModel* into = nullptr);

}  // namespace retrace::vision
