#pragma once

#include <QObject>
#include <QString>
#include <optional>

#include "core/Clock.h"
#include "hardware/Camera.h"

namespace retrace::hw {

struct CameraWatchdogSettings {
  double stall_timeout_s = 0.8;    ///< no frame for this long: stalled (detected within 1 s)
  double reopen_interval_s = 0.5;  ///< while stalled, reopening is tried this often
};

/// Takes frames from a camera and notices when it stops delivering: after stall_timeout_s
/// without a frame (on the injected clock) it reports the stall once, closes the camera and
/// tries to reopen it every reopen_interval_s until frames come again. Call poll() from the one
/// thread that uses the camera.
class CameraWatchdog : public QObject {
  Q_OBJECT

 public:
  CameraWatchdog(Camera& camera, const Clock& clock, CameraWatchdogSettings settings = {},
                 QObject* parent = nullptr);

  /// A new frame, or nothing (and the stall bookkeeping advanced).
  std::optional<Frame> poll();

  bool stalled() const { return stalled_; }
  int reopenAttempts() const { return reopenAttempts_; }
  int stallCount() const { return stallCount_; }
  /// The clock time of the last frame (or of the start).
  double lastFrame_s() const { return lastFrame_s_; }

 signals:
  /// The camera stopped delivering; one translated line naming the camera.
  void stallDetected(const QString& message);
  /// Frames arrive again after a stall.
  void recovered(const QString& message);

 private:
  Camera& camera_;
  const Clock& clock_;
  CameraWatchdogSettings settings_;
  double lastFrame_s_;
  double lastReopen_s_ = 0.0;
  bool stalled_ = false;
  int reopenAttempts_ = 0;
  int stallCount_ = 0;
};

}  // namespace retrace::hw
