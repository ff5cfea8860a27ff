#pragma once

// Small worlds built in code for the renderer tests.

#include "hardware/sim/World.h"

namespace retrace::sim::test {

inline TextureSpec texture(TextureKind kind, std::uint32_t seed) {
  TextureSpec t;
  t.kind = kind;
  t.seed = seed;
  return t;
}

inline Wall wall(double x0, double z0, double x1, double z1, TextureSpec t, double h = 2.6) {
  Wall w;
  w.from = {x0, z0};
  w.to = {x1, z1};
  w.height_m = h;
  w.texture = t;
  return w;
}

/// A closed square room of side 2 * half centred on the origin, every wall with texture `t`.
inline World room(double half, TextureSpec t, std::uint32_t seed = 5) {
  World w;
  w.name = QStringLiteral("test room");
  w.seed = seed;
  w.camera.noise_sigma = 0.0;
  w.walls = {wall(-half, -half, half, -half, t), wall(half, -half, half, half, t),
             wall(half, half, -half, half, t), wall(-half, half, -half, -half, t)};
  return w;
}

/// A straight hallway 2.4 m wide along +z from z = 0 to z = length, poster and brick walls.
inline World hallway(double length = 20.0) {
  World w;
  w.name = QStringLiteral("test hallway");
  w.seed = 11;
  w.walls = {wall(0, 0, 0, length, texture(TextureKind::Posters, 3)),
             wall(0, length, 2.4, length, texture(TextureKind::Noise, 4)),
             wall(2.4, length, 2.4, 0, texture(TextureKind::Brick, 5)),
             wall(2.4, 0, 0, 0, texture(TextureKind::Wood, 6))};
  return w;
}

}  // namespace retrace::sim::test
