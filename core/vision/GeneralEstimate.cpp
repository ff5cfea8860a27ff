#include "core/vision/GeneralEstimate.h"

#include <QLoggingCategory>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "core/Logging.h"
#include "core/vision/EssentialRefinement.h"
#include "core/vision/MotionEstimator.h"
#include "core/vision/MotionMeasures.h"

namespace retrace::vision::detail {

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

/// The first 3×3 solution of a stacked result, as doubles; empty when there is none.
cv::Mat firstSolution(const cv::Mat& stacked) {
  if (stacked.rows < 3 || stacked.cols != 3) return {};
  cv::Mat m;
  stacked.rowRange(0, 3).convertTo(m, CV_64F);
  return cv::checkRange(m) ? m : cv::Mat();
}

}  // namespace

void estimateGeneral(MotionResult& r, const std::vector<cv::Point2f>& current,
                     const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                     const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold,
                     double threshold_px, int minimum, const MotionParams& params,
                     const CameraModel& model, bool calibrated) {
  MotionEstimate& e = r.estimate;
  const int n = int(current.size());
  r.model = calibrated ? MotionModel::Essential : MotionModel::Fundamental;
  cv::Mat mask;
  cv::Mat E;
  try {
    if (calibrated) {
      const int method = params.method == RobustMethod::Magsac ? cv::USAC_MAGSAC : cv::RANSAC;
      E = firstSolution(cv::findEssentialMat(current, reference, K, method, params.confidence,
                                             threshold_px, params.maxIterations, mask));
    } else {
      const int method =
          params.method == RobustMethod::Magsac ? int(cv::USAC_MAGSAC) : int(cv::FM_RANSAC);
      const cv::Mat F = firstSolution(cv::findFundamentalMat(
          current, reference, method, threshold_px, params.confidence, params.maxIterations, mask));
      if (!F.empty()) E = cv::Mat(K.t()) * F * cv::Mat(K);
    }
  } catch (const cv::Exception& ex) {
    qCDebug(lcVision) << "epipolar geometry failed:" << ex.what();
    E.release();
  }
  if (E.empty() || mask.total() != size_t(n)) {
    r.problem = MotionProblem::EstimationFailed;
    applyDisplacement(e, meanDisplacement(current, reference));
    return;
  }
  r.inlierMask.assign(mask.ptr<unsigned char>(), mask.ptr<unsigned char>() + n);
  e.inliers = cv::countNonZero(mask);
  r.generalInliers = e.inliers;
  if (e.inliers < minimum) {
    r.problem = MotionProblem::TooFewInliers;
    applyDisplacement(e, meanDisplacement(current, reference));
    return;
  }

  // Polish E on all inliers, take the inliers of the polished model, polish once more.
  // The polish fits the points within a wider band than the inlier threshold: cutting the noise
  // distribution at the threshold of the (biased) RANSAC model would keep the bias.
  const double fitThreshold = params.refineBand * threshold;
  auto score = [&](const cv::Matx33d& model) {  // MSAC: truncated squared Sampson distances
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double d = sampsonDistance(model, x1[i], x2[i]);
      sum += std::min(d * d, fitThreshold * fitThreshold);
    }
    return sum;
  };
  cv::Matx33d essential(E);
  double best = score(essential);
  std::vector<unsigned char> fitMask = r.inlierMask;
  for (int round = 0; round < 3; ++round) {
    if (calibrated) {
      for (int i = 0; i < n; ++i) {
        fitMask[i] = sampsonDistance(essential, x1[i], x2[i]) < fitThreshold ? 1 : 0;
      }
    }
    const cv::Matx33d polished = refineEssential(essential, x1, x2, fitMask, 10);
    const double polishedScore = score(polished);
    if (!(polishedScore < best)) break;
    essential = polished;
    best = polishedScore;
  }
  // Uncalibrated, F chose the inliers: a nominal K need not fit them all as an essential matrix.
  if (calibrated) {
    for (int i = 0; i < n; ++i) {
      r.inlierMask[i] = sampsonDistance(essential, x1[i], x2[i]) < threshold ? 1 : 0;
    }
  }
  e.inliers = int(std::count(r.inlierMask.begin(), r.inlierMask.end(), 1));
  r.generalInliers = e.inliers;
  if (e.inliers < minimum) {
    r.problem = MotionProblem::TooFewInliers;
    applyDisplacement(e, meanDisplacement(current, reference));
    return;
  }
  e.geometryValid = true;
  applyDisplacement(e, meanDisplacement(current, reference, r.inlierMask));

  // A rotation alone explains the flow when the baseline is too short: then t is noise. Of the
  // two rotations E allows, the one that carries the points over best is the rotation.
  cv::Mat R1, R2, tAny;
  cv::decomposeEssentialMat(cv::Mat(essential), R1, R2, tAny);
  const double parallax1 = medianParallax(current, reference, r.inlierMask, K, cv::Matx33d(R1));
  const double parallax2 = medianParallax(current, reference, r.inlierMask, K, cv::Matx33d(R2));
  const double parallax = std::min(parallax1, parallax2);
  const double shortBelow = shortBaselineBelow_px(essential, x1, x2, r.inlierMask, params, model);
  if (parallax < shortBelow) {
    r.problem = MotionProblem::ShortBaseline;
    r.R = cv::Matx33d(parallax1 <= parallax2 ? R1 : R2);
    r.t = cv::Vec3d(0, 0, 0);
    r.medianParallax_px = parallax;
    e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
    e.phi_deg = 0.0;
    e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
    return;
  }

  if (params.selectModel &&
      resolvePlanarScene(r, current, reference, x1, x2, K, threshold_px, minimum, params)) {
    return;
  }

  cv::Mat Rm, tm;
  cv::Mat cheirality(r.inlierMask, true);
  int inFront = 0;
  try {
    inFront =
        cv::recoverPose(cv::Mat(essential), current, reference, cv::Mat(K), Rm, tm, cheirality);
  } catch (const cv::Exception& ex) {
    qCDebug(lcVision) << "pose recovery failed:" << ex.what();
  }
  if (inFront <= 0 || Rm.empty() || tm.empty()) {
    r.problem = MotionProblem::EstimationFailed;
    e.geometryValid = false;
    applyDisplacement(e, meanDisplacement(current, reference));
    return;
  }
  Rm.convertTo(Rm, CV_64F);
  tm.convertTo(tm, CV_64F);
  r.R = cv::Matx33d(Rm);
  r.t = cv::Vec3d(tm.at<double>(0), tm.at<double>(1), tm.at<double>(2));
  r.medianParallax_px = medianParallax(current, reference, r.inlierMask, K, r.R);
  // The reference optical axis seen from the current camera is Rᵀ·(0, 0, 1): R's third row.
  e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
  e.phi_deg = phiOf_deg(r.R, r.t);  // the reference camera's centre seen from the current one
  e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
  r.phiUncertainty_deg = phiUncertainty_deg(r.R, r.t, x1, x2, r.inlierMask, false);
}

namespace {

double angleOfRotation(const cv::Matx33d& R) {
  return std::acos(std::clamp(0.5 * (cv::trace(R) - 1.0), -1.0, 1.0)) * kToDeg;
}

}  // namespace

int epipolarSupport(const cv::Matx33d& R, const cv::Vec3d& t, const std::vector<cv::Vec3d>& x1,
                    const std::vector<cv::Vec3d>& x2, double threshold) {
  const cv::Matx33d E = essentialOf(R, t);
  int support = 0;
  for (size_t i = 0; i < x1.size(); ++i) {
    if (sampsonDistance(E, x1[i], x2[i]) < threshold) ++support;
  }
  return support;
}

PlaneFit fitPlane(const std::vector<cv::Point2f>& current,
                  const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                  const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold_px,
                  int minimum, int epipolarInliers, const MotionParams& params) {
  PlaneFit fit;
  const int n = int(current.size());
  cv::Mat mask;
  cv::Mat H;
  try {
    H = cv::findHomography(current, reference, cv::RANSAC,
                           params.homographyThresholdFactor * threshold_px, mask,
                           params.maxIterations, params.confidence);
  } catch (const cv::Exception& ex) {
    qCDebug(lcVision) << "homography failed:" << ex.what();
    return fit;
  }
  if (H.empty() || mask.total() != size_t(n) || !cv::checkRange(H)) return fit;
  fit.inliers = cv::countNonZero(mask);
  if (fit.inliers < params.planarSceneRatio * epipolarInliers || fit.inliers < minimum) return fit;
  fit.planar = true;
  fit.mask.assign(mask.ptr<unsigned char>(), mask.ptr<unsigned char>() + n);

  // One plane explains the matches: E is not determined by them, the homography's decomposition
  // (Malis and Vargas 2007) gives the motion up to a two-fold ambiguity. (For a vertical wall
  // and a motion on the floor both readings are motions on the floor.)
  const double focal = 0.5 * (K(0, 0) + K(1, 1));
  const double epipolarThreshold = threshold_px / focal;
  std::vector<cv::Mat> rotations, translations, normals;
  H.convertTo(H, CV_64F);
  cv::decomposeHomographyMat(H, cv::Mat(K), rotations, translations, normals);
  for (size_t s = 0; s < rotations.size(); ++s) {
    PlaneReading p;
    p.R = cv::Matx33d(rotations[s]);
    p.t = cv::Vec3d(translations[s]);
    const cv::Vec3d normal(normals[s]);
    const cv::Vec3d normal2 = p.R * normal;
    int visible = 0;
    for (int i = 0; i < n; ++i) {
      if (fit.mask[i] && normal.dot(x1[i]) > 0.0 && normal2.dot(x2[i]) > 0.0) ++visible;
    }
    if (visible < 0.9 * fit.inliers || cv::norm(p.t) < 1e-9) continue;
    p.t /= cv::norm(p.t);
    const cv::Vec3d c = -(p.R.t() * p.t);  // c[1] also gives the reading's angle off the floor
    p.phi_deg = std::atan2(c[0], c[2]) * kToDeg;
    p.yaw_deg = std::atan2(p.R(2, 0), p.R(2, 2)) * kToDeg;
    // The rotation about the vertical nearest to R: R_y(θ) with θ from its first row.
    const double theta = std::atan2(p.R(0, 2), p.R(0, 0));
    const cv::Matx33d Ry(std::cos(theta), 0, std::sin(theta), 0, 1, 0, -std::sin(theta), 0,
                         std::cos(theta));
    p.offFloor_deg =
        angleOfRotation(p.R * Ry.t()) + std::asin(std::min(1.0, std::abs(c[1]))) * kToDeg;
    p.support = epipolarSupport(p.R, p.t, x1, x2, epipolarThreshold);
    qCDebug(lcVision) << "homography reading: phi" << p.phi_deg << "yaw" << p.yaw_deg
                      << "off the floor by" << p.offFloor_deg << "deg, support" << p.support;
    fit.readings.push_back(p);
  }
  std::sort(
      fit.readings.begin(), fit.readings.end(),
      [](const PlaneReading& a, const PlaneReading& b) { return a.offFloor_deg < b.offFloor_deg; });
  return fit;
}

void applyPlaneReading(MotionResult& r, const PlaneFit& fit, const PlaneReading* chosen,
                       const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& reference, const cv::Matx33d& K) {
  MotionEstimate& e = r.estimate;
  r.homographyInliers = fit.inliers;
  r.inlierMask = fit.mask;
  e.inliers = fit.inliers;
  e.geometryValid = true;
  r.model = MotionModel::Homography;
  applyDisplacement(e, meanDisplacement(current, reference, r.inlierMask));
  if (!chosen) {
    // Two motions explain the plane equally well: no direction, only the views' agreement.
    r.problem = MotionProblem::PlanarScene;
    r.t = cv::Vec3d(0, 0, 0);
    if (!fit.readings.empty()) r.R = fit.readings.front().R;
    e.phi_deg = 0.0;
    r.phiUncertainty_deg = -1.0;
  } else {
    r.problem = MotionProblem::None;
    r.R = chosen->R;
    r.t = chosen->t;
    e.phi_deg = chosen->phi_deg;
  }
  e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
  e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
  r.medianParallax_px = medianParallax(current, reference, r.inlierMask, K, r.R);
}

bool resolvePlanarScene(MotionResult& r, const std::vector<cv::Point2f>& current,
                        const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                        const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold_px,
                        int minimum, const MotionParams& params) {
  const PlaneFit fit =
      fitPlane(current, reference, x1, x2, K, threshold_px, minimum, r.estimate.inliers, params);
  r.homographyInliers = fit.inliers;
  if (!fit.planar) return false;
  const PlaneReading* chosen = nullptr;
  const auto& possible = fit.readings;
  if (possible.size() == 1) {
    chosen = &possible[0];
  } else if (possible.size() >= 2) {
    const PlaneReading& a = possible[0];  // the nearer to a motion on the floor
    const PlaneReading& b = possible[1];
    const double dphi = std::abs(std::remainder(a.phi_deg - b.phi_deg, 360.0));
    const double dyaw = std::abs(std::remainder(a.yaw_deg - b.yaw_deg, 360.0));
    if (dphi <= params.planarSceneAgreement_deg && dyaw <= params.planarSceneAgreement_deg) {
      chosen = &a;  // the two readings agree
    } else if (params.planar && b.offFloor_deg > 2.0 * a.offFloor_deg &&
               b.offFloor_deg - a.offFloor_deg > params.planarSceneAgreement_deg) {
      chosen = &a;  // only one of them is a motion on the floor
    } else if (a.support >= b.support + params.parallaxSupportMargin) {
      chosen = &a;  // the points off the plane side with one reading
    } else if (b.support >= a.support + params.parallaxSupportMargin) {
      chosen = &b;
    }
  }
  applyPlaneReading(r, fit, chosen, current, reference, K);
  return true;
}

}  // namespace retrace::vision::detail
