#include "core/route/RouteJson.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "core/Elide.h"
#include "core/StrictJson.h"

namespace retrace::route {

namespace {

QString joinField(const QString& path, const QString& key) {
  return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

QString waypointField(qsizetype index, const char* key = nullptr) {
  QString field = QStringLiteral("waypoints[%1]").arg(index);
  if (key) field += QLatin1Char('.') + QLatin1String(key);
  return field;
}

/// "a string (\"foo\")", "a number (3)", "an object", ... for "expected X, got Y" messages.
QString describe(const QJsonValue& value) {
  switch (value.type()) {
    case QJsonValue::Null:
      return QCoreApplication::translate("RouteJson", "null");
    case QJsonValue::Bool:
      return QCoreApplication::translate("RouteJson", "a boolean (%1)")
          .arg(value.toBool() ? QStringLiteral("true") : QStringLiteral("false"));
    case QJsonValue::Double:
      return QCoreApplication::translate("RouteJson", "a number (%1)").arg(value.toDouble());
    case QJsonValue::String:
      return QCoreApplication::translate("RouteJson", "a string (\"%1\")")
          .arg(elide(value.toString()));
    case QJsonValue::Array:
      return QCoreApplication::translate("RouteJson", "an array");
    case QJsonValue::Object:
      return QCoreApplication::translate("RouteJson", "an object");
    case QJsonValue::Undefined:
      break;
  }
  return QCoreApplication::translate("RouteJson", "nothing");
}

QJsonObject poseToJson(const Pose2D& pose) {
  return QJsonObject{{QStringLiteral("x_m"), pose.x_m},
                     {QStringLiteral("z_m"), pose.z_m},
                     {QStringLiteral("heading_deg"), pose.heading_deg}};
}

bool isSafeRelativePath(const QString& path) {
  if (path.isEmpty() || path.startsWith(QLatin1Char('/')) || path.startsWith(QLatin1Char('\\')))
    return false;
  if (path.size() >= 2 && path[1] == QLatin1Char(':')) return false;  // C:...
  const QStringList parts = path.split(QRegularExpression(QStringLiteral("[/\\\\]")));
  for (const QString& part : parts) {
    if (part == QLatin1String("..")) return false;
  }
  return true;
}

/// Reads typed values out of JSON objects and keeps the first problem it meets.
class JsonReader {
 public:
  explicit JsonReader(QString file) : file_(std::move(file)) {}

  bool ok() const { return !error_.has_value(); }
  const std::optional<RouteError>& error() const { return error_; }

  void fail(const QString& field, const QString& problem) {
    if (!error_) error_ = RouteError{file_, field, problem};
  }

  /// Refuses keys outside `allowed` (route.json is strict so that typos do not pass silently).
  void onlyKeys(const QJsonObject& object, const QString& path,
                std::initializer_list<const char*> allowed) {
    for (auto it = object.begin(); it != object.end() && ok(); ++it) {
      bool known = false;
      QStringList names;
      for (const char* key : allowed) {
        names << QLatin1String(key);
        known = known || it.key() == QLatin1String(key);
      }
      if (!known) {
        fail(joinField(path, elide(it.key())),
             QCoreApplication::translate("RouteJson", "unknown key (allowed here: %1)")
                 .arg(names.join(QStringLiteral(", "))));
      }
    }
  }

  /// The value of a key, or nothing (with a "missing" error when `required`).
  std::optional<QJsonValue> value(const QJsonObject& object, const QString& path, const char* key,
                                  bool required) {
    const auto it = object.constFind(QLatin1String(key));
    if (it == object.constEnd()) {
      if (required) {
        fail(joinField(path, QLatin1String(key)),
             QCoreApplication::translate("RouteJson", "required key is missing"));
      }
      return std::nullopt;
    }
    return it.value();
  }

  std::optional<double> number(const QJsonObject& object, const QString& path, const char* key,
                               bool required = true) {
    const auto v = value(object, path, key, required);
    if (!v) return std::nullopt;
    if (!v->isDouble()) {
      fail(joinField(path, QLatin1String(key)),
           QCoreApplication::translate("RouteJson", "expected a number, got %1").arg(describe(*v)));
      return std::nullopt;
    }
    return v->toDouble();
  }

  std::optional<int> integer(const QJsonObject& object, const QString& path, const char* key,
                             bool required = true) {
    const auto v = value(object, path, key, required);
    if (!v) return std::nullopt;
    const double d = v->toDouble(std::numeric_limits<double>::quiet_NaN());
    if (!v->isDouble() || std::floor(d) != d || std::abs(d) > std::numeric_limits<int>::max()) {
      fail(joinField(path, QLatin1String(key)),
           QCoreApplication::translate("RouteJson", "expected an integer, got %1")
               .arg(describe(*v)));
      return std::nullopt;
    }
    return int(d);
  }

  std::optional<QString> string(const QJsonObject& object, const QString& path, const char* key,
                                bool required = true) {
    const auto v = value(object, path, key, required);
    if (!v) return std::nullopt;
    if (!v->isString()) {
      fail(joinField(path, QLatin1String(key)),
           QCoreApplication::translate("RouteJson", "expected a string, got %1").arg(describe(*v)));
      return std::nullopt;
    }
    return v->toString();
  }

  std::optional<QJsonObject> object(const QJsonObject& parent, const QString& path, const char* key,
                                    bool required = true) {
    const auto v = value(parent, path, key, required);
    if (!v) return std::nullopt;
    if (!v->isObject()) {
      fail(
          joinField(path, QLatin1String(key)),
          QCoreApplication::translate("RouteJson", "expected an object, got %1").arg(describe(*v)));
      return std::nullopt;
    }
    return v->toObject();
  }

  Pose2D pose(const QJsonObject& object, const QString& path) {
    onlyKeys(object, path, {"x_m", "z_m", "heading_deg"});
    Pose2D p;
    p.x_m = number(object, path, "x_m").value_or(0.0);
    p.z_m = number(object, path, "z_m").value_or(0.0);
    p.heading_deg = number(object, path, "heading_deg").value_or(0.0);
    return p;
  }

 private:
  QString file_;
  std::optional<RouteError> error_;
};

void readCamera(JsonReader& in, const QJsonObject& object, CameraModel* camera) {
  const QString path = QStringLiteral("camera");
  in.onlyKeys(object, path, {"width", "height", "fx_px", "fy_px", "cx_px", "cy_px", "k1", "k2"});
  camera->width = in.integer(object, path, "width").value_or(0);
  camera->height = in.integer(object, path, "height").value_or(0);
  camera->fx_px = in.number(object, path, "fx_px").value_or(0.0);
  camera->fy_px = in.number(object, path, "fy_px").value_or(0.0);
  camera->cx_px = in.number(object, path, "cx_px").value_or(0.0);
  camera->cy_px = in.number(object, path, "cy_px").value_or(0.0);
  camera->k1 = in.number(object, path, "k1", false).value_or(0.0);
  camera->k2 = in.number(object, path, "k2", false).value_or(0.0);
}

void readWaypoint(JsonReader& in, const QJsonValue& value, qsizetype i, Waypoint* waypoint,
                  QString* imagePath) {
  const QString path = waypointField(i);
  if (!value.isObject()) {
    in.fail(path, QCoreApplication::translate("RouteJson", "expected an object, got %1")
                      .arg(describe(value)));
    return;
  }
  const QJsonObject object = value.toObject();
  in.onlyKeys(object, path, {"index", "kind", "image", "odometry", "ground_truth", "t_s", "notes"});
  if (const auto index = in.integer(object, path, "index"); index && *index != i) {
    in.fail(waypointField(i, "index"),
            QCoreApplication::translate("RouteJson",
                                        "expected %1, got %2: waypoints must be listed in order "
                                        "with indices 0, 1, 2, ...")
                .arg(i)
                .arg(*index));
  }
  if (const auto kind = in.string(object, path, "kind")) {
    if (const auto parsed = parseWaypointKind(*kind)) {
      waypoint->kind = *parsed;
    } else {
      in.fail(waypointField(i, "kind"),
              QCoreApplication::translate(
                  "RouteJson", "expected \"intermediate\", \"stop\" or \"final\", got \"%1\"")
                  .arg(elide(*kind)));
    }
  }
  if (const auto image = in.string(object, path, "image")) {
    if (!isSafeRelativePath(*image)) {
      in.fail(waypointField(i, "image"),
              QCoreApplication::translate(
                  "RouteJson", "expected a relative path inside the route folder, got \"%1\"")
                  .arg(elide(*image)));
    }
    *imagePath = *image;
  }
  if (const auto odometry = in.object(object, path, "odometry")) {
    waypoint->odometry = in.pose(*odometry, waypointField(i, "odometry"));
  }
  if (const auto truth = in.object(object, path, "ground_truth", false)) {
    waypoint->groundTruth = in.pose(*truth, waypointField(i, "ground_truth"));
  }
  waypoint->t_s = in.number(object, path, "t_s").value_or(0.0);
  waypoint->notes = in.string(object, path, "notes", false).value_or(QString());
}

std::optional<RouteError> checkPose(const Pose2D& pose, const QString& file, const QString& path) {
  const std::pair<const char*, double> parts[] = {
      {"x_m", pose.x_m}, {"z_m", pose.z_m}, {"heading_deg", pose.heading_deg}};
  for (const auto& [key, v] : parts) {
    if (!std::isfinite(v)) {
      return RouteError{file, joinField(path, QLatin1String(key)),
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

QString waypointImageFileName(int index) {
  return QStringLiteral("images/%1.png").arg(index, 4, 10, QLatin1Char('0'));
}

QJsonObject routeToJson(const Route& route) {
  QJsonArray waypoints;
  for (size_t i = 0; i < route.waypoints.size(); ++i) {
    const Waypoint& w = route.waypoints[i];
    QJsonObject o{{QStringLiteral("index"), qint64(i)},
                  {QStringLiteral("kind"), waypointKindName(w.kind)},
                  {QStringLiteral("image"), waypointImageFileName(int(i))},
                  {QStringLiteral("odometry"), poseToJson(w.odometry)},
                  {QStringLiteral("t_s"), w.t_s}};
    if (w.groundTruth) o.insert(QStringLiteral("ground_truth"), poseToJson(*w.groundTruth));
    if (!w.notes.isEmpty()) o.insert(QStringLiteral("notes"), w.notes);
    waypoints.append(o);
  }
  const CameraModel& c = route.camera;
  QJsonObject root{{QStringLiteral("format"), QLatin1String(kRouteFormatName)},
                   {QStringLiteral("version"), kRouteFormatVersion},
                   {QStringLiteral("name"), route.name},
                   {QStringLiteral("created"), route.created.toUTC().toString(Qt::ISODateWithMs)},
                   {QStringLiteral("notes"), route.notes},
                   {QStringLiteral("camera"), QJsonObject{{QStringLiteral("width"), c.width},
                                                          {QStringLiteral("height"), c.height},
                                                          {QStringLiteral("fx_px"), c.fx_px},
                                                          {QStringLiteral("fy_px"), c.fy_px},
                                                          {QStringLiteral("cx_px"), c.cx_px},
                                                          {QStringLiteral("cy_px"), c.cy_px},
                                                          {QStringLiteral("k1"), c.k1},
                                                          {QStringLiteral("k2"), c.k2}}},
                   {QStringLiteral("features"), vision::featureTypeName(route.features)},
                   {QStringLiteral("teaching"), route.teaching},
                   {QStringLiteral("waypoints"), waypoints}};
  if (!route.world.isEmpty()) root.insert(QStringLiteral("world"), route.world);
  return root;
}

std::optional<RouteError> parseRouteJson(const QByteArray& bytes, const QString& file, Route* route,
                                         QStringList* imagePaths) {
  StrictJsonError jsonError;
  const std::optional<QJsonObject> parsed = parseStrictJsonObject(bytes, &jsonError);
  if (!parsed) {
    switch (jsonError.kind) {
      case StrictJsonError::Kind::Syntax:
        return RouteError{
            file, QString(),
            QCoreApplication::translate("RouteJson",
                                        "not valid JSON at line %1, column %2 (byte %3 of %4): %5")
                .arg(jsonError.line)
                .arg(jsonError.column)
                .arg(jsonError.offset)
                .arg(bytes.size())
                .arg(jsonError.problem)};
      case StrictJsonError::Kind::NotAnObject:
        return RouteError{file, QString(),
                          QCoreApplication::translate("RouteJson", "expected a JSON object")};
      case StrictJsonError::Kind::Refused:
        return RouteError{file, jsonError.path, jsonError.problem};
    }
  }
  const QJsonObject& root = *parsed;
  JsonReader in(file);
  const QString top;
  // Format and version first: a newer file may well have keys this build does not know.
  if (const auto format = in.string(root, top, "format");
      format && *format != QLatin1String(kRouteFormatName)) {
    in.fail(QStringLiteral("format"),
            QCoreApplication::translate("RouteJson", "expected \"%1\", got \"%2\"")
                .arg(QLatin1String(kRouteFormatName), elide(*format)));
  }
  if (!in.ok()) return in.error();
  if (const auto version = in.integer(root, top, "version");
      version && *version != kRouteFormatVersion) {
    in.fail(QStringLiteral("version"),
            QCoreApplication::translate("RouteJson",
                                        "version %1 is not supported; this build reads version %2")
                .arg(*version)
                .arg(kRouteFormatVersion));
  }
  if (!in.ok()) return in.error();
  in.onlyKeys(root, top,
              {"format", "version", "name", "created", "notes", "camera", "features", "teaching",
               "world", "waypoints"});

  Route r;
  r.name = in.string(root, top, "name").value_or(QString());
  if (const auto created = in.string(root, top, "created")) {
    r.created = QDateTime::fromString(*created, Qt::ISODateWithMs).toUTC();
    if (!r.created.isValid()) {
      in.fail(QStringLiteral("created"),
              QCoreApplication::translate("RouteJson",
                                          "expected an ISO 8601 date and time such as "
                                          "\"2024-05-01T12:00:00Z\", got \"%1\"")
                  .arg(elide(*created)));
    }
  }
  r.notes = in.string(root, top, "notes", false).value_or(QString());
  if (const auto camera = in.object(root, top, "camera")) readCamera(in, *camera, &r.camera);
  if (const auto features = in.string(root, top, "features")) {
    if (const auto type = vision::parseFeatureType(*features)) {
      r.features = *type;
    } else {
      in.fail(QStringLiteral("features"),
              QCoreApplication::translate("RouteJson",
                                          "expected \"sift\", \"orb\" or \"akaze\", got \"%1\"")
                  .arg(elide(*features)));
    }
  }
  r.teaching = in.object(root, top, "teaching", false).value_or(QJsonObject());
  r.world = in.string(root, top, "world", false).value_or(QString());

  QStringList paths;
  if (const auto waypoints = in.value(root, top, "waypoints", true)) {
    if (!waypoints->isArray()) {
      in.fail(QStringLiteral("waypoints"),
              QCoreApplication::translate("RouteJson", "expected an array, got %1")
                  .arg(describe(*waypoints)));
    }
    const QJsonArray array = waypoints->toArray();
    for (qsizetype i = 0; i < array.size() && in.ok(); ++i) {
      Waypoint w;
      QString imagePath;
      readWaypoint(in, array[i], i, &w, &imagePath);
      r.waypoints.push_back(std::move(w));
      paths << imagePath;
    }
  }
  if (!in.ok()) return in.error();
  if (auto error = validateRoute(r, file, ImageCheck::Skip)) return error;
  *route = std::move(r);
  *imagePaths = paths;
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
      {"cx_px", c.cx_px}, {"cy_px", c.cy_px}, {"k1", c.k1}, {"k2", c.k2}};
  for (const auto& [key, v] : others) {
    if (!std::isfinite(v)) {
      return problem(QStringLiteral("camera.") + QLatin1String(key),
                     QCoreApplication::translate("RouteJson", "must be a finite number"));
    }
  }
  for (auto it = route.teaching.begin(); it != route.teaching.end(); ++it) {
    const QJsonValue v = it.value();
    if (!v.isDouble() && !v.isString() && !v.isBool()) {
      return problem(
          QStringLiteral("teaching.") + it.key(),
          QCoreApplication::translate("RouteJson", "expected a number, string or boolean, got %1")
              .arg(describe(v)));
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
