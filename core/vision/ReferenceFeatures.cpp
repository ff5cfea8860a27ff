#include "core/vision/ReferenceFeatures.h"

#include "core/vision/FeatureExtractor.h"

namespace retrace::vision {

ReferenceFeatures::ReferenceFeatures(FeatureSet features, cv::Size imageSize) {
  auto data = std::make_shared<Data>();
  cv::KeyPoint::convert(features.keypoints, data->points);
  data->features = std::move(features);
  data->imageSize = imageSize;
  data_ = std::move(data);
}

ReferenceFeatures ReferenceFeatures::fromImage(const cv::Mat& image, FeatureExtractor& extractor) {
  return ReferenceFeatures(extractor.extract(image), image.size());
}

const FeatureSet& ReferenceFeatures::features() const {
  static const FeatureSet none;
  return data_ ? data_->features : none;
}

const std::vector<cv::Point2f>& ReferenceFeatures::points() const {
  static const std::vector<cv::Point2f> none;
  return data_ ? data_->points : none;
}

}  // namespace retrace::vision
