#pragma once

#include <QString>
#include <opencv2/core/matx.hpp>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

#include "core/CameraModel.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"
#include "core/vision/MotionEstimate.h"
#include "core/vision/PaperCamera.h"
#include "core/vision/ReferenceFeatures.h"

namespace retrace::vision {

/// The robust estimator of the epipolar geometry.
enum class RobustMethod {
  Ransac,  ///< cv::RANSAC / cv::FM_RANSAC (deterministic: OpenCV seeds it the same every call)
  Magsac,  ///< cv::USAC_MAGSAC (OpenCV 4.6 fixes its iterations at 1000)
};

/// Settings of the geometric verification. Pixel values are stated at the paper's camera
/// (fx = 265.2 px) and multiplied by pixelScale() of the camera in use.
struct MotionParams {
  /// Fewest correspondences (and inliers) for the epipolar geometry; the paper's 8.
  int minCorrespondences = 8;
  double ransacThreshold_px = 1.0;  ///< epipolar distance of an inlier
  /// The least-squares polish of E fits the points within this multiple of the threshold.
  double refineBand = 2.0;
  double confidence = 0.999;
  int maxIterations = 1000;
  RobustMethod method = RobustMethod::Ransac;
  /// The camera moves on a level floor, its y axis vertical: with a calibrated camera, fit the
  /// two-degree-of-freedom planar motion (yaw, direction of travel) instead of a general
  /// essential matrix (five). Much steadier φ, yaw and derotated Δv; false for a handheld or
  /// tilted camera.
  bool planar = true;
  /// Model selection. With the planar model, also fit a general five-point essential matrix: the
  /// planar fit stands while it explains at least planarSupportRatio of what the general one
  /// does; below that φ is declared unknown (MotionProblem::OffFloorMotion), never taken from a
  /// model the robot's motion cannot have. Without the planar model, test the general fit for a
  /// planar scene with a homography. false: one fit, no test, as before.
  bool selectModel = true;
  double planarSupportRatio = 0.8;
  /// A planar scene: a homography explains at least this share of the epipolar inliers.
  double planarSceneRatio = 0.8;
  /// The homography's transfer threshold as a multiple of the epipolar one: its error has two
  /// degrees of freedom, the epipolar distance one (√(5.99 / 3.84), as in ORB-SLAM).
  double homographyThresholdFactor = 1.25;
  /// A planar scene's two readings count as one when their φ and yaw agree within this.
  double planarSceneAgreement_deg = 5.0;
  /// ... and one of them is taken when the points off the plane give it at least this many
  /// more epipolar inliers than the other.
  int parallaxSupportMargin = 5;
  /// Per call, when known: the yaw (degrees, as MotionEstimate::yaw_deg) that earlier frames and
  /// the odometry's turn since give (MVH's track_yaw). A valid planar estimate is fitted again
  /// with this yaw fixed, φ alone: with few matches, or all of them at one depth, the free fit
  /// trades yaw for sideways translation (a 1° yaw error was a 10° φ error 0.3 m from a
  /// waypoint). The fixed fit is kept only while it explains knownYawSupportRatio of the free
  /// fit's inliers, so a wrong prior is never forced on a frame.
  std::optional<double> knownYaw_deg;
  double knownYawSupportRatio = 0.8;
  /// Guided matching (feature-set paths, calibrated): once a frame's motion is valid, match its
  /// keypoints again among the pairs within guidedBand × the RANSAC threshold of that motion and
  /// in front of both cameras, and fit again. Keypoints that look like many others (bricks,
  /// carpet) fail the image-wide ratio test but pass it among their few epipolar candidates.
  /// The second fit stands when it keeps more inliers and a valid direction; with the yaw known,
  /// the frame's free yaw (MotionResult::freeYaw_deg) stays the first pass's, which the prior
  /// did not pick the matches for.
  bool guidedMatching = true;
  double guidedBand = 2.0;
  /// The floor-alias check (planar model): a repeating floor matched one period away gives a
  /// coherent false motion that can outvote the scene. The matches above the horizon (by this
  /// margin, in both levelled views) are fitted on their own, and their motion is taken when it
  /// explains floorAliasCoherence of them, disagrees with the fit to all, and the fit to all
  /// explains at most floorAliasAboveShare of what it explains of them (the arena's alias: 16 of
  /// 18 above against 0). false: the fit to all stands, as before.
  bool floorAliasCheck = true;
  double floorAliasHorizon_deg = 1.0;
  double floorAliasAboveShare = 0.5;
  double floorAliasCoherence = 0.75;
  /// Below this median parallax (what is left of the flow once the estimated rotation is undone)
  /// the translation cannot be told from noise: the baseline is too short for φ.
  double minParallax_px = 0.75;
  /// ... or below this multiple of the median epipolar residual (the noise of the matches).
  double parallaxToNoise = 3.0;
  /// The camera assumed for φ and yaw (E = Kᵀ F K) when no calibrated camera is given.
  CameraModel nominalCamera = paperCamera();
};

/// Why an estimate carries no (or no complete) geometry.
enum class MotionProblem {
  None,
  TooFewMatches,     ///< fewer correspondences than MotionParams::minCorrespondences
  TooFewInliers,     ///< the robust fit kept fewer inliers than that
  EstimationFailed,  ///< the robust fit or the decomposition found nothing
  ShortBaseline,     ///< geometry valid, but the translation is unobservable: φ is set to 0
  PlanarScene,       ///< one plane explains the matches and its two motions disagree: no φ
  /// With the planar model: a general essential matrix explains clearly more matches than a
  /// motion on the level floor, so the camera is not where its calibration and mount say (or
  /// the robot is not on a level floor). The planar fit's inliers and yaw are kept; φ is not.
  OffFloorMotion,
  SizeMismatch,  ///< the two images (or the camera) differ in size
  TypeMismatch,  ///< the two feature sets are of different types
};

/// One line saying what the problem means (translated); empty for None.
QString describeProblem(MotionProblem problem);

/// The problem's fixed name for files and JSON: "valid" for None, else e.g. "planar scene",
/// "too few inliers", "short baseline".
const char* problemKey(MotionProblem problem);

/// The model an estimate came from.
enum class MotionModel {
  None,         ///< no geometry
  Planar,       ///< the two-degree-of-freedom motion on a level floor (calibrated)
  Essential,    ///< a general five-point essential matrix (calibrated)
  Fundamental,  ///< a fundamental matrix with a nominal camera (uncalibrated)
  Homography,   ///< the decomposition of a homography (a planar scene)
};

/// "none", "planar", "essential", "fundamental" or "homography".
const char* motionModelName(MotionModel model);

/// A MotionEstimate plus what produced it.
struct MotionResult {
  MotionEstimate estimate;
  MotionProblem problem = MotionProblem::None;
  /// True when the baseline is too short for φ: hold the last good heading. The inliers, yaw and
  /// the mean displacements are still valid (estimate.geometryValid stays true).
  bool shortBaseline() const { return problem == MotionProblem::ShortBaseline; }
  /// True when the geometry holds but says nothing about the direction (a short baseline or an
  /// ambiguous planar scene): hold the last bearing, never drive along φ.
  bool phiUnknown() const {
    return problem == MotionProblem::ShortBaseline || problem == MotionProblem::PlanarScene ||
           problem == MotionProblem::OffFloorMotion;
  }
  MotionModel model = MotionModel::None;
  /// Support of each model that was fitted (inliers at the same threshold); −1 when not fitted.
  int planarInliers = -1;
  int generalInliers = -1;
  int homographyInliers = -1;
  /// The support of the fit to all matches that the floor-alias check set aside (its matches
  /// above the horizon disagreed; MotionParams::floorAliasCheck); −1 when it did not.
  int floorAliasInliers = -1;
  /// One standard deviation of φ that the inliers leave under the chosen model (degrees; see
  /// phiUncertainty_deg() in EssentialRefinement.h); −1 when φ was not estimated.
  double phiUncertainty_deg = -1.0;
  double medianParallax_px = 0.0;  ///< median derotated flow over the inliers
  /// φ was fitted with MotionParams::knownYaw_deg fixed (estimate.yaw_deg is that yaw); the free
  /// planar fit's yaw is then freeYaw_deg (the yaw this frame itself measures).
  bool yawFixed = false;
  double freeYaw_deg = 0.0;
  /// Feature matches (queryIdx: current, trainIdx: reference); empty for the point API.
  std::vector<cv::DMatch> matches;
  std::vector<unsigned char> inlierMask;  ///< per correspondence: 1 for an inlier
  cv::Matx33d R = cv::Matx33d::eye();     ///< X_reference = R · X_current + t
  cv::Vec3d t = cv::Vec3d(0, 0, 0);       ///< unit length when the geometry is valid
};

/// Mean and median displacements between corresponding points (current minus reference).
struct Displacement {
  double mean_du_px = 0.0;
  double mean_dv_px = 0.0;
  double mean_duv_px = 0.0;
  double median_du_px = 0.0;
  int count = 0;
};

/// Displacements over the correspondences whose mask entry is non-zero (all when `mask` is
/// empty).
Displacement meanDisplacement(const std::vector<cv::Point2f>& current,
                              const std::vector<cv::Point2f>& reference,
                              const std::vector<unsigned char>& mask = {});

/// The motion from the current view to the reference view, from point correspondences
/// (current[i] ↔ reference[i], pixels). With a camera, the essential matrix (calibrated; the
/// points are levelled first: lens model removed, rotated by the camera's mount, see
/// levelledPixels()); without, the fundamental matrix picks the
/// inliers and E = Kᵀ F K with params.nominalCamera gives φ and yaw (calibrated = false).
MotionResult estimateMotion(const std::vector<cv::Point2f>& current,
                            const std::vector<cv::Point2f>& reference, const CameraModel* camera,
                            const MotionParams& params = {});

/// Matches two feature sets, then estimateMotion() on the matched keypoints.
MotionResult estimateMotion(const FeatureSet& current, const FeatureSet& reference,
                            const CameraModel* camera, const MatchParams& matchParams = {},
                            const MotionParams& params = {});

/// The feature-set path: matches, fits (estimateMotion()) and, with MotionParams::guidedMatching
/// and a camera, matches again among the pairs the valid fit explains and fits again. Leaves the
/// matched pixels of the result in currentPoints/referencePoints.
MotionResult matchAndEstimate(const FeatureSet& current, const FeatureSet& reference,
                              const CameraModel* camera, FeatureMatcher& matcher,
                              const MotionParams& params, std::vector<cv::Point2f>& currentPoints,
                              std::vector<cv::Point2f>& referencePoints);

/// Everything the per-frame path needs.
struct MotionEstimatorSettings {
  FeatureExtractorParams features;
  MatchParams matching;
  MotionParams motion;
};

/// The per-frame path of homing: extract the current frame's features once, match them against
/// cached reference features, estimate the geometry. Holds its detector and matcher buffers, so
/// nothing is reallocated per frame. One per thread.
class MotionEstimator {
 public:
  /// `camera`: the calibrated camera; none means uncalibrated, with nominalCamera() of the
  /// image size assumed for φ and yaw.
  explicit MotionEstimator(std::optional<CameraModel> camera,
                           MotionEstimatorSettings settings = {});

  const std::optional<CameraModel>& camera() const { return camera_; }
  const MotionEstimatorSettings& settings() const { return settings_; }

  FeatureSet extract(const cv::Mat& image) { return extractor_.extract(image); }
  ReferenceFeatures makeReference(const cv::Mat& image);

  /// `knownYaw_deg`: see MotionParams::knownYaw_deg (calibrated, planar model only).
  MotionResult estimate(const cv::Mat& currentImage, const ReferenceFeatures& reference,
                        std::optional<double> knownYaw_deg = std::nullopt);
  /// With the current frame's features already extracted (e.g. to try several references).
  MotionResult estimate(const FeatureSet& current, cv::Size currentSize,
                        const ReferenceFeatures& reference,
                        std::optional<double> knownYaw_deg = std::nullopt);

 private:
  std::optional<CameraModel> camera_;
  MotionEstimatorSettings settings_;
  FeatureExtractor extractor_;
  FeatureMatcher matcher_;
  std::vector<cv::Point2f> currentPoints_, referencePoints_;
};

}  // namespace retrace::vision
