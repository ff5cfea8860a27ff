#pragma once

#include <QString>
#include <memory>

#include "core/run/Rig.h"

namespace retrace {
class Clock;
}

namespace retrace::hw {

class Robot;
class Camera;
class LatestFrameGrabber;
class StreamCamera;

/// Real hardware as a run::Rig: a robot from makeRobot() (`create2:`, `kobuki:`, `arduino:`) and
/// a camera from makeCamera() (`device:`, `file:`, `images:`) on the wall clock, without ground
/// truth. A live camera is read on a thread of its own by a LatestFrameGrabber (with its
/// CameraWatchdog), so a stalled device never blocks the control step inside
/// cv::VideoCapture::read; grab() takes the newest frame, waiting at most kFrameWait_ms for one.
/// A recording (a video file, an image folder) hands out its next frame on demand and is read
/// in the step; one that has ended counts as stalled. Going away stops the robot first, then closes
/// the link.
class HardwareRig final : public run::Rig {
 public:
  static constexpr int kFrameWait_ms = 40;

  /// Takes the opened robot and camera (and the clock the camera stamps with).
  HardwareRig(std::unique_ptr<Clock> clock, std::unique_ptr<Robot> robot,
              std::unique_ptr<Camera> camera);
  ~HardwareRig() override;

  run::RobotPort& robot() override;
  const run::RobotPort& robot() const override;
  CameraModel cameraModel() const override;
  double time_s() const override;
  void advanceTo(double) override {}
  bool simulated() const override { return false; }
  bool cameraStalled() const override;

  Robot& hardwareRobot() { return *robot_; }

 protected:
  std::optional<run::Frame> grabFrame() override;

 private:
  std::unique_ptr<Clock> clock_;
  std::unique_ptr<Robot> robot_;
  std::unique_ptr<Camera> camera_;
  const StreamCamera* stream_ = nullptr;         // camera_ when it is a stream (looked up once)
  std::unique_ptr<LatestFrameGrabber> grabber_;  // live cameras only
};

}  // namespace retrace::hw
