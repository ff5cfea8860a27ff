#include "core/dataset/DatasetJson.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonDocument>

#include "core/AtomicFile.h"
#include "core/InputFile.h"
#include "core/StrictJson.h"
#include "core/route/RouteJson.h"

namespace retrace::dataset {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(DatasetJson)
};
constexpr const char* kFormat = "retrace-dataset";
constexpr int kVersion = 1;
}  // namespace

QJsonObject completionJson(bool complete, std::uint64_t frames, std::uint64_t dropped,
                           const QString& failure) {
  QJsonObject o{
      {"complete", complete}, {"frames", qint64(frames)}, {"frames_dropped", qint64(dropped)}};
  if (!failure.isEmpty()) o["failure"] = failure;
  return o;
}

bool writeDatasetInfo(const QString& path, const DatasetInfo& info, const QJsonObject& recording,
                      QString* error) {
  const QJsonObject camera = route::cameraToJson(info.camera);
  QJsonObject root{{"format", kFormat},     {"version", kVersion},
                   {"source", info.source}, {"camera_uri", info.camera_uri},
                   {"camera", camera},      {"world", info.world},
                   {"route", info.route},   {"notes", info.notes},
                   {"recording", recording}};
  return writeFileAtomically(path, QJsonDocument(root).toJson(), error);
}

bool readDatasetInfo(const QString& path, DatasetInfo* info, QString* error) {
  auto fail = [&](const QString& message) {
    if (error) *error = Tr::tr("%1: %2").arg(path, message);
    return false;
  };
  QString problem;
  const auto bytes = readInputFile(path, input_limits::kSmallJsonBytes, &problem);
  if (!bytes) return fail(problem);
  StrictJsonError jsonError;
  const std::optional<QJsonObject> parsed = parseStrictJsonObject(*bytes, &jsonError);
  if (!parsed) {
    if (jsonError.kind != StrictJsonError::Kind::Syntax) return fail(jsonError.located());
    return fail(Tr::tr("not JSON: %1 at byte %2").arg(jsonError.problem).arg(jsonError.offset));
  }
  const QJsonObject& root = *parsed;
  if (root["format"].toString() != QLatin1String(kFormat)) {
    return fail(Tr::tr("'format' must be \"%1\"").arg(kFormat));
  }
  if (root["version"].toInt(-1) != kVersion) {
    return fail(Tr::tr("'version' %1 is not supported (expected %2)")
                    .arg(root["version"].toVariant().toString())
                    .arg(kVersion));
  }
  const QJsonObject camera = root["camera"].toObject();
  for (const char* key : {"width", "height", "fx_px", "fy_px", "cx_px", "cy_px"}) {
    if (!camera[key].isDouble())
      return fail(Tr::tr("'camera.%1' is missing or not a number").arg(key));
  }
  CameraModel& c = info->camera;
  c.width = camera["width"].toInt();
  c.height = camera["height"].toInt();
  if (c.width <= 0 || c.height <= 0) return fail(Tr::tr("'camera' must have a positive size"));
  c.fx_px = camera["fx_px"].toDouble();
  c.fy_px = camera["fy_px"].toDouble();
  c.cx_px = camera["cx_px"].toDouble();
  c.cy_px = camera["cy_px"].toDouble();
  c.k1 = camera["k1"].toDouble();
  c.k2 = camera["k2"].toDouble();
  c.p1 = camera["p1"].toDouble();
  c.p2 = camera["p2"].toDouble();
  c.k3 = camera["k3"].toDouble();
  if (camera.contains("mount")) {  // as route.json writes it (route::cameraToJson)
    const QJsonObject mount = camera["mount"].toObject();
    if (!mount["pitch_deg"].isDouble() || !mount["roll_deg"].isDouble()) {
      return fail(Tr::tr("'camera.mount' needs the numbers pitch_deg and roll_deg"));
    }
    c.mount.pitch_deg = mount["pitch_deg"].toDouble();
    c.mount.roll_deg = mount["roll_deg"].toDouble();
    c.mount.uncertainty_deg = mount["uncertainty_deg"].toDouble();
    const QString source = mount["source"].toString(QStringLiteral("assumed"));
    if (!parseMountSource(source.toUtf8().constData(), &c.mount.source)) {
      return fail(Tr::tr("'camera.mount.source' '%1' is unknown (use assumed, calibration, "
                         "estimated or world)")
                      .arg(source));
    }
  }
  info->source = root["source"].toString();
  info->camera_uri = root["camera_uri"].toString();
  info->world = root["world"].toString();
  info->route = root["route"].toString();
  info->notes = root["notes"].toString();
  return true;
}

}  // namespace retrace::dataset
