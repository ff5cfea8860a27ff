#pragma once

#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/baselines/QvnFunnelLane.h"
#include "core/baselines/QvnMilestones.h"
#include "core/baselines/QvnParameters.h"
#include "core/homing/ReplayMethod.h"

namespace retrace::baselines {

/// QVN replay behind the ReplayMethod seam: at a fixed forward speed, track the segment's KLT
/// features (found again in the current frame from the milestone image at each segment start),
/// steer by the funnel-lane vote (plus the taught curvature times the speed), and switch to the
/// next milestone when its features reached their milestone coordinates.
class QvnReplayMethod final : public homing::ReplayMethod {
 public:
  /// `route` must come from QVN teaching (see QvnMilestones); `speed_mps` is the fixed speed.
  QvnReplayMethod(const route::Route& route, QvnMilestones milestones,
                  const QvnParameters& parameters);

  QString name() const override { return QStringLiteral("qvn"); }
  homing::ReplayMethodStep step(const cv::Mat& frame, double t_s, const Pose2D& odometry) override;
  homing::HomingState state() const override { return state_; }
  int target() const override { return segment_ + 1; }
  void stop() override { state_ = homing::HomingState::Stopped; }
  int waypointCount() const override { return int(images_.size()); }
  QJsonObject parameters() const override { return qvnParametersToJson(p_); }

 private:
  bool acquire(const cv::Mat& grey);
  void track(const cv::Mat& grey);

  QvnParameters p_;
  QvnMilestones milestones_;
  std::vector<cv::Mat> images_;  ///< grey milestone images
  double scale_;
  cv::Point2f centre_;
  homing::HomingState state_ = homing::HomingState::Approach;
  int segment_ = -1;  ///< -1 before the first frame
  double segmentStart_s_ = 0.0;
  cv::Mat previous_;
  std::vector<cv::Point2f> current_, destination_;
  QvnMilestoneSwitch switch_;
};

}  // namespace retrace::baselines
