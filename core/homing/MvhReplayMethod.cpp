#include "core/homing/MvhReplayMethod.h"

#include "core/homing/MvhParameterTable.h"

namespace retrace::homing {

MvhReplayMethod::MvhReplayMethod(QString name, const route::Route& route,
                                 MvhEngineSettings settings,
                                 std::vector<vision::ReferenceFeatures> references)
    : name_(std::move(name)), engine_(route, std::move(references), std::move(settings)) {}

ReplayMethodStep MvhReplayMethod::step(const cv::Mat& frame, double t_s, const Pose2D& odometry) {
  HomingStep s = engine_.step(frame, t_s, odometry);
  return {s.decision, s.record};
}

QJsonObject MvhReplayMethod::parameters() const {
  return mvhParametersToJson(engine_.settings().mvh);
}

}  // namespace retrace::homing
