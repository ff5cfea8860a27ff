#pragma once

#include <QByteArray>
#include <opencv2/core/mat.hpp>

#include "hardware/sim/World.h"

namespace retrace::sim {

struct WorldMapOptions {
  double scale_px_per_m = 40.0;
  double margin_m = 1.0;
  /// Doors are drawn open or closed as they are at this time.
  double time_s = 0.0;
};

/// The limits of WorldMapOptions::scale_px_per_m and of the drawn image's sides.
inline constexpr double kMinMapScale_px_per_m = 5.0;
inline constexpr double kMaxMapScale_px_per_m = 400.0;
inline constexpr int kMaxMapSide_px = 8000;

/// The size a map of `world` would have, in pixels (width, height).
cv::Size worldMapSize(const World& world, const WorldMapOptions& options = {});

/// A top-down map of a world (+x to the right, +z up): walls coloured by texture kind, doors,
/// boxes, the actors' paths, the route with numbered waypoints, the start pose's arrow, a metre
/// scale bar, a legend and the world's name. BGR, 8 bits. Empty if it would exceed
/// kMaxMapSide_px on a side.
cv::Mat drawWorldMap(const World& world, const WorldMapOptions& options = {});

/// The PNG encoding of an image; empty on failure.
QByteArray encodePng(const cv::Mat& image);

}  // namespace retrace::sim
