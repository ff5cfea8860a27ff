#include "hardware/camera/VideoFileCamera.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <opencv2/videoio.hpp>

namespace retrace::hw {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(VideoFileCamera)
};
}  // namespace

VideoFileCamera::VideoFileCamera(QString path, QObject* parent)
    : StreamCamera(parent), path_(std::move(path)) {}

VideoFileCamera::~VideoFileCamera() { close(); }

QString VideoFileCamera::uri() const { return QStringLiteral("file:") + path_; }

bool VideoFileCamera::open(QString* error) {
  close();
  resetStats();
  if (!QFileInfo(path_).isFile()) {
    if (error) *error = Tr::tr("%1: no such file").arg(path_);
    return false;
  }
  auto capture = std::make_unique<cv::VideoCapture>();
  try {
    // Not CAP_ANY: it would also offer the file to camera backends (gphoto2, image sequences).
    const std::string file = QFile::encodeName(path_).toStdString();
    if (!capture->open(file, cv::CAP_FFMPEG)) capture->open(file, cv::CAP_OPENCV_MJPEG);
  } catch (const cv::Exception& ex) {
    if (error) {
      *error = Tr::tr("%1: not a readable video: %2")
                   .arg(path_, QString::fromStdString(ex.msg).simplified());
    }
    return false;
  }
  if (!capture->isOpened()) {
    if (error) *error = Tr::tr("%1: not a readable video file").arg(path_);
    return false;
  }
  format_.fps = capture->get(cv::CAP_PROP_FPS);
  if (!(format_.fps > 0.0 && format_.fps < 1000.0)) format_.fps = 10.0;
  format_.width = int(capture->get(cv::CAP_PROP_FRAME_WIDTH));
  format_.height = int(capture->get(cv::CAP_PROP_FRAME_HEIGHT));
  const double count = capture->get(cv::CAP_PROP_FRAME_COUNT);
  declaredFrames_ = count > 0 && count < 1e9 ? int(count) : 0;
  capture_ = std::move(capture);
  seq_ = 0;
  return true;
}

void VideoFileCamera::close() {
  if (capture_) capture_->release();
  capture_.reset();
}

std::optional<Frame> VideoFileCamera::grab() {
  if (!capture_ || atEnd_) return std::nullopt;
  Frame frame;
  bool ok = false;
  try {
    ok = capture_->read(frame.image);
  } catch (const cv::Exception& ex) {
    report(Tr::tr("%1: frame %2 cannot be decoded: %3")
               .arg(path_)
               .arg(seq_)
               .arg(QString::fromStdString(ex.msg).simplified()));
  }
  if (!ok || frame.image.empty()) {
    atEnd_ = true;
    if (declaredFrames_ > 0 && seq_ < std::uint64_t(declaredFrames_)) {
      report(Tr::tr("%1: truncated or corrupt: the video ended after %2 of its %3 frames")
                 .arg(path_)
                 .arg(seq_)
                 .arg(declaredFrames_));
    }
    return std::nullopt;
  }
  frame.t_s = double(seq_) / format_.fps;
  frame.seq = seq_++;
  format_.width = frame.image.cols;
  format_.height = frame.image.rows;
  ++stats_.delivered;
  return frame;
}

CameraModel VideoFileCamera::model() const { return modelOrNominal(320, 240); }

}  // namespace retrace::hw
