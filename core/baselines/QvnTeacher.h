#pragma once

#include <QString>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/baselines/QvnMilestones.h"
#include "core/baselines/QvnParameters.h"
#include "core/route/Route.h"

namespace retrace::baselines {

/// QVN teaching (Chen & Birchfield): a milestone image every milestone_period_s; up to
/// max_features KLT corners found in each milestone image are tracked frame by frame to the
/// next, where their coordinates are the milestone coordinates of the segment.
class QvnTeacher {
 public:
  QvnTeacher(const QvnParameters& parameters, const CameraModel& camera, QString routeName);

  /// Every teaching frame; captures a milestone when the period has passed.
  void onFrame(const cv::Mat& image, double t_s, const Pose2D& odometry,
               const std::optional<Pose2D>& truth);
  /// The last milestone (the route's final waypoint).
  void finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
              const std::optional<Pose2D>& truth);

  int milestoneCount() const { return int(route_.waypoints.size()); }
  /// The route so far: milestones as waypoints, the segments in teaching.qvn_segments.
  route::Route route() const;
  /// The camera mount the route stores.
  void setCameraMount(const CameraMount& mount) { route_.camera.mount = mount; }

 private:
  void capture(const cv::Mat& grey, const cv::Mat& image, double t_s, const Pose2D& odometry,
               const std::optional<Pose2D>& truth, route::WaypointKind kind);
  void track(const cv::Mat& grey);

  QvnParameters p_;
  route::Route route_;
  QvnMilestones milestones_;
  cv::Mat previous_;
  std::vector<cv::Point2f> start_, current_;
  double lastMilestone_s_ = 0.0;
  Pose2D lastOdometry_;
  Pose2D previousOdometry_;
  double segmentDistance_m_ = 0.0;
};

/// A grey copy of a BGR or grey 8-bit image.
cv::Mat qvnGrey(const cv::Mat& image);

/// Tracks *points from `previous` into `grey` by pyramidal KLT (QVN's window and levels), and
/// keeps those found inside the frame, with the entries of *companion at the same indices (a
/// point's start or destination).
void qvnTrack(const cv::Mat& previous, const cv::Mat& grey, const QvnParameters& parameters,
              std::vector<cv::Point2f>* points, std::vector<cv::Point2f>* companion);

}  // namespace retrace::baselines
