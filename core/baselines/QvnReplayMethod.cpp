#include "core/baselines/QvnReplayMethod.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <opencv2/video/tracking.hpp>

#include "core/baselines/QvnTeacher.h"
#include "core/route/Route.h"

namespace retrace::baselines {

namespace {
QvnMilestoneSwitch::Settings switchSettings(const QvnParameters& p, double scale) {
  QvnMilestoneSwitch::Settings s;
  s.reachFraction = p.reach_fraction;
  s.rise_px = p.minimum_rise_px * scale;
  s.confirmFrames = p.minimum_confirm_frames;
  s.minFeatures = p.min_features;
  s.minOffset_px = float(10.0 * scale);
  return s;
}
double focal(const route::Route& route) {
  return route.camera.fx_px > 0 ? route.camera.fx_px : 265.2;
}
}  // namespace

QvnReplayMethod::QvnReplayMethod(const route::Route& route, QvnMilestones milestones,
                                 const QvnParameters& parameters)
    : p_(parameters),
      milestones_(std::move(milestones)),
      scale_(focal(route) / parameters.reference_fx_px),
      switch_(switchSettings(parameters, focal(route) / parameters.reference_fx_px)) {
  for (const route::Waypoint& w : route.waypoints) images_.push_back(qvnGrey(w.image));
  const cv::Size size = images_.empty() ? cv::Size(320, 240) : images_.front().size();
  centre_ = route.camera.cx_px > 0
                ? cv::Point2f(float(route.camera.cx_px), float(route.camera.cy_px))
                : cv::Point2f(size.width / 2.0f, size.height / 2.0f);
  if (images_.size() < 2 || milestones_.segments.size() + 1 != images_.size()) {
    state_ = homing::HomingState::Lost;
  }
}

bool QvnReplayMethod::acquire(const cv::Mat& grey) {
  const QvnSegment& s = milestones_.segments[size_t(segment_)];
  current_.clear();
  destination_.clear();
  if (s.start_px.empty()) return false;
  std::vector<cv::Point2f> found;
  std::vector<unsigned char> status;
  std::vector<float> err;
  cv::calcOpticalFlowPyrLK(images_[size_t(segment_)], grey, s.start_px, found, status, err,
                           cv::Size(p_.klt_window_px, p_.klt_window_px), p_.klt_levels);
  const cv::Rect frame(0, 0, grey.cols, grey.rows);
  for (size_t i = 0; i < found.size(); ++i) {
    if (!status[i] || !frame.contains(cv::Point(int(found[i].x), int(found[i].y)))) continue;
    current_.push_back(found[i]);
    destination_.push_back(s.end_px[i]);
  }
  switch_.reset();
  return int(current_.size()) >= p_.min_features;
}

void QvnReplayMethod::track(const cv::Mat& grey) {
  qvnTrack(previous_, grey, p_, &current_, &destination_);
}

homing::ReplayMethodStep QvnReplayMethod::step(const cv::Mat& frame, double t_s,
                                               const Pose2D& /*odometry: QVN is purely visual*/) {
  const auto started = std::chrono::steady_clock::now();
  homing::ReplayMethodStep out;
  homing::HomingDecision& d = out.decision;
  const cv::Mat grey = qvnGrey(frame);
  const char* reason = "";
  bool active = state_ == homing::HomingState::Approach;

  if (active && segment_ < 0) {
    // The replay starts at milestone 0, where teaching started.
    segment_ = 0;
    segmentStart_s_ = t_s;
    d.arrived = true;
    d.arrivedWaypoint = 0;
    if (!acquire(grey)) {
      state_ = homing::HomingState::Lost;
      reason = "QVN found too few of the first segment's features";
    }
  } else if (active) {
    track(grey);
    if (switch_.add(current_, destination_, centre_)) {
      d.arrived = true;
      d.arrivedWaypoint = segment_ + 1;
      ++segment_;
      segmentStart_s_ = t_s;
      if (segment_ + 1 >= int(images_.size())) {
        state_ = homing::HomingState::Finished;
      } else if (!acquire(grey)) {
        state_ = homing::HomingState::Lost;
        reason = "QVN found too few features of the next segment";
      }
    } else if (t_s - segmentStart_s_ >
               p_.segment_timeout_factor *
                   std::max(1.0, milestones_.segments[size_t(segment_)].duration_s) *
                   p_.teach_speed_mps / std::max(p_.speed_mps, 1e-3)) {
      state_ = homing::HomingState::Lost;
      reason = "QVN did not reach the milestone in time";
    }
  }
  previous_ = grey.clone();

  const FunnelVote vote = funnelLaneVote(current_, destination_, centre_.x);
  active = state_ == homing::HomingState::Approach;
  if (active) {
    const double v = p_.speed_mps;
    double w_dps = p_.steer_gain_dps_per_px * vote.mean_violation_px / scale_;
    if (p_.use_odometry && segment_ >= 0) {
      w_dps +=
          milestones_.segments[size_t(segment_)].curvature_per_m * v * 180.0 / std::numbers::pi;
    }
    d.command = {v, std::clamp(w_dps, -p_.max_turn_dps, p_.max_turn_dps)};
  }
  d.state = state_;
  d.waypoint = std::min(segment_ + 1, int(images_.size()) - 1);
  d.reason = reason;

  homing::TelemetryRecord& r = out.record;
  r.t_s = t_s;
  r.state = state_;
  r.waypoint = d.arrived ? d.arrivedWaypoint : d.waypoint;
  r.matches = int(current_.size());
  r.inliers = int(current_.size());
  double du = 0, dv = 0;
  for (size_t i = 0; i < current_.size(); ++i) {
    du += std::abs(current_[i].x - destination_[i].x);
    dv += std::abs(current_[i].y - destination_[i].y);
  }
  if (!current_.empty()) {
    r.mean_du_px = du / double(current_.size());
    r.mean_dv_px = dv / double(current_.size());
  }
  r.phi_deg = 0.0;
  r.v_mps = d.command.v_mps;
  r.w_dps = d.command.w_dps;
  r.arrived = d.arrived;
  r.processing_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return out;
}

}  // namespace retrace::baselines
