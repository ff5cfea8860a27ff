#include "core/teach/TeachSession.h"

#include <cmath>

#include "core/Logging.h"

namespace retrace::teach {

TeachSession::TeachSession(const CameraModel& camera, TeachSessionSettings settings,
                           QString routeName)
    : settings_(std::move(settings)),
      estimator_(camera, settings_.vision),
      selector_(settings_.selection) {
  route_.name = std::move(routeName);
  route_.camera = camera;
  route_.features = settings_.vision.features.type;
}

void TeachSession::setReference(const cv::Mat& frame) {
  referenceImage_ = frame.clone();
  reference_ = estimator_.makeReference(referenceImage_);
}

void TeachSession::trackDistance(const Pose2D& odometry) {
  if (lastOdometry_) {
    distance_m_ += std::hypot(odometry.x_m - lastOdometry_->x_m, odometry.z_m - lastOdometry_->z_m);
  }
  lastOdometry_ = odometry;
}

TeachEvent TeachSession::capture(ReferenceAction action, const cv::Mat& frame, double t_s,
                                 const Pose2D& odometry, const std::optional<Pose2D>& groundTruth) {
  TeachEvent event;
  event.action = action;
  if (action == ReferenceAction::None) return event;
  setReference(frame);
  lastMatches_ = -1;
  if (action == ReferenceAction::CaptureDeparting) return event;
  route::Waypoint w;
  w.kind = action == ReferenceAction::CaptureFinal  ? route::WaypointKind::Final
           : action == ReferenceAction::CaptureStop ? route::WaypointKind::Stop
                                                    : route::WaypointKind::Intermediate;
  w.image = referenceImage_;
  w.odometry = odometry;
  w.groundTruth = groundTruth;
  w.t_s = t_s;
  route_.waypoints.push_back(std::move(w));
  event.waypoint = int(route_.waypoints.size()) - 1;
  event.features = reference_.empty() ? 0 : int(reference_.points().size());
  qCInfo(lcRoute) << "captured waypoint" << event.waypoint
                  << route::waypointKindName(route_.waypoints.back().kind) << "at t =" << t_s
                  << "s," << event.features << "features";
  // Flag at once a view the replay will struggle with: too few features, or one that looks like
  // an earlier waypoint's.
  const int i = event.waypoint;
  waypointFeatures_.resize(size_t(i));
  waypointFeatures_.push_back(reference_.empty() ? vision::FeatureSet{} : reference_.features());
  std::erase_if(warnings_, [i](const ViewWarning& w) { return w.waypoint >= i; });
  event.warnings = viewWarnings(
      route_, i, [this](int k) { return int(waypointFeatures_[size_t(k)].keypoints.size()); },
      [this](int k, int j) {
        return compareViews(waypointFeatures_[size_t(j)], waypointFeatures_[size_t(k)],
                            settings_.vision.matching);
      },
      settings_.warnings);
  for (const ViewWarning& w : event.warnings) {
    qCWarning(lcRoute).noquote() << viewWarningText(w);
    warnings_.push_back(w);
  }
  return event;
}

TeachEvent TeachSession::onFrame(const cv::Mat& frame, double t_s, TeachMotion motion,
                                 const Pose2D& odometry, const std::optional<Pose2D>& groundTruth) {
  if (finished_) return {};
  trackDistance(odometry);
  if (!started_) {
    started_ = true;
    return capture(selector_.start(distance_m_), frame, t_s, odometry, groundTruth);
  }
  int matches = -1;
  if (selector_.wantsComparison(motion) && t_s - lastCompare_s_ >= settings_.compare_period_s) {
    lastCompare_s_ = t_s;
    matches = estimator_.estimate(frame, reference_).estimate.inliers;
    lastMatches_ = matches;
  }
  TeachEvent event =
      capture(selector_.onFrame(motion, matches, distance_m_), frame, t_s, odometry, groundTruth);
  event.matches = matches;
  return event;
}

bool TeachSession::dropCloseIntermediate(const Pose2D& odometry) {
  // An intermediate waypoint just before a stop or the end adds nothing but a leg too short to
  // home on: the stop (or final) waypoint replaces it.
  if (!settings_.drop_close_intermediate || route_.waypoints.empty() ||
      route_.waypoints.back().kind != route::WaypointKind::Intermediate) {
    return false;
  }
  const Pose2D& last = route_.waypoints.back().odometry;
  if (std::hypot(odometry.x_m - last.x_m, odometry.z_m - last.z_m) >=
      settings_.selection.min_spacing_m) {
    return false;
  }
  route_.waypoints.pop_back();
  return true;
}

TeachEvent TeachSession::markStop(const cv::Mat& frame, double t_s, const Pose2D& odometry,
                                  const std::optional<Pose2D>& groundTruth) {
  if (finished_) return {};
  trackDistance(odometry);
  started_ = true;
  const bool replaced = dropCloseIntermediate(odometry);
  TeachEvent event = capture(selector_.markStop(distance_m_), frame, t_s, odometry, groundTruth);
  event.replacedPrevious = replaced;
  return event;
}

TeachEvent TeachSession::finish(const cv::Mat& frame, double t_s, const Pose2D& odometry,
                                const std::optional<Pose2D>& groundTruth) {
  if (finished_) return {};
  trackDistance(odometry);
  started_ = true;
  finished_ = true;
  const bool replaced = dropCloseIntermediate(odometry);
  TeachEvent event = capture(selector_.finish(), frame, t_s, odometry, groundTruth);
  event.replacedPrevious = replaced;
  return event;
}

}  // namespace retrace::teach
