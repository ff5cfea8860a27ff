#include "hardware/camera/StreamCamera.h"

#include <cmath>

#include "core/vision/PaperCamera.h"
#include "hardware/Logging.h"

namespace retrace::hw {

StreamCamera::StreamCamera(QObject* parent) : Camera(parent) {}

StreamCamera::~StreamCamera() = default;

void StreamCamera::report(const QString& message) {
  lastError_ = message;
  qCWarning(lcCamera).noquote() << message;
  emit problem(message);
}

void StreamCamera::countDelivered(double t_s) {
  ++stats_.delivered;
  if (lastT_s_ >= 0.0 && format_.fps > 0.0) {
    const double period = 1.0 / format_.fps;
    const double gap = t_s - lastT_s_;
    if (gap > 1.5 * period) {
      ++stats_.late;
      stats_.dropped += std::uint64_t(std::max(0.0, std::floor(gap / period + 0.5) - 1.0));
    }
  }
  lastT_s_ = t_s;
}

CameraModel StreamCamera::modelOrNominal(int fallbackWidth, int fallbackHeight) const {
  if (calibration_) return *calibration_;
  return vision::nominalCamera(format_.width > 0 ? format_.width : fallbackWidth,
                               format_.height > 0 ? format_.height : fallbackHeight);
}

void StreamCamera::resetStats() {
  stats_ = {};
  lastT_s_ = -1.0;
  atEnd_ = false;
  lastError_.clear();
}

}  // namespace retrace::hw
