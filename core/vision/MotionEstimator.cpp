#include "core/vision/MotionEstimator.h"

#include <QCoreApplication>
#include <QLoggingCategory>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "core/Logging.h"
#include "core/vision/CameraGeometry.h"
#include "core/vision/EssentialRefinement.h"
#include "core/vision/MotionMeasures.h"
#include "core/vision/PlanarEstimate.h"

namespace retrace::vision {

namespace {

using detail::applyDisplacement;
using detail::matrixOf;
using detail::meanDerotatedDv;
using detail::median;
using detail::medianParallax;

constexpr double kToDeg = 180.0 / std::numbers::pi;

/// The first 3×3 solution of a stacked result, as doubles; empty when there is none.
cv::Mat firstSolution(const cv::Mat& stacked) {
  if (stacked.rows < 3 || stacked.cols != 3) return {};
  cv::Mat m;
  stacked.rowRange(0, 3).convertTo(m, CV_64F);
  return cv::checkRange(m) ? m : cv::Mat();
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

  // Into the ideal, level pinhole image of the same K (lens model and mount undone), where the
  // planar model holds and the displacements are measured.
  std::vector<cv::Point2f> levelledCurrent, levelledReference;
  const bool level = !camera || (!camera->distorted() && camera->mount.isLevel());
  if (!level) {
    levelledCurrent = levelledPixels(currentIn, *camera);
    levelledReference = levelledPixels(referenceIn, *camera);
  }
  const auto& current = level ? currentIn : levelledCurrent;
  const auto& reference = level ? referenceIn : levelledReference;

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
    detail::estimatePlanar(r, current, reference, x1, x2, K, threshold, minimum, params, model);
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
