#include "core/vision/FeatureMatcher.h"

#include <QLoggingCategory>
#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>

#include "core/Logging.h"

namespace retrace::vision {

namespace {

int normFor(FeatureType type) { return type == FeatureType::Sift ? cv::NORM_L2 : cv::NORM_HAMMING; }

struct RowBest {
  float best = std::numeric_limits<float>::infinity();
  float second = std::numeric_limits<float>::infinity();
  int index = -1;
};

}  // namespace

std::vector<cv::DMatch> FeatureMatcher::match(const FeatureSet& current,
                                              const FeatureSet& reference) {
  std::vector<cv::DMatch> matches;
  if (current.empty() || reference.empty()) {
    distances_.release();  // nothing for rematch() to reuse
    return matches;
  }
  if (current.type != reference.type ||
      current.descriptors.type() != reference.descriptors.type() ||
      current.descriptors.cols != reference.descriptors.cols) {
    qCWarning(lcVision) << "cannot match" << featureTypeName(current.type) << "features against"
                        << featureTypeName(reference.type) << "features";
    distances_.release();
    return matches;
  }
  const int norm = normFor(current.type);
  // Hamming distances come as integers; OpenCV computes them no other way.
  cv::batchDistance(current.descriptors, reference.descriptors, distances_,
                    norm == cv::NORM_HAMMING ? CV_32S : CV_32F, cv::noArray(), norm, 0);
  if (distances_.type() != CV_32F) distances_.convertTo(distances_, CV_32F);
  return select(nullptr);
}

std::vector<cv::DMatch> FeatureMatcher::rematch(const cv::Mat& allowed) {
  if (distances_.empty() || allowed.type() != CV_8U || allowed.size() != distances_.size()) {
    qCWarning(lcVision) << "the admitted pairs are" << allowed.rows << "x" << allowed.cols
                        << "but the last match was" << distances_.rows << "x" << distances_.cols;
    return {};
  }
  return select(&allowed);
}

std::vector<cv::DMatch> FeatureMatcher::select(const cv::Mat* allowed) {
  std::vector<cv::DMatch> matches;
  const int n = distances_.rows;
  const int m = distances_.cols;
  std::vector<RowBest> rows(n);
  columnBest_.assign(m, std::numeric_limits<float>::infinity());
  columnBestIndex_.assign(m, -1);
  for (int i = 0; i < n; ++i) {
    const float* d = distances_.ptr<float>(i);
    const unsigned char* admitted = allowed ? allowed->ptr<unsigned char>(i) : nullptr;
    RowBest& row = rows[i];
    for (int j = 0; j < m; ++j) {
      if (admitted && !admitted[j]) continue;
      const float dij = d[j];
      if (dij < row.best) {
        row.second = row.best;
        row.best = dij;
        row.index = j;
      } else if (dij < row.second) {
        row.second = dij;
      }
      if (dij < columnBest_[j]) {
        columnBest_[j] = dij;
        columnBestIndex_[j] = i;
      }
    }
  }

  const float ratio = float(params_.ratio);
  for (int i = 0; i < n; ++i) {
    const RowBest& row = rows[i];
    if (row.index < 0) continue;
    // With a single candidate there is no second neighbour to compare with.
    if (row.second < std::numeric_limits<float>::infinity() && !(row.best < ratio * row.second)) {
      continue;
    }
    if (params_.mutualCheck && columnBestIndex_[row.index] != i) continue;
    matches.emplace_back(i, row.index, row.best);
  }
  return matches;
}

void matchedPoints(const FeatureSet& current, const FeatureSet& reference,
                   const std::vector<cv::DMatch>& matches, std::vector<cv::Point2f>& currentPoints,
                   std::vector<cv::Point2f>& referencePoints) {
  currentPoints.clear();
  referencePoints.clear();
  currentPoints.reserve(matches.size());
  referencePoints.reserve(matches.size());
  for (const cv::DMatch& match : matches) {
    currentPoints.push_back(current.keypoints[match.queryIdx].pt);
    referencePoints.push_back(reference.keypoints[match.trainIdx].pt);
  }
}

}  // namespace retrace::vision
