#pragma once

#include <opencv2/core/types.hpp>
#include <vector>

namespace retrace::baselines {

/// The funnel-lane vote of QVN on horizontal coordinates (Chen & Birchfield): with u_C the
/// feature's coordinate now and u_D in the milestone image, both relative to the image centre,
/// a feature votes "turn right" if u_C > max(0, u_D), "turn left" if u_C < min(0, u_D), and
/// "straight" inside its lane.
struct FunnelVote {
  int right = 0;
  int left = 0;
  int straight = 0;
  /// Mean over all features of how far each lies outside its lane, px: > 0 turn right.
  double mean_violation_px = 0.0;
};

FunnelVote funnelLaneVote(const std::vector<cv::Point2f>& current,
                          const std::vector<cv::Point2f>& milestone, float centreU_px);

/// Share of the features that have reached (or passed) their milestone coordinates: moving
/// forward, a feature moves away from the image centre vertically, so it has reached its
/// milestone when |v_C − c_v| ≥ |v_D − c_v| on the same side. Features whose milestone lies
/// within minOffset_px of the centre line say nothing and are not counted. 0 when none count.
double reachedFraction(const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& milestone, float centreV_px,
                       float minOffset_px);

/// Mean Euclidean distance between the features and their milestone coordinates, px.
double milestoneError(const std::vector<cv::Point2f>& current,
                      const std::vector<cv::Point2f>& milestone);

/// Decides that a milestone is reached: enough features reached their milestone coordinates,
/// or the error to them stopped decreasing (rose by `rise_px` above its minimum for
/// `confirmFrames` frames), or too few features are left to steer by.
class QvnMilestoneSwitch {
 public:
  struct Settings {
    double reachFraction = 0.5;
    double rise_px = 0.5;
    int confirmFrames = 3;
    int minFeatures = 6;
    float minOffset_px = 10.0f;
  };
  explicit QvnMilestoneSwitch(Settings settings) : s_(settings) {}

  void reset();
  /// One frame's tracked features and their milestone coordinates; true: switch now.
  bool add(const std::vector<cv::Point2f>& current, const std::vector<cv::Point2f>& milestone,
           cv::Point2f centre_px);
  /// Why the last add() said true: "reached", "error-minimum" or "few-features".
  const char* reason() const { return reason_; }

 private:
  Settings s_;
  double minimum_ = 1e300;
  int risen_ = 0;
  const char* reason_ = "";
};

}  // namespace retrace::baselines
