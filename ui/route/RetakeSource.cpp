#include "ui/route/RetakeSource.h"

#include <opencv2/imgproc.hpp>

#include "ui/controllers/TeachController.h"

namespace retrace::ui {

namespace {
/// The frame as an 8-bit BGR or grey cv::Mat (a deep copy).
cv::Mat toMat(const QImage& frame, bool grey) {
  if (grey) {
    const QImage g = frame.convertToFormat(QImage::Format_Grayscale8);
    return cv::Mat(g.height(), g.width(), CV_8UC1, const_cast<uchar*>(g.constBits()),
                   size_t(g.bytesPerLine()))
        .clone();
  }
  const QImage rgb = frame.convertToFormat(QImage::Format_RGB888);
  const cv::Mat view(rgb.height(), rgb.width(), CV_8UC3, const_cast<uchar*>(rgb.constBits()),
                     size_t(rgb.bytesPerLine()));
  cv::Mat bgr;
  cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}
}  // namespace

RetakeSource::RetakeSource(QObject* parent) : QObject(parent) {
  reason_ = tr("No camera frame from the robot yet: connect it in the Teach mode first.");
}

void RetakeSource::follow(TeachController* teach) {
  connect(teach, &TeachController::frame, this,
          [this](const QImage& image, int) { setFrame(image); });
  connect(teach, &TeachController::snapshot, this, &RetakeSource::setSnapshot);
  connect(teach, &TeachController::failed, this,
          [this](const QString& why) { clear(tr("The robot's camera failed: %1").arg(why)); });
}

void RetakeSource::setFrame(const QImage& frame) {
  const bool was = isAvailable();
  frame_ = frame;
  update(was);
}

void RetakeSource::setSnapshot(const RobotSnapshot& snapshot) {
  const bool was = isAvailable();
  snapshot_ = snapshot;
  hasPose_ = true;
  update(was);
}

void RetakeSource::clear(const QString& reason) {
  const bool was = isAvailable();
  frame_ = {};
  hasPose_ = false;
  reason_ = reason;
  update(was);
}

void RetakeSource::update(bool wasAvailable) {
  if (wasAvailable != isAvailable()) emit availabilityChanged(isAvailable());
}

QString RetakeSource::whyUnavailable() const {
  if (isAvailable()) return {};
  if (!frame_.isNull()) return tr("No robot pose yet: connect the robot in the Teach mode first.");
  return reason_;
}

std::optional<route::Waypoint> RetakeSource::waypointFor(const route::Route& route,
                                                         QString* error) const {
  if (!isAvailable()) {
    *error = whyUnavailable();
    return std::nullopt;
  }
  if (frame_.width() != route.camera.width || frame_.height() != route.camera.height) {
    *error = tr("The robot's camera gives %1x%2 images, but the route was taught at %3x%4.")
                 .arg(frame_.width())
                 .arg(frame_.height())
                 .arg(route.camera.width)
                 .arg(route.camera.height);
    return std::nullopt;
  }
  const bool grey = route.waypoints.empty() || route.waypoints.front().image.channels() == 1;
  route::Waypoint w;
  w.kind = route::WaypointKind::Intermediate;
  w.image = toMat(frame_, grey);
  w.odometry = snapshot_.odometry;
  if (snapshot_.hasGroundTruth) w.groundTruth = snapshot_.groundTruth;
  return w;
}

}  // namespace retrace::ui
