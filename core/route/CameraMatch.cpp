#include "core/route/CameraMatch.h"

#include <QCoreApplication>
#include <cmath>

#include "core/route/Route.h"

namespace retrace::route {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CameraMatch)
};

bool close(double a, double b, double relative) {
  return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

QString describe(const CameraModel& c) {
  return QStringLiteral("%1×%2, fx %3, fy %4, cx %5, cy %6")
      .arg(c.width)
      .arg(c.height)
      .arg(c.fx_px, 0, 'f', 1)
      .arg(c.fy_px, 0, 'f', 1)
      .arg(c.cx_px, 0, 'f', 1)
      .arg(c.cy_px, 0, 'f', 1);
}
}  // namespace

bool checkCameraMatchesRoute(const CameraModel& camera, const Route& route, bool allowRescale,
                             QString* error) {
  const CameraModel& taught = route.camera;
  auto fail = [&](const QString& message) {
    if (error) *error = message;
    return false;
  };
  if (camera.width <= 0 || camera.height <= 0) {
    return fail(Tr::tr("the camera reports no image size"));
  }
  const double aspect = double(camera.width) / camera.height;
  const double taughtAspect = double(taught.width) / taught.height;
  if (!close(aspect, taughtAspect, 0.01)) {
    return fail(
        Tr::tr("the camera's images are %1×%2, the route '%3' was taught at %4×%5: the aspect "
               "ratios differ, so the images cannot be rescaled")
            .arg(camera.width)
            .arg(camera.height)
            .arg(route.name)
            .arg(taught.width)
            .arg(taught.height));
  }
  if (camera.width != taught.width || camera.height != taught.height) {
    if (allowRescale) return true;
    return fail(Tr::tr("the camera's images are %1×%2, the route '%3' was taught at %4×%5; use a "
                       "camera at the route's resolution or allow rescaling")
                    .arg(camera.width)
                    .arg(camera.height)
                    .arg(route.name)
                    .arg(taught.width)
                    .arg(taught.height));
  }
  const bool same =
      close(camera.fx_px, taught.fx_px, 0.01) && close(camera.fy_px, taught.fy_px, 0.01) &&
      std::abs(camera.cx_px - taught.cx_px) <= 0.01 * camera.width &&
      std::abs(camera.cy_px - taught.cy_px) <= 0.01 * camera.height &&
      std::abs(camera.k1 - taught.k1) <= 0.01 && std::abs(camera.k2 - taught.k2) <= 0.01;
  if (same || allowRescale) return true;
  return fail(Tr::tr("the camera's calibration (%1) differs from the route '%2' (%3); use the "
                     "camera the route was taught with or allow rescaling")
                  .arg(describe(camera), route.name, describe(taught)));
}

}  // namespace retrace::route
