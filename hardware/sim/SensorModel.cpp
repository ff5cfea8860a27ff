#include "hardware/sim/SensorModel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hardware/sim/TextureGenerator.h"

namespace retrace::sim {

namespace {

constexpr int kGaussianBits = 16;

/// xorshift64*: a small, fast generator; the stream depends only on the seed.
struct FastRng {
  std::uint64_t state;
  explicit FastRng(std::uint64_t seed) : state(seed ? seed : 0x9E3779B97F4A7C15ull) {}
  std::uint64_t next() {
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return state * 0x2545F4914F6CDD1Dull;
  }
};

template <int C>
void gainAndNoise(const cv::Mat& src, cv::Mat& dst, float gain, float sigma,
                  const std::vector<float>& table, std::uint64_t seed) {
  FastRng rng(seed);
  std::uint64_t bits = 0;
  int left = 0;
  const int n = src.cols * C;
  for (int y = 0; y < src.rows; ++y) {
    const float* s = src.ptr<float>(y);
    uchar* d = dst.ptr<uchar>(y);
    if (sigma > 0.0f) {
      for (int i = 0; i < n; ++i) {
        if (left == 0) {
          bits = rng.next();
          left = 4;
        }
        const float noise = table[bits & ((1u << kGaussianBits) - 1)];
        bits >>= kGaussianBits;
        --left;
        d[i] = cv::saturate_cast<uchar>(s[i] * gain + sigma * noise);
      }
    } else {
      for (int i = 0; i < n; ++i) d[i] = cv::saturate_cast<uchar>(s[i] * gain);
    }
  }
}

}  // namespace

SensorModel::SensorModel(const CameraModel& model) : model_(model) {
  gaussian_.resize(std::size_t(1) << kGaussianBits);
  cv::RNG rng(0x5E0502);
  cv::Mat samples(1, int(gaussian_.size()), CV_32F, gaussian_.data());
  rng.fill(samples, cv::RNG::NORMAL, 0.0, 1.0);
}

std::uint64_t SensorModel::noiseSeedFor(std::uint32_t worldSeed, double t_s) {
  std::int64_t micros = std::llround(t_s * 1e6);
  std::uint64_t bits;
  std::memcpy(&bits, &micros, sizeof bits);
  return mixSeed(mixSeed(worldSeed, 0x401'5E), bits);
}

void SensorModel::ensureDistortionMap(double k1) {
  if (!mapX_.empty() && mapK1_ == k1 && mapX_.cols == model_.width) return;
  mapK1_ = k1;
  mapX_.create(model_.height, model_.width, CV_32F);
  mapY_.create(model_.height, model_.width, CV_32F);
  for (int v = 0; v < model_.height; ++v) {
    for (int u = 0; u < model_.width; ++u) {
      // The output is distorted: find the undistorted point that lands on (u, v).
      const double xd = (u - model_.cx_px) / model_.fx_px;
      const double yd = (v - model_.cy_px) / model_.fy_px;
      double xu = xd, yu = yd;
      for (int i = 0; i < 20; ++i) {
        const double f = 1.0 + k1 * (xu * xu + yu * yu);
        xu = xd / f;
        yu = yd / f;
      }
      mapX_.at<float>(v, u) = float(model_.cx_px + model_.fx_px * xu);
      mapY_.at<float>(v, u) = float(model_.cy_px + model_.fy_px * yu);
    }
  }
}

void SensorModel::blurRows(cv::Mat& image, const SensorSettings& s) const {
  const int w = image.cols;
  const int cn = image.channels();
  std::vector<float> half(static_cast<std::size_t>(w));
  bool any = false;
  for (int u = 0; u < w; ++u) {
    const double xn = (u - model_.cx_px) / model_.fx_px;
    half[std::size_t(u)] =
        float(0.5 * (s.blurTurn_px * (1.0 + xn * xn) + s.blurForward_px * std::abs(xn)));
    any = any || half[std::size_t(u)] > 0.05f;
  }
  if (!any) return;
  std::vector<double> prefix(static_cast<std::size_t>(w + 1));
  // Integral of the row (pixel u covers [u - 0.5, u + 0.5]) at a real position, edges replicated.
  auto integral = [&](double x) {
    if (x <= -0.5) return prefix[0] + (x + 0.5) * (prefix[1] - prefix[0]);
    if (x >= w - 0.5)
      return prefix[std::size_t(w)] +
             (x - (w - 0.5)) * (prefix[std::size_t(w)] - prefix[std::size_t(w - 1)]);
    const double p = x + 0.5;
    const int i = int(p);
    return prefix[std::size_t(i)] + (p - i) * (prefix[std::size_t(i + 1)] - prefix[std::size_t(i)]);
  };
  std::vector<float> out(static_cast<std::size_t>(w));
  for (int y = 0; y < image.rows; ++y) {
    float* row = image.ptr<float>(y);
    for (int c = 0; c < cn; ++c) {
      prefix[0] = 0.0;
      for (int u = 0; u < w; ++u)
        prefix[std::size_t(u + 1)] = prefix[std::size_t(u)] + row[u * cn + c];
      for (int u = 0; u < w; ++u) {
        const double h = std::max(0.5f, half[std::size_t(u)]);
        out[std::size_t(u)] = float((integral(u + h) - integral(u - h)) / (2.0 * h));
      }
      for (int u = 0; u < w; ++u) row[u * cn + c] = out[std::size_t(u)];
    }
  }
}

cv::Mat SensorModel::apply(const cv::Mat& ideal, const SensorSettings& s) {
  CV_Assert(ideal.depth() == CV_32F && (ideal.channels() == 1 || ideal.channels() == 3));
  CV_Assert(ideal.cols == model_.width && ideal.rows == model_.height);
  cv::Mat work = ideal;
  if (s.radial_k1 != 0.0) {
    ensureDistortionMap(s.radial_k1);
    cv::remap(work, distorted_, mapX_, mapY_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
    work = distorted_;
  }
  if (s.blurTurn_px > 0.0 || s.blurForward_px > 0.0) {
    if (work.data == ideal.data) {
      ideal.copyTo(blurred_);
      work = blurred_;
    }
    blurRows(work, s);
  }
  cv::Mat out(work.rows, work.cols, ideal.channels() == 1 ? CV_8UC1 : CV_8UC3);
  const float sigma = float(std::max(0.0, s.noise_sigma));
  if (ideal.channels() == 1) {
    gainAndNoise<1>(work, out, float(s.gain), sigma, gaussian_, s.noiseSeed);
  } else {
    gainAndNoise<3>(work, out, float(s.gain), sigma, gaussian_, s.noiseSeed);
  }
  return out;
}

}  // namespace retrace::sim
