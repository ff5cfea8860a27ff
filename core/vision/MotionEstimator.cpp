#include "core/vision/MotionEstimator.h"

#include <QCoreApplication>
#include <QLoggingCategory>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>

#include "core/Logging.h"
#include "core/vision/CameraGeometry.h"
#include "core/vision/GeneralEstimate.h"
#include "core/vision/GuidedMatching.h"
#include "core/vision/MotionMeasures.h"
#include "core/vision/PlanarEstimate.h"

namespace retrace::vision {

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
    case MotionProblem::PlanarScene:
      return QCoreApplication::translate(
          "MotionEstimator",
          "one plane explains the matches and its two readings of the motion disagree: no "
          "direction");
    case MotionProblem::OffFloorMotion:
      return QCoreApplication::translate(
          "MotionEstimator",
          "a general motion explains clearly more matches than one on a level floor: no "
          "direction (check the camera's calibration and mount)");
    case MotionProblem::SizeMismatch:
      return QCoreApplication::translate("MotionEstimator",
                                         "the images (or the camera) differ in size");
    case MotionProblem::TypeMismatch:
      return QCoreApplication::translate("MotionEstimator",
                                         "the feature sets are of different types");
  }
  return {};
}

const char* problemKey(MotionProblem problem) {
  switch (problem) {
    case MotionProblem::None:
      return "valid";
    case MotionProblem::TooFewMatches:
      return "too few matches";
    case MotionProblem::TooFewInliers:
      return "too few inliers";
    case MotionProblem::EstimationFailed:
      return "estimation failed";
    case MotionProblem::ShortBaseline:
      return "short baseline";
    case MotionProblem::PlanarScene:
      return "planar scene";
    case MotionProblem::OffFloorMotion:
      return "off-floor motion";
    case MotionProblem::SizeMismatch:
      return "size mismatch";
    case MotionProblem::TypeMismatch:
      return "type mismatch";
  }
  return "estimation failed";
}

const char* motionModelName(MotionModel model) {
  switch (model) {
    case MotionModel::None:
      return "none";
    case MotionModel::Planar:
      return "planar";
    case MotionModel::Essential:
      return "essential";
    case MotionModel::Fundamental:
      return "fundamental";
    case MotionModel::Homography:
      return "homography";
  }
  return "none";
}

namespace {

/// The planar fit is not degenerate on one plane in general, but it is on a wall the camera
/// faces: a sideways step and a turn move its points alike, and both of a homography's readings
/// are motions on the floor. When a homography explains the planar fit's matches as well, the
/// reading that disagrees with the planar fit is weighed against it over all matches (the points
/// off the plane decide): the planar fit stands when it has more support, is replaced when that
/// reading has clearly more (MotionParams::parallaxSupportMargin), and φ is unknown when they tie.
MotionResult checkPlanarScene(const MotionResult& planar, const std::vector<cv::Point2f>& current,
                              const std::vector<cv::Point2f>& reference,
                              const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                              const cv::Matx33d& K, double threshold_px, int minimum,
                              const MotionParams& params) {
  MotionResult kept = planar;
  const detail::PlaneFit fit = detail::fitPlane(current, reference, x1, x2, K, threshold_px,
                                                minimum, planar.estimate.inliers, params);
  kept.homographyInliers = fit.inliers;
  if (!fit.planar) return kept;
  // The planar fit's inliers are its epipolar support at the same threshold.
  const int planarSupport = planar.estimate.inliers;
  const detail::PlaneReading* rival = nullptr;
  for (const detail::PlaneReading& p : fit.readings) {
    const bool onFloor = p.offFloor_deg <= params.planarSceneAgreement_deg;
    const bool disagrees = std::abs(std::remainder(p.phi_deg - planar.estimate.phi_deg, 360.0)) >
                           params.planarSceneAgreement_deg;
    if (onFloor && disagrees && (!rival || p.support > rival->support)) rival = &p;
  }
  if (!rival || rival->support < planarSupport - 1) return kept;  // the points off it side
  MotionResult scene = planar;
  const bool replace = rival->support >= planarSupport + params.parallaxSupportMargin;
  detail::applyPlaneReading(scene, fit, replace ? rival : nullptr, current, reference, K);
  qCDebug(lcVision) << "planar scene: the planar fit's phi" << planar.estimate.phi_deg << "("
                    << planarSupport << "inliers) against the homography's" << rival->phi_deg << "("
                    << rival->support << "):" << problemKey(scene.problem);
  return scene;
}

/// The planar estimate `free`, with φ fitted again at the known yaw (MotionParams::knownYaw_deg)
/// when that explains the frame about as well as the free fit; `free` unchanged otherwise.
MotionResult withKnownYaw(const MotionResult& free, const std::vector<cv::Point2f>& current,
                          const std::vector<cv::Point2f>& reference,
                          const std::vector<cv::Vec3d>& x1, const std::vector<cv::Vec3d>& x2,
                          const cv::Matx33d& K, double threshold, int minimum,
                          const MotionParams& params, const CameraModel& model) {
  if (!params.knownYaw_deg || free.model != MotionModel::Planar ||
      free.problem != MotionProblem::None) {
    return free;
  }
  MotionResult fixed = free;
  detail::estimatePlanar(fixed, current, reference, x1, x2, K, threshold, minimum, params, model,
                         params.knownYaw_deg);
  if (fixed.problem != MotionProblem::None ||
      fixed.estimate.inliers < params.knownYawSupportRatio * free.estimate.inliers) {
    qCDebug(lcVision) << "the known yaw" << *params.knownYaw_deg << "explains"
                      << fixed.estimate.inliers << "of the free fit's" << free.estimate.inliers
                      << "inliers (yaw" << free.estimate.yaw_deg << "): the free fit stands";
    return free;
  }
  fixed.yawFixed = true;
  fixed.freeYaw_deg = free.estimate.yaw_deg;
  return fixed;
}

/// The normalized bearings of all keypoints in the level pinhole camera (levelledPixels()).
std::vector<cv::Vec3d> levelledBearings(const FeatureSet& features, const CameraModel& camera) {
  std::vector<cv::Point2f> pixels;
  cv::KeyPoint::convert(features.keypoints, pixels);
  pixels = levelledPixels(pixels, camera);
  const cv::Matx33d Kinv = detail::matrixOf(camera).inv();
  std::vector<cv::Vec3d> bearings(pixels.size());
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    bearings[i] = Kinv * cv::Vec3d(pixels[i].x, pixels[i].y, 1.0);
  }
  return bearings;
}

}  // namespace

MotionResult matchAndEstimate(const FeatureSet& current, const FeatureSet& reference,
                              const CameraModel* camera, FeatureMatcher& matcher,
                              const MotionParams& params, std::vector<cv::Point2f>& currentPoints,
                              std::vector<cv::Point2f>& referencePoints) {
  std::vector<cv::DMatch> matches = matcher.match(current, reference);
  matchedPoints(current, reference, matches, currentPoints, referencePoints);
  MotionResult r = estimateMotion(currentPoints, referencePoints, camera, params);
  r.matches = std::move(matches);
  if (!camera || !params.guidedMatching || r.problem != MotionProblem::None ||
      !r.estimate.geometryValid) {
    return r;
  }
  const double focal = 0.5 * (camera->fx_px + camera->fy_px);
  const double band = params.guidedBand * params.ransacThreshold_px * pixelScale(*camera) / focal;
  const cv::Mat allowed = epipolarCandidates(levelledBearings(current, *camera),
                                             levelledBearings(reference, *camera), r.R, r.t, band);
  std::vector<cv::DMatch> guided = matcher.rematch(allowed);
  std::vector<cv::Point2f> a, b;
  matchedPoints(current, reference, guided, a, b);
  MotionResult g = estimateMotion(a, b, camera, params);
  qCDebug(lcVision) << "guided matching:" << r.matches.size() << "matches," << r.estimate.inliers
                    << "inliers, phi" << r.estimate.phi_deg << "->" << guided.size() << "matches,"
                    << g.estimate.inliers << "inliers, phi" << g.estimate.phi_deg;
  if (g.problem != MotionProblem::None || g.estimate.inliers <= r.estimate.inliers) return r;
  if (r.yawFixed) {
    // The candidates came from the motion at the known yaw, so a free fit to them finds that yaw
    // again: the frame's own measurement of the yaw is the first pass's free fit, and a second
    // pass that dropped the known yaw has none.
    if (!g.yawFixed) return r;
    g.freeYaw_deg = r.freeYaw_deg;
  }
  g.matches = std::move(guided);
  currentPoints = std::move(a);
  referencePoints = std::move(b);
  return g;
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
  const cv::Matx33d K = detail::matrixOf(model);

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
    detail::applyDisplacement(e, meanDisplacement(current, reference));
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
  if (!(camera && params.planar)) {
    detail::estimateGeneral(r, current, reference, x1, x2, K, threshold, threshold_px, minimum,
                            params, model, camera != nullptr);
    return r;
  }

  // Model selection: the planar fit (two degrees of freedom) stands while it explains about as
  // many matches as a general essential matrix (five); when it does not, the camera is not where
  // the mount says (or the robot is not on a level floor), and the general fit's φ is no
  // direction the robot could drive either.
  MotionResult planar = r;
  detail::estimatePlanar(planar, current, reference, x1, x2, K, threshold, minimum, params, model);
  planar.model = MotionModel::Planar;
  planar.planarInliers = planar.estimate.inliers;
  const bool planarFits =
      planar.problem == MotionProblem::None || planar.problem == MotionProblem::ShortBaseline;
  const auto chosen = [&](const MotionResult& m) {
    return withKnownYaw(m, current, reference, x1, x2, K, threshold, minimum, params, model);
  };
  if (!params.selectModel) return chosen(planar);
  // A floor alias that the check set aside is a motion on the floor too: the planar model's
  // support is the larger of the two fits'.
  const int planarSupport = std::max(planar.estimate.inliers, planar.floorAliasInliers);
  // When the planar fit explains that share of all matches, no general fit can beat it by the
  // margin: skip fitting one.
  if (!planarFits || planarSupport < params.planarSupportRatio * n) {
    MotionParams generalParams = params;
    generalParams.selectModel = false;  // only its support is wanted
    MotionResult general = r;
    detail::estimateGeneral(general, current, reference, x1, x2, K, threshold, threshold_px,
                            minimum, generalParams, model, true);
    planar.generalInliers = general.generalInliers;
    if (!planarFits) return planar;
    if (planarSupport < params.planarSupportRatio * general.generalInliers) {
      qCDebug(lcVision) << "the planar model explains" << planar.estimate.inliers << "of" << n
                        << "matches, a general essential matrix" << general.generalInliers
                        << ": no direction (is the camera's calibration or mount wrong?)";
      planar.problem = MotionProblem::OffFloorMotion;
      planar.estimate.phi_deg = 0.0;
      planar.t = cv::Vec3d(0, 0, 0);
      planar.phiUncertainty_deg = -1.0;
      return planar;
    }
  }
  // A homography of the floor would only find the alias again: the matches above the horizon
  // have decided.
  if (planar.shortBaseline() || planar.floorAliasInliers >= 0) return chosen(planar);
  return chosen(
      checkPlanarScene(planar, current, reference, x1, x2, K, threshold_px, minimum, params));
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
  std::vector<cv::Point2f> a, b;
  return matchAndEstimate(current, reference, camera, matcher, params, a, b);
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
                                       const ReferenceFeatures& reference,
                                       std::optional<double> knownYaw_deg) {
  return estimate(extractor_.extract(currentImage), currentImage.size(), reference, knownYaw_deg);
}

MotionResult MotionEstimator::estimate(const FeatureSet& current, cv::Size currentSize,
                                       const ReferenceFeatures& reference,
                                       std::optional<double> knownYaw_deg) {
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
  MotionParams params = settings_.motion;
  if (camera_) {
    params.knownYaw_deg = knownYaw_deg;
  } else {
    params.nominalCamera = nominalCamera(currentSize.width, currentSize.height);
  }
  return matchAndEstimate(current, reference.features(), camera_ ? &*camera_ : nullptr, matcher_,
                          params, currentPoints_, referencePoints_);
}

}  // namespace retrace::vision
