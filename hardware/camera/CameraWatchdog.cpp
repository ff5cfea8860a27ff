#include "hardware/camera/CameraWatchdog.h"

#include <QCoreApplication>

#include "hardware/Logging.h"

namespace retrace::hw {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CameraWatchdog)
};
}  // namespace

CameraWatchdog::CameraWatchdog(Camera& camera, const Clock& clock, CameraWatchdogSettings settings,
                               QObject* parent)
    : QObject(parent),
      camera_(camera),
      clock_(clock),
      settings_(settings),
      lastFrame_s_(clock.now_s()) {}

std::optional<Frame> CameraWatchdog::poll() {
  const double now = clock_.now_s();
  if (stalled_ && now - lastReopen_s_ >= settings_.reopen_interval_s) {
    lastReopen_s_ = now;
    ++reopenAttempts_;
    camera_.close();
    QString error;
    if (camera_.open(&error)) {
      qCInfo(lcCamera).noquote() << Tr::tr("%1: reopened").arg(camera_.uri());
    } else {
      qCInfo(lcCamera).noquote() << Tr::tr("%1: reopening failed: %2").arg(camera_.uri(), error);
    }
  }
  std::optional<Frame> frame = camera_.grab();
  if (frame) {
    lastFrame_s_ = now;
    if (stalled_) {
      stalled_ = false;
      emit recovered(Tr::tr("camera %1 delivers again").arg(camera_.uri()));
    }
    return frame;
  }
  if (!stalled_ && now - lastFrame_s_ >= settings_.stall_timeout_s) {
    stalled_ = true;
    ++stallCount_;
    lastReopen_s_ = now;
    const QString message = Tr::tr("camera %1 stopped delivering frames %2 s ago; reopening it")
                                .arg(camera_.uri())
                                .arg(now - lastFrame_s_, 0, 'f', 2);
    qCWarning(lcCamera).noquote() << message;
    emit stallDetected(message);
  }
  return std::nullopt;
}

}  // namespace retrace::hw
