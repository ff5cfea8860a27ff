#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace retrace::vision {

/// Relative pose of two views of a camera that moves on a level floor: a rotation by `theta_rad`
/// about the camera's vertical (y) axis and a unit translation at `alpha_rad` in the camera's
/// x–z plane. In OpenCV's convention (x2 = R x1 + t): R = R_y(theta), t = (sin α, 0, cos α).
struct PlanarMotion {
  double theta_rad = 0.0;
  double alpha_rad = 0.0;
};

/// R_y(theta): [[cos, 0, sin], [0, 1, 0], [-sin, 0, cos]].
cv::Matx33d planarRotation(double theta_rad);
cv::Vec3d planarTranslation(double alpha_rad);
/// E = [t]× R of a planar motion.
cv::Matx33d planarEssential(const PlanarMotion& motion);

struct PlanarFitParams {
  double threshold = 0.004;  ///< Sampson distance of an inlier, normalized image units
  double refineBand = 2.0;   ///< the polish fits the points within this multiple of it
  double confidence = 0.999;
  int maxIterations = 1000;
  /// When set, the rotation is known and only the direction of travel is fitted (one degree of
  /// freedom: RANSAC over one point, the polish on α alone).
  std::optional<double> fixedTheta_rad;
};

struct PlanarFit {
  bool ok = false;
  PlanarMotion motion;  ///< translation sign chosen so that most inliers lie in front
  std::vector<unsigned char> inliers;
  int inlierCount = 0;
};

/// Robust fit of a planar motion to normalized correspondences (x2ᵀ E x1 = 0; x1 the first
/// view, x2 the second), by RANSAC over the 2-point minimal solver, a Gauss–Newton polish on the
/// inliers and a cheirality test for the sign of t. Two degrees of freedom instead of the five
/// of a general essential matrix: far less noise in the direction, and no degeneracy when the
/// scene is one wall. With PlanarFitParams::fixedTheta_rad only α is fitted. Deterministic (fixed
/// random seed).
PlanarFit fitPlanarMotion(const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const PlanarFitParams& params);

/// The end of fitPlanarMotion() from the motion `start` (a RANSAC winner): the polish on the
/// points near it, the inliers and the sign of t. Also finishes a motion found on a subset of
/// the correspondences, over all of them.
PlanarFit finishPlanarFit(const PlanarMotion& start, const std::vector<cv::Vec3d>& x1,
                          const std::vector<cv::Vec3d>& x2, const PlanarFitParams& params);

/// The rotation about the vertical axis that best carries x1 onto x2 when the views differ by a
/// rotation only: the median difference of the horizontal angles.
double planarRotationOnly(const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const std::vector<unsigned char>& mask);

}  // namespace retrace::vision
