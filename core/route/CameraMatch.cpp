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

/// "k1 -0.2 (route: 0)": the two values with as many digits as it takes to tell them apart.
QString difference(const char* field, double camera, double taught) {
  int digits = 6;
  while (digits < 17 &&
         QString::number(camera, 'g', digits) == QString::number(taught, 'g', digits))
    ++digits;
  return Tr::tr("%1 %2 (route: %3)")
      .arg(QLatin1String(field), QString::number(camera, 'g', digits),
           QString::number(taught, 'g', digits));
}

/// The calibration fields of `camera` that are not the route's, within the tolerances above.
QStringList calibrationDifferences(const CameraModel& camera, const CameraModel& taught) {
  QStringList differences;
  if (!close(camera.fx_px, taught.fx_px, 0.01))
    differences << difference("fx", camera.fx_px, taught.fx_px);
  if (!close(camera.fy_px, taught.fy_px, 0.01))
    differences << difference("fy", camera.fy_px, taught.fy_px);
  if (std::abs(camera.cx_px - taught.cx_px) > 0.01 * camera.width)
    differences << difference("cx", camera.cx_px, taught.cx_px);
  if (std::abs(camera.cy_px - taught.cy_px) > 0.01 * camera.height)
    differences << difference("cy", camera.cy_px, taught.cy_px);
  if (std::abs(camera.k1 - taught.k1) > 0.01) differences << difference("k1", camera.k1, taught.k1);
  if (std::abs(camera.k2 - taught.k2) > 0.01) differences << difference("k2", camera.k2, taught.k2);
  return differences;
}
}  // namespace

bool checkCameraMatchesRoute(const CameraModel& camera, const Route& route, bool allowRescale,
                             QString* error, const QString& rescaleOption) {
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
    const QString advice = rescaleOption.isEmpty()
                               ? Tr::tr("use a camera at the route's resolution")
                               : Tr::tr(
                                     "use a camera at the route's resolution or allow rescaling "
                                     "with %1")
                                     .arg(rescaleOption);
    return fail(Tr::tr("the camera's images are %1×%2, the route '%3' was taught at %4×%5; %6")
                    .arg(camera.width)
                    .arg(camera.height)
                    .arg(route.name)
                    .arg(taught.width)
                    .arg(taught.height)
                    .arg(advice));
  }
  const QStringList differences = calibrationDifferences(camera, taught);
  if (differences.isEmpty() || allowRescale) return true;
  const QString advice = rescaleOption.isEmpty()
                             ? Tr::tr("use the camera the route was taught with")
                             : Tr::tr(
                                   "use the camera the route was taught with, or allow "
                                   "rescaling with %1")
                                   .arg(rescaleOption);
  return fail(Tr::tr("the camera's calibration differs from the route '%1': %2; %3")
                  .arg(route.name, differences.join(QStringLiteral(", ")), advice));
}

}  // namespace retrace::route
