// worldToJson: the writing half of hardware/sim/WorldLoader.h.
#include <QDir>
#include <QJsonArray>

#include "hardware/sim/WorldLoader.h"

namespace retrace::sim {

namespace {

QJsonArray point(const Vec2& p) { return QJsonArray{p.x, p.z}; }

QJsonArray points(const std::vector<Vec2>& list) {
  QJsonArray array;
  for (const Vec2& p : list) array.append(point(p));
  return array;
}

QJsonObject texture(const TextureSpec& spec, const QString& baseDir) {
  if (spec.repeatOfWall >= 0) return QJsonObject{{"repeat_of", spec.repeatOfWall}};
  QJsonObject o{{"kind", textureKindName(spec.kind)}, {"seed", static_cast<qint64>(spec.seed)}};
  if (spec.kind == TextureKind::Image) {
    o.insert("path",
             baseDir.isEmpty() ? spec.imagePath : QDir(baseDir).relativeFilePath(spec.imagePath));
  }
  if (spec.tile_m > 0.0) o.insert("tile_m", spec.tile_m);
  return o;
}

QJsonObject camera(const CameraSpec& c) {
  QJsonObject o{{"width", c.width},
                {"height", c.height},
                {"hfov_deg", c.hfov_deg},
                {"vfov_deg", c.vfov_deg},
                {"height_m", c.height_m},
                {"noise_sigma", c.noise_sigma},
                {"motion_blur", c.motion_blur},
                {"radial_k1", c.radial_k1},
                {"color", c.color}};
  // The mount only when tilted, so that the files of level cameras read as before.
  if (c.pitch_deg != 0.0) o.insert("pitch_deg", c.pitch_deg);
  if (c.roll_deg != 0.0) o.insert("roll_deg", c.roll_deg);
  return o;
}

QJsonObject robot(const RobotSpec& r) {
  return QJsonObject{
      {"max_speed_mps", r.max_speed_mps}, {"max_accel_mps2", r.max_accel_mps2},
      {"max_turn_dps", r.max_turn_dps},   {"max_turn_accel_dps2", r.max_turn_accel_dps2},
      {"latency_s", r.latency_s},         {"odometry_noise", r.odometry_noise},
      {"radius_m", r.radius_m},           {"watchdog_s", r.watchdog_s}};
}

}  // namespace

QJsonObject worldToJson(const World& world, const QString& baseDir) {
  QJsonObject root{{"format", "retrace-world"},
                   {"version", 1},
                   {"name", world.name},
                   {"seed", static_cast<qint64>(world.seed)},
                   {"camera", camera(world.camera)},
                   {"robot", robot(world.robot)},
                   {"floor", QJsonObject{{"texture", texture(world.floor.texture, baseDir)}}},
                   {"ceiling", QJsonObject{{"height_m", world.ceiling.height_m},
                                           {"texture", texture(world.ceiling.texture, baseDir)}}}};
  QJsonArray walls;
  for (const Wall& w : world.walls) {
    walls.append(QJsonObject{{"from", point(w.from)},
                             {"to", point(w.to)},
                             {"height_m", w.height_m},
                             {"texture", texture(w.texture, baseDir)}});
  }
  root.insert("walls", walls);
  QJsonArray boxes;
  for (const Box& b : world.boxes) {
    boxes.append(QJsonObject{{"center", point(b.center)},
                             {"size_m", QJsonArray{b.size_x_m, b.size_z_m, b.height_m}},
                             {"yaw_deg", b.yaw_deg},
                             {"texture", texture(b.texture, baseDir)}});
  }
  root.insert("boxes", boxes);
  QJsonArray actors;
  for (const Actor& a : world.actors) {
    actors.append(QJsonObject{{"kind", a.kind},
                              {"path", points(a.path)},
                              {"speed_mps", a.speed_mps},
                              {"start_s", a.start_s},
                              {"loop", a.loop},
                              {"radius_m", a.radius_m},
                              {"height_m", a.height_m},
                              {"texture", texture(a.texture, baseDir)}});
  }
  root.insert("actors", actors);
  QJsonArray doors;
  for (const Door& d : world.doors) {
    doors.append(QJsonObject{{"wall", d.wall},
                             {"at_m", d.at_m},
                             {"width_m", d.width_m},
                             {"height_m", d.height_m},
                             {"opens_at_s", d.opens_at_s < 0.0 ? -1.0 : d.opens_at_s},
                             {"texture", texture(d.texture, baseDir)}});
  }
  root.insert("doors", doors);
  QJsonArray lighting;
  for (const LightingKey& k : world.lighting) {
    lighting.append(QJsonObject{{"t_s", k.t_s}, {"gain", k.gain}});
  }
  root.insert("lighting", lighting);
  QJsonArray markers;
  for (const Marker& m : world.markers) {
    markers.append(QJsonObject{{"at", QJsonArray{m.x_m, m.y_m, m.z_m}}, {"radius_m", m.radius_m}});
  }
  root.insert("markers", markers);
  if (world.route) {
    const Pose2D& s = world.route->start;
    root.insert("route", QJsonObject{{"start", QJsonArray{s.x_m, s.z_m, s.heading_deg}},
                                     {"waypoints", points(world.route->waypoints)}});
  }
  return root;
}

}  // namespace retrace::sim
