#pragma once

#include <array>

namespace retrace::sim {

struct Box;
struct Vec2;

/// The geometry both top-down maps of a world share: the PNG of `retrace world map`
/// (WorldMap.cpp, OpenCV) and the window's map (ui/widgets/SimMapView, QPainter). Each draws in
/// its own style; where things are on the map is computed here once.

/// The smallest rectangle of the floor plane around the points added to it.
struct MapBounds {
  double minX = 0, maxX = 0, minZ = 0, maxZ = 0;
  bool empty = true;
  void add(double x, double z);
};

/// A box's corners on the floor plane, in order around it.
std::array<Vec2, 4> boxCorners(const Box& box);

/// A point of a map image, pixels (x to the right, y down).
struct MapPixel {
  double x_px = 0.0;
  double y_px = 0.0;
};

/// How the floor lands on a map: `bounds` plus `margin_m` around them, at `scale_px_per_m`, the
/// corner (bounds.minX - margin_m, bounds.maxZ + margin_m) at (left_px, top_px); +x to the
/// right, +z up.
struct MapFrame {
  MapBounds bounds;
  double margin_m = 0.0;
  double scale_px_per_m = 1.0;
  double left_px = 0.0;
  double top_px = 0.0;

  MapPixel toPixel(double x_m, double z_m) const {
    return {left_px + (x_m - bounds.minX + margin_m) * scale_px_per_m,
            top_px + (bounds.maxZ - z_m + margin_m) * scale_px_per_m};
  }
};

}  // namespace retrace::sim
