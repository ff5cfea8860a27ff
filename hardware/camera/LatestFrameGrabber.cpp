#include "hardware/camera/LatestFrameGrabber.h"

#include <chrono>

namespace retrace::hw {

LatestFrameGrabber::LatestFrameGrabber(Camera& camera, const Clock& clock,
                                       CameraWatchdogSettings settings, QObject* parent)
    : QObject(parent), camera_(camera), clock_(clock), settings_(settings) {}

LatestFrameGrabber::~LatestFrameGrabber() { stop(); }

void LatestFrameGrabber::start() {
  if (thread_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    stopping_ = false;
  }
  thread_ = std::thread([this] { run(); });
}

void LatestFrameGrabber::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void LatestFrameGrabber::run() {
  CameraWatchdog watchdog(camera_, clock_, settings_);
  QObject::connect(
      &watchdog, &CameraWatchdog::stallDetected, this,
      [this](const QString& m) {
        stalled_ = true;
        emit stallDetected(m);
      },
      Qt::DirectConnection);
  QObject::connect(
      &watchdog, &CameraWatchdog::recovered, this,
      [this](const QString& m) {
        stalled_ = false;
        emit recovered(m);
      },
      Qt::DirectConnection);
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    std::optional<Frame> frame = watchdog.poll();
    std::unique_lock lock(mutex_);
    if (frame) {
      if (latest_) ++overwritten_;
      latest_ = std::move(frame);
      ++grabbed_;
      lock.unlock();
      changed_.notify_all();
    } else {
      // A camera without a new frame (a file at its end, a stalled device): look again soon.
      changed_.wait_for(lock, std::chrono::milliseconds(5), [this] { return stopping_; });
    }
  }
}

std::optional<Frame> LatestFrameGrabber::takeLatest() {
  std::lock_guard lock(mutex_);
  std::optional<Frame> frame = std::move(latest_);
  latest_.reset();
  return frame;
}

std::optional<Frame> LatestFrameGrabber::waitLatest(int timeout_ms) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms),
                    [this] { return latest_.has_value() || stopping_; });
  std::optional<Frame> frame = std::move(latest_);
  latest_.reset();
  return frame;
}

}  // namespace retrace::hw
