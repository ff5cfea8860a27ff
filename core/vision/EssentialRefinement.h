#pragma once

#include <array>
#include <opencv2/core/matx.hpp>
#include <vector>

namespace retrace::vision {

/// Sampson distance of a correspondence to the epipolar geometry x2ᵀ E x1 = 0, in the units of
/// the (homogeneous, z = 1) points.
double sampsonDistance(const cv::Matx33d& E, const cv::Vec3d& x1, const cv::Vec3d& x2);

/// Least-squares polish of an essential matrix on the masked correspondences (RANSAC keeps the
/// best minimal sample, which is noisy): Levenberg–Marquardt over its five degrees of freedom
/// (rotation, direction of translation) on the squared Sampson distances. Points are normalized
/// (K⁻¹·pixel), z = 1.
cv::Matx33d refineEssential(const cv::Matx33d& E, const std::vector<cv::Vec3d>& x1,
                            const std::vector<cv::Vec3d>& x2,
                            const std::vector<unsigned char>& mask, int iterations = 3);

}  // namespace retrace::vision
