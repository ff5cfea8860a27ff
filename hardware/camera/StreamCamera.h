#pragma once

#include <QString>
#include <cstdint>

#include "hardware/Camera.h"

namespace retrace::hw {

/// Frame counts of a camera since it was opened.
struct CameraStats {
  std::uint64_t delivered = 0;  ///< frames handed out by grab()
  std::uint64_t dropped = 0;    ///< frames lost (unreadable images, gaps in a device's stream)
  std::uint64_t late = 0;       ///< frames that came later than 1.5 frame periods after the last
};

/// What was asked of a camera and what it granted (0: not asked / unknown).
struct CameraFormat {
  int width = 0;
  int height = 0;
  double fps = 0.0;
};

/// A camera reading a stream (a device, a video file or an image folder): counts its frames,
/// remembers the last problem and says when a finite stream has ended.
class StreamCamera : public Camera {
  Q_OBJECT

 public:
  ~StreamCamera() override;

  CameraStats stats() const { return stats_; }
  /// The last problem (one line naming the file or device), empty when there was none.
  QString lastError() const { return lastError_; }
  /// True when a file or folder has no more frames (a device never ends).
  bool atEnd() const { return atEnd_; }
  /// True for a recording (a video file, an image folder): every grab() hands out the next
  /// recorded frame however fast it is called, so a viewer steps through it on demand instead of
  /// polling it on a timer. False for a live device.
  virtual bool isRecording() const { return false; }
  /// The size and rate delivered (a device: what the driver granted).
  CameraFormat format() const { return format_; }
  /// Use these intrinsics (from a calibration file) instead of the nominal camera; they must be
  /// for the delivered resolution (checkCameraMatchesRoute tells).
  void setCalibration(const CameraModel& calibrated) { calibration_ = calibrated; }
  /// The calibration when one was set, else the nominal camera (62.2° field of view) of the
  /// delivered size (`fallbackWidth`×`fallbackHeight` before the first frame).
  CameraModel modelOrNominal(int fallbackWidth, int fallbackHeight) const;

 signals:
  /// A problem while reading, reported once per occurrence (e.g. a corrupt image, skipped).
  void problem(const QString& message);

 protected:
  explicit StreamCamera(QObject* parent = nullptr);
  void report(const QString& message);
  /// Counts a delivered frame at `t_s`; a gap of more than 1.5 periods counts a late frame and
  /// the frames that would have fitted into it as dropped.
  void countDelivered(double t_s);
  void resetStats();

  CameraStats stats_;
  CameraFormat format_;
  QString lastError_;
  bool atEnd_ = false;
  std::optional<CameraModel> calibration_;
  double lastT_s_ = -1.0;
};

}  // namespace retrace::hw
