#pragma once

#include <QStringList>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

namespace retrace::calibration {

/// When a calibration's views are not enough to trust it, whatever its RMS: a low RMS over a few
/// similar views only says that the model fits those views (the same view captured thirteen
/// times fits with a small RMS and a focal length 20% off).
struct CalibrationQualitySettings {
  int min_views = 10;         ///< fewer views: too few (OpenCV's tutorial asks for 10 or more)
  double min_coverage = 0.5;  ///< share of the coverage grid's cells with a corner in them
  /// A view whose corners lie on average closer than this share of the image diagonal to those
  /// of an earlier view repeats it.
  double repeat_px_fraction = 0.01;
  /// The largest angle between two views' board planes must reach this: the focal length is
  /// only determined by boards seen at different tilts.
  double min_tilt_spread_deg = 15.0;
};

/// How well a set of views constrains the calibration.
struct CalibrationQuality {
  int views = 0;
  double coveredFraction = 0.0;  ///< of the CalibrationCoverage grid (8×6), 0..1
  int repeatedViews = 0;         ///< views that repeat an earlier one
  double tiltSpread_deg = 0.0;   ///< the largest angle between two views' board planes
  bool tooFew = false;
  bool poorCoverage = false;
  bool tooAlike = false;
  bool trustworthy() const { return !tooFew && !poorCoverage && !tooAlike; }
};

/// Judges the found views of a calibration: each view's corners (in pixels) and its board's
/// rotation (a Rodrigues vector from cv::calibrateCamera), on an image of `imageSize`. Logs the
/// distance between views in retrace.core.vision (debug).
CalibrationQuality assessCalibrationViews(const std::vector<std::vector<cv::Point2f>>& corners,
                                          const std::vector<cv::Mat>& rotations, cv::Size imageSize,
                                          const CalibrationQualitySettings& settings = {});

/// One translated line per problem, saying what to do about it; empty when there is none. The
/// command line prints them and the GUI wizard shows them.
QStringList calibrationWarnings(const CalibrationQuality& quality,
                                const CalibrationQualitySettings& settings = {});

}  // namespace retrace::calibration
