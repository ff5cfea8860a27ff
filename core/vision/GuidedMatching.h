#pragma once
// Guided matching: once a motion is estimated, match again among the keypoint pairs it explains.
// A brick wall or a carpet has many keypoints that look alike; the image-wide ratio test drops
// them all, although only one of them lies on the epipolar line.

#include <opencv2/core/mat.hpp>
#include <opencv2/core/matx.hpp>
#include <vector>

namespace retrace::vision {

/// The pairs (CV_8U; a row per current, a column per reference bearing; 1: admitted) that the
/// motion X_reference = R · X_current + t explains: within `threshold` (Sampson distance,
/// normalized units) of its epipolar geometry and, where the pair has more parallax than that,
/// triangulated in front of both cameras. Bearings are normalized (z = 1).
cv::Mat epipolarCandidates(const std::vector<cv::Vec3d>& current,
                           const std::vector<cv::Vec3d>& reference, const cv::Matx33d& R,
                           const cv::Vec3d& t, double threshold);

}  // namespace retrace::vision
