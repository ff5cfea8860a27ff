#pragma once

#include <QObject>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <thread>

#include "core/Clock.h"
#include "hardware/Camera.h"
#include "hardware/camera/CameraWatchdog.h"

namespace retrace::hw {

/// Grabs frames on its own thread and keeps only the newest one, so that a slow consumer (the
/// homing step) always works on the latest image, never on a backlog. The camera belongs to the
/// grabber's thread between start() and stop(); a CameraWatchdog on that thread detects stalls
/// and reopens the camera. The clock must be safe to read from another thread (WallClock is).
class LatestFrameGrabber : public QObject {
  Q_OBJECT

 public:
  LatestFrameGrabber(Camera& camera, const Clock& clock, CameraWatchdogSettings settings = {},
                     QObject* parent = nullptr);
  ~LatestFrameGrabber() override;

  /// Starts the thread (the camera must be open).
  void start();
  /// Stops and joins the thread (bounded: the camera's grab() must return).
  void stop();

  /// The newest frame not taken yet, or nothing.
  std::optional<Frame> takeLatest();
  /// Like takeLatest() but waits up to `timeout_ms` for one (wall time; for consumers that
  /// pace themselves on the camera).
  std::optional<Frame> waitLatest(int timeout_ms);

  std::uint64_t grabbed() const { return grabbed_; }
  /// Frames replaced by a newer one before anyone took them.
  std::uint64_t overwritten() const { return overwritten_; }
  bool stalled() const { return stalled_; }

 signals:
  void stallDetected(const QString& message);
  void recovered(const QString& message);

 private:
  void run();

  Camera& camera_;
  const Clock& clock_;
  CameraWatchdogSettings settings_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Frame> latest_;
  bool stopping_ = false;
  std::atomic<std::uint64_t> grabbed_{0};
  std::atomic<std::uint64_t> overwritten_{0};
  std::atomic<bool> stalled_{false};
};

}  // namespace retrace::hw
