#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "core/calibration/CalibrationQuality.h"
#include "core/vision/CameraFile.h"

namespace cv {
class Mat;
}

namespace retrace::calibration {

struct ChessboardSettings {
  int inner_columns = 9;  ///< inner corners per row (OpenCV's board_width)
  int inner_rows = 6;     ///< inner corners per column (board_height)
  double square_m = 0.025;
  /// Keep fx/fy at `aspect_ratio` (OpenCV's CALIB_FIX_ASPECT_RATIO).
  bool fix_aspect = false;
  double aspect_ratio = 1.0;
  /// A view is flagged bad when its error exceeds both this and `bad_view_factor` × the median.
  double bad_view_min_px = 0.5;
  double bad_view_factor = 3.0;
};

/// One image offered to the calibration.
struct CalibrationView {
  QString name;  ///< file name or a label
  bool boardFound = false;
  double error_px = 0.0;  ///< RMS reprojection error of this view (after calibration)
  bool bad = false;       ///< much worse than the others: consider dropping it
};

struct CalibrationResult {
  vision::CameraCalibration calibration;
  double rms_px = 0.0;  ///< RMS reprojection error over every corner of every used view
  std::vector<CalibrationView> views;  ///< every offered view, in order
  int usedViews = 0;
  ChessboardSettings settings;
  /// Whether the views are enough to trust the result (calibrationWarnings() says why not).
  CalibrationQuality quality;
};

/// Chessboard calibration as OpenCV's calibration sample does it: corners found with adaptive
/// thresholding, refined to subpixel accuracy (11×11 window), then cv::calibrateCamera with five
/// distortion coefficients (k1, k2, p1, p2, k3). Views are added one by one, so a live wizard and
/// the command line use the same code.
class ChessboardCalibrator {
 public:
  explicit ChessboardCalibrator(ChessboardSettings settings);
  ~ChessboardCalibrator();

  /// Looks for the board in `image` (grey or BGR); true when it was found and the view kept.
  /// Every image must have the size of the first one; *error says otherwise.
  bool addView(const cv::Mat& image, const QString& name, QString* error = nullptr);
  /// Reads and adds an image file; false with *error when it cannot be read or has another size
  /// (a view without the board returns false with an empty error).
  bool addImageFile(const QString& path, QString* error);

  int foundViews() const;
  const std::vector<CalibrationView>& views() const { return views_; }
  /// The found corners of the last added view (empty when not found), for drawing.
  const std::vector<std::pair<float, float>>& lastCorners() const { return lastCorners_; }

  /// Calibrates on the found views (at least 3); nothing with *error otherwise.
  std::optional<CalibrationResult> calibrate(QString* error) const;

 private:
  struct Data;
  ChessboardSettings settings_;
  std::unique_ptr<Data> data_;
  std::vector<CalibrationView> views_;
  std::vector<std::pair<float, float>> lastCorners_;
};

/// Writes the result with the keys of OpenCV's calibration sample (calibration_time, nframes,
/// image_width, image_height, board_width, board_height, square_size, aspectRatio (with a fixed
/// aspect), flags, camera_matrix, distortion_coefficients, avg_reprojection_error,
/// per_view_reprojection_errors); vision::readCameraFile reads it back. Atomic.
bool writeCalibrationFile(const QString& path, const CalibrationResult& result, QString* error);

/// Files matching a glob such as "DIR/left*.jpg", sorted by name; a plain folder gives its
/// images.
QStringList expandImagePattern(const QString& pattern);

}  // namespace retrace::calibration
