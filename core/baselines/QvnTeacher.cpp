#include "core/baselines/QvnTeacher.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace retrace::baselines {

cv::Mat qvnGrey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

QvnTeacher::QvnTeacher(const QvnParameters& parameters, const CameraModel& camera,
                       QString routeName)
    : p_(parameters) {
  route_.name = std::move(routeName);
  route_.camera = camera;
}

void qvnTrack(const cv::Mat& previous, const cv::Mat& grey, const QvnParameters& parameters,
              std::vector<cv::Point2f>* points, std::vector<cv::Point2f>* companion) {
  if (previous.empty() || points->empty()) return;
  std::vector<cv::Point2f> next;
  std::vector<unsigned char> status;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(previous, grey, *points, next, status, err,
                           cv::Size(parameters.klt_window_px, parameters.klt_window_px),
                           parameters.klt_levels);
  std::vector<cv::Point2f> kept, keptCompanion;
  const cv::Rect frame(0, 0, grey.cols, grey.rows);
  for (size_t i = 0; i < next.size(); ++i) {
    if (!status[i] || !frame.contains(cv::Point(int(next[i].x), int(next[i].y)))) continue;
    kept.push_back(next[i]);
    keptCompanion.push_back((*companion)[i]);
  }
  *points = std::move(kept);
  *companion = std::move(keptCompanion);
}

void QvnTeacher::track(const cv::Mat& grey) { qvnTrack(previous_, grey, p_, &current_, &start_); }

void QvnTeacher::capture(const cv::Mat& grey, const cv::Mat& image, double t_s,
                         const Pose2D& odometry, const std::optional<Pose2D>& truth,
                         route::WaypointKind kind) {
  if (!route_.waypoints.empty()) {
    QvnSegment s;
    s.start_px = start_;
    s.end_px = current_;
    s.duration_s = t_s - lastMilestone_s_;
    const double turn_rad =
        wrapDeg(odometry.heading_deg - lastOdometry_.heading_deg) * std::numbers::pi / 180.0;
    const double maxCurvature = 5.0;  // rad/m: a turn on the spot is no curvature to follow
    s.curvature_per_m = segmentDistance_m_ > 1e-3
                            ? std::clamp(turn_rad / segmentDistance_m_, -maxCurvature, maxCurvature)
                            : 0.0;
    milestones_.segments.push_back(std::move(s));
  }
  route::Waypoint w;
  w.kind = kind;
  w.image = image.clone();
  w.odometry = odometry;
  w.groundTruth = truth;
  w.t_s = t_s;
  route_.waypoints.push_back(std::move(w));

  current_.clear();
  cv::goodFeaturesToTrack(grey, current_, p_.max_features, p_.corner_quality,
                          p_.corner_min_distance_px);
  start_ = current_;
  lastMilestone_s_ = t_s;
  lastOdometry_ = odometry;
  segmentDistance_m_ = 0.0;
}

void QvnTeacher::onFrame(const cv::Mat& image, double t_s, const Pose2D& odometry,
                         const std::optional<Pose2D>& truth) {
  const cv::Mat grey = qvnGrey(image);
  if (!route_.waypoints.empty()) {
    track(grey);
    segmentDistance_m_ +=
        std::hypot(odometry.x_m - previousOdometry_.x_m, odometry.z_m - previousOdometry_.z_m);
  }
  previous_ = grey.clone();
  previousOdometry_ = odometry;
  if (route_.waypoints.empty() || t_s - lastMilestone_s_ >= p_.milestone_period_s - 1e-9) {
    capture(grey, image, t_s, odometry, truth, route::WaypointKind::Intermediate);
  }
}

void QvnTeacher::finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
                        const std::optional<Pose2D>& truth) {
  const cv::Mat grey = qvnGrey(image);
  if (!route_.waypoints.empty()) {
    track(grey);
    segmentDistance_m_ +=
        std::hypot(odometry.x_m - previousOdometry_.x_m, odometry.z_m - previousOdometry_.z_m);
  }
  capture(grey, image, t_s, odometry, truth, route::WaypointKind::Final);
  previous_ = grey.clone();
  previousOdometry_ = odometry;
}

route::Route QvnTeacher::route() const {
  route::Route r = route_;
  r.teaching.insert("method", "qvn");
  r.teaching.insert("milestone_period_s", p_.milestone_period_s);
  r.teaching.insert("max_features", p_.max_features);
  r.teaching.insert("qvn_segments", milestones_.toJsonText());
  return r;
}

}  // namespace retrace::baselines
