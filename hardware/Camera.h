#pragma once

#include <QObject>
#include <QString>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/CameraModel.h"

namespace retrace::hw {

/// One image from a camera, with its capture time and sequence number.
struct Frame {
  cv::Mat image;     ///< CV_8UC1 (grey) or CV_8UC3 (BGR)
  double t_s = 0.0;  ///< capture time on the camera's clock (monotonic)
  std::uint64_t seq = 0;
};

/// A source of frames. Every backend (the simulator, V4L2 devices, files, image folders)
/// implements it.
class Camera : public QObject {
  Q_OBJECT

 public:
  ~Camera() override;

  virtual QString uri() const = 0;
  virtual bool open(QString* error) = 0;
  virtual void close() = 0;
  /// The newest frame, or nothing when no new frame is available.
  virtual std::optional<Frame> grab() = 0;
  /// Resolution and intrinsics (nominal when the camera is uncalibrated).
  virtual CameraModel model() const = 0;

 protected:
  explicit Camera(QObject* parent = nullptr);
};

}  // namespace retrace::hw
