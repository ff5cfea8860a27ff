#pragma once
// The estimate under the general model: a five-point essential matrix (calibrated) or a
// fundamental matrix with a nominal camera; internal to core/vision (called by estimateMotion()).

#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::vision {
struct MotionParams;
struct MotionResult;
}  // namespace retrace::vision

namespace retrace::vision::detail {

/// Fits E (calibrated) or F (then E = Kᵀ F K), polishes it, tells a short baseline, and with
/// MotionParams::selectModel tests whether one plane explains the matches as well (see
/// resolvePlanarScene()). `current`/`reference` are levelled pixels, x1/x2 their normalized
/// bearings; `threshold` is the inlier threshold in normalized units, `threshold_px` in pixels.
void estimateGeneral(MotionResult& r, const std::vector<cv::Point2f>& current,
                     const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                     const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold,
                     double threshold_px, int minimum, const MotionParams& params,
                     const CameraModel& model, bool calibrated);

/// One physically possible reading of a homography's decomposition.
struct PlaneReading {
  cv::Matx33d R;
  cv::Vec3d t;
  double phi_deg = 0.0;
  double yaw_deg = 0.0;
  /// How far the motion is from one on a level floor: the rotation left once the yaw about the
  /// vertical is undone, plus the climb of the translation (degrees).
  double offFloor_deg = 0.0;
  /// Correspondences of all (on the plane or not) within the epipolar threshold of this motion:
  /// the points off the plane tell the readings apart.
  int support = 0;
};

/// A homography fitted to the correspondences and, when it explains at least
/// MotionParams::planarSceneRatio of `epipolarInliers` (`planar`), its readings, nearest to a
/// motion on the floor first.
struct PlaneFit {
  bool planar = false;
  int inliers = 0;
  std::vector<unsigned char> mask;
  std::vector<PlaneReading> readings;
};

PlaneFit fitPlane(const std::vector<cv::Point2f>& current,
                  const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                  const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold_px,
                  int minimum, int epipolarInliers, const MotionParams& params);

/// Correspondences within `threshold` (normalized units, Sampson) of the motion X2 = R X1 + t.
int epipolarSupport(const cv::Matx33d& R, const cv::Vec3d& t, const std::vector<cv::Vec3d>& x1,
                    const std::vector<cv::Vec3d>& x2, double threshold);

/// Sets r from a planar scene: the chosen reading's motion, or (none) φ unknown
/// (MotionProblem::PlanarScene); the homography's inliers either way.
void applyPlaneReading(MotionResult& r, const PlaneFit& fit, const PlaneReading* chosen,
                       const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& reference, const cv::Matx33d& K);

/// The degeneracy test: fits a homography to the correspondences; when it explains nearly as many
/// of them as r's epipolar geometry (MotionParams::planarSceneRatio), the scene is one plane and E
/// is not determined by it. Then the homography's decomposition gives the motion if its
/// physically possible solutions agree (or the floor-plane prior picks one); otherwise r's φ is
/// declared unknown (MotionProblem::PlanarScene). Returns true when it decided r (planar scene),
/// false when the general estimate stands.
bool resolvePlanarScene(MotionResult& r, const std::vector<cv::Point2f>& current,
                        const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                        const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold_px,
                        int minimum, const MotionParams& params);

}  // namespace retrace::vision::detail
