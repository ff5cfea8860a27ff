#include "hardware/camera/CameraFactory.h"

#include <QCoreApplication>
#include <QUrlQuery>

#include "core/vision/CameraFile.h"
#include "hardware/camera/DeviceCamera.h"
#include "hardware/camera/ImageSequenceCamera.h"
#include "hardware/camera/VideoFileCamera.h"
#include "hardware/sim/SimCamera.h"

namespace retrace::hw {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(CameraFactory)
};

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

/// A positive number option, or 0 when absent; false on a bad value.
bool numberOption(const QUrlQuery& query, const QString& key, const QString& uri, double* value,
                  QString* error) {
  *value = 0.0;
  if (!query.hasQueryItem(key)) return true;
  bool ok = false;
  *value = query.queryItemValue(key).toDouble(&ok);
  if (!ok || !(*value > 0.0) || *value > 100000.0) {
    return fail(error, Tr::tr("%1: '%2' must be a positive number").arg(uri, key));
  }
  return true;
}
}  // namespace

QStringList knownCameraSchemes() { return {"device", "file", "images", "sim"}; }

std::unique_ptr<Camera> makeCamera(const QString& uri, const CameraContext& context,
                                   QString* error) {
  const int colon = uri.indexOf(QLatin1Char(':'));
  if (colon <= 0) {
    fail(error, Tr::tr("%1: not a camera URI (expected %2:...)")
                    .arg(uri, knownCameraSchemes().join(QStringLiteral(":, "))));
    return nullptr;
  }
  const QString scheme = uri.left(colon);
  QString rest = uri.mid(colon + 1);
  QUrlQuery query;
  const int question = rest.indexOf(QLatin1Char('?'));
  if (question >= 0) {
    query.setQuery(rest.mid(question + 1));
    rest = rest.left(question);
  }
  const QStringList known{"width", "height", "fps", "calibration"};
  for (const auto& item : query.queryItems()) {
    if (!known.contains(item.first)) {
      fail(error, Tr::tr("%1: unknown option '%2'").arg(uri, item.first));
      return nullptr;
    }
  }

  if (scheme == QLatin1String("sim")) {
    if (!context.clock || !context.world || !context.groundTruthPose) {
      fail(error, Tr::tr("%1: the simulated camera needs a simulation").arg(uri));
      return nullptr;
    }
    return std::make_unique<sim::SimCamera>(*context.world, *context.clock,
                                            context.groundTruthPose);
  }

  std::unique_ptr<StreamCamera> camera;
  double width = 0, height = 0, fps = 0;
  if (!numberOption(query, "width", uri, &width, error) ||
      !numberOption(query, "height", uri, &height, error) ||
      !numberOption(query, "fps", uri, &fps, error)) {
    return nullptr;
  }
  if (rest.isEmpty()) {
    fail(error, Tr::tr("%1: names no %2")
                    .arg(uri, scheme == QLatin1String("device") ? Tr::tr("device")
                                                                : Tr::tr("file or folder")));
    return nullptr;
  }
  if (scheme == QLatin1String("device")) {
    if (!context.clock) {
      fail(error, Tr::tr("%1: a device camera needs a clock").arg(uri));
      return nullptr;
    }
    camera = std::make_unique<DeviceCamera>(rest, CameraFormat{int(width), int(height), fps},
                                            *context.clock);
  } else if (scheme == QLatin1String("file")) {
    camera = std::make_unique<VideoFileCamera>(rest);
  } else if (scheme == QLatin1String("images")) {
    camera = std::make_unique<ImageSequenceCamera>(rest, fps > 0 ? fps : 10.0);
  } else {
    fail(error, Tr::tr("%1: unknown camera scheme '%2' (known: %3)")
                    .arg(uri, scheme, knownCameraSchemes().join(QStringLiteral(", "))));
    return nullptr;
  }
  if (query.hasQueryItem("calibration")) {
    const auto calibration = vision::readCameraFile(query.queryItemValue("calibration"), error);
    if (!calibration) return nullptr;
    camera->setCalibration(calibration->camera);
  }
  return camera;
}

QString cameraUriWithCalibration(const QString& uri, const QString& calibrationPath) {
  QString base = uri;
  QUrlQuery query;
  const int question = uri.indexOf(QLatin1Char('?'));
  if (question >= 0) {
    query.setQuery(uri.mid(question + 1));
    base = uri.left(question);
  }
  query.removeAllQueryItems(QStringLiteral("calibration"));
  query.addQueryItem(QStringLiteral("calibration"), calibrationPath);
  return base + QLatin1Char('?') + query.toString(QUrl::FullyDecoded);
}

}  // namespace retrace::hw
