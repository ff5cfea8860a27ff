#pragma once
// What the motion estimates measure on the point correspondences, shared by the general
// (MotionEstimator.cpp) and the planar (PlanarEstimate.cpp) estimate. Internal to core/vision.

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

#include "core/CameraModel.h"
#include "core/vision/MotionEstimate.h"

namespace retrace::vision {
struct Displacement;
struct MotionParams;
}  // namespace retrace::vision

namespace retrace::vision::detail {

/// The median of `values` (reordered); 0 for none.
double median(std::vector<double>& values);

/// K of a camera.
cv::Matx33d matrixOf(const CameraModel& camera);

/// Below this median parallax (pixels) the baseline is too short for φ: MotionParams'
/// minParallax_px (scaled to the camera), or parallaxToNoise times the median epipolar residual
/// of E over the masked correspondences, whichever is larger.
double shortBaselineBelow_px(const cv::Matx33d& E, const std::vector<cv::Vec3d>& x1,
                             const std::vector<cv::Vec3d>& x2,
                             const std::vector<unsigned char>& mask, const MotionParams& params,
                             const CameraModel& model);

/// Copies the displacements into the estimate.
void applyDisplacement(MotionEstimate& e, const Displacement& d);

/// Median distance between the reference points and the current points carried over by the
/// rotation alone (the infinite homography K R K⁻¹): the flow translation explains.
double medianParallax(const std::vector<cv::Point2f>& current,
                      const std::vector<cv::Point2f>& reference,
                      const std::vector<unsigned char>& mask, const cv::Matx33d& K,
                      const cv::Matx33d& R);

/// Mean |v' - v| over the inliers once the current points are rotated into the reference
/// camera's orientation (H = K R K⁻¹): what is left is the translation's share alone.
double meanDerotatedDv(const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& reference,
                       const std::vector<unsigned char>& mask, const cv::Matx33d& K,
                       const cv::Matx33d& R);

}  // namespace retrace::vision::detail
