#include "core/vision/PlanarEstimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/vision/EssentialRefinement.h"
#include "core/vision/MotionEstimator.h"
#include "core/vision/MotionMeasures.h"
#include "core/vision/PlanarMotion.h"

namespace retrace::vision::detail {

namespace {
constexpr double kToDeg = 180.0 / std::numbers::pi;
}  // namespace

void estimatePlanar(MotionResult& r, const std::vector<cv::Point2f>& current,
                    const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                    const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold,
                    int minimum, const MotionParams& params, const CameraModel& model,
                    std::optional<double> fixedYaw_deg) {
  MotionEstimate& e = r.estimate;
  PlanarFitParams fitParams;
  if (fixedYaw_deg) fitParams.fixedTheta_rad = -*fixedYaw_deg / kToDeg;  // yaw = −θ
  fitParams.threshold = threshold;
  fitParams.refineBand = params.refineBand;
  fitParams.confidence = params.confidence;
  fitParams.maxIterations = params.maxIterations;
  const PlanarFit fit = fitPlanarMotion(x1, x2, fitParams);
  if (!fit.ok) {
    r.problem = MotionProblem::EstimationFailed;
    applyDisplacement(e, meanDisplacement(current, reference));
    return;
  }
  r.inlierMask = fit.inliers;
  e.inliers = fit.inlierCount;
  if (e.inliers < minimum) {
    r.problem = MotionProblem::TooFewInliers;
    applyDisplacement(e, meanDisplacement(current, reference));
    return;
  }
  e.geometryValid = true;
  applyDisplacement(e, meanDisplacement(current, reference, r.inlierMask));

  const cv::Matx33d R = planarRotation(fit.motion.theta_rad);
  const cv::Matx33d Rrot = planarRotation(planarRotationOnly(x1, x2, r.inlierMask));
  const cv::Matx33d E = planarEssential(fit.motion);
  const double parallaxE = medianParallax(current, reference, r.inlierMask, K, R);
  const double parallaxRot = medianParallax(current, reference, r.inlierMask, K, Rrot);
  const double parallax = std::min(parallaxE, parallaxRot);
  const double shortBelow = shortBaselineBelow_px(E, x1, x2, r.inlierMask, params, model);
  r.medianParallax_px = parallax;
  if (parallax < shortBelow) {
    r.problem = MotionProblem::ShortBaseline;
    r.R = parallaxRot <= parallaxE ? Rrot : R;
    r.t = cv::Vec3d(0, 0, 0);
    e.phi_deg = 0.0;
  } else {
    r.R = R;
    r.t = planarTranslation(fit.motion.alpha_rad);
    const cv::Vec3d c = -(r.R.t() * r.t);
    e.phi_deg = std::atan2(c[0], c[2]) * kToDeg;
    r.phiUncertainty_deg = phiUncertainty_deg(r.R, r.t, x1, x2, r.inlierMask, true);
  }
  e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
  e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
}

}  // namespace retrace::vision::detail
