#include "core/calibration/CalibrationQuality.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/calibration/CalibrationCoverage.h"

namespace retrace::calibration {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CalibrationQuality)
};

double meanCornerShift_px(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b) {
  if (a.empty() || a.size() != b.size()) return 1e9;
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += std::hypot(a[i].x - b[i].x, a[i].y - b[i].y);
  return sum / double(a.size());
}

cv::Mat rotationMatrix(const cv::Mat& rvec) {
  cv::Mat v, r;
  rvec.convertTo(v, CV_64F);
  cv::Rodrigues(v, r);
  return r;
}

/// The angle of the rotation between two boards' orientations.
double rotationBetween_deg(const cv::Mat& ra, const cv::Mat& rb) {
  const cv::Mat relative = ra.t() * rb;
  const double c = std::clamp((cv::trace(relative)[0] - 1.0) / 2.0, -1.0, 1.0);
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
      if (meanCornerShift_px(corners[i], corners[j]) < repeat_px) {
        ++q.repeatedViews;
        break;
      }
    }
  }
  std::vector<cv::Mat> matrices;
  for (const cv::Mat& rvec : rotations) matrices.push_back(rotationMatrix(rvec));
  for (size_t i = 0; i < matrices.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      q.rotationSpread_deg =
          std::max(q.rotationSpread_deg, rotationBetween_deg(matrices[i], matrices[j]));
    }
  }
  q.tooFew = q.views < settings.min_views;
  q.poorCoverage = q.coveredFraction < settings.min_coverage;
  q.tooAlike = q.repeatedViews > 0 || q.rotationSpread_deg < settings.min_rotation_spread_deg;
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
  if (q.rotationSpread_deg < settings.min_rotation_spread_deg) {
    lines << Tr::tr(
                 "The views are too alike: the board turns by at most %1° between them (at "
                 "least %2° are needed): tilt it more.")
                 .arg(q.rotationSpread_deg, 0, 'f', 0)
                 .arg(settings.min_rotation_spread_deg, 0, 'f', 0);
  }
  return lines;
}

}  // namespace retrace::calibration
