#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/CameraModel.h"

namespace retrace::run {

/// One image from a camera, with its capture time and sequence number.
struct Frame {
  cv::Mat image;     ///< CV_8UC1 (grey) or CV_8UC3 (BGR)
  double t_s = 0.0;  ///< capture time on the camera's clock (monotonic)
  std::uint64_t seq = 0;
};

/// What a run needs of a camera: the newest frame and the camera's model. hw::Camera (the
/// simulator's camera, V4L2 devices, files, image folders) implements it.
class CameraPort {
 public:
  virtual ~CameraPort() = default;
  /// The newest frame, or nothing when no new frame is available.
  virtual std::optional<Frame> grab() = 0;
  /// Resolution and intrinsics (nominal when the camera is uncalibrated).
  virtual CameraModel model() const = 0;

 protected:
  CameraPort() = default;
  CameraPort(const CameraPort&) = default;
  CameraPort& operator=(const CameraPort&) = default;
};

}  // namespace retrace::run
