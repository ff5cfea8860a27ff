#include "core/calibration/ChessboardDetection.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calibration/ChessboardCalibration.h"

namespace retrace::calibration {

std::vector<cv::Point2f> findChessboard(const cv::Mat& grey, const ChessboardSettings& settings,
                                        BoardSearch search) {
  std::vector<cv::Point2f> corners;
  if (grey.empty() || grey.type() != CV_8UC1) return corners;
  const cv::Size pattern(settings.inner_columns, settings.inner_rows);
  const bool found = cv::findChessboardCorners(
      grey, pattern, corners,
      cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_FAST_CHECK | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!found) return {};
  if (search == BoardSearch::Refined) {
    cv::cornerSubPix(grey, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-4));
  }
  return corners;
}

}  // namespace retrace::calibration
