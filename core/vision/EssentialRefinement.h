#pragma once

#include <array>
#include <opencv2/core/matx.hpp>
#include <vector>

namespace retrace::vision {

/// Sampson distance of a correspondence to the epipolar geometry x2ᵀ E x1 = 0, in the units of
/// the (homogeneous, z = 1) points.
double sampsonDistance(const cv::Matx33d& E, const cv::Vec3d& x1, const cv::Vec3d& x2);

/// E = [t]× R, the essential matrix of the motion X2 = R·X1 + t.
cv::Matx33d essentialOf(const cv::Matx33d& R, const cv::Vec3d& t);

/// φ of the motion X2 = R·X1 + t, degrees: the direction in which the first camera sees the
/// second one's centre c = −Rᵀt, atan2(c.x, c.z).
double phiOf_deg(const cv::Matx33d& R, const cv::Vec3d& t);

/// Least-squares polish of an essential matrix on the masked correspondences (RANSAC keeps the
/// best minimal sample, which is noisy): Levenberg–Marquardt over its five degrees of freedom
/// (rotation, direction of translation) on the squared Sampson distances. Points are normalized
/// (K⁻¹·pixel), z = 1.
cv::Matx33d refineEssential(const cv::Matx33d& E, const std::vector<cv::Vec3d>& x1,
                            const std::vector<cv::Vec3d>& x2,
                            const std::vector<unsigned char>& mask, int iterations = 3);

/// The standard deviation of the direction φ (degrees) that the masked correspondences leave, for
/// the motion X2 = R·X1 + t: the Gauss–Newton covariance of the model's parameters (σ² (JᵀJ)⁻¹ on
/// the signed Sampson residuals, σ from their sum of squares) carried to φ = atan2(c.x, c.z),
/// c = −Rᵀt. `planar`: the two parameters of a motion on a level floor (a yaw about y, the
/// direction of t in the x–z plane); else the five of a general essential matrix. Large when
/// the matches do not determine the direction (a short baseline, the bas-relief ambiguity of a
/// narrow view, too few or clustered points); infinity when the problem is singular.
double phiUncertainty_deg(const cv::Matx33d& R, const cv::Vec3d& t,
                          const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const std::vector<unsigned char>& mask, bool planar);

}  // namespace retrace::vision
