#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "core/CameraModel.h"
#include "core/Pose.h"
#include "core/vision/Features.h"

namespace retrace::route {

/// What the robot does at a waypoint during replay (the paper's Fig. 5): pass through an
/// intermediate one, stop (and usually turn) at a stop one, and align its heading at the final one.
enum class WaypointKind { Intermediate, Stop, Final };

/// "intermediate", "stop", "final".
QString waypointKindName(WaypointKind kind);
/// Parses the names above (exactly, lower case); nothing for anything else.
std::optional<WaypointKind> parseWaypointKind(const QString& name);

/// Where a waypoint's image lies on disk, as last read or written. A later save uses it to link
/// the unchanged file instead of encoding the image again, after checking that both the pixels and
/// the file still have these hashes. It is bookkeeping, not content: equality ignores it.
struct ImageFileOrigin {
  QString path;          ///< absolute path of the PNG file
  QByteArray fileSha1;   ///< SHA-1 of the file's bytes
  QByteArray pixelSha1;  ///< imageContentHash() of the decoded image
};

/// One reference image of a taught route and what was known when it was captured.
struct Waypoint {
  WaypointKind kind = WaypointKind::Intermediate;
  cv::Mat image;    ///< 8-bit grey (CV_8UC1) or BGR (CV_8UC3), at the route camera's resolution
  Pose2D odometry;  ///< the robot's odometry at capture
  std::optional<Pose2D> groundTruth;  ///< the true pose, known in the simulator only
  double t_s = 0.0;                   ///< seconds since teaching started
  QString notes;
  std::optional<ImageFileOrigin> imageOrigin;

  /// Compares every field of content; images pixel by pixel (size, type and every byte).
  friend bool operator==(const Waypoint& a, const Waypoint& b);
};

/// A taught route: everything `route.json` holds, with the images in memory.
struct Route {
  QString name;
  QDateTime created = QDateTime::currentDateTimeUtc();
  QString notes;
  CameraModel camera;
  vision::FeatureType features = vision::FeatureType::Sift;
  /// The parameters used when teaching (e.g. speed_mps, turn_dps, method): numbers, strings or
  /// booleans under keys of the teacher's choosing.
  QJsonObject teaching;
  /// The simulated world the route was taught in (e.g. "builtin:hall-rectangle"); empty for a
  /// real robot.
  QString world;
  std::vector<Waypoint> waypoints;

  /// Number of waypoints of one kind.
  int count(WaypointKind kind) const;
  /// Length of the polyline through the waypoints' odometry positions, in metres.
  double taughtLength_m() const;

  friend bool operator==(const Route& a, const Route& b);
};

/// Where the teaching run started (the route's teaching.start_x_m, start_z_m and
/// start_heading_deg, which the simulator's scripted operator records); nothing without them.
std::optional<Pose2D> teachingStart(const Route& route);

/// True when both images have the same size, type and bytes (two empty images are the same).
bool sameImage(const cv::Mat& a, const cv::Mat& b);

/// SHA-1 over an image's size, type and pixel bytes (row by row, without padding). Names the
/// image's content independent of how it was encoded; the feature cache and saving use it.
QByteArray imageContentHash(const cv::Mat& image);

}  // namespace retrace::route
