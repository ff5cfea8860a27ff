#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QStringList>
#include <optional>

#include "core/route/Route.h"
#include "core/route/RouteError.h"

namespace retrace::route {

/// The format name and the one version of route.json this build reads and writes.
inline constexpr const char* kRouteFormatName = "retrace-route";
inline constexpr int kRouteFormatVersion = 1;

/// The image file of waypoint `index` inside a route folder: "images/0003.png".
QString waypointImageFileName(int index);

/// The content of route.json for `route`, its images named by waypointImageFileName().
QJsonObject routeToJson(const Route& route);

/// Parses route.json (its bytes) into `route`, without the images, whose relative paths go to
/// `imagePaths` (one per waypoint). Checks the syntax, every key and type, the format name and
/// version and the waypoint order, then everything validateRoute() checks but the images.
/// `file` names route.json in the error.
std::optional<RouteError> parseRouteJson(const QByteArray& bytes, const QString& file, Route* route,
                                         QStringList* imagePaths);

/// What validateRoute() checks.
enum class ImageCheck { Skip, Check };

/// Checks a route in memory against every rule a saved route must satisfy: at least one waypoint,
/// a "final" waypoint only at the end, timestamps that are finite, non-negative and never
/// decrease, finite poses, a sane camera, a name, a valid creation time, teaching parameters that
/// are numbers, strings or booleans, and (with ImageCheck::Check) 8-bit grey or BGR images of the
/// camera's size. `file` names the route in the error.
std::optional<RouteError> validateRoute(const Route& route, const QString& file,
                                        ImageCheck images = ImageCheck::Check);

/// Checks one waypoint image: not empty, 8-bit grey or BGR, of the camera's size. `file` and
/// `field` name it in the error.
std::optional<RouteError> checkWaypointImage(const cv::Mat& image, const CameraModel& camera,
                                             const QString& file, const QString& field);

}  // namespace retrace::route
