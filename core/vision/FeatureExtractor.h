#pragma once

#include <memory>

#include "core/vision/Features.h"

namespace retrace::vision {

/// Settings of the feature detectors. Defaults: SIFT as in the paper.
struct FeatureExtractorParams {
  FeatureType type = FeatureType::Sift;
  /// Keep at most this many keypoints, the strongest first (SIFT and ORB; 0 = all for SIFT).
  int maxFeatures = 1000;
  double siftContrastThreshold = 0.04;  ///< OpenCV's default
  /// A view poorer than this (fewer keypoints at siftContrastThreshold) is detected again at
  /// siftFallbackContrastThreshold: at 320×240 the default found 120–250 keypoints in simulated
  /// views, and a third of that where a camera pitched down sees half floor, too few for φ
  /// (docs/methods.md). After a poor view the extractor detects at the fallback threshold at
  /// once, until a view has this many keypoints of the usual threshold's response (so in a
  /// stream one SIFT pass per frame). 0 turns the fallback off.
  int siftMinKeypoints = 400;
  double siftFallbackContrastThreshold = 0.02;
  double siftEdgeThreshold = 10.0;  ///< OpenCV's default
  float akazeThreshold = 0.001f;    ///< OpenCV's default detector response threshold
};

/// Detects keypoints and computes descriptors of one type. Colour images are converted to grey.
/// The detector is created once; keep one extractor per thread (extract() is not reentrant).
/// The library never changes OpenCV's thread count: SIFT and AKAZE use as many threads as the
/// caller allows through cv::setNumThreads.
class FeatureExtractor {
 public:
  explicit FeatureExtractor(FeatureExtractorParams params = {});
  explicit FeatureExtractor(FeatureType type);
  ~FeatureExtractor();
  FeatureExtractor(FeatureExtractor&&) noexcept;
  FeatureExtractor& operator=(FeatureExtractor&&) noexcept;

  FeatureType type() const { return params_.type; }
  const FeatureExtractorParams& params() const { return params_; }

  /// Features of an 8-bit grey, BGR or BGRA image (16-bit images are scaled to 8 bits).
  /// An empty image gives an empty set.
  FeatureSet extract(const cv::Mat& image);

 private:
  struct Detector;
  FeatureExtractorParams params_;
  std::unique_ptr<Detector> detector_;
  bool lastViewPoor_ = false;  ///< the last view needed the fallback threshold
};

/// The 8-bit grey version of `image` (a view when it already is one).
cv::Mat toGrey8(const cv::Mat& image);

}  // namespace retrace::vision
