#include "core/route/RouteJson.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QRegularExpression>

#include "core/Elide.h"
#include "core/JsonFieldReader.h"

namespace retrace::route {

namespace {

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

Pose2D readPose(const JsonField& field) {
  const JsonObjectReader o = field.object({"x_m", "z_m", "heading_deg"});
  Pose2D p;
  p.x_m = o.required("x_m").number();
  p.z_m = o.required("z_m").number();
  p.heading_deg = o.required("heading_deg").number();
  return p;
}

CameraMount readMount(const JsonField& field) {
  const JsonObjectReader o = field.object({"pitch_deg", "roll_deg", "source", "uncertainty_deg"});
  CameraMount mount;
  mount.pitch_deg = o.required("pitch_deg").number();
  mount.roll_deg = o.required("roll_deg").number();
  if (auto u = o.optional("uncertainty_deg")) mount.uncertainty_deg = u->number();
  if (auto source = o.optional("source")) {
    const QString name = source->string();
    if (!parseMountSource(name.toUtf8().constData(), &mount.source)) {
      source->fail(
          QCoreApplication::translate("RouteJson",
                                      "unknown mount source '%1' (use assumed, calibration, "
                                      "estimated or world)")
              .arg(name));
    }
  }
  return mount;
}

CameraModel readCamera(const JsonField& field) {
  const JsonObjectReader o = field.object({"width", "height", "fx_px", "fy_px", "cx_px", "cy_px",
                                           "k1", "k2", "p1", "p2", "k3", "mount"});
  CameraModel camera;
  camera.width = o.required("width").integer();
  camera.height = o.required("height").integer();
  camera.fx_px = o.required("fx_px").number();
  camera.fy_px = o.required("fy_px").number();
  camera.cx_px = o.required("cx_px").number();
  camera.cy_px = o.required("cy_px").number();
  if (auto k1 = o.optional("k1")) camera.k1 = k1->number();
  if (auto k2 = o.optional("k2")) camera.k2 = k2->number();
  if (auto p1 = o.optional("p1")) camera.p1 = p1->number();
  if (auto p2 = o.optional("p2")) camera.p2 = p2->number();
  if (auto k3 = o.optional("k3")) camera.k3 = k3->number();
  if (auto mount = o.optional("mount")) camera.mount = readMount(*mount);
  return camera;
}

/// Reads waypoint `i` (of `field`) into `waypoint` and its image path into `imagePath`.
void readWaypoint(const JsonField& field, qsizetype i, Waypoint* waypoint, QString* imagePath) {
  const JsonObjectReader o =
      field.object({"index", "kind", "image", "odometry", "ground_truth", "t_s", "notes"});
  const JsonField indexField = o.required("index");
  if (const int index = indexField.integer(); index != i) {
    indexField.fail(QCoreApplication::translate("RouteJson",
                                                "expected %1, got %2: waypoints must be listed in "
                                                "order with indices 0, 1, 2, ...")
                        .arg(i)
                        .arg(index));
  }
  const JsonField kindField = o.required("kind");
  const QString kind = kindField.string();
  if (const auto parsed = parseWaypointKind(kind)) {
    waypoint->kind = *parsed;
  } else {
    kindField.fail(QCoreApplication::translate(
                       "RouteJson", "expected \"intermediate\", \"stop\" or \"final\", got \"%1\"")
                       .arg(elide(kind)));
  }
  const JsonField imageField = o.required("image");
  *imagePath = imageField.string();
  if (!isSafeRelativePath(*imagePath)) {
    imageField.fail(QCoreApplication::translate(
                        "RouteJson", "expected a relative path inside the route folder, got \"%1\"")
                        .arg(elide(*imagePath)));
  }
  waypoint->odometry = readPose(o.required("odometry"));
  if (auto truth = o.optional("ground_truth")) waypoint->groundTruth = readPose(*truth);
  waypoint->t_s = o.required("t_s").number();
  if (auto notes = o.optional("notes")) waypoint->notes = notes->string();
}

/// Reads route.json's top-level object into `route` and the waypoints' image paths into `paths`;
/// throws JsonFieldError.
void readRoute(const QJsonObject& root, Route* route, QStringList* paths) {
  // Format and version first: a newer file may well have keys this build does not know.
  checkJsonFileFormat(root, QLatin1String(kRouteFormatName), kRouteFormatVersion);
  const JsonObjectReader top =
      JsonField(root, QString())
          .object({"format", "version", "name", "created", "notes", "camera", "features",
                   "teaching", "world", "waypoints"});
  route->name = top.required("name").string();
  const JsonField createdField = top.required("created");
  const QString created = createdField.string();
  route->created = QDateTime::fromString(created, Qt::ISODateWithMs).toUTC();
  if (!route->created.isValid()) {
    createdField.fail(QCoreApplication::translate("RouteJson",
                                                  "expected an ISO 8601 date and time such as "
                                                  "\"2024-05-01T12:00:00Z\", got \"%1\"")
                          .arg(elide(created)));
  }
  if (auto notes = top.optional("notes")) route->notes = notes->string();
  route->camera = readCamera(top.required("camera"));
  const JsonField featuresField = top.required("features");
  const QString features = featuresField.string();
  if (const auto type = vision::parseFeatureType(features)) {
    route->features = *type;
  } else {
    featuresField.fail(QCoreApplication::translate(
                           "RouteJson", "expected \"sift\", \"orb\" or \"akaze\", got \"%1\"")
                           .arg(elide(features)));
  }
  if (auto teaching = top.optional("teaching")) route->teaching = teaching->objectOfAnyKeys();
  if (auto world = top.optional("world")) route->world = world->string();
  const std::vector<JsonField> waypoints = top.required("waypoints").elements();
  for (size_t i = 0; i < waypoints.size(); ++i) {
    Waypoint w;
    QString imagePath;
    readWaypoint(waypoints[i], qsizetype(i), &w, &imagePath);
    route->waypoints.push_back(std::move(w));
    *paths << imagePath;
  }
}

}  // namespace

QJsonObject cameraToJson(const CameraModel& c) {
  QJsonObject o{{QStringLiteral("width"), c.width}, {QStringLiteral("height"), c.height},
                {QStringLiteral("fx_px"), c.fx_px}, {QStringLiteral("fy_px"), c.fy_px},
                {QStringLiteral("cx_px"), c.cx_px}, {QStringLiteral("cy_px"), c.cy_px},
                {QStringLiteral("k1"), c.k1},       {QStringLiteral("k2"), c.k2}};
  if (c.p1 != 0.0 || c.p2 != 0.0 || c.k3 != 0.0) {
    o.insert(QStringLiteral("p1"), c.p1);
    o.insert(QStringLiteral("p2"), c.p2);
    o.insert(QStringLiteral("k3"), c.k3);
  }
  const CameraMount& m = c.mount;
  if (!m.isLevel() || m.source != CameraMount::Source::Assumed) {
    QJsonObject mount{{QStringLiteral("pitch_deg"), m.pitch_deg},
                      {QStringLiteral("roll_deg"), m.roll_deg},
                      {QStringLiteral("source"), QLatin1String(mountSourceName(m.source))}};
    if (m.uncertainty_deg != 0.0)
      mount.insert(QStringLiteral("uncertainty_deg"), m.uncertainty_deg);
    o.insert(QStringLiteral("mount"), mount);
  }
  return o;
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
  QJsonObject root{{QStringLiteral("format"), QLatin1String(kRouteFormatName)},
                   {QStringLiteral("version"), kRouteFormatVersion},
                   {QStringLiteral("name"), route.name},
                   {QStringLiteral("created"), route.created.toUTC().toString(Qt::ISODateWithMs)},
                   {QStringLiteral("notes"), route.notes},
                   {QStringLiteral("camera"), cameraToJson(route.camera)},
                   {QStringLiteral("features"), vision::featureTypeName(route.features)},
                   {QStringLiteral("teaching"), route.teaching},
                   {QStringLiteral("waypoints"), waypoints}};
  if (!route.world.isEmpty()) root.insert(QStringLiteral("world"), route.world);
  return root;
}

std::optional<RouteError> parseRouteJson(const QByteArray& bytes, const QString& file, Route* route,
                                         QStringList* imagePaths) {
  Route r;
  QStringList paths;
  try {
    readRoute(parseJsonFile(bytes), &r, &paths);
  } catch (const JsonFieldError& e) {
    return RouteError{file, e.path, e.problem};
  }
  if (auto error = validateRoute(r, file, ImageCheck::Skip)) return error;
  *route = std::move(r);
  *imagePaths = paths;
  return std::nullopt;
}

}  // namespace retrace::route
