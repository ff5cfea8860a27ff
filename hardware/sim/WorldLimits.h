#pragma once

#include <vector>

#include "core/JsonFieldReader.h"

namespace retrace::sim {

/// The most of each thing a world file may hold (docs/world-format.md, "Limits"). The renderer's
/// cost grows with the surfaces and textures: 20,000 walls took minutes per frame and gigabytes,
/// so a world beyond these is refused when it loads, not when it renders.
struct WorldLimits {
  static constexpr int kWalls = 1000;
  static constexpr int kBoxes = 500;
  static constexpr int kActors = 100;
  static constexpr int kActorPathPoints = 1000;
  static constexpr int kDoors = 500;
  static constexpr int kLightingKeys = 1000;
  static constexpr int kMarkers = 1000;
  static constexpr int kRouteWaypoints = 1000;
  /// Textures of kind "image" (each a photo decoded in full when the renderer is built).
  static constexpr int kImageTextures = 64;
  /// The camera's mount (camera.pitch_deg, camera.roll_deg), ± degrees: the renderer draws a
  /// tilted camera from a level image that covers its whole view, which grows with the tilt.
  static constexpr double kMaxCameraPitch_deg = 30.0;
  static constexpr double kMaxCameraRoll_deg = 15.0;
};

namespace detail {

/// The elements of the array `list`; refuses it (naming its path, its length and the limit) when
/// it has more than `limit` elements.
std::vector<JsonField> elementsUpTo(const JsonField& list, int limit);

}  // namespace detail

}  // namespace retrace::sim
