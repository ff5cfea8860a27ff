#pragma once

#include "core/homing/MvhEngine.h"
#include "core/homing/ReplayMethod.h"

namespace retrace::homing {

/// MVH (and its ablation mvh-disp) behind the ReplayMethod seam: an adapter over MvhEngine.
class MvhReplayMethod final : public ReplayMethod {
 public:
  MvhReplayMethod(QString name, const route::Route& route, MvhEngineSettings settings,
                  std::vector<vision::ReferenceFeatures> references = {});

  QString name() const override { return name_; }
  ReplayMethodStep step(const cv::Mat& frame, double t_s, const Pose2D& odometry) override;
  HomingState state() const override { return engine_.state(); }
  int target() const override { return engine_.target(); }
  void stop() override { engine_.stop(); }
  int waypointCount() const override { return engine_.waypointCount(); }
  QJsonObject parameters() const override;

  const MvhEngine& engine() const { return engine_; }

 private:
  QString name_;
  MvhEngine engine_;
};

}  // namespace retrace::homing
