#include "hardware/sim/World.h"

#include <algorithm>
#include <cmath>

namespace retrace::sim {

namespace {
double distance(const Vec2& a, const Vec2& b) { return std::hypot(b.x - a.x, b.z - a.z); }
}  // namespace

Vec2 Actor::positionAt(double t_s) const {
  if (path.empty()) return {};
  if (path.size() == 1 || t_s <= start_s || speed_mps <= 0.0) return path.front();
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += distance(path[i - 1], path[i]);
  if (length <= 0.0) return path.front();
  double s = (t_s - start_s) * speed_mps;
  if (loop) {
    s = std::fmod(s, 2.0 * length);
    if (s > length) s = 2.0 * length - s;  // walk back
  } else {
    s = std::min(s, length);
  }
  for (size_t i = 1; i < path.size(); ++i) {
    const double d = distance(path[i - 1], path[i]);
    if (s <= d || i + 1 == path.size()) {
      const double f = d > 0.0 ? std::min(1.0, s / d) : 0.0;
      return {path[i - 1].x + f * (path[i].x - path[i - 1].x),
              path[i - 1].z + f * (path[i].z - path[i - 1].z)};
    }
    s -= d;
  }
  return path.back();
}

double RouteSpec::length_m() const {
  double length = 0.0;
  Vec2 last{start.x_m, start.z_m};
  for (const Vec2& w : waypoints) {
    length += distance(last, w);
    last = w;
  }
  return length;
}

double World::gainAt(double t_s) const {
  if (lighting.empty()) return 1.0;
  if (t_s <= lighting.front().t_s) return lighting.front().gain;
  for (size_t i = 1; i < lighting.size(); ++i) {
    if (t_s <= lighting[i].t_s) {
      const LightingKey& a = lighting[i - 1];
      const LightingKey& b = lighting[i];
      const double f = b.t_s > a.t_s ? (t_s - a.t_s) / (b.t_s - a.t_s) : 1.0;
      return a.gain + f * (b.gain - a.gain);
    }
  }
  return lighting.back().gain;
}

}  // namespace retrace::sim
