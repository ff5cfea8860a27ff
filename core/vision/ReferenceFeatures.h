#pragma once

#include <memory>
#include <opencv2/core/types.hpp>
#include <vector>

#include "core/vision/Features.h"

namespace retrace::vision {

class FeatureExtractor;

/// A reference view (a waypoint's image) reduced to what matching needs: its features, computed
/// once, and its image size. Immutable and cheap to copy (the data is shared), so a route can
/// hand its references to a worker thread without copying descriptors.
class ReferenceFeatures {
 public:
  ReferenceFeatures() = default;
  /// Wraps features computed elsewhere (e.g. read from a route's feature cache).
  ReferenceFeatures(FeatureSet features, cv::Size imageSize);

  /// Extracts the features of `image` once.
  static ReferenceFeatures fromImage(const cv::Mat& image, FeatureExtractor& extractor);

  bool empty() const { return !data_ || data_->features.empty(); }
  FeatureType type() const { return data_ ? data_->features.type : FeatureType::Sift; }
  cv::Size imageSize() const { return data_ ? data_->imageSize : cv::Size(); }
  const FeatureSet& features() const;
  /// The keypoints' pixel positions, in keypoint order.
  const std::vector<cv::Point2f>& points() const;

 private:
  struct Data {
    FeatureSet features;
    cv::Size imageSize;
    std::vector<cv::Point2f> points;
  };
  std::shared_ptr<const Data> data_;
};

}  // namespace retrace::vision
