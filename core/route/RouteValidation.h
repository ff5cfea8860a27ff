#pragma once

#include <QString>
#include <optional>

#include "core/route/Route.h"
#include "core/route/RouteError.h"

namespace retrace::route {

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
