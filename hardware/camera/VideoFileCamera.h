#pragma once

#include <memory>

#include "hardware/camera/StreamCamera.h"

namespace cv {
class VideoCapture;
}

namespace retrace::hw {

/// `file:clip.avi`: the frames of a video file, in order, timestamped by their position in the
/// file (frame number / the file's frame rate). A file that cannot be decoded is refused at
/// open(); one that ends before the frame count its header promises is reported as truncated.
class VideoFileCamera final : public StreamCamera {
  Q_OBJECT

 public:
  explicit VideoFileCamera(QString path, QObject* parent = nullptr);
  ~VideoFileCamera() override;

  QString uri() const override;
  bool open(QString* error) override;
  void close() override;
  std::optional<Frame> grab() override;
  CameraModel model() const override;
  bool isRecording() const override { return true; }

  /// The frame count in the file's header (0 when unknown).
  int declaredFrameCount() const { return declaredFrames_; }

 private:
  QString path_;
  std::unique_ptr<cv::VideoCapture> capture_;
  std::uint64_t seq_ = 0;
  int declaredFrames_ = 0;
};

}  // namespace retrace::hw
