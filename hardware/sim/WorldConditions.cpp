// Changed conditions for a generated world's replay (issue 17): light, boxes, people.
#include <algorithm>
#include <cmath>

#include "hardware/sim/GeneratorGeometry.h"
#include "hardware/sim/TextureGenerator.h"
#include "hardware/sim/WorldGenerator.h"

namespace retrace::sim {

using namespace gen;

World changedConditions(const World& world, std::uint64_t seed) {
  Rng rng(mixSeed(seed, 0xC4A46E));
  World w = world;
  const std::vector<Vec2> route = routePoints(world);
  // Light: the whole schedule brighter or darker.
  const double factor = rng.uniform(0.5, 1.5);
  if (w.lighting.empty()) w.lighting = {{0.0, 1.0}};
  for (LightingKey& k : w.lighting) k.gain = std::clamp(k.gain * factor, 0.01, 16.0);
  // A box is free where it crosses no wall, keeps the route's clearance and stands in the part of
  // the building the route is in (seen from its nearest point of the route).
  auto freeFor = [&](const Box& b) {
    const Rect fp = footprint(b);
    if (rectHitsWall(fp, w) || routeDistance(fp, route) < kRouteClearance_m) return false;
    const Vec2 q = nearestOnRoute(b.center, route).first;
    return !crossesAnyWall(b.center, q, w) && length(b.center - q) < 4.0;
  };
  for (Box& b : w.boxes) {
    if (!rng.chance(0.5)) continue;
    Box moved = b;
    const bool alongX = b.size_x_m >= b.size_z_m;
    const double shift = (rng.chance(0.5) ? 1 : -1) * rng.uniform(0.2, 0.8);
    (alongX ? moved.center.x : moved.center.z) += shift;
    const Rect fp = footprint(moved);
    const bool onAnother = std::any_of(w.boxes.begin(), w.boxes.end(), [&](const Box& o) {
      return &o != &b && footprint(o).overlaps(fp);
    });
    if (!onAnother && freeFor(moved)) b = moved;
  }
  // New boxes against walls the route passes.
  const int added = 1 + rng.index(2);
  for (int k = 0, tries = 0; k < added && tries < 200; ++tries) {
    if (w.walls.empty()) break;
    const Wall& wall = w.walls[size_t(rng.index(int(w.walls.size())))];
    const double len = length(wall.to - wall.from);
    if (len < 1.5) continue;
    const Vec2 d = (1.0 / len) * (wall.to - wall.from);
    const Vec2 n = (rng.chance(0.5) ? 1.0 : -1.0) * Vec2{d.z, -d.x};
    Box b;
    const double along = rng.uniform(0.5, 1.2), depth = rng.uniform(0.3, 0.5);
    b.center =
        wall.from + rng.uniform(0.5 * along, len - 0.5 * along) * d + (0.5 * depth + 0.01) * n;
    b.yaw_deg = std::atan2(d.x, d.z) * 180.0 / M_PI;  // size_z along the wall
    b.size_x_m = depth;
    b.size_z_m = along;
    b.height_m = rng.uniform(0.5, std::min(1.5, w.ceiling.height_m - 0.1));
    b.texture = {rng.chance(0.5) ? TextureKind::Wood : TextureKind::Noise,
                 rng.seed32() % 1000000,
                 {},
                 0.0,
                 -1};
    const Rect fp = footprint(b);
    const bool onAnother = std::any_of(w.boxes.begin(), w.boxes.end(),
                                       [&](const Box& o) { return footprint(o).overlaps(fp); });
    if (onAnother || !freeFor(b)) continue;
    w.boxes.push_back(b);
    ++k;
  }
  // More people, walking along the route's legs at a distance from it, or standing.
  const int people = 1 + rng.index(3);
  for (int k = 0, tries = 0; k < people && tries < 300 && route.size() >= 2; ++tries) {
    const size_t leg = 1 + size_t(rng.index(int(route.size()) - 1));
    const Vec2 a = route[leg - 1], b = route[leg];
    const double legLen = length(b - a);
    if (legLen < 1.0) continue;
    const Vec2 d = (1.0 / legLen) * (b - a);
    const Vec2 side = (rng.chance(0.5) ? 1.0 : -1.0) * Vec2{d.z, -d.x};
    const double lateral = rng.uniform(kPersonClearance_m, 2.0);
    const double s0 = rng.uniform(0.0, legLen);
    const bool walks = rng.chance(0.7);
    const double s1 = walks ? std::clamp(s0 + rng.uniform(-4.0, 4.0), 0.0, legLen) : s0;
    const Vec2 p0 = a + s0 * d + lateral * side, p1 = a + s1 * d + lateral * side;
    bool ok = !crossesAnyWall(a + s0 * d, p0, w);
    for (double t = 0.0; ok && t <= 1.0; t += 0.05) {
      const Vec2 q = p0 + t * (p1 - p0);
      ok = wallDistance(q, w) > 0.35 && routeDistance(q, route) >= kPersonClearance_m &&
           !crossesAnyWall(p0, q, w);
      for (const Box& box : w.boxes) ok = ok && footprint(box).distanceTo(Rect::around(q, q)) > 0.3;
    }
    if (!ok) continue;
    Actor actor;
    actor.path = walks && length(p1 - p0) > 0.5 ? std::vector<Vec2>{p0, p1} : std::vector<Vec2>{p0};
    actor.speed_mps = actor.path.size() > 1 ? rng.uniform(0.5, 1.4) : 0.0;
    actor.start_s = rng.uniform(0.0, 60.0);
    actor.loop = actor.path.size() > 1;
    actor.height_m = rng.uniform(1.55, 1.9);
    actor.texture = {TextureKind::Paint, rng.seed32() % 1000000, {}, 0.0, -1};
    w.actors.push_back(actor);
    ++k;
  }
  return w;
}

}  // namespace retrace::sim
