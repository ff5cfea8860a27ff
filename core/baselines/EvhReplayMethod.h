#pragma once

#include <vector>

#include "core/baselines/EvhController.h"
#include "core/homing/ReplayMethod.h"
#include "core/vision/MotionEstimator.h"

namespace retrace::baselines {

/// EVH behind the ReplayMethod seam: the epipoles of the current frame against the target
/// waypoint's image (the same SIFT matching and RANSAC as MVH), fed to EvhController.
class EvhReplayMethod final : public homing::ReplayMethod {
 public:
  EvhReplayMethod(const route::Route& route, const EvhParameters& parameters,
                  vision::MotionEstimatorSettings vision);

  QString name() const override { return QStringLiteral("evh"); }
  homing::ReplayMethodStep step(const cv::Mat& frame, double t_s, const Pose2D& odometry) override;
  homing::HomingState state() const override { return controller_.state(); }
  int target() const override { return controller_.target(); }
  void stop() override { controller_.stop(); }
  int waypointCount() const override { return int(references_.size()); }
  QJsonObject parameters() const override { return evhParametersToJson(parameters_); }

  /// The horizontal epipoles (target image, current image) of a motion result, pixels at focal
  /// length alpha_px; false when the geometry is not valid.
  static bool epipoles(const vision::MotionResult& motion, double alpha_px, double* e_target_px,
                       double* e_current_px);

 private:
  EvhParameters parameters_;
  vision::MotionEstimator estimator_;
  std::vector<vision::ReferenceFeatures> references_;
  double alpha_px_;
  EvhController controller_;
};

}  // namespace retrace::baselines
