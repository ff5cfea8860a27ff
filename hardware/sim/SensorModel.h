#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "core/CameraModel.h"

namespace retrace::sim {

/// What the sensor does to one frame.
struct SensorSettings {
  double gain = 1.0;         ///< exposure gain (World::gainAt)
  double noise_sigma = 0.0;  ///< Gaussian noise, grey levels
  std::uint64_t noiseSeed = 0;
  double radial_k1 = 0.0;  ///< radial distortion of the output (x_d = x_u (1 + k1 r_u^2))
  /// Horizontal motion blur: the image moves by blurTurn_px * (1 + xn^2) pixels during the
  /// exposure from turning (xn = (u - cx) / fx) and by blurForward_px * |xn| from driving forward.
  double blurTurn_px = 0.0;
  double blurForward_px = 0.0;
};

/// The camera sensor: turns an ideal rendered image (CV_32FC1/CV_32FC3, grey levels 0..255) into
/// the image a camera delivers (CV_8UC1/CV_8UC3): radial distortion, horizontal motion blur,
/// exposure gain and Gaussian noise, in that order. Deterministic: the noise comes from
/// SensorSettings::noiseSeed only.
class SensorModel {
 public:
  explicit SensorModel(const CameraModel& model);
  cv::Mat apply(const cv::Mat& ideal, const SensorSettings& settings);

  /// A seed for the noise of the frame at t_s in a world with seed `worldSeed`.
  static std::uint64_t noiseSeedFor(std::uint32_t worldSeed, double t_s);

 private:
  void ensureDistortionMap(double k1);
  void blurRows(cv::Mat& image, const SensorSettings& settings) const;

  CameraModel model_;
  std::vector<float> gaussian_;  ///< 65536 samples of N(0, 1)
  double mapK1_ = 0.0;
  cv::Mat mapX_, mapY_;
  cv::Mat distorted_, blurred_;  ///< work buffers, reused between frames
};

}  // namespace retrace::sim
