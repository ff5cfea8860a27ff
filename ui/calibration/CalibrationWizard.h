#pragma once

#include <QImage>
#include <QString>
#include <QWizard>
#include <cstdint>
#include <map>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/calibration/CalibrationCoverage.h"
#include "core/calibration/ChessboardCalibration.h"

namespace retrace::hw {
class Camera;
}

namespace retrace::ui {

class CalibrationCapturePage;
class CalibrationResultPage;

/// The camera calibration wizard: a live view of the camera with the chessboard found in it, a
/// coverage map of where the board's corners have been captured, a button that captures the
/// view shown, then the result (RMS reprojection error, intrinsics, the error of every view with
/// the bad ones flagged), saved atomically as OpenCV-compatible YAML and attached to the camera:
/// attachedCameraUri() is the camera's URI with `calibration=` set. The calibration itself is
/// core/calibration's, the same code as `retrace calibrate`, and so is the judgement of the views
/// (too few, too little of the image covered, too alike) that the result page shows.
///
/// A live camera is polled on a timer. A recording (an `images:` folder, a video file) hands out
/// its next frame on every grab, so the wizard steps through it on demand instead: one image at a
/// time, Capture takes the image shown and moves on to the next one, Next image skips one, and
/// Capture all takes every remaining image with the board. No frame is ever captured twice.
///
/// Open it from a menu with an opened camera:
///   auto* wizard = new CalibrationWizard(camera, board, this);
///   wizard->setAttribute(Qt::WA_DeleteOnClose);
///   connect(wizard, &CalibrationWizard::calibrationAttached, ...);  // store the new camera URI
///   wizard->open();
class CalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  /// `camera` must be open and outlive the wizard. The live view polls it every
  /// liveInterval_ms (0: only when pollCamera() is called, as tests do).
  CalibrationWizard(hw::Camera* camera, calibration::ChessboardSettings board,
                    QWidget* parent = nullptr, int liveInterval_ms = 100);
  ~CalibrationWizard() override;

  /// Takes the camera's newest frame (a recording: its next one) and looks for the board in it;
  /// false when the camera had no new frame (a recording: it has ended).
  bool pollCamera();
  /// Whether the board was found in the frame shown.
  bool boardVisible() const { return !liveCorners_.empty(); }
  /// Captures the frame shown as a calibration view; false (and a message on the page) when the
  /// board is not in it, the frame was captured already, or it has another size than the first
  /// view. A recording then moves on to its next frame.
  bool captureView();
  /// Whether Capture can take the frame shown (the board is in it and it was not captured yet).
  bool canCapture() const;
  /// A recording: captures the frame shown and every remaining one with the board in it; the
  /// number captured.
  int captureAllRemaining();
  int capturedViews() const;
  /// True when the camera is a recording, stepped through on demand (see the class comment).
  bool stepsThroughRecording() const;
  /// A recording that has handed out its last frame.
  bool recordingEnded() const { return recordingEnded_; }
  /// The sequence number of the frame shown (the camera's), or nothing before the first.
  std::optional<std::uint64_t> liveFrameSeq() const { return liveSeq_; }
  const calibration::CalibrationCoverage& coverage() const { return coverage_; }
  /// The frame shown, with the corners found drawn in.
  QImage liveImage() const { return liveImage_; }
  QString status() const { return status_; }

  /// Calibrates on the captured views; the result page does this when it is shown.
  bool calibrate(QString* error);
  const std::optional<calibration::CalibrationResult>& result() const { return result_; }

  /// Where saveCalibration() writes (default: camera.yml in the working folder).
  void setCalibrationPath(const QString& path);
  QString calibrationPath() const { return calibrationPath_; }
  /// Writes the result atomically and attaches it to the camera; false with *error on failure.
  bool saveCalibration(QString* error);
  /// The camera's URI with the saved calibration (empty until saved).
  QString attachedCameraUri() const { return attachedUri_; }

  int liveInterval_ms() const { return liveInterval_ms_; }

 signals:
  /// The frame shown, the captured views or the status changed.
  void liveChanged();
  void calibrationPathChanged(const QString& path);
  /// The calibration was saved at `calibrationPath`; `cameraUri` names the camera with it.
  void calibrationAttached(const QString& cameraUri, const QString& calibrationPath);

 private:
  void setStatus(const QString& status);

  void showStatusOfFrame();

  hw::Camera* camera_;
  calibration::ChessboardSettings board_;
  int liveInterval_ms_;
  std::unique_ptr<calibration::ChessboardCalibrator> calibrator_;
  calibration::CalibrationCoverage coverage_;
  cv::Mat liveFrame_;  ///< grey, as the calibration wants it
  std::vector<cv::Point2f> liveCorners_;
  std::optional<std::uint64_t> liveSeq_;
  std::map<std::uint64_t, int> capturedSeqs_;  ///< frame sequence number → view number
  int recordingFrames_ = -1;                   ///< frames of an image folder, -1 when unknown
  bool recordingEnded_ = false;
  QImage liveImage_;
  QString status_;
  std::optional<calibration::CalibrationResult> result_;
  QString calibrationPath_;
  QString attachedUri_;
  CalibrationCapturePage* capturePage_ = nullptr;
  CalibrationResultPage* resultPage_ = nullptr;
};

}  // namespace retrace::ui
