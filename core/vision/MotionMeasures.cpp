#include "core/vision/MotionMeasures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>

#include "core/vision/EssentialRefinement.h"
#include "core/vision/MotionEstimator.h"

namespace retrace::vision {

namespace detail {

double median(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto mid = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  const double upper = *mid;
  const double lower = *std::max_element(values.begin(), mid);
  return 0.5 * (lower + upper);
}

cv::Matx33d matrixOf(const CameraModel& camera) {
  return {camera.fx_px, 0.0, camera.cx_px, 0.0, camera.fy_px, camera.cy_px, 0.0, 0.0, 1.0};
}

double shortBaselineBelow_px(const cv::Matx33d& E, const std::vector<cv::Vec3d>& x1,
                             const std::vector<cv::Vec3d>& x2,
                             const std::vector<unsigned char>& mask, const MotionParams& params,
                             const CameraModel& model) {
  const double focal = 0.5 * (model.fx_px + model.fy_px);
  std::vector<double> residuals;
  for (size_t i = 0; i < x1.size(); ++i) {
    if (mask[i]) residuals.push_back(sampsonDistance(E, x1[i], x2[i]) * focal);
  }
  const double noise_px = median(residuals);
  return std::max(params.minParallax_px * pixelScale(model), params.parallaxToNoise * noise_px);
}

void applyDisplacement(MotionEstimate& e, const Displacement& d) {
  e.mean_du_px = d.mean_du_px;
  e.mean_dv_px = d.mean_dv_px;
  e.mean_duv_px = d.mean_duv_px;
  e.median_du_px = d.median_du_px;
}

double medianParallax(const std::vector<cv::Point2f>& current,
                      const std::vector<cv::Point2f>& reference,
                      const std::vector<unsigned char>& mask, const cv::Matx33d& K,
                      const cv::Matx33d& R) {
  const cv::Matx33d H = K * R * K.inv();
  std::vector<double> residuals;
  residuals.reserve(current.size());
  for (size_t i = 0; i < current.size(); ++i) {
    if (!mask[i]) continue;
    const cv::Vec3d q = H * cv::Vec3d(current[i].x, current[i].y, 1.0);
    if (q[2] <= 1e-12) {
      residuals.push_back(std::numeric_limits<double>::infinity());
      continue;
    }
    residuals.push_back(std::hypot(q[0] / q[2] - reference[i].x, q[1] / q[2] - reference[i].y));
  }
  return median(residuals);
}

double meanDerotatedDv(const std::vector<cv::Point2f>& current,
                       const std::vector<cv::Point2f>& reference,
                       const std::vector<unsigned char>& mask, const cv::Matx33d& K,
                       const cv::Matx33d& R) {
  const cv::Matx33d H = K * R * K.inv();
  double sum = 0.0;
  int count = 0;
  for (size_t i = 0; i < current.size(); ++i) {
    if (!mask[i]) continue;
    const cv::Vec3d q = H * cv::Vec3d(current[i].x, current[i].y, 1.0);
    if (q[2] <= 1e-12) continue;
    sum += std::abs(q[1] / q[2] - reference[i].y);
    ++count;
  }
  return count > 0 ? sum / count : -1.0;
}

}  // namespace detail

using detail::median;

Displacement meanDisplacement(const std::vector<cv::Point2f>& current,
                              const std::vector<cv::Point2f>& reference,
                              const std::vector<unsigned char>& mask) {
  Displacement d;
  const size_t n = std::min(current.size(), reference.size());
  std::vector<double> signedDu;
  signedDu.reserve(n);
  double sumU = 0.0, sumV = 0.0, sumUv = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (!mask.empty() && !mask[i]) continue;
    const double du = double(current[i].x) - double(reference[i].x);
    const double dv = double(current[i].y) - double(reference[i].y);
    sumU += std::abs(du);
    sumV += std::abs(dv);
    sumUv += std::hypot(du, dv);
    signedDu.push_back(du);
  }
  d.count = int(signedDu.size());
  if (d.count == 0) return d;
  d.mean_du_px = sumU / d.count;
  d.mean_dv_px = sumV / d.count;
  d.mean_duv_px = sumUv / d.count;
  d.median_du_px = median(signedDu);
  return d;
}

}  // namespace retrace::vision
