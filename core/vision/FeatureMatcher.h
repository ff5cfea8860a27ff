#pragma once

#include <opencv2/core/types.hpp>
#include <vector>

#include "core/vision/Features.h"

namespace retrace::vision {

/// Settings of descriptor matching.
struct MatchParams {
  /// Lowe's ratio test: keep the nearest neighbour when its distance is below ratio × the
  /// second nearest's.
  double ratio = 0.8;
  /// Keep a match only when the reference descriptor's own nearest neighbour among the current
  /// descriptors is the same one.
  bool mutualCheck = true;
};

/// Brute-force descriptor matching with the norm of the feature type (L2 for SIFT, Hamming for
/// ORB and AKAZE), the 2-nearest-neighbour ratio test and a mutual check. The distances between
/// both sets are computed once and serve both directions, so the mutual check costs no second
/// search, and rematch() costs none either. Keep one per thread.
class FeatureMatcher {
 public:
  explicit FeatureMatcher(MatchParams params = {}) : params_(params) {}

  const MatchParams& params() const { return params_; }

  /// Matches with queryIdx into `current` and trainIdx into `reference`, ordered by queryIdx.
  /// Sets of different types (or descriptor layouts) give no matches.
  std::vector<cv::DMatch> match(const FeatureSet& current, const FeatureSet& reference);

  /// Guided matching: the last match() call's two sets matched again among the pairs that
  /// `allowed` admits (CV_8U, a row per current and a column per reference keypoint, non-zero:
  /// admitted), reusing its distances. The ratio test and the mutual check then compare a
  /// keypoint with the candidates that, say, an estimated motion leaves it. Nothing when
  /// `allowed` does not have the last sets' shape.
  std::vector<cv::DMatch> rematch(const cv::Mat& allowed);

 private:
  std::vector<cv::DMatch> select(const cv::Mat* allowed);

  MatchParams params_;
  cv::Mat distances_;  // the last match()'s distances, CV_32F, current × reference
  std::vector<float> columnBest_;
  std::vector<int> columnBestIndex_;
};

/// The pixel positions of matched keypoints, in match order.
void matchedPoints(const FeatureSet& current, const FeatureSet& reference,
                   const std::vector<cv::DMatch>& matches, std::vector<cv::Point2f>& currentPoints,
                   std::vector<cv::Point2f>& referencePoints);

}  // namespace retrace::vision
