#include "hardware/sim/Collision.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace retrace::sim {

namespace {

double dot(const Vec2& a, const Vec2& b) { return a.x * b.x + a.z * b.z; }
Vec2 sub(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.z - b.z}; }
double dist(const Vec2& a, const Vec2& b) { return std::hypot(a.x - b.x, a.z - b.z); }
Vec2 lerp(const Vec2& a, const Vec2& b, double f) {
  return {a.x + f * (b.x - a.x), a.z + f * (b.z - a.z)};
}

struct Interval {
  double from = 0.0;
  double to = 0.0;
};

// Keeps `best` the deepest of the contacts seen so far.
void consider(std::optional<Contact>& best, ObstacleKind kind, int index, const Vec2& point,
              double depth_m) {
  if (depth_m <= 0.0) return;
  if (!best || depth_m > best->depth_m) best = Contact{kind, index, point, depth_m};
}

}  // namespace

Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = sub(b, a);
  const double len2 = dot(ab, ab);
  if (len2 <= 0.0) return a;
  const double f = std::clamp(dot(sub(p, a), ab) / len2, 0.0, 1.0);
  return lerp(a, b, f);
}

double distancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return dist(p, closestPointOnSegment(p, a, b));
}

bool circleHitsSegment(const Vec2& center, double radius_m, const Vec2& a, const Vec2& b) {
  return distancePointSegment(center, a, b) < radius_m;
}

bool circleHitsCircle(const Vec2& center, double radius_m, const Vec2& other,
                      double other_radius_m) {
  return dist(center, other) < radius_m + other_radius_m;
}

OrientedRect OrientedRect::of(const Box& box) {
  return {box.center, box.size_x_m, box.size_z_m, box.yaw_deg};
}

Vec2 closestPointOnRect(const Vec2& p, const OrientedRect& rect) {
  const double yaw = rect.yaw_deg * std::numbers::pi / 180.0;
  // The box's local axes: x = (cos, -sin), z = (sin, cos), as a pose's right and forward.
  const Vec2 ax{std::cos(yaw), -std::sin(yaw)};
  const Vec2 az{std::sin(yaw), std::cos(yaw)};
  const Vec2 d = sub(p, rect.center);
  const double lx = std::clamp(dot(d, ax), -rect.size_x_m / 2.0, rect.size_x_m / 2.0);
  const double lz = std::clamp(dot(d, az), -rect.size_z_m / 2.0, rect.size_z_m / 2.0);
  return {rect.center.x + lx * ax.x + lz * az.x, rect.center.z + lx * ax.z + lz * az.z};
}

bool circleHitsRect(const Vec2& center, double radius_m, const OrientedRect& rect) {
  return dist(center, closestPointOnRect(center, rect)) < radius_m;
}

std::vector<SolidSegment> solidSegmentsAt(const World& world, double t_s) {
  std::vector<SolidSegment> out;
  out.reserve(world.walls.size() + world.doors.size());
  for (size_t w = 0; w < world.walls.size(); ++w) {
    const Wall& wall = world.walls[w];
    const double length = dist(wall.from, wall.to);
    std::vector<Interval> gaps;
    for (size_t d = 0; d < world.doors.size(); ++d) {
      const Door& door = world.doors[d];
      if (door.wall != int(w)) continue;
      const Interval span{std::clamp(door.at_m, 0.0, length),
                          std::clamp(door.at_m + door.width_m, 0.0, length)};
      if (span.to <= span.from) continue;
      gaps.push_back(span);
      if (!door.isOpenAt(t_s) && length > 0.0) {
        out.push_back({lerp(wall.from, wall.to, span.from / length),
                       lerp(wall.from, wall.to, span.to / length), ObstacleKind::Door, int(d)});
      }
    }
    std::sort(gaps.begin(), gaps.end(),
              [](const Interval& a, const Interval& b) { return a.from < b.from; });
    double s = 0.0;
    auto addPiece = [&](double from, double to) {
      if (length <= 0.0) {
        out.push_back({wall.from, wall.to, ObstacleKind::Wall, int(w)});
      } else if (to > from) {
        out.push_back({lerp(wall.from, wall.to, from / length),
                       lerp(wall.from, wall.to, to / length), ObstacleKind::Wall, int(w)});
      }
    };
    for (const Interval& gap : gaps) {
      if (gap.from > s) addPiece(s, gap.from);
      s = std::max(s, gap.to);
    }
    if (s < length || length <= 0.0) addPiece(s, length);
  }
  return out;
}

QString Contact::name(const World& world) const {
  switch (kind) {
    case ObstacleKind::Wall:
      return QCoreApplication::translate("Collision", "wall %1").arg(index);
    case ObstacleKind::Door:
      return QCoreApplication::translate("Collision", "door %1").arg(index);
    case ObstacleKind::Box:
      return QCoreApplication::translate("Collision", "box %1").arg(index);
    case ObstacleKind::Actor: {
      const bool known = index >= 0 && size_t(index) < world.actors.size() &&
                         !world.actors[size_t(index)].kind.isEmpty();
      const QString kindName = known ? world.actors[size_t(index)].kind : QStringLiteral("actor");
      return QStringLiteral("%1 %2").arg(kindName).arg(index);
    }
  }
  return {};
}

std::optional<Contact> deepestContact(const World& world, const Vec2& center, double radius_m,
                                      double t_s) {
  std::optional<Contact> best;
  for (const SolidSegment& seg : solidSegmentsAt(world, t_s)) {
    const Vec2 q = closestPointOnSegment(center, seg.a, seg.b);
    consider(best, seg.kind, seg.index, q, radius_m - dist(center, q));
  }
  for (size_t i = 0; i < world.boxes.size(); ++i) {
    const OrientedRect rect = OrientedRect::of(world.boxes[i]);
    const Vec2 q = closestPointOnRect(center, rect);
    double depth = radius_m - dist(center, q);
    if (q == center) depth = radius_m + std::min(rect.size_x_m, rect.size_z_m) / 2.0;  // inside
    consider(best, ObstacleKind::Box, int(i), q, depth);
  }
  for (size_t i = 0; i < world.actors.size(); ++i) {
    const Actor& actor = world.actors[i];
    const Vec2 c = actor.positionAt(t_s);
    const double d = dist(center, c);
    // The actor's point nearest to the robot's centre.
    const Vec2 q = d > 0.0 ? lerp(c, center, std::min(1.0, actor.radius_m / d)) : c;
    consider(best, ObstacleKind::Actor, int(i), q, radius_m + actor.radius_m - d);
  }
  return best;
}

}  // namespace retrace::sim
