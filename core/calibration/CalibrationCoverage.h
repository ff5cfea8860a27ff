#pragma once

#include <opencv2/core/types.hpp>
#include <vector>

namespace retrace::calibration {

/// Where in the image the board's corners have been seen, on a coarse grid: a calibration is only
/// as good as its views' spread, and lens distortion shows most near the edges and corners. The
/// GUI wizard draws it as its coverage map.
class CalibrationCoverage {
 public:
  /// A grid of columns × rows cells over an image of the given size.
  CalibrationCoverage(cv::Size imageSize, int columns = 8, int rows = 6);

  /// Counts the corners of one captured view into their cells.
  void addView(const std::vector<cv::Point2f>& corners);
  void clear();

  cv::Size imageSize() const { return imageSize_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  /// Corners seen in cell (column, row).
  int count(int column, int row) const;
  /// The largest count of any cell (0 when nothing was seen).
  int maxCount() const;
  /// The share of cells in which at least one corner was seen, 0..1.
  double coveredFraction() const;
  int views() const { return views_; }

 private:
  cv::Size imageSize_;
  int columns_;
  int rows_;
  std::vector<int> counts_;
  int views_ = 0;
};

}  // namespace retrace::calibration
