#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/vision/FeatureExtractor.h"
#include "core/vision/FeatureMatcher.h"
#include "core/vision/MountEstimation.h"

namespace retrace::teach {

struct TeachMountSettings {
  double keyframe_travel_m = 0.25;  ///< a keyframe after this much odometry travel …
  double keyframe_turn_deg = 10.0;  ///< … or this much turn since the last one
  int pairs_per_keyframe = 2;       ///< each keyframe is paired with this many before it
  /// A pair whose rotation angle differs from the odometry's turn by more than this (and 10 % of
  /// the turn) is dropped: its essential matrix traded rotation for translation (the bas-relief
  /// ambiguity of a narrow field of view).
  double max_turn_disagreement_deg = 1.0;
  vision::FeatureExtractorParams features;
  vision::MatchParams matching;
  vision::MountEstimationSettings estimation;
  /// A calibration's mount that differs from the estimate by more than this is logged.
  double warn_difference_deg = 2.0;
};

/// Estimates the camera's mount while a route is taught: keyframes from the frames of the run
/// (every keyframe_travel_m of odometry travel or keyframe_turn_deg of turn), each paired with the
/// keyframes before it (vision::viewPairMotion), and the pairs' floor normal at the end
/// (vision::estimateMount). Fed by run::TeachRun, the teaching loop of `retrace teach` and the
/// window's Teach mode alike.
class TeachMountEstimator {
 public:
  /// `camera`: the rig's calibration (the lens model is used; its mount is what routeMount()
  /// keeps when it comes from a calibration file or the estimate fails).
  explicit TeachMountEstimator(const CameraModel& camera, TeachMountSettings settings = {});

  /// A frame of the run with the odometry at it.
  void onFrame(const cv::Mat& image, const Pose2D& odometry);

  int keyframes() const { return keyframes_; }
  const std::vector<vision::ViewPairMotion>& pairs() const { return pairs_; }
  vision::MountEstimate estimate() const;

  /// The mount the taught route stores, logged: the calibration's when the camera has one (with a
  /// warning when the estimate differs by more than warn_difference_deg), else the estimate, else
  /// the camera's (level, assumed), with the reason.
  CameraMount routeMount() const;

 private:
  CameraModel camera_;
  TeachMountSettings settings_;
  vision::FeatureExtractor extractor_;
  vision::FeatureMatcher matcher_;
  struct Keyframe {
    vision::FeatureSet features;
    Pose2D odometry;
  };
  std::deque<Keyframe> recent_;  ///< the last keyframes, newest last
  std::vector<vision::ViewPairMotion> pairs_;
  std::optional<Pose2D> lastKeyframe_;
  int keyframes_ = 0;
};

/// The angle between the floor normals two mounts see (degrees).
double mountDifference_deg(const CameraMount& a, const CameraMount& b);

}  // namespace retrace::teach
