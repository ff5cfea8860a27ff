#pragma once

#include <QString>
#include <opencv2/core/types.hpp>
#include <optional>
#include <vector>

namespace retrace::baselines {

/// One QVN segment, from milestone i to milestone i + 1: the KLT corners found in milestone i's
/// image and tracked through the teaching frames into milestone i + 1's image.
struct QvnSegment {
  std::vector<cv::Point2f> start_px;  ///< in milestone i's image
  std::vector<cv::Point2f> end_px;    ///< the same features in milestone i + 1's image
  double curvature_per_m = 0.0;       ///< taught heading change per metre (rad/m, > 0 right)
  double duration_s = 0.0;            ///< taught time between the two milestones
};

/// Everything QVN teaching adds to a route: one segment per pair of consecutive milestones (the
/// route's waypoints are the milestone images). Stored in the route's `teaching` object under
/// `qvn_segments` as compact JSON text (docs/route-format.md).
struct QvnMilestones {
  std::vector<QvnSegment> segments;

  QString toJsonText() const;
  /// Nothing with *error naming the problem.
  static std::optional<QvnMilestones> fromJsonText(const QString& text, QString* error);
};

}  // namespace retrace::baselines
