#include "tests/support/FaultyCamera.h"

#include <algorithm>

#include "hardware/Logging.h"

namespace retrace::sim {

FaultyCamera::FaultyCamera(std::unique_ptr<hw::Camera> inner, std::uint64_t seed, QObject* parent)
    : hw::Camera(parent), inner_(std::move(inner)), random_(seed) {
  Q_ASSERT(inner_);
}

FaultyCamera::~FaultyCamera() = default;

QString FaultyCamera::uri() const { return inner_->uri(); }

bool FaultyCamera::open(QString* error) { return inner_->open(error); }

void FaultyCamera::close() { inner_->close(); }

CameraModel FaultyCamera::model() const { return inner_->model(); }

void FaultyCamera::setDropEveryNth(int n) {
  dropEveryNth_ = std::max(0, n);
  countSinceNth_ = 0;
}

void FaultyCamera::setDropProbability(double p) { dropProbability_ = std::clamp(p, 0.0, 1.0); }

void FaultyCamera::setFrozen(bool frozen) {
  if (frozen != frozen_) qCInfo(lcCamera) << (frozen ? "camera frozen" : "camera unfrozen");
  frozen_ = frozen;
}

void FaultyCamera::setBlackout(bool blackout) {
  if (blackout != blackout_) qCInfo(lcCamera) << (blackout ? "camera blacked out" : "camera back");
  blackout_ = blackout;
}

std::optional<hw::Frame> FaultyCamera::grab() {
  std::optional<hw::Frame> frame = inner_->grab();
  if (frozen_ && last_) {
    hw::Frame copy = *last_;
    copy.image = last_->image.clone();  // the caller may scribble on its copy
    return copy;
  }
  if (!frame) return std::nullopt;
  // Draw for every frame, so the drop pattern depends only on the seed and the frame count.
  const bool randomDrop = random_.uniform() < dropProbability_;
  const bool nthDrop = dropEveryNth_ > 0 && ++countSinceNth_ % dropEveryNth_ == 0;
  if (!frozen_ && (randomDrop || nthDrop)) {
    ++dropped_;
    return std::nullopt;
  }
  if (blackout_ && !frozen_)
    frame->image = cv::Mat::zeros(frame->image.size(), frame->image.type());
  last_ = hw::Frame{frame->image.clone(), frame->t_s, frame->seq};
  return frame;
}

}  // namespace retrace::sim
