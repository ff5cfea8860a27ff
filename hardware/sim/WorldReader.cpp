#include "hardware/sim/WorldReader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Elide.h"
#include "hardware/sim/WorldLimits.h"

namespace retrace::sim::detail {

namespace {

constexpr int kFormatVersion = 1;
constexpr double kMinWallLength_m = 0.01;
constexpr double kSamePoint_m = 1e-3;
constexpr double kMaxTime_s = 1e6;

double distance(const Vec2& a, const Vec2& b) { return std::hypot(b.x - a.x, b.z - a.z); }

}  // namespace

Vec2 readPoint(const JsonField& field) {
  field.numbers(2);  // checks the shape
  const QJsonArray array = field.value().toArray();
  const double x =
      JsonField(array[0], field.indexPath(0)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  const double z =
      JsonField(array[1], field.indexPath(1)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  return {x, z};
}

std::uint32_t readSeed(const JsonField& field) {
  return static_cast<std::uint32_t>(field.integer(0, std::numeric_limits<std::uint32_t>::max()));
}

World WorldReader::read(const QJsonObject& root) {
  checkJsonFileFormat(root, QStringLiteral("retrace-world"), kFormatVersion);
  const JsonField rootField(root, QString());
  const JsonObjectReader top =
      rootField.object({"format", "version", "name", "seed", "camera", "robot", "floor", "ceiling",
                        "walls", "boxes", "actors", "doors", "lighting", "markers", "route"});
  World world;
  world.name = top.required("name").string().trimmed();
  if (world.name.isEmpty())
    top.required("name").fail(QCoreApplication::translate("WorldLoader", "must not be empty"));
  if (auto seed = top.optional("seed")) world.seed = readSeed(*seed);
  if (auto floor = top.optional("floor")) world.floor = readFloor(*floor);
  if (auto ceiling = top.optional("ceiling")) world.ceiling = readCeiling(*ceiling);
  ceiling_m_ = world.ceiling.height_m;
  world.camera = readCamera(top.required("camera"));
  world.robot = readRobot(top.required("robot"));
  if (auto walls = top.optional("walls")) {
    for (const JsonField& wall : elementsUpTo(*walls, WorldLimits::kWalls))
      world.walls.push_back(readWall(wall));
    resolveRepeats(world.walls, *walls);
  }
  if (auto boxes = top.optional("boxes")) {
    for (const JsonField& box : elementsUpTo(*boxes, WorldLimits::kBoxes))
      world.boxes.push_back(readBox(box));
  }
  if (auto actors = top.optional("actors")) {
    for (const JsonField& actor : elementsUpTo(*actors, WorldLimits::kActors))
      world.actors.push_back(readActor(actor));
  }
  if (auto doors = top.optional("doors")) {
    const auto list = elementsUpTo(*doors, WorldLimits::kDoors);
    for (const JsonField& door : list) world.doors.push_back(readDoor(door, world.walls));
    checkDoorOverlaps(world.doors, list);
  }
  if (auto lighting = top.optional("lighting")) world.lighting = readLighting(*lighting);
  if (auto markers = top.optional("markers")) {
    for (const JsonField& marker : elementsUpTo(*markers, WorldLimits::kMarkers)) {
      world.markers.push_back(readMarker(marker));
    }
  }
  if (auto route = top.optional("route")) world.route = readRoute(*route);
  return world;
}

SurfaceSpec WorldReader::readFloor(const JsonField& field) const {
  const JsonObjectReader o = field.object({"texture"});
  return SurfaceSpec{0.0, readTexture(o.required("texture"), false)};
}

SurfaceSpec WorldReader::readCeiling(const JsonField& field) const {
  const JsonObjectReader o = field.object({"height_m", "texture"});
  return SurfaceSpec{o.required("height_m").positive(100.0),
                     readTexture(o.required("texture"), false)};
}

CameraSpec WorldReader::readCamera(const JsonField& field) const {
  const JsonObjectReader o =
      field.object({"width", "height", "hfov_deg", "vfov_deg", "height_m", "noise_sigma",
                    "motion_blur", "radial_k1", "color", "pitch_deg", "roll_deg"});
  CameraSpec c;
  c.width = static_cast<int>(o.required("width").integer(16, 4096));
  c.height = static_cast<int>(o.required("height").integer(16, 4096));
  c.hfov_deg = o.required("hfov_deg").strictlyBetween(0.0, 180.0);
  c.vfov_deg = o.required("vfov_deg").strictlyBetween(0.0, 180.0);
  const JsonField height = o.required("height_m");
  c.height_m = height.positive(kMaxSize_m);
  if (c.height_m >= ceiling_m_) {
    height.fail(QCoreApplication::translate("WorldLoader", "%1 m is not below the ceiling (%2 m)")
                    .arg(formatJsonNumber(c.height_m), formatJsonNumber(ceiling_m_)));
  }
  c.noise_sigma = o.required("noise_sigma").nonNegative(64.0);
  if (auto blur = o.optional("motion_blur")) c.motion_blur = blur->nonNegative(1.0);
  if (auto k1 = o.optional("radial_k1")) c.radial_k1 = k1->between(-1.0, 1.0);
  if (auto color = o.optional("color")) c.color = color->boolean();
  if (auto pitch = o.optional("pitch_deg")) {
    c.pitch_deg =
        pitch->between(-WorldLimits::kMaxCameraPitch_deg, WorldLimits::kMaxCameraPitch_deg);
  }
  if (auto roll = o.optional("roll_deg")) {
    c.roll_deg = roll->between(-WorldLimits::kMaxCameraRoll_deg, WorldLimits::kMaxCameraRoll_deg);
  }
  return c;
}

RobotSpec WorldReader::readRobot(const JsonField& field) {
  const JsonObjectReader o =
      field.object({"max_speed_mps", "max_accel_mps2", "max_turn_dps", "latency_s",
                    "odometry_noise", "max_turn_accel_dps2", "radius_m", "watchdog_s"});
  RobotSpec r;
  r.max_speed_mps = o.required("max_speed_mps").positive(10.0);
  r.max_accel_mps2 = o.required("max_accel_mps2").positive(100.0);
  r.max_turn_dps = o.required("max_turn_dps").positive(3600.0);
  r.latency_s = o.required("latency_s").nonNegative(10.0);
  r.odometry_noise = o.required("odometry_noise").nonNegative(1.0);
  if (auto a = o.optional("max_turn_accel_dps2")) r.max_turn_accel_dps2 = a->positive(36000.0);
  if (auto radius = o.optional("radius_m")) r.radius_m = radius->positive(5.0);
  if (auto watchdog = o.optional("watchdog_s")) r.watchdog_s = watchdog->positive(60.0);
  return r;
}

double WorldReader::readHeightBelowCeiling(const JsonField& field) const {
  const double h = field.positive(kMaxSize_m);
  if (h > ceiling_m_ + 1e-9) {
    field.fail(QCoreApplication::translate("WorldLoader", "%1 m is above the ceiling (%2 m)")
                   .arg(formatJsonNumber(h), formatJsonNumber(ceiling_m_)));
  }
  return h;
}

Wall WorldReader::readWall(const JsonField& field) const {
  const JsonObjectReader o = field.object({"from", "to", "height_m", "texture"});
  Wall wall;
  wall.from = readPoint(o.required("from"));
  const JsonField to = o.required("to");
  wall.to = readPoint(to);
  if (distance(wall.from, wall.to) < kMinWallLength_m) {
    to.fail(QCoreApplication::translate("WorldLoader", "the wall has no length (to equals from)"));
  }
  wall.height_m = ceiling_m_;
  if (auto height = o.optional("height_m")) wall.height_m = readHeightBelowCeiling(*height);
  wall.texture = readTexture(o.required("texture"), true);
  return wall;
}

Box WorldReader::readBox(const JsonField& field) const {
  const JsonObjectReader o = field.object({"center", "size_m", "yaw_deg", "texture"});
  Box box;
  box.center = readPoint(o.required("center"));
  const JsonField size = o.required("size_m");
  size.numbers(3);
  const QJsonArray sizes = size.value().toArray();
  box.size_x_m = JsonField(sizes[0], size.indexPath(0)).positive(kMaxSize_m);
  box.size_z_m = JsonField(sizes[1], size.indexPath(1)).positive(kMaxSize_m);
  box.height_m = readHeightBelowCeiling(JsonField(sizes[2], size.indexPath(2)));
  if (auto yaw = o.optional("yaw_deg")) box.yaw_deg = yaw->between(-360.0, 360.0);
  box.texture = readTexture(o.required("texture"), false);
  return box;
}

Actor WorldReader::readActor(const JsonField& field) const {
  const JsonObjectReader o = field.object(
      {"kind", "path", "speed_mps", "start_s", "loop", "radius_m", "height_m", "texture"});
  Actor actor;
  const JsonField kind = o.required("kind");
  actor.kind = kind.string();
  if (actor.kind != QLatin1String("person")) {
    kind.fail(
        QCoreApplication::translate("WorldLoader", "unknown actor kind \"%1\" (expected: person)")
            .arg(elide(actor.kind)));
  }
  const JsonField path = o.required("path");
  for (const JsonField& point : elementsUpTo(path, WorldLimits::kActorPathPoints))
    actor.path.push_back(readPoint(point));
  if (actor.path.empty())
    path.fail(QCoreApplication::translate("WorldLoader", "expected at least one point"));
  actor.speed_mps = o.required("speed_mps").nonNegative(10.0);
  actor.start_s = o.required("start_s").nonNegative(kMaxTime_s);
  actor.loop = o.required("loop").boolean();
  if (auto radius = o.optional("radius_m")) actor.radius_m = radius->positive(5.0);
  if (auto height = o.optional("height_m")) actor.height_m = readHeightBelowCeiling(*height);
  if (auto texture = o.optional("texture")) actor.texture = readTexture(*texture, false);
  return actor;
}

Door WorldReader::readDoor(const JsonField& field, const std::vector<Wall>& walls) const {
  const JsonObjectReader o =
      field.object({"wall", "at_m", "width_m", "height_m", "opens_at_s", "texture"});
  Door door;
  const JsonField wallField = o.required("wall");
  const auto index = wallField.integer(0, 1000000);
  if (index >= static_cast<qint64>(walls.size())) {
    wallField.fail(QCoreApplication::translate("WorldLoader",
                                               "wall %1 does not exist (the world has %2 walls)")
                       .arg(index)
                       .arg(walls.size()));
  }
  door.wall = static_cast<int>(index);
  const Wall& wall = walls[static_cast<size_t>(index)];
  const double length = distance(wall.from, wall.to);
  door.at_m = o.required("at_m").nonNegative(kMaxSize_m);
  const JsonField width = o.required("width_m");
  door.width_m = width.positive(kMaxSize_m);
  if (door.at_m + door.width_m > length + 1e-9) {
    width.fail(
        QCoreApplication::translate("WorldLoader",
                                    "the door (from %1 m to %2 m along the wall) does not fit in "
                                    "wall %3, which is %4 m long")
            .arg(formatJsonNumber(door.at_m), formatJsonNumber(door.at_m + door.width_m))
            .arg(index)
            .arg(formatJsonNumber(length)));
  }
  if (auto height = o.optional("height_m")) {
    door.height_m = height->positive(kMaxSize_m);
    if (door.height_m > wall.height_m + 1e-9) {
      height->fail(QCoreApplication::translate("WorldLoader", "%1 m is higher than wall %2 (%3 m)")
                       .arg(formatJsonNumber(door.height_m))
                       .arg(index)
                       .arg(formatJsonNumber(wall.height_m)));
    }
  } else {
    door.height_m = std::min(door.height_m, wall.height_m);
  }
  door.opens_at_s = o.required("opens_at_s").between(-1.0, kMaxTime_s);
  if (door.opens_at_s < 0.0) door.opens_at_s = -1.0;
  if (auto texture = o.optional("texture")) door.texture = readTexture(*texture, false);
  return door;
}

void WorldReader::checkDoorOverlaps(const std::vector<Door>& doors,
                                    const std::vector<JsonField>& list) {
  for (size_t i = 0; i < doors.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      const Door& a = doors[i];
      const Door& b = doors[j];
      if (a.wall == b.wall && a.at_m < b.at_m + b.width_m && b.at_m < a.at_m + a.width_m) {
        JsonField(list[i].value(), list[i].keyPath("at_m"))
            .fail(
                QCoreApplication::translate("WorldLoader", "the door overlaps doors[%1] on wall %2")
                    .arg(j)
                    .arg(a.wall));
      }
    }
  }
}

std::vector<LightingKey> WorldReader::readLighting(const JsonField& field) {
  std::vector<LightingKey> keys;
  for (const JsonField& element : elementsUpTo(field, WorldLimits::kLightingKeys)) {
    const JsonObjectReader o = element.object({"t_s", "gain"});
    LightingKey key;
    const JsonField t = o.required("t_s");
    key.t_s = t.nonNegative(kMaxTime_s);
    if (!keys.empty() && key.t_s <= keys.back().t_s) {
      t.fail(QCoreApplication::translate(
                 "WorldLoader", "times must increase: %1 s is not after the previous key's %2 s")
                 .arg(formatJsonNumber(key.t_s), formatJsonNumber(keys.back().t_s)));
    }
    key.gain = o.required("gain").positive(16.0);
    keys.push_back(key);
  }
  return keys;
}

Marker WorldReader::readMarker(const JsonField& field) const {
  const JsonObjectReader o = field.object({"at", "radius_m"});
  const JsonField at = o.required("at");
  at.numbers(3);
  const QJsonArray xyz = at.value().toArray();
  Marker marker;
  marker.x_m = JsonField(xyz[0], at.indexPath(0)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  marker.y_m = JsonField(xyz[1], at.indexPath(1)).between(0.0, ceiling_m_);
  marker.z_m = JsonField(xyz[2], at.indexPath(2)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  if (auto radius = o.optional("radius_m")) marker.radius_m = radius->positive(10.0);
  return marker;
}

RouteSpec WorldReader::readRoute(const JsonField& field) {
  const JsonObjectReader o = field.object({"start", "waypoints"});
  const JsonField start = o.required("start");
  start.numbers(3);
  const QJsonArray pose = start.value().toArray();
  RouteSpec route;
  route.start.x_m =
      JsonField(pose[0], start.indexPath(0)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  route.start.z_m =
      JsonField(pose[1], start.indexPath(1)).between(-kMaxCoordinate_m, kMaxCoordinate_m);
  route.start.heading_deg = JsonField(pose[2], start.indexPath(2)).between(-360.0, 360.0);
  const JsonField waypoints = o.required("waypoints");
  Vec2 previous{route.start.x_m, route.start.z_m};
  for (const JsonField& element : elementsUpTo(waypoints, WorldLimits::kRouteWaypoints)) {
    const Vec2 w = readPoint(element);
    if (distance(w, previous) < kSamePoint_m) {
      element.fail(
          route.waypoints.empty()
              ? QCoreApplication::translate("WorldLoader",
                                            "the first waypoint is the start position")
              : QCoreApplication::translate("WorldLoader", "repeats the previous waypoint"));
    }
    route.waypoints.push_back(w);
    previous = w;
  }
  if (route.waypoints.empty())
    waypoints.fail(QCoreApplication::translate("WorldLoader", "expected at least one waypoint"));
  return route;
}

}  // namespace retrace::sim::detail
