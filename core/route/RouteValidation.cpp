#include "core/route/RouteValidation.h"

#include <QCoreApplication>
#include <QJsonValue>
#include <cmath>
#include <utility>

#include "core/JsonFieldReader.h"

namespace retrace::route {

namespace {

QString joinField(const QString& path, const char* key) {
  return path + QLatin1Char('.') + QLatin1String(key);
}

QString waypointField(qsizetype index, const char* key) {
  return QStringLiteral("waypoints[%1].").arg(index) + QLatin1String(key);
}

std::optional<RouteError> checkPose(const Pose2D& pose, const QString& file, const QString& path) {
  const std::pair<const char*, double> parts[] = {
      {"x_m", pose.x_m}, {"z_m", pose.z_m}, {"heading_deg", pose.heading_deg}};
  for (const auto& [key, v] : parts) {
    if (!std::isfinite(v)) {
      return RouteError{file, joinField(path, key),
                        QCoreApplication::translate("RouteJson", "must be a finite number")};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<RouteError> checkWaypointImage(const cv::Mat& image, const CameraModel& camera,
                                             const QString& file, const QString& field) {
  if (image.empty()) {
    return RouteError{file, field, QCoreApplication::translate("RouteJson", "the image is empty")};
  }
  if (image.type() != CV_8UC1 && image.type() != CV_8UC3) {
    return RouteError{file, field,
                      QCoreApplication::translate("RouteJson",
                                                  "expected an 8-bit grey or BGR image, got %1 "
                                                  "channel(s) of %2 bits")
                          .arg(image.channels())
                          .arg(image.elemSize1() * 8)};
  }
  if (image.cols != camera.width || image.rows != camera.height) {
    return RouteError{
        file, field,
        QCoreApplication::translate("RouteJson", "the image is %1x%2 but the camera is %3x%4")
            .arg(image.cols)
            .arg(image.rows)
            .arg(camera.width)
            .arg(camera.height)};
  }
  return std::nullopt;
}

std::optional<RouteError> validateRoute(const Route& route, const QString& file,
                                        ImageCheck images) {
  auto problem = [&](const QString& field, const QString& text) {
    return std::optional<RouteError>(RouteError{file, field, text});
  };
  if (route.name.trimmed().isEmpty()) {
    return problem(QStringLiteral("name"),
                   QCoreApplication::translate("RouteJson", "the route has no name"));
  }
  if (!route.created.isValid()) {
    return problem(QStringLiteral("created"),
                   QCoreApplication::translate("RouteJson", "not a valid date and time"));
  }
  const CameraModel& c = route.camera;
  if (c.width <= 0 || c.height <= 0) {
    return problem(QStringLiteral("camera"),
                   QCoreApplication::translate("RouteJson", "the resolution %1x%2 is not positive")
                       .arg(c.width)
                       .arg(c.height));
  }
  const std::pair<const char*, double> intrinsics[] = {{"fx_px", c.fx_px}, {"fy_px", c.fy_px}};
  for (const auto& [key, v] : intrinsics) {
    if (!(std::isfinite(v) && v > 0.0)) {
      return problem(QStringLiteral("camera.") + QLatin1String(key),
                     QCoreApplication::translate("RouteJson", "must be positive, got %1").arg(v));
    }
  }
  const std::pair<const char*, double> others[] = {
      {"cx_px", c.cx_px}, {"cy_px", c.cy_px}, {"k1", c.k1}, {"k2", c.k2},
      {"p1", c.p1},       {"p2", c.p2},       {"k3", c.k3}};
  for (const auto& [key, v] : others) {
    if (!std::isfinite(v)) {
      return problem(QStringLiteral("camera.") + QLatin1String(key),
                     QCoreApplication::translate("RouteJson", "must be a finite number"));
    }
  }
  const std::pair<const char*, double> mount[] = {{"mount.pitch_deg", c.mount.pitch_deg},
                                                  {"mount.roll_deg", c.mount.roll_deg}};
  for (const auto& [key, v] : mount) {
    if (!(std::isfinite(v) && std::abs(v) <= kMaxMountAngle_deg)) {
      return problem(QStringLiteral("camera.") + QLatin1String(key),
                     QCoreApplication::translate("RouteJson", "must be within ±%1°, got %2")
                         .arg(kMaxMountAngle_deg)
                         .arg(v));
    }
  }
  for (auto it = route.teaching.begin(); it != route.teaching.end(); ++it) {
    const QJsonValue v = it.value();
    if (!v.isDouble() && !v.isString() && !v.isBool()) {
      return problem(
          QStringLiteral("teaching.") + it.key(),
          QCoreApplication::translate("RouteJson", "expected a number, string or boolean, got %1")
              .arg(describeJsonValue(v)));
    }
  }
  if (route.waypoints.empty()) {
    return problem(QStringLiteral("waypoints"),
                   QCoreApplication::translate("RouteJson", "the route has no waypoints"));
  }
  const qsizetype last = qsizetype(route.waypoints.size()) - 1;
  for (qsizetype i = 0; i <= last; ++i) {
    const Waypoint& w = route.waypoints[size_t(i)];
    if (w.kind == WaypointKind::Final && i != last) {
      return problem(waypointField(i, "kind"),
                     QCoreApplication::translate(
                         "RouteJson", "only the last waypoint (waypoint %1) may be \"final\"")
                         .arg(last + 1));
    }
    if (!std::isfinite(w.t_s) || w.t_s < 0.0) {
      return problem(
          waypointField(i, "t_s"),
          QCoreApplication::translate("RouteJson", "expected a time of 0 s or later, got %1")
              .arg(w.t_s));
    }
    if (i > 0 && w.t_s < route.waypoints[size_t(i - 1)].t_s) {
      return problem(waypointField(i, "t_s"),
                     QCoreApplication::translate("RouteJson",
                                                 "%1 s is earlier than the %2 s of waypoint %3; "
                                                 "timestamps must not decrease")
                         .arg(w.t_s)
                         .arg(route.waypoints[size_t(i - 1)].t_s)
                         .arg(i));  // the previous waypoint, numbered from 1 as in the window
    }
    if (auto error = checkPose(w.odometry, file, waypointField(i, "odometry"))) return error;
    if (w.groundTruth) {
      if (auto error = checkPose(*w.groundTruth, file, waypointField(i, "ground_truth")))
        return error;
    }
    if (images == ImageCheck::Check) {
      if (auto error = checkWaypointImage(w.image, c, file, waypointField(i, "image")))
        return error;
    }
  }
  return std::nullopt;
}

}  // namespace retrace::route
