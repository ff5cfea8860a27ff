#include "core/vision/MatchDrawing.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace retrace::vision {

namespace {

cv::Mat toBgr(const cv::Mat& image) {
  cv::Mat eight;
  if (image.depth() == CV_8U) {
    eight = image;
  } else {
    image.convertTo(eight, CV_8U, image.depth() == CV_16U ? 1.0 / 256.0 : 1.0);
  }
  cv::Mat bgr;
  if (eight.channels() == 1) {
    cv::cvtColor(eight, bgr, cv::COLOR_GRAY2BGR);
  } else if (eight.channels() == 4) {
    cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR);
  } else {
    bgr = eight;
  }
  return bgr;
}

}  // namespace

cv::Mat drawMatchPicture(const cv::Mat& current, const cv::Mat& reference,
                         const std::vector<cv::Point2f>& currentPoints,
                         const std::vector<cv::Point2f>& referencePoints,
                         const std::vector<unsigned char>& inlierMask) {
  const cv::Mat a = toBgr(current);
  const cv::Mat b = toBgr(reference);
  cv::Mat canvas(std::max(a.rows, b.rows), a.cols + b.cols, CV_8UC3, cv::Scalar::all(0));
  if (!a.empty()) a.copyTo(canvas(cv::Rect(0, 0, a.cols, a.rows)));
  if (!b.empty()) b.copyTo(canvas(cv::Rect(a.cols, 0, b.cols, b.rows)));

  // Lines one pixel wide at 320×240, thicker on large images so they stay visible.
  const int thickness = std::max(1, int(std::lround(canvas.rows / 480.0)));
  const int radius = 2 * thickness + 1;
  const cv::Point2f offset(float(a.cols), 0.0f);
  const size_t n = std::min(currentPoints.size(), referencePoints.size());
  for (int pass = 0; pass < 2; ++pass) {
    const bool inliers = pass == 1;
    const cv::Scalar& colour = inliers ? kInlierColour : kOutlierColour;
    for (size_t i = 0; i < n; ++i) {
      const bool isInlier = i < inlierMask.size() && inlierMask[i] != 0;
      if (isInlier != inliers) continue;
      const cv::Point2f p = currentPoints[i];
      const cv::Point2f q = referencePoints[i] + offset;
      cv::line(canvas, p, q, colour, thickness, cv::LINE_AA);
      cv::circle(canvas, p, radius, colour, thickness, cv::LINE_AA);
      cv::circle(canvas, q, radius, colour, thickness, cv::LINE_AA);
    }
  }
  return canvas;
}

}  // namespace retrace::vision
