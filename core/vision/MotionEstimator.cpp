#include "core/vision/MotionEstimator.h"

#include <QCoreApplication>
#include <QLoggingCategory>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "core/Logging.h"
#include "core/vision/EssentialRefinement.h"
#include "core/vision/PlanarMotion.h"

namespace retrace::vision {

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

double median(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(values.begin(), mid);
  return 0.5 * (lower + upper);
}

cv::Matx33d matrixOf(const CameraModel& camera) {
  return {camera.fx_px, 0.0, camera.cx_px, 0.0, camera.fy_px, camera.cy_px, 0.0, 0.0, 1.0};
}

void applyDisplacement(MotionEstimate& e, const Displacement& d) {
  e.mean_du_px = d.mean_du_px;
  e.mean_dv_px = d.mean_dv_px;
  e.mean_duv_px = d.mean_duv_px;
  e.median_du_px = d.median_du_px;
}

/// The first 3×3 solution of a stacked result, as doubles; empty when there is none.
cv::Mat firstSolution(const cv::Mat& stacked) {
  if (stacked.rows < 3 || stacked.cols != 3) return {};
  cv::Mat m;
  stacked.rowRange(0, 3).convertTo(m, CV_64F);
  return cv::checkRange(m) ? m : cv::Mat();
}

/// Median distance between the reference points and the current points carried over by the
/// rotation alone (the infinite homography K R K⁻¹): the flow translation explains.
double medianParallax(const std::vector<cv::Point2f>& current,
                      const std::vector<cv::Point2f>& reference,
                      const std::vector<unsigned char>& mask, const cv::Matx33d& K,
                      const cv::Matx33d& R) {
  const cv::Matx33d H = K * R * K.inv();
  std::vector<double> residuals;
  residuals.reserve(current.size());
  for (size_t i = 0; i < current.size(); ++i) {
    if (!mask[i]) continue;
    const cv::Vec3d q = H * cv::Vec3d(current[i].x, current[i].y, 1.0);
    if (q[2] <= 1e-12) {
      residuals.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    residuals.push_back(std::hypot(q[0] / q[2] - reference[i].x, q[1] / q[2] - reference[i].y));
  }
  return median(residuals);
}

/// Mean |v' - v| over the inliers once the current points are rotated into the reference
/// camera's orientation (H = K R K⁻¹): what is left is the translation's share alone.
double meanDerotatedDv(const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& reference,
                       const std::vector<unsigned char>& mask, const cv::Matx33d& K,
                       const cv::Matx33d& R) {
  const cv::Matx33d H = K * R * K.inv();
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < current.size(); ++i) {
    if (!mask[i]) continue;
    const cv::Vec3d q = H * cv::Vec3d(current[i].x, current[i].y, 1.0);
    if (q[2] <= 1e-12) continue;
    sum += std::abs(q[1] / q[2] - reference[i].y);
    ++count;
  }
  return count > 0 ? sum / count : -1.0;
}

/// The calibrated estimate under the planar-motion model (rotation about the vertical axis,
/// translation in the floor plane): see PlanarMotion.h.
void estimatePlanar(MotionResult& r, const std::vector<cv::Point2f>& current,
                    const std::vector<cv::Point2f>& reference, const std::vector<cv::Vec3d>& x1,
                    const std::vector<cv::Vec3d>& x2, const cv::Matx33d& K, double threshold,
                    int minimum, const MotionParams& params, const CameraModel& model) {
  MotionEstimate& e = r.estimate;
  PlanarFitParams fitParams;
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
  std::vector<double> residuals;
  residuals.reserve(e.inliers);
  const double focal = 0.5 * (model.fx_px + model.fy_px);
  for (size_t i = 0; i < x1.size(); ++i) {
    if (r.inlierMask[i]) residuals.push_back(sampsonDistance(E, x1[i], x2[i]) * focal);
  }
  const double noise_px = median(residuals);
  const double parallaxE = medianParallax(current, reference, r.inlierMask, K, R);
  const double parallaxRot = medianParallax(current, reference, r.inlierMask, K, Rrot);
  const double parallax = std::min(parallaxE, parallaxRot);
  const double shortBelow =
      std::max(params.minParallax_px * pixelScale(model), params.parallaxToNoise * noise_px);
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
  }
  e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
  e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
}

}  // namespace

QString describeProblem(MotionProblem problem) {
  switch (problem) {
    case MotionProblem::None:
      return {};
    case MotionProblem::TooFewMatches:
      return QCoreApplication::translate("MotionEstimator",
                                         "too few matches for the epipolar geometry");
    case MotionProblem::TooFewInliers:
      return QCoreApplication::translate("MotionEstimator",
                                         "too few matches agree with one epipolar geometry");
    case MotionProblem::EstimationFailed:
      return QCoreApplication::translate("MotionEstimator",
                                         "the epipolar geometry could not be estimated");
    case MotionProblem::ShortBaseline:
      return QCoreApplication::translate(
          "MotionEstimator",
          "the baseline is too short for a direction (the views differ by a "
          "rotation only)");
    case MotionProblem::SizeMismatch:
      return QCoreApplication::translate("MotionEstimator",
                                         "the images (or the camera) differ in size");
    case MotionProblem::TypeMismatch:
      return QCoreApplication::translate("MotionEstimator",
                                         "the feature sets are of different types");
  }
  return {};
}

Displacement meanDisplacement(const std::vector<cv::Point2f>& current,
                              const std::vector<cv::Point2f>& reference,
                              const std::vector<unsigned char>& mask) {
  Displacement d;
  const size_t n = std::min(current.size(), reference.size());
  std::vector<double> signedDu;
  signedDu.reserve(n);
  double sumU = 0.0, sumV = 0.0, sumUv = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (!mask.empty() && !mask[i]) continue;
    const double du = double(current[i].x) - double(reference[i].x);
    const double dv = double(current[i].y) - double(reference[i].y);
    sumU += std::abs(du);
    sumV += std::abs(dv);
    sumUv += std::hypot(du, dv);
    signedDu.push_back(du);
  }
  d.count = int(signedDu.size());
  if (d.count == 0) return d;
  d.mean_du_px = sumU / d.count;
  d.mean_dv_px = sumV / d.count;
  d.mean_duv_px = sumUv / d.count;
  d.median_du_px = median(signedDu);
  return d;
}

MotionResult estimateMotion(const std::vector<cv::Point2f>& currentIn,
                            const std::vector<cv::Point2f>& referenceIn, const CameraModel* camera,
                            const MotionParams& params) {
  MotionResult r;
  MotionEstimate& e = r.estimate;
  if (currentIn.size() != referenceIn.size()) {
    r.problem = MotionProblem::SizeMismatch;
    return r;
  }
  const int n = int(currentIn.size());
  e.matches = n;
  e.calibrated = camera != nullptr;
  const CameraModel& model = camera ? *camera : params.nominalCamera;
  const cv::Matx33d K = matrixOf(model);

  // Undistort into the ideal pinhole image of the same K, where the displacements are measured.
  std::vector<cv::Point2f> undistortedCurrent, undistortedReference;
  const bool distorted = camera && (camera->k1 != 0.0 || camera->k2 != 0.0);
  if (distorted && n > 0) {
    const cv::Vec4d dist(camera->k1, camera->k2, 0.0, 0.0);
    cv::undistortPoints(currentIn, undistortedCurrent, K, dist, cv::noArray(), K);
    cv::undistortPoints(referenceIn, undistortedReference, K, dist, cv::noArray(), K);
  }
  const auto& current = distorted ? undistortedCurrent : currentIn;
  const auto& reference = distorted ? undistortedReference : referenceIn;

  const int minimum = std::max(5, params.minCorrespondences);
  if (n < minimum || model.fx_px <= 0.0 || model.fy_px <= 0.0) {
    r.problem = MotionProblem::TooFewMatches;
    applyDisplacement(e, meanDisplacement(current, reference));
    return r;
  }

  const double threshold_px = params.ransacThreshold_px * pixelScale(model);
  const cv::Matx33d Kinv = K.inv();
  std::vector<cv::Vec3d> x1(n), x2(n);
  for (int i = 0; i < n; ++i) {
    x1[i] = Kinv * cv::Vec3d(current[i].x, current[i].y, 1.0);
    x2[i] = Kinv * cv::Vec3d(reference[i].x, reference[i].y, 1.0);
  }
  const double focal = 0.5 * (model.fx_px + model.fy_px);
  const double threshold = threshold_px / focal;  // in normalized units
  if (camera && params.planar) {
    estimatePlanar(r, current, reference, x1, x2, K, threshold, minimum, params, model);
    return r;
  }

  cv::Mat mask;
  cv::Mat E;
  try {
    if (camera) {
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
    return r;
  }
  r.inlierMask.assign(mask.ptr<unsigned char>(), mask.ptr<unsigned char>() + n);
  e.inliers = cv::countNonZero(mask);
  if (e.inliers < minimum) {
    r.problem = MotionProblem::TooFewInliers;
    applyDisplacement(e, meanDisplacement(current, reference));
    return r;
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
    if (camera) {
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
  if (camera) {
    for (int i = 0; i < n; ++i) {
      r.inlierMask[i] = sampsonDistance(essential, x1[i], x2[i]) < threshold ? 1 : 0;
    }
  }
  e.inliers = int(std::count(r.inlierMask.begin(), r.inlierMask.end(), 1));
  if (e.inliers < minimum) {
    r.problem = MotionProblem::TooFewInliers;
    applyDisplacement(e, meanDisplacement(current, reference));
    return r;
  }
  e.geometryValid = true;
  applyDisplacement(e, meanDisplacement(current, reference, r.inlierMask));

  // A rotation alone explains the flow when the baseline is too short: then t is noise. Of the
  // two rotations E allows, the one that carries the points over best is the rotation.
  cv::Mat R1, R2, tAny;
  cv::decomposeEssentialMat(cv::Mat(essential), R1, R2, tAny);
  const double parallax1 = medianParallax(current, reference, r.inlierMask, K, cv::Matx33d(R1));
  const double parallax2 = medianParallax(current, reference, r.inlierMask, K, cv::Matx33d(R2));
  std::vector<double> residuals;
  residuals.reserve(e.inliers);
  for (int i = 0; i < n; ++i) {
    if (r.inlierMask[i]) residuals.push_back(sampsonDistance(essential, x1[i], x2[i]) * focal);
  }
  const double noise_px = median(residuals);
  const double parallax = std::min(parallax1, parallax2);
  const double shortBelow =
      std::max(params.minParallax_px * pixelScale(model), params.parallaxToNoise * noise_px);
  if (parallax < shortBelow) {
    r.problem = MotionProblem::ShortBaseline;
    r.R = cv::Matx33d(parallax1 <= parallax2 ? R1 : R2);
    r.t = cv::Vec3d(0, 0, 0);
    r.medianParallax_px = parallax;
    e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
    e.phi_deg = 0.0;
    e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
    return r;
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
    return r;
  }
  Rm.convertTo(Rm, CV_64F);
  tm.convertTo(tm, CV_64F);
  r.R = cv::Matx33d(Rm);
  r.t = cv::Vec3d(tm.at<double>(0), tm.at<double>(1), tm.at<double>(2));
  r.medianParallax_px = medianParallax(current, reference, r.inlierMask, K, r.R);
  // The reference optical axis seen from the current camera is Rᵀ·(0, 0, 1): R's third row.
  e.yaw_deg = std::atan2(r.R(2, 0), r.R(2, 2)) * kToDeg;
  // The reference camera's centre seen from the current camera: c = -Rᵀ t.
  const cv::Vec3d c = -(r.R.t() * r.t);
  e.phi_deg = std::atan2(c[0], c[2]) * kToDeg;
  e.mean_dv_derotated_px = meanDerotatedDv(current, reference, r.inlierMask, K, r.R);
  return r;
}

MotionResult estimateMotion(const FeatureSet& current, const FeatureSet& reference,
                            const CameraModel* camera, const MatchParams& matchParams,
                            const MotionParams& params) {
  if (current.type != reference.type) {
    MotionResult r;
    r.problem = MotionProblem::TypeMismatch;
    return r;
  }
  FeatureMatcher matcher(matchParams);
  std::vector<cv::DMatch> matches = matcher.match(current, reference);
  std::vector<cv::Point2f> a, b;
  matchedPoints(current, reference, matches, a, b);
  MotionResult r = estimateMotion(a, b, camera, params);
  r.matches = std::move(matches);
  return r;
}

MotionEstimator::MotionEstimator(std::optional<CameraModel> camera,
                                 MotionEstimatorSettings settings)
    : camera_(std::move(camera)),
      settings_(std::move(settings)),
      extractor_(settings_.features),
      matcher_(settings_.matching) {}

ReferenceFeatures MotionEstimator::makeReference(const cv::Mat& image) {
  return ReferenceFeatures::fromImage(image, extractor_);
}

MotionResult MotionEstimator::estimate(const cv::Mat& currentImage,
                                       const ReferenceFeatures& reference) {
  return estimate(extractor_.extract(currentImage), currentImage.size(), reference);
}

MotionResult MotionEstimator::estimate(const FeatureSet& current, cv::Size currentSize,
                                       const ReferenceFeatures& reference) {
  MotionResult r;
  if (current.type != reference.type()) {
    qCWarning(lcVision) << "current features are" << featureTypeName(current.type)
                        << "but the reference's are" << featureTypeName(reference.type());
    r.problem = MotionProblem::TypeMismatch;
    return r;
  }
  if (currentSize != reference.imageSize() ||
      (camera_ && currentSize != cv::Size(camera_->width, camera_->height))) {
    qCWarning(lcVision) << "image size" << currentSize.width << "x" << currentSize.height
                        << "differs from the reference's or the camera's";
    r.problem = MotionProblem::SizeMismatch;
    return r;
  }
  std::vector<cv::DMatch> matches = matcher_.match(current, reference.features());
  matchedPoints(current, reference.features(), matches, currentPoints_, referencePoints_);
  if (camera_) {
    r = estimateMotion(currentPoints_, referencePoints_, &*camera_, settings_.motion);
  } else {
    MotionParams params = settings_.motion;
    params.nominalCamera = nominalCamera(currentSize.width, currentSize.height);
    r = estimateMotion(currentPoints_, referencePoints_, nullptr, params);
  }
  r.matches = std::move(matches);
  return r;
}

}  // namespace retrace::vision
