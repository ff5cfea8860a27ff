#pragma once

#include <QString>
#include <optional>
#include <vector>

#include "hardware/sim/World.h"

/// Floor-plane geometry for the simulated robot's footprint (a circle) against a World's
/// obstacles. "Hits" means overlaps with positive depth: a circle that exactly touches an obstacle
/// does not hit it.
namespace retrace::sim {

/// Closest point to `p` on the segment a-b.
Vec2 closestPointOnSegment(const Vec2& p, const Vec2& a, const Vec2& b);
double distancePointSegment(const Vec2& p, const Vec2& a, const Vec2& b);

bool circleHitsSegment(const Vec2& center, double radius_m, const Vec2& a, const Vec2& b);
bool circleHitsCircle(const Vec2& center, double radius_m, const Vec2& other,
                      double other_radius_m);

/// An upright rectangle of size (size_x_m, size_z_m) around `center`, rotated by yaw_deg with the
/// heading convention of core/Pose.h (positive yaw turns the box's +z axis toward +x).
struct OrientedRect {
  Vec2 center;
  double size_x_m = 0.0;
  double size_z_m = 0.0;
  double yaw_deg = 0.0;
  static OrientedRect of(const Box& box);
};

/// Closest point of the (filled) rectangle to `p`; `p` itself when it is inside.
Vec2 closestPointOnRect(const Vec2& p, const OrientedRect& rect);
bool circleHitsRect(const Vec2& center, double radius_m, const OrientedRect& rect);

enum class ObstacleKind { Wall, Door, Box, Actor };

/// A solid piece of wall at one time: a wall minus its door openings, or a closed door panel.
struct SolidSegment {
  Vec2 a;
  Vec2 b;
  ObstacleKind kind = ObstacleKind::Wall;  ///< Wall or Door
  int index = 0;                           ///< index into World::walls or World::doors
};

/// The walls of `world` as solid segments at time t_s: open doors leave gaps, closed doors are
/// panels named by their door index. Doors outside their wall are clipped to it.
std::vector<SolidSegment> solidSegmentsAt(const World& world, double t_s);

/// What a circle overlaps.
struct Contact {
  ObstacleKind kind = ObstacleKind::Wall;
  int index = 0;
  Vec2 point;            ///< the obstacle's point closest to the circle's centre
  double depth_m = 0.0;  ///< how far the circle overlaps (> 0)
  /// "wall 3", "door 0", "box 1", "person 0" (an actor is named by its kind).
  QString name(const World& world) const;
};

/// The deepest obstacle that a circle at `center` overlaps at time t_s (actors at their
/// positionAt(t_s), doors open or closed at t_s), or nothing when the circle is free.
std::optional<Contact> deepestContact(const World& world, const Vec2& center, double radius_m,
                                      double t_s);

}  // namespace retrace::sim
