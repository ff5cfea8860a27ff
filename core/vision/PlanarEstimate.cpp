#include "core/vision/PlanarEstimate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "core/Logging.h"
#include "core/vision/EssentialRefinement.h"
#include "core/vision/MotionEstimator.h"
#include "core/vision/MotionMeasures.h"
#include "core/vision/PlanarMotion.h"

namespace retrace::vision::detail {

namespace {
constexpr double kToDeg = 180.0 / std::numbers::pi;

double phiOf(const PlanarMotion& m) {
  return phiOf_deg(planarRotation(m.theta_rad), planarTranslation(m.alpha_rad));
}

/// A repeating floor (tiles, a carpet's pattern) matches itself one period away, and its matches
/// then agree on a false motion: the true one shifted by the period. Where the floor fills much
/// of the view, that alias can outvote the scene above it. Nothing above the camera's horizon
/// is floor, so the matches seen above it in both views are fitted on their own; when their fit
/// agrees on one motion (MotionParams::floorAliasCoherence of them), disagrees in φ with the fit
/// to all (MotionParams::planarSceneAgreement_deg), and the fit to all explains at most
/// MotionParams::floorAliasAboveShare of what it explains of them, the floor outvoted them:
/// their motion is taken and finished over all matches; nothing otherwise.
std::optional<PlanarFit> checkFloorAlias(const PlanarFit& fit, const std::vector<cv::Vec3d>& x1,
                                         const std::vector<cv::Vec3d>& x2,
                                         const PlanarFitParams& fitParams, int minimum,
                                         const MotionParams& params) {
  const double limit = -std::tan(params.floorAliasHorizon_deg / kToDeg);  // y points down
  std::vector<cv::Vec3d> a1, a2;
  int fitAbove = 0;
  for (std::size_t i = 0; i < x1.size(); ++i) {
    if (!(x1[i][1] < limit && x2[i][1] < limit)) continue;
    a1.push_back(x1[i]);
    a2.push_back(x2[i]);
    fitAbove += fit.inliers[i];
  }
  if (int(a1.size()) < minimum || a1.size() == x1.size()) return std::nullopt;
  const PlanarFit above = fitPlanarMotion(a1, a2, fitParams);
  // An alias leaves a coherent scene above unexplained. The few matches above the horizon of
  // opencv-doc's photographs (a chessboard below, clutter above) are mostly wrong: their own fit
  // keeps 30–61 % of them, against 89 % in the arena, and must not decide.
  if (!above.ok || above.inlierCount < std::max(minimum, fitAbove + params.parallaxSupportMargin) ||
      fitAbove > params.floorAliasAboveShare * above.inlierCount ||
      above.inlierCount < params.floorAliasCoherence * double(a1.size())) {
    return std::nullopt;
  }
  const double phiAll = phiOf(fit.motion), phiAbove = phiOf(above.motion);
  if (std::abs(std::remainder(phiAbove - phiAll, 360.0)) <= params.planarSceneAgreement_deg) {
    return std::nullopt;
  }
  PlanarFit finished = finishPlanarFit(above.motion, x1, x2, fitParams);
  qCDebug(lcVision) << "floor alias: phi" << phiAll << "from all" << fit.inlierCount << "inliers ("
                    << fitAbove << "of" << a1.size() << "above the horizon), phi" << phiAbove
                    << "from those above (" << above.inlierCount << "):" << finished.inlierCount
                    << "inliers, phi" << phiOf(finished.motion);
  if (!finished.ok) return std::nullopt;
  return finished;
}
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
  PlanarFit fit = fitPlanarMotion(x1, x2, fitParams);
  if (fit.ok && params.floorAliasCheck) {
    if (std::optional<PlanarFit> checked =
            checkFloorAlias(fit, x1, x2, fitParams, minimum, params)) {
      r.floorAliasInliers = fit.inlierCount;
      fit = std::move(*checked);
    }
  }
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
    e.phi_deg = phiOf_deg(r.R, r.t);
    r.phiUncertainty_deg = phiUncertainty_deg(r.R, r.t, x1, x2, r.inlierMask, true);
  }
  e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
  e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
}

}  // namespace retrace::vision::detail
