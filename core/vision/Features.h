#pragma once

#include <QString>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

namespace retrace::vision {

/// Local feature types; SIFT is the paper's and the default.
enum class FeatureType { Sift, Orb, Akaze };

/// "sift", "orb", "akaze".
QString featureTypeName(FeatureType type);
/// Parses "sift", "orb", "akaze" (case-insensitive); nothing for anything else.
std::optional<FeatureType> parseFeatureType(const QString& name);

/// Keypoints and their descriptors (one row per keypoint) from one image.
struct FeatureSet {
  FeatureType type = FeatureType::Sift;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  bool empty() const { return keypoints.empty(); }
};

}  // namespace retrace::vision
