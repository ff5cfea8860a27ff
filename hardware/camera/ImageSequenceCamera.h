#pragma once

#include <QStringList>
#include <vector>

#include "hardware/camera/StreamCamera.h"

namespace retrace::hw {

/// `images:DIR`: the images of a folder in natural order (img2 before img10). Timestamps come
/// from an optional `times.txt` beside them (one line per image, "NAME T_S" or just "T_S", '#'
/// starts a comment; strictly increasing), else from frame number / fps. An unreadable image is
/// reported, counted as dropped and skipped.
class ImageSequenceCamera final : public StreamCamera {
  Q_OBJECT

 public:
  explicit ImageSequenceCamera(QString folder, double fps = 10.0, QObject* parent = nullptr);

  QString uri() const override;
  bool open(QString* error) override;
  void close() override;
  std::optional<Frame> grab() override;
  CameraModel model() const override;
  bool isRecording() const override { return true; }

  int frameCount() const { return int(files_.size()); }

 private:
  bool readTimes(const QString& path, QString* error);

  QString folder_;
  double fps_;
  QStringList files_;
  std::vector<double> times_s_;
  size_t next_ = 0;
  std::uint64_t seq_ = 0;
  bool open_ = false;
};

}  // namespace retrace::hw
