#pragma once

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <vector>

namespace retrace::vision {

/// Colours of a match picture (BGR).
inline const cv::Scalar kInlierColour(0, 200, 0);
inline const cv::Scalar kOutlierColour(0, 0, 255);

/// Both images side by side (current on the left, reference on the right, tops aligned) with a
/// line per correspondence: inliers green, outliers red (inliers drawn last, on top). `inlierMask`
/// may be empty (all outliers) or hold one entry per correspondence. Grey inputs become BGR.
cv::Mat drawMatchPicture(const cv::Mat& current, const cv::Mat& reference,
                         const std::vector<cv::Point2f>& currentPoints,
                         const std::vector<cv::Point2f>& referencePoints,
                         const std::vector<unsigned char>& inlierMask);

}  // namespace retrace::vision
