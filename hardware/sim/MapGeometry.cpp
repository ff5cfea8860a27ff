#include "hardware/sim/MapGeometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "hardware/sim/World.h"

namespace retrace::sim {

void MapBounds::add(double x, double z) {
  if (empty) {
    minX = maxX = x;
    minZ = maxZ = z;
    empty = false;
  }
  minX = std::min(minX, x);
  maxX = std::max(maxX, x);
  minZ = std::min(minZ, z);
  maxZ = std::max(maxZ, z);
}

std::array<Vec2, 4> boxCorners(const Box& b) {
  const double yaw = b.yaw_deg * std::numbers::pi / 180.0;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  std::array<Vec2, 4> corners;
  int i = 0;
  for (const auto& [lx, lz] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
    const double x = lx * b.size_x_m;
    const double z = lz * b.size_z_m;
    // Local z is the box's "forward": a yaw turns it like a heading (clockwise seen from above).
    corners[size_t(i++)] = {b.center.x + x * c + z * s, b.center.z - x * s + z * c};
  }
  return corners;
}

}  // namespace retrace::sim
