#pragma once

#include <QString>

#include "core/CameraModel.h"

namespace retrace::route {

struct Route;

/// Whether a replay may use `camera` for `route`: its resolution and intrinsics (fx, fy, cx, cy
/// within 1 %, k1 and k2 within 0.01) must be the route's. With `allowRescale` (the user asked
/// for it) a camera of another resolution or calibration is accepted, as long as its aspect ratio
/// is the route's: images are then rescaled to the route's size. False with one translated line
/// in *error naming each field that differs, both values with enough digits to tell them apart;
/// it suggests `rescaleOption` (e.g. "--allow-rescale") when given, and no option otherwise.
bool checkCameraMatchesRoute(const CameraModel& camera, const Route& route, bool allowRescale,
                             QString* error, const QString& rescaleOption = QString());

}  // namespace retrace::route
