#include "hardware/camera/DeviceCamera.h"

#include <QCoreApplication>
#include <QFile>
#include <opencv2/videoio.hpp>

#include "hardware/Logging.h"

namespace retrace::hw {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(DeviceCamera)
};
}  // namespace

DeviceCamera::DeviceCamera(QString device, CameraFormat requested, const Clock& clock,
                           QObject* parent)
    : StreamCamera(parent), device_(std::move(device)), requested_(requested), clock_(clock) {}

DeviceCamera::~DeviceCamera() { close(); }

QString DeviceCamera::uri() const { return QStringLiteral("device:") + device_; }

bool DeviceCamera::open(QString* error) {
  close();
  resetStats();
  auto capture = std::make_unique<cv::VideoCapture>();
  bool isIndex = false;
  const int index = device_.toInt(&isIndex);
  try {
    if (isIndex) {
      capture->open(index, cv::CAP_V4L2);
    } else {
      capture->open(QFile::encodeName(device_).toStdString(), cv::CAP_V4L2);
    }
  } catch (const cv::Exception& ex) {
    if (error) {
      *error = Tr::tr("camera %1: %2").arg(device_, QString::fromStdString(ex.msg).simplified());
    }
    return false;
  }
  if (!capture->isOpened()) {
    if (error)
      *error = Tr::tr("camera %1: cannot be opened (no such V4L2 device, or busy)").arg(device_);
    return false;
  }
  if (requested_.width > 0) capture->set(cv::CAP_PROP_FRAME_WIDTH, requested_.width);
  if (requested_.height > 0) capture->set(cv::CAP_PROP_FRAME_HEIGHT, requested_.height);
  if (requested_.fps > 0.0) capture->set(cv::CAP_PROP_FPS, requested_.fps);
  format_.width = int(capture->get(cv::CAP_PROP_FRAME_WIDTH));
  format_.height = int(capture->get(cv::CAP_PROP_FRAME_HEIGHT));
  format_.fps = capture->get(cv::CAP_PROP_FPS);
  qCInfo(lcCamera).noquote() << Tr::tr("camera %1: asked %2×%3 at %4 fps, granted %5×%6 at %7 fps")
                                    .arg(device_)
                                    .arg(requested_.width)
                                    .arg(requested_.height)
                                    .arg(requested_.fps)
                                    .arg(format_.width)
                                    .arg(format_.height)
                                    .arg(format_.fps);
  capture_ = std::move(capture);
  seq_ = 0;
  return true;
}

void DeviceCamera::close() {
  if (capture_) capture_->release();
  capture_.reset();
}

std::optional<Frame> DeviceCamera::grab() {
  if (!capture_) return std::nullopt;
  Frame frame;
  bool ok = false;
  try {
    ok = capture_->read(frame.image);
  } catch (const cv::Exception& ex) {
    report(Tr::tr("camera %1: %2").arg(device_, QString::fromStdString(ex.msg).simplified()));
    return std::nullopt;
  }
  if (!ok || frame.image.empty()) return std::nullopt;
  frame.t_s = clock_.now_s();
  frame.seq = seq_++;
  countDelivered(frame.t_s);
  return frame;
}

CameraModel DeviceCamera::model() const { return modelOrNominal(640, 480); }

}  // namespace retrace::hw
