#include "core/run/TeachRun.h"

#include "core/baselines/QvnTeacher.h"
#include "core/run/Rig.h"
#include "core/teach/TeachMountEstimator.h"
#include "core/teach/TeachSession.h"

namespace retrace::run {

void TeachRecorder::markStop(const cv::Mat&, double, const Pose2D&, const std::optional<Pose2D>&) {}

void SessionRecorder::onFrame(const cv::Mat& image, double t_s, teach::TeachMotion motion,
                              const Pose2D& odometry, const std::optional<Pose2D>& truth) {
  session_.onFrame(image, t_s, motion, odometry, truth);
}
void SessionRecorder::markStop(const cv::Mat& image, double t_s, const Pose2D& odometry,
                               const std::optional<Pose2D>& truth) {
  session_.markStop(image, t_s, odometry, truth);
}
void SessionRecorder::finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
                             const std::optional<Pose2D>& truth) {
  session_.finish(image, t_s, odometry, truth);
}

void SessionRecorder::setCameraMount(const CameraMount& mount) {
  session_.route().camera.mount = mount;
}

void QvnRecorder::onFrame(const cv::Mat& image, double t_s, teach::TeachMotion,
                          const Pose2D& odometry, const std::optional<Pose2D>& truth) {
  teacher_.onFrame(image, t_s, odometry, truth);
}
void QvnRecorder::finish(const cv::Mat& image, double t_s, const Pose2D& odometry,
                         const std::optional<Pose2D>& truth) {
  teacher_.finish(image, t_s, odometry, truth);
}

void QvnRecorder::setCameraMount(const CameraMount& mount) { teacher_.setCameraMount(mount); }

TeachRun::TeachRun(Rig& rig, TeachRecorder& recorder, StepTiming timing)
    : rig_(rig),
      recorder_(recorder),
      timing_(timing),
      mount_(std::make_unique<teach::TeachMountEstimator>(rig.cameraModel())) {}

TeachRun::~TeachRun() = default;

TeachStep TeachRun::step(const TeachInput& input) {
  TeachStep out;
  const double t = rig_.time_s();
  if (finished_) {
    rig_.command(0.0, 0.0);
    rig_.advanceTo(t + timing_.control_period_s);
    out.finished = true;
    return out;
  }
  out.frame = rig_.grab();
  if (!out.frame) {  // nothing to record: the robot waits for the camera
    rig_.command(0.0, 0.0);
    rig_.advanceTo(t + timing_.control_period_s);
    return out;
  }
  const cv::Mat& image = out.frame->image;
  const Pose2D odometry = rig_.robot().odometry().pose;
  const std::optional<Pose2D> truth = rig_.groundTruth();
  mount_->onFrame(image, odometry);
  if (pending_ != Pending::None && rig_.atRest()) {
    if (pending_ == Pending::Stop) {
      recorder_.markStop(image, t, odometry, truth);
      out.stopCaptured = true;
    } else {
      recorder_.finish(image, t, odometry, truth);
      recorder_.setCameraMount(mount_->routeMount());
      finished_ = out.finished = true;
      pending_ = Pending::None;
      rig_.command(0.0, 0.0);
      return out;  // the route is complete where the robot stands
    }
    pending_ = Pending::None;
  } else if (pending_ == Pending::None && input.markStop) {
    pending_ = Pending::Stop;
  } else if (pending_ == Pending::None && input.finish) {
    pending_ = Pending::Final;
  } else if (pending_ == Pending::None) {
    recorder_.onFrame(image, t, input.motion, odometry, truth);
  }
  const RobotStatus status = rig_.robot().status();
  if (status.fault != RobotFault::None) out.fault = status.faultMessage;
  const bool still = pending_ != Pending::None || !out.fault.isEmpty();
  rig_.command(still ? Twist{} : input.twist);
  rig_.advanceTo(t + timing_.control_period_s);
  return out;
}

}  // namespace retrace::run
