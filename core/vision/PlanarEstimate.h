#pragma once
// The calibrated motion estimate under the planar-motion model; internal to core/vision (called
// by estimateMotion()).

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::vision {
struct MotionParams;
struct MotionResult;
}  // namespace retrace::vision

namespace retrace::vision::detail {

/// The calibrated estimate under the planar-motion model (rotation about the vertical axis,
/// translation in the floor plane): see PlanarMotion.h. With `fixedYaw_deg` the yaw is taken as
/// given and φ alone is fitted.
void estimatePlanar(MotionResult& r, const std::vector<cv::Point2f>& current,
                    const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                    const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold,
                    int minimum, const MotionParams& params, const CameraModel& model,
                    std::optional<double> fixedYaw_deg = std::nullopt);

}  // namespace retrace::vision::detail
