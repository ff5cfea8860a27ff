#include "hardware/HardwareRig.h"

#include "core/Clock.h"
#include "hardware/Camera.h"
#include "hardware/Robot.h"
#include "hardware/camera/LatestFrameGrabber.h"
#include "hardware/camera/StreamCamera.h"

namespace retrace::hw {

HardwareRig::HardwareRig(std::unique_ptr<Clock> clock, std::unique_ptr<Robot> robot,
                         std::unique_ptr<Camera> camera)
    : clock_(std::move(clock)), robot_(std::move(robot)), camera_(std::move(camera)) {
  stream_ = dynamic_cast<const StreamCamera*>(camera_.get());
  if (!stream_ || !stream_->isRecording()) {
    grabber_ = std::make_unique<LatestFrameGrabber>(*camera_, *clock_);
    grabber_->start();
  }
  startCounting();
}

HardwareRig::~HardwareRig() {
  robot_->emergencyStop();  // a real robot stops before its link goes away
  if (grabber_) grabber_->stop();
  robot_->close();
  camera_->close();
}

run::RobotPort& HardwareRig::robot() { return *robot_; }
const run::RobotPort& HardwareRig::robot() const { return *robot_; }
CameraModel HardwareRig::cameraModel() const { return camera_->model(); }
double HardwareRig::time_s() const { return clock_->now_s(); }
bool HardwareRig::cameraStalled() const {
  if (grabber_) return grabber_->stalled();
  return stream_ && stream_->atEnd();  // a recording that has ended delivers nothing more
}

std::optional<run::Frame> HardwareRig::grabFrame() {
  if (grabber_) return grabber_->waitLatest(kFrameWait_ms);
  return camera_->grab();
}

}  // namespace retrace::hw
