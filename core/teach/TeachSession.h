#pragma once

#include <QString>
#include <optional>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/route/Route.h"
#include "core/teach/ReferenceSelector.h"
#include "core/teach/ViewWarnings.h"
#include "core/vision/MotionEstimator.h"

namespace retrace::teach {

struct TeachSessionSettings {
  ReferenceSelectionParameters selection;
  vision::MotionEstimatorSettings vision;
  /// Compare the view with the last reference at most this often while driving.
  double compare_period_s = 0.5;
  /// What makes a waypoint's view hard to find again on replay (too few features, or it looks
  /// like an earlier waypoint's): flagged at its capture (TeachEvent::warnings, warnings()) and
  /// logged as a warning.
  ViewWarningSettings warnings;
  /// An intermediate waypoint closer than selection.min_spacing_m to the stop or final waypoint
  /// that follows is dropped (the scripted operator's runs). Off where a person teaches and has
  /// seen the waypoint captured: no captured waypoint is lost without the operator deleting it.
  bool drop_close_intermediate = true;
};

/// What one teaching step did.
struct TeachEvent {
  ReferenceAction action = ReferenceAction::None;
  int waypoint = -1;  ///< index of the waypoint captured, -1 when none (or a departing image)
  int matches = -1;   ///< inliers with the last reference, when compared at this step
  /// The intermediate waypoint captured just before lay too close to this stop or final
  /// waypoint and was dropped: this one took its index.
  bool replacedPrevious = false;
  int features = -1;  ///< features of the waypoint image captured, -1 when none was captured
  std::vector<ViewWarning> warnings;  ///< about the waypoint captured
};

/// Records a route while an operator (a person, or the simulator's scripted operator) drives:
/// frames come in with the robot's odometry; the ReferenceSelector decides when a frame becomes a
/// waypoint. Shared by the GUI's Teach mode and `retrace teach`.
class TeachSession {
 public:
  TeachSession(const CameraModel& camera, TeachSessionSettings settings = {},
               QString routeName = {});

  /// A frame while teaching. The first frame starts the session (a departing reference).
  TeachEvent onFrame(const cv::Mat& frame, double t_s, TeachMotion motion, const Pose2D& odometry,
                     const std::optional<Pose2D>& groundTruth = {});
  /// The operator stops here to turn: the frame becomes a stop waypoint.
  TeachEvent markStop(const cv::Mat& frame, double t_s, const Pose2D& odometry,
                      const std::optional<Pose2D>& groundTruth = {});
  /// The operator finishes here: the frame becomes the final waypoint.
  TeachEvent finish(const cv::Mat& frame, double t_s, const Pose2D& odometry,
                    const std::optional<Pose2D>& groundTruth = {});

  bool started() const { return started_; }
  bool finished() const { return finished_; }
  /// The warnings about the route's waypoints so far (a replaced waypoint's go with it).
  const std::vector<ViewWarning>& warnings() const { return warnings_; }
  /// Inliers of the last comparison with the current reference (-1 before the first).
  int lastMatches() const { return lastMatches_; }
  /// The image the view is compared with now (a waypoint or a departing image).
  const cv::Mat& currentReference() const { return referenceImage_; }
  const route::Route& route() const { return route_; }
  route::Route& route() { return route_; }

 private:
  TeachEvent capture(ReferenceAction action, const cv::Mat& frame, double t_s,
                     const Pose2D& odometry, const std::optional<Pose2D>& groundTruth);
  void setReference(const cv::Mat& frame);
  void trackDistance(const Pose2D& odometry);
  /// Drops the last waypoint when it is an intermediate closer than the minimum spacing.
  bool dropCloseIntermediate(const Pose2D& odometry);

  TeachSessionSettings settings_;
  vision::MotionEstimator estimator_;
  ReferenceSelector selector_;
  route::Route route_;
  vision::ReferenceFeatures reference_;
  cv::Mat referenceImage_;
  bool started_ = false;
  bool finished_ = false;
  int lastMatches_ = -1;
  double lastCompare_s_ = -1e9;
  double distance_m_ = 0.0;
  std::optional<Pose2D> lastOdometry_;
  std::vector<vision::FeatureSet> waypointFeatures_;  ///< one per waypoint of route_
  std::vector<ViewWarning> warnings_;
};

}  // namespace retrace::teach
