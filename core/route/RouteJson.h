#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QStringList>
#include <optional>

#include "core/route/Route.h"
#include "core/route/RouteError.h"
#include "core/route/RouteValidation.h"  // parseRouteJson() checks these rules too

namespace retrace::route {

/// The format name and the one version of route.json this build reads and writes.
inline constexpr const char* kRouteFormatName = "retrace-route";
inline constexpr int kRouteFormatVersion = 1;

/// The image file of waypoint `index` inside a route folder: "images/0003.png".
QString waypointImageFileName(int index);

/// The camera as route.json (and a dataset's info) holds it; p1, p2, k3 and the mount only when
/// they are not zero and assumed, so the files of a plain camera read as before.
QJsonObject cameraToJson(const CameraModel& camera);

/// The content of route.json for `route`, its images named by waypointImageFileName().
QJsonObject routeToJson(const Route& route);

/// Parses route.json (its bytes) into `route`, without the images, whose relative paths go to
/// `imagePaths` (one per waypoint). Checks the syntax, every key and type, the format name and
/// version and the waypoint order, then everything validateRoute() checks but the images.
/// `file` names route.json in the error.
std::optional<RouteError> parseRouteJson(const QByteArray& bytes, const QString& file, Route* route,
                                         QStringList* imagePaths);

}  // namespace retrace::route
