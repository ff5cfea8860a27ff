#include "core/vision/FeatureExtractor.h"

#include <algorithm>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/MatBufferPool.h"

namespace retrace::vision {

struct FeatureExtractor::Detector {
  cv::Ptr<cv::Feature2D> feature2d;
  cv::Ptr<cv::Feature2D> poorView;  ///< SIFT at the fallback threshold, when there is one
};

namespace {

cv::Ptr<cv::Feature2D> makeDetector(const FeatureExtractorParams& p) {
  switch (p.type) {
    case FeatureType::Sift:
      return cv::SIFT::create(std::max(0, p.maxFeatures), 3, p.siftContrastThreshold,
                              p.siftEdgeThreshold);
    case FeatureType::Orb:
      return cv::ORB::create(p.maxFeatures > 0 ? p.maxFeatures : 1000);
    case FeatureType::Akaze: {
      auto akaze = cv::AKAZE::create();
      akaze->setThreshold(p.akazeThreshold);
      return akaze;
    }
  }
  return cv::SIFT::create();
}

}  // namespace

FeatureExtractor::FeatureExtractor(FeatureExtractorParams params)
    : params_(params), detector_(std::make_unique<Detector>()) {
  installMatBufferPool();
  detector_->feature2d = makeDetector(params_);
  if (params_.type == FeatureType::Sift && params_.siftMinKeypoints > 0 &&
      params_.siftFallbackContrastThreshold > 0.0 &&
      params_.siftFallbackContrastThreshold < params_.siftContrastThreshold) {
    FeatureExtractorParams fallback = params_;
    fallback.siftContrastThreshold = params_.siftFallbackContrastThreshold;
    detector_->poorView = makeDetector(fallback);
  }
}

FeatureExtractor::FeatureExtractor(FeatureType type)
    : FeatureExtractor([type] {
        FeatureExtractorParams p;
        p.type = type;
        return p;
      }()) {}

FeatureExtractor::~FeatureExtractor() = default;
FeatureExtractor::FeatureExtractor(FeatureExtractor&&) noexcept = default;
FeatureExtractor& FeatureExtractor::operator=(FeatureExtractor&&) noexcept = default;

cv::Mat toGrey8(const cv::Mat& image) {
  if (image.empty()) return {};
  cv::Mat eight;
  if (image.depth() == CV_8U) {
    eight = image;
  } else if (image.depth() == CV_16U) {
    image.convertTo(eight, CV_8U, 1.0 / 256.0);
  } else {
    double lo = 0.0, hi = 0.0;
    cv::minMaxLoc(image.reshape(1), &lo, &hi);
    image.convertTo(eight, CV_8U, hi > lo ? 255.0 / (hi - lo) : 1.0,
                    hi > lo ? -lo * 255.0 / (hi - lo) : 0.0);
  }
  cv::Mat grey;
  switch (eight.channels()) {
    case 1:
      return eight;
    case 3:
      cv::cvtColor(eight, grey, cv::COLOR_BGR2GRAY);
      return grey;
    case 4:
      cv::cvtColor(eight, grey, cv::COLOR_BGRA2GRAY);
      return grey;
    default:
      cv::extractChannel(eight, grey, 0);
      return grey;
  }
}

FeatureSet FeatureExtractor::extract(const cv::Mat& image) {
  FeatureSet set;
  set.type = params_.type;
  const cv::Mat grey = toGrey8(image);
  if (grey.empty()) return set;
  if (!detector_->poorView) {
    detector_->feature2d->detectAndCompute(grey, cv::noArray(), set.keypoints, set.descriptors);
  } else {
    // A stream of views (a replay, a teaching run) is poor or rich for many frames in a row:
    // after a poor view, detect at the fallback threshold at once, and go back to the usual one
    // when a view has enough keypoints that it admits. OpenCV's SIFT keeps a keypoint when
    // |contrast| · nOctaveLayers (3) reaches the threshold and reports |contrast| as its response.
    if (!lastViewPoor_) {
      detector_->feature2d->detectAndCompute(grey, cv::noArray(), set.keypoints, set.descriptors);
      lastViewPoor_ = int(set.keypoints.size()) < params_.siftMinKeypoints;
    }
    if (lastViewPoor_) {
      detector_->poorView->detectAndCompute(grey, cv::noArray(), set.keypoints, set.descriptors);
      const float strong = float(params_.siftContrastThreshold / 3.0);
      const auto admitted =
          std::count_if(set.keypoints.begin(), set.keypoints.end(),
                        [strong](const cv::KeyPoint& k) { return k.response >= strong; });
      lastViewPoor_ = admitted < params_.siftMinKeypoints;
    }
  }
  if (set.descriptors.rows != int(set.keypoints.size())) {
    set.keypoints.clear();
    set.descriptors.release();
  }
  return set;
}

}  // namespace retrace::vision
