#pragma once

// The floor-plan geometry that the world generator (WorldGenerator.cpp) and the changed
// conditions (WorldConditions.cpp) share: a seeded draw, 2-D vectors, rectangles, distances to
// the route and the walls. Internal to hardware/sim.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "hardware/sim/World.h"

namespace retrace::sim::gen {

/// Draws from the standard's mt19937_64, whose output is fixed; the conversions to numbers are
/// ours, so a seed gives the same world with any standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * double(engine_() >> 11) * 0x1.0p-53;
  }
  int index(int n) { return std::min(n - 1, int(uniform(0.0, double(n)))); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::uint32_t seed32() { return std::uint32_t(engine_() >> 32); }
  /// An index drawn with the given weights.
  template <size_t N>
  int weighted(const std::array<double, N>& weights) {
    double total = 0.0;
    for (double w : weights) total += w;
    double u = uniform(0.0, total);
    for (size_t i = 0; i < N; ++i) {
      if (u < weights[i]) return int(i);
      u -= weights[i];
    }
    return int(N) - 1;
  }

 private:
  std::mt19937_64 engine_;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.z + b.z}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.z - b.z}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.z}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.z * b.z; }
inline double length(Vec2 a) { return std::hypot(a.x, a.z); }

/// The four directions of the floor plan: 0 along +z (heading 0°), 1 along +x (90°), 2, 3.
inline Vec2 direction(int q) {
  static constexpr std::array<Vec2, 4> kDirs{{{0, 1}, {1, 0}, {0, -1}, {-1, 0}}};
  return kDirs[size_t(((q % 4) + 4) % 4)];
}

/// An axis-aligned rectangle of the floor.
struct Rect {
  double minX = 0, maxX = 0, minZ = 0, maxZ = 0;
  static Rect around(Vec2 a, Vec2 b) {
    return {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.z, b.z), std::max(a.z, b.z)};
  }
  Rect grown(double m) const { return {minX - m, maxX + m, minZ - m, maxZ + m}; }
  bool overlaps(const Rect& o) const {
    return minX < o.maxX && o.minX < maxX && minZ < o.maxZ && o.minZ < maxZ;
  }
  double distanceTo(const Rect& o) const {
    const double dx = std::max({0.0, o.minX - maxX, minX - o.maxX});
    const double dz = std::max({0.0, o.minZ - maxZ, minZ - o.maxZ});
    return std::hypot(dx, dz);
  }
  bool contains(Vec2 p) const { return p.x > minX && p.x < maxX && p.z > minZ && p.z < maxZ; }
};

/// A box's footprint, exact for yaw 0 and 90 (the generator's boxes), bounding otherwise.
inline Rect footprint(const Box& b) {
  const double c = std::abs(std::cos(b.yaw_deg * M_PI / 180.0));
  const double s = std::abs(std::sin(b.yaw_deg * M_PI / 180.0));
  const double hx = 0.5 * (c * b.size_x_m + s * b.size_z_m);
  const double hz = 0.5 * (s * b.size_x_m + c * b.size_z_m);
  return {b.center.x - hx, b.center.x + hx, b.center.z - hz, b.center.z + hz};
}

/// Whether the segment a-b passes through the open rectangle (Liang–Barsky clipping).
inline bool segmentCrosses(Vec2 a, Vec2 b, const Rect& r) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  const std::array<std::pair<double, double>, 4> edges{
      {{-d.x, a.x - r.minX}, {d.x, r.maxX - a.x}, {-d.z, a.z - r.minZ}, {d.z, r.maxZ - a.z}}};
  for (const auto& [p, q] : edges) {
    if (std::abs(p) < 1e-12) {
      if (q <= 0.0) return false;
      continue;
    }
    const double t = q / p;
    if (p < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 >= t1) return false;
  }
  return true;
}

inline double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  const double l2 = dot(d, d);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, d) / l2, 0.0, 1.0) : 0.0;
  return length(p - (a + t * d));
}

inline double rectSegmentDistance(const Rect& r, Vec2 a, Vec2 b) {
  if (segmentCrosses(a, b, r) || r.contains(a)) return 0.0;
  double best = std::min(Rect::around(a, a).distanceTo(r), Rect::around(b, b).distanceTo(r));
  for (Vec2 c :
       {Vec2{r.minX, r.minZ}, Vec2{r.maxX, r.minZ}, Vec2{r.minX, r.maxZ}, Vec2{r.maxX, r.maxZ}}) {
    best = std::min(best, pointSegmentDistance(c, a, b));
  }
  return best;
}

inline bool segmentsCross(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  auto cross = [](Vec2 u, Vec2 v) { return u.x * v.z - u.z * v.x; };
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

/// The route's polyline, start first.
inline std::vector<Vec2> routePoints(const World& w) {
  std::vector<Vec2> points;
  if (!w.route) return points;
  points.push_back({w.route->start.x_m, w.route->start.z_m});
  points.insert(points.end(), w.route->waypoints.begin(), w.route->waypoints.end());
  return points;
}

inline double routeDistance(const Rect& r, const std::vector<Vec2>& route) {
  double best = 1e9;
  for (size_t i = 1; i < route.size(); ++i) {
    best = std::min(best, rectSegmentDistance(r, route[i - 1], route[i]));
  }
  return best;
}

inline double routeDistance(Vec2 p, const std::vector<Vec2>& route) {
  double best = 1e9;
  for (size_t i = 1; i < route.size(); ++i) {
    best = std::min(best, pointSegmentDistance(p, route[i - 1], route[i]));
  }
  return best;
}

/// The point of the route nearest to p, and the direction of its leg.
inline std::pair<Vec2, Vec2> nearestOnRoute(Vec2 p, const std::vector<Vec2>& route) {
  double best = 1e9;
  std::pair<Vec2, Vec2> out{p, {0, 1}};
  for (size_t i = 1; i < route.size(); ++i) {
    const Vec2 d = route[i] - route[i - 1];
    const double l2 = dot(d, d);
    if (l2 <= 0.0) continue;
    const double t = std::clamp(dot(p - route[i - 1], d) / l2, 0.0, 1.0);
    const Vec2 q = route[i - 1] + t * d;
    if (length(p - q) < best) {
      best = length(p - q);
      out = {q, (1.0 / std::sqrt(l2)) * d};
    }
  }
  return out;
}

inline bool crossesAnyWall(Vec2 a, Vec2 b, const World& w) {
  for (const Wall& wall : w.walls) {
    if (segmentsCross(a, b, wall.from, wall.to)) return true;
  }
  return false;
}

inline bool rectHitsWall(const Rect& r, const World& w) {
  const Rect inner = r.grown(-0.01);
  for (const Wall& wall : w.walls) {
    if (segmentCrosses(wall.from, wall.to, inner)) return true;
  }
  return false;
}

inline double wallDistance(Vec2 p, const World& w) {
  double best = 1e9;
  for (const Wall& wall : w.walls)
    best = std::min(best, pointSegmentDistance(p, wall.from, wall.to));
  return best;
}

/// Clearances, metres: the route from walls and boxes, people from the route.
inline constexpr double kRouteClearance_m = 0.55;
inline constexpr double kPersonClearance_m = 0.8;
inline constexpr int kMaxPhotoWalls = 40;  ///< below the world's limit of 64 image textures

}  // namespace retrace::sim::gen
