#include "core/calibration/CalibrationCoverage.h"

#include <algorithm>

namespace retrace::calibration {

CalibrationCoverage::CalibrationCoverage(cv::Size imageSize, int columns, int rows)
    : imageSize_(imageSize),
      columns_(std::max(1, columns)),
      rows_(std::max(1, rows)),
      counts_(size_t(columns_ * rows_), 0) {}

void CalibrationCoverage::addView(const std::vector<cv::Point2f>& corners) {
  if (imageSize_.width <= 0 || imageSize_.height <= 0) return;
  for (const cv::Point2f& p : corners) {
    if (p.x < 0 || p.y < 0 || p.x >= imageSize_.width || p.y >= imageSize_.height) continue;
    const int c = std::min(columns_ - 1, int(p.x * columns_ / imageSize_.width));
    const int r = std::min(rows_ - 1, int(p.y * rows_ / imageSize_.height));
    ++counts_[size_t(r * columns_ + c)];
  }
  ++views_;
}

void CalibrationCoverage::clear() {
  std::fill(counts_.begin(), counts_.end(), 0);
  views_ = 0;
}

int CalibrationCoverage::count(int column, int row) const {
  if (column < 0 || row < 0 || column >= columns_ || row >= rows_) return 0;
  return counts_[size_t(row * columns_ + column)];
}

int CalibrationCoverage::maxCount() const {
  return counts_.empty() ? 0 : *std::max_element(counts_.begin(), counts_.end());
}

double CalibrationCoverage::coveredFraction() const {
  const auto covered = std::count_if(counts_.begin(), counts_.end(), [](int n) { return n > 0; });
  return double(covered) / double(counts_.size());
}

}  // namespace retrace::calibration
