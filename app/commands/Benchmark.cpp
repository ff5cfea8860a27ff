#include "app/commands/Benchmark.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numbers>

namespace retrace::app {

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

/// The route as a polyline: its start, then its waypoints.
std::vector<sim::Vec2> routePoints(const sim::World& world) {
  std::vector<sim::Vec2> points;
  if (!world.route || world.route->waypoints.empty()) return points;
  points.push_back({world.route->start.x_m, world.route->start.z_m});
  points.insert(points.end(), world.route->waypoints.begin(), world.route->waypoints.end());
  return points;
}

}  // namespace

std::vector<Pose2D> posesAlongRoute(const sim::World& world, int count) {
  std::vector<Pose2D> poses;
  const std::vector<sim::Vec2> points = routePoints(world);
  if (!points.empty()) {
    const double length = world.route->length_m();
    for (int i = 0; i < count; ++i) {
      double s = length * (i + 0.5) / count;
      for (std::size_t k = 1; k < points.size(); ++k) {
        const double dx = points[k].x - points[k - 1].x, dz = points[k].z - points[k - 1].z;
        const double d = std::hypot(dx, dz);
        if (s <= d || k + 1 == points.size()) {
          const double f = d > 0 ? std::min(1.0, s / d) : 0.0;
          const double heading = std::atan2(dx, dz) * kToDeg;
          poses.push_back({points[k - 1].x + f * dx, points[k - 1].z + f * dz, heading});
          break;
        }
        s -= d;
      }
    }
    return poses;
  }
  double x = 0, z = 0;
  for (const sim::Wall& w : world.walls) {
    x += 0.5 * (w.from.x + w.to.x) / double(world.walls.size());
    z += 0.5 * (w.from.z + w.to.z) / double(world.walls.size());
  }
  for (int i = 0; i < count; ++i) poses.push_back({x, z, 360.0 * i / count});
  return poses;
}

std::vector<PosePair> posePairsAlongRoute(const sim::World& world, int count, double ahead_m,
                                          double lateral_m, double turn_deg) {
  std::vector<PosePair> pairs;
  const std::vector<sim::Vec2> points = routePoints(world);
  // The usable part of each leg: where the pose ahead_m further is still on the leg.
  std::vector<double> usable;
  double total = 0.0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double d = std::hypot(points[k].x - points[k - 1].x, points[k].z - points[k - 1].z);
    usable.push_back(std::max(0.0, d - ahead_m));
    total += usable.back();
  }
  if (total <= 0.0 || count <= 0) return pairs;
  for (int i = 0; i < count; ++i) {
    double s = total * (i + 0.5) / count;
    std::size_t k = 0;
    while (k + 1 < usable.size() && s > usable[k]) s -= usable[k++];
    const sim::Vec2& a = points[k];
    const sim::Vec2& b = points[k + 1];
    const double d = std::hypot(b.x - a.x, b.z - a.z);
    const double ux = (b.x - a.x) / d, uz = (b.z - a.z) / d;  // along the leg
    const double heading = std::atan2(ux, uz) * kToDeg;
    const double along = std::min(s, usable[k]);
    // Deterministic offsets that vary from pose to pose and cover the whole range.
    const double side = lateral_m * std::sin(1.7 * i);
    const double turn = turn_deg * std::cos(2.3 * i);
    PosePair pair;
    pair.current = {a.x + along * ux + side * uz, a.z + along * uz - side * ux,
                    wrapDeg(heading + turn)};
    pair.reference = {a.x + (along + ahead_m) * ux, a.z + (along + ahead_m) * uz, heading};
    pairs.push_back(pair);
  }
  return pairs;
}

double threadCpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

}  // namespace retrace::app
