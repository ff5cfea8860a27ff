#pragma once

// Internal to the world loader: reading a world document (docs/world-format.md) into a World,
// every value through the JSON field reader so that every refusal names its path. Not part of the
// public API (hardware/sim/WorldLoader.h is).

#include <QJsonObject>
#include <QString>
#include <cstdint>
#include <vector>

#include "core/JsonFieldReader.h"
#include "hardware/sim/World.h"

namespace retrace::sim::detail {

/// Coordinates beyond this many metres from the origin are refused (they are typos).
inline constexpr double kMaxCoordinate_m = 1000.0;
/// The largest size (of a box, a texture tile, a door, ...) a world file may give.
inline constexpr double kMaxSize_m = 1000.0;

/// [x, z] in metres, each within kMaxCoordinate_m.
Vec2 readPoint(const JsonField& field);
/// A seed: a whole number in [0, 2^32).
std::uint32_t readSeed(const JsonField& field);

/// Reads one world document; throws JsonFieldError. WorldTextureReader.cpp reads the textures.
class WorldReader {
 public:
  explicit WorldReader(QString baseDir) : baseDir_(std::move(baseDir)) {}

  World read(const QJsonObject& root);

 private:
  TextureSpec readTexture(const JsonField& field, bool onWall) const;
  QString readImagePath(const JsonField& field) const;
  static void resolveRepeats(std::vector<Wall>& walls, const JsonField& list);
  SurfaceSpec readFloor(const JsonField& field) const;
  SurfaceSpec readCeiling(const JsonField& field) const;
  CameraSpec readCamera(const JsonField& field) const;
  static RobotSpec readRobot(const JsonField& field);
  double readHeightBelowCeiling(const JsonField& field) const;
  Wall readWall(const JsonField& field) const;
  Box readBox(const JsonField& field) const;
  Actor readActor(const JsonField& field) const;
  Door readDoor(const JsonField& field, const std::vector<Wall>& walls) const;
  static void checkDoorOverlaps(const std::vector<Door>& doors, const std::vector<JsonField>& list);
  static std::vector<LightingKey> readLighting(const JsonField& field);
  Marker readMarker(const JsonField& field) const;
  static RouteSpec readRoute(const JsonField& field);

  QString baseDir_;
  double ceiling_m_ = 2.6;
  mutable int imageTextures_ = 0;  ///< seen so far, against WorldLimits::kImageTextures
};

}  // namespace retrace::sim::detail
