#include "core/calibration/CalibrationQuality.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/Logging.h"
#include "core/calibration/CalibrationCoverage.h"

namespace retrace::calibration {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CalibrationQuality)
};

/// The mean distance between two views' corners, in either order (the board's corners may be
/// found from either end).
double meanCornerShift_px(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  if (a.empty() || a.size() != b.size()) return 1e9;
  double same = 0.0, reversed = 0.0;
  const size_t n = a.size();
  for (size_t i = 0; i < n; ++i) {
    same += std::hypot(a[i].x - b[i].x, a[i].y - b[i].y);
    reversed += std::hypot(a[i].x - b[n - 1 - i].x, a[i].y - b[n - 1 - i].y);
  }
  return std::min(same, reversed) / double(n);
}

/// The board's normal in the camera's frame (the third column of its rotation).
cv::Vec3d boardNormal(const cv::Mat& rvec) {
  cv::Mat v, r;
  rvec.convertTo(v, CV_64F);
  cv::Rodrigues(v, r);
  return {r.at<double>(0, 2), r.at<double>(1, 2), r.at<double>(2, 2)};
}

/// The angle between two boards' planes (0..90°): how differently they are tilted, whatever
/// their turn within their plane.
double tiltBetween_deg(const cv::Vec3d& a, const cv::Vec3d& b) {
  const double c = std::clamp(std::abs(a.dot(b)), 0.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}
}  // namespace

CalibrationQuality assessCalibrationViews(const std::vector<std::vector<cv::Point2f>>& corners,
                                          const std::vector<cv::Mat>& rotations, cv::Size imageSize,
                                          const CalibrationQualitySettings& settings) {
  CalibrationQuality q;
  q.views = int(corners.size());
  CalibrationCoverage coverage(imageSize);
  for (const auto& view : corners) coverage.addView(view);
  q.coveredFraction = coverage.coveredFraction();
  const double repeat_px =
      settings.repeat_px_fraction * std::hypot(double(imageSize.width), double(imageSize.height));
  for (size_t i = 1; i < corners.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const double shift_px = meanCornerShift_px(corners[i], corners[j]);
      qCDebug(lcVision, "calibration views %d and %d: corners %.1f px apart", int(j + 1),
              int(i + 1), shift_px);
      if (shift_px < repeat_px) {
        ++q.repeatedViews;
        break;
      }
    }
  }
  std::vector<cv::Vec3d> normals;
  for (const cv::Mat& rvec : rotations) normals.push_back(boardNormal(rvec));
  for (size_t i = 0; i < normals.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      q.tiltSpread_deg = std::max(q.tiltSpread_deg, tiltBetween_deg(normals[i], normals[j]));
    }
  }
  q.tooFew = q.views < settings.min_views;
  q.poorCoverage = q.coveredFraction < settings.min_coverage;
  q.tooAlike = q.repeatedViews > 0 || q.tiltSpread_deg < settings.min_tilt_spread_deg;
  return q;
}

QStringList calibrationWarnings(const CalibrationQuality& q,
                                const CalibrationQualitySettings& settings) {
  QStringList lines;
  if (q.tooFew) {
    lines << Tr::tr("Too few views: %1 (at least %2 are needed to trust the result).")
                 .arg(q.views)
                 .arg(settings.min_views);
  }
  if (q.poorCoverage) {
    lines << Tr::tr(
                 "The views cover %1% of the image (at least %2% are needed): show the board "
                 "near the edges and corners too.")
                 .arg(qRound(100.0 * q.coveredFraction))
                 .arg(qRound(100.0 * settings.min_coverage));
  }
  if (q.repeatedViews > 0) {
    lines << Tr::tr("%n view(s) repeat an earlier one (almost the same corners): they add nothing.",
                    nullptr, q.repeatedViews);
  }
  if (q.tiltSpread_deg < settings.min_tilt_spread_deg) {
    lines << Tr::tr(
                 "The views are too alike: the board's tilt differs by at most %1° between "
                 "them (at least %2° are needed): tilt it more, to different sides.")
                 .arg(q.tiltSpread_deg, 0, 'f', 0)
                 .arg(settings.min_tilt_spread_deg, 0, 'f', 0);
  }
  return lines;
}

}  // namespace retrace::calibration
