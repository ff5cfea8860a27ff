#pragma once

#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

#include "core/Pose.h"

namespace retrace::homing {

/// How one waypoint was reached in a replay. Errors are ground truth expressed in the frame of
/// the waypoint's taught pose, actual minus taught: lateral along its x axis (> 0 right of it),
/// forward along its heading (> 0 past it), heading in degrees (> 0 turned right of it).
struct WaypointResult {
  int index = 0;
  QString kind;  ///< "intermediate", "stop" or "final"
  bool reached = false;
  double arrival_time_s = 0.0;
  std::optional<double> lateral_error_m;
  std::optional<double> forward_error_m;
  std::optional<double> heading_error_deg;
};

/// The outcome of one replay, as written to report.json.
struct ReplayReport {
  QString method = QStringLiteral("mvh");
  QString world;
  QString route;
  bool success = false;
  QString failure;  ///< empty on success; e.g. "lost at waypoint 7: ..." or "collision with wall 3"
  double duration_s = 0.0;
  double distance_m = 0.0;
  int collisions = 0;
  std::vector<WaypointResult> waypoints;

  /// Largest |lateral| or |forward| error over the reached waypoints, metres; nothing if none.
  std::optional<double> maxPositionError_m() const;
  QJsonObject toJson() const;
  static std::optional<ReplayReport> fromJson(const QJsonObject& json, QString* error);
};

/// Fills the error fields of `result` from the ground-truth pose at arrival and the taught pose.
void measureWaypointError(WaypointResult& result, const Pose2D& actual, const Pose2D& taught);

}  // namespace retrace::homing
