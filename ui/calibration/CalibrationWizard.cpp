#include "ui/calibration/CalibrationWizard.h"

#include <QDir>
#include <QFileInfo>
#include <opencv2/imgproc.hpp>

#include "core/calibration/ChessboardDetection.h"
#include "hardware/Camera.h"
#include "hardware/camera/CameraFactory.h"
#include "hardware/camera/ImageSequenceCamera.h"
#include "ui/calibration/CalibrationCapturePage.h"
#include "ui/calibration/CalibrationResultPage.h"

namespace retrace::ui {

namespace {
/// The grey frame as an RGB picture with the board's corners drawn in (green when found).
QImage pictureOf(const cv::Mat& grey, const std::vector<cv::Point2f>& corners,
                 const calibration::ChessboardSettings& board) {
  cv::Mat rgb;
  cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
  // Row by row, joined in order as OpenCV's sample draws them: a board seen whole.
  const cv::Scalar green(40, 220, 60);
  for (size_t i = 0; i < corners.size(); ++i) {
    if (i > 0 && int(i) % board.inner_columns != 0) {
      cv::line(rgb, corners[i - 1], corners[i], green, 1, cv::LINE_AA);
    }
    cv::circle(rgb, corners[i], 3, green, 1, cv::LINE_AA);
  }
  return QImage(rgb.data, rgb.cols, rgb.rows, int(rgb.step), QImage::Format_RGB888).copy();
}
}  // namespace

CalibrationWizard::CalibrationWizard(hw::Camera* camera, calibration::ChessboardSettings board,
                                     QWidget* parent, int liveInterval_ms)
    : QWizard(parent),
      camera_(camera),
      board_(board),
      liveInterval_ms_(liveInterval_ms),
      calibrator_(std::make_unique<calibration::ChessboardCalibrator>(board)),
      coverage_(cv::Size(camera ? camera->model().width : 0, camera ? camera->model().height : 0)),
      calibrationPath_(QDir::current().filePath(QStringLiteral("camera.yml"))) {
  setWindowTitle(tr("Calibrate the camera"));
  capturePage_ = new CalibrationCapturePage(this);
  resultPage_ = new CalibrationResultPage(this);
  addPage(capturePage_);
  addPage(resultPage_);
  if (const auto* folder = dynamic_cast<const hw::ImageSequenceCamera*>(camera_)) {
    recordingFrames_ = folder->frameCount();
  }
  setStatus(stepsThroughRecording()
                ? tr("Step through the recording: capture each view that shows the whole %1×%2 "
                     "board.")
                      .arg(board_.inner_columns + 1)
                      .arg(board_.inner_rows + 1)
                : tr("Hold the %1×%2 board in front of the camera.")
                      .arg(board_.inner_columns + 1)
                      .arg(board_.inner_rows + 1));
}

CalibrationWizard::~CalibrationWizard() = default;

bool CalibrationWizard::stepsThroughRecording() const {
  const auto* stream = dynamic_cast<const hw::StreamCamera*>(camera_);
  return stream && stream->isRecording();
}

bool CalibrationWizard::pollCamera() {
  if (!camera_ || recordingEnded_) return false;
  const auto frame = camera_->grab();
  if (!frame || frame->image.empty()) {
    if (stepsThroughRecording()) {
      recordingEnded_ = true;
      setStatus(
          tr("The recording has no more frames; %n view(s) captured.", nullptr, capturedViews()));
    }
    return false;
  }
  liveSeq_ = frame->seq;
  if (frame->image.channels() == 3) {
    cv::cvtColor(frame->image, liveFrame_, cv::COLOR_BGR2GRAY);
  } else {
    liveFrame_ = frame->image.clone();
  }
  if (coverage_.imageSize() != liveFrame_.size() && capturedViews() == 0) {
    coverage_ = calibration::CalibrationCoverage(liveFrame_.size());
  }
  liveCorners_ = calibration::findChessboard(liveFrame_, board_, calibration::BoardSearch::Preview);
  liveImage_ = pictureOf(liveFrame_, liveCorners_, board_);
  showStatusOfFrame();
  return true;
}

void CalibrationWizard::showStatusOfFrame() {
  QString where;
  if (stepsThroughRecording() && liveSeq_) {
    where = recordingFrames_ > 0 ? tr("Image %1 of %2: ").arg(*liveSeq_ + 1).arg(recordingFrames_)
                                 : tr("Frame %1: ").arg(*liveSeq_ + 1);
  }
  if (!boardVisible()) {
    setStatus(where + (stepsThroughRecording()
                           ? tr("no board in this frame; go on to the next one.")
                           : tr("No board in view. Show the whole board, tilted a little.")));
  } else if (liveSeq_ && capturedSeqs_.count(*liveSeq_)) {
    setStatus(where + tr("this frame is view %1 already.").arg(capturedSeqs_.at(*liveSeq_)));
  } else {
    setStatus(where + tr("Board found: capture this view."));
  }
}

bool CalibrationWizard::canCapture() const {
  return !liveFrame_.empty() && boardVisible() && !(liveSeq_ && capturedSeqs_.count(*liveSeq_));
}

bool CalibrationWizard::captureView() {
  if (liveFrame_.empty() || !boardVisible()) {
    setStatus(tr("The board is not in view: nothing captured."));
    return false;
  }
  if (liveSeq_ && capturedSeqs_.count(*liveSeq_)) {
    setStatus(tr("This frame is view %1 already: nothing captured. Wait for a new frame.")
                  .arg(capturedSeqs_.at(*liveSeq_)));
    return false;
  }
  QString error;
  const QString name = tr("view %1").arg(calibrator_->views().size() + 1);
  if (!calibrator_->addView(liveFrame_, name, &error)) {
    setStatus(error.isEmpty() ? tr("The board was lost in this frame: nothing captured.") : error);
    return false;
  }
  std::vector<cv::Point2f> corners;
  for (const auto& [x, y] : calibrator_->lastCorners()) corners.emplace_back(x, y);
  coverage_.addView(corners);
  if (liveSeq_) capturedSeqs_[*liveSeq_] = capturedViews();
  result_.reset();
  const QString captured =
      tr("%n view(s) captured; %1% of the image covered.", nullptr, capturedViews())
          .arg(qRound(100.0 * coverage_.coveredFraction()));
  setStatus(captured);
  if (stepsThroughRecording() && pollCamera()) setStatus(captured + QLatin1Char(' ') + status_);
  return true;
}

int CalibrationWizard::captureAllRemaining() {
  if (!stepsThroughRecording()) return 0;
  int captured = 0;
  do {
    if (canCapture() && captureView()) {
      ++captured;
      continue;  // captureView() moved on to the next frame
    }
    if (!pollCamera()) break;
  } while (!recordingEnded_);
  setStatus(tr("Captured %n view(s) from the rest of the recording; ", nullptr, captured) +
            tr("%n view(s) in all, %1% of the image covered.", nullptr, capturedViews())
                .arg(qRound(100.0 * coverage_.coveredFraction())));
  return captured;
}

int CalibrationWizard::capturedViews() const { return calibrator_->foundViews(); }

bool CalibrationWizard::calibrate(QString* error) {
  result_ = calibrator_->calibrate(error);
  return result_.has_value();
}

void CalibrationWizard::setCalibrationPath(const QString& path) {
  if (path == calibrationPath_) return;
  calibrationPath_ = path;
  emit calibrationPathChanged(path);
}

bool CalibrationWizard::saveCalibration(QString* error) {
  if (!result_) {
    if (error) *error = tr("There is no calibration to save yet.");
    return false;
  }
  if (!calibration::writeCalibrationFile(calibrationPath_, *result_, error)) return false;
  const QString absolute = QFileInfo(calibrationPath_).absoluteFilePath();
  attachedUri_ = hw::cameraUriWithCalibration(camera_ ? camera_->uri() : QString(), absolute);
  emit calibrationAttached(attachedUri_, absolute);
  return true;
}

void CalibrationWizard::setStatus(const QString& status) {
  status_ = status;
  emit liveChanged();
}

}  // namespace retrace::ui
