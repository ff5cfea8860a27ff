#pragma once

#include <memory>

#include "core/Clock.h"
#include "hardware/camera/StreamCamera.h"

namespace cv {
class VideoCapture;
}

namespace retrace::hw {

/// `device:0` or `device:/dev/video0`: a V4L2 camera through cv::VideoCapture. The requested
/// size and rate are asked of the driver; format() holds what it granted. grab() blocks until
/// the driver delivers a frame, so it belongs on a LatestFrameGrabber's thread. Frames are
/// stamped with the injected (monotonic) clock when they arrive; gaps count late and dropped
/// frames.
class DeviceCamera final : public StreamCamera {
  Q_OBJECT

 public:
  DeviceCamera(QString device, CameraFormat requested, const Clock& clock,
               QObject* parent = nullptr);
  ~DeviceCamera() override;

  QString uri() const override;
  bool open(QString* error) override;
  void close() override;
  std::optional<Frame> grab() override;
  CameraModel model() const override;

  CameraFormat requested() const { return requested_; }

 private:
  QString device_;
  CameraFormat requested_;
  const Clock& clock_;
  std::unique_ptr<cv::VideoCapture> capture_;
  std::uint64_t seq_ = 0;
};

}  // namespace retrace::hw
