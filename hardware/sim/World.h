#pragma once

#include <QString>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/CameraModel.h"
#include "core/Pose.h"

namespace retrace::sim {

/// A point on the floor plane, metres.
struct Vec2 {
  double x = 0.0;
  double z = 0.0;
  friend bool operator==(const Vec2&, const Vec2&) = default;
};

/// Glass comes last so that the seeds of the older kinds (mixed with the kind's index) stay put.
enum class TextureKind { Posters, Brick, Wood, Noise, Paint, Carpet, CeilingTiles, Image, Glass };

/// How a surface looks. Every kind but Image is generated deterministically from `seed`
/// (mixed with the world's seed).
struct TextureSpec {
  TextureKind kind = TextureKind::Paint;
  std::uint32_t seed = 0;
  QString imagePath;      ///< absolute path of the photo, for TextureKind::Image
  double tile_m = 0.0;    ///< metres covered by one texture tile; 0 = the kind's default
  int repeatOfWall = -1;  ///< >= 0: this wall reuses wall[repeatOfWall]'s texture ("repeat_of")
  friend bool operator==(const TextureSpec&, const TextureSpec&) = default;
};

/// The robot's camera: a pinhole camera looking along the heading, tilted by pitch_deg and roll_deg
/// (CameraMount's convention).
struct CameraSpec {
  int width = 320;
  int height = 240;
  double hfov_deg = 62.2;
  double vfov_deg = 46.4;
  double height_m = 0.45;    ///< optical centre above the floor
  double noise_sigma = 2.0;  ///< Gaussian sensor noise, grey levels (0..255)
  double motion_blur = 0.0;  ///< 0 = off; 1 = blur over the full exposure of one control period
  double radial_k1 = 0.0;    ///< radial distortion applied to the rendered image; 0 = none
  bool color = false;        ///< BGR output instead of grey
  double pitch_deg = 0.0;    ///< the mount: positive looks down (WorldLimits::kMaxCameraPitch_deg)
  double roll_deg = 0.0;     ///< positive: right side down (WorldLimits::kMaxCameraRoll_deg)
  /// The camera as the simulated camera reports it: the intrinsics and the lens (radial_k1), and a
  /// level mount (the mount is not reported, like a calibration file without one; a teaching run
  /// estimates it).
  CameraModel model() const {
    CameraModel m = CameraModel::fromFov(width, height, hfov_deg, vfov_deg);
    m.k1 = radial_k1;
    return m;
  }
  /// The true mount (source World).
  CameraMount mount() const { return {pitch_deg, roll_deg, CameraMount::Source::World, 0.0}; }
  friend bool operator==(const CameraSpec&, const CameraSpec&) = default;
};

/// The robot's dynamics (a unicycle).
struct RobotSpec {
  double max_speed_mps = 1.2;
  double max_accel_mps2 = 1.0;
  double max_turn_dps = 90.0;
  double max_turn_accel_dps2 = 360.0;
  double latency_s = 0.05;       ///< actuation latency: a command acts this long after it is sent
  double odometry_noise = 0.01;  ///< relative standard deviation of odometry increments
  double radius_m = 0.25;        ///< footprint radius used for collisions
  double watchdog_s = 0.5;       ///< stop this long after the last command
  friend bool operator==(const RobotSpec&, const RobotSpec&) = default;
};

struct Wall {
  Vec2 from;
  Vec2 to;
  double height_m = 2.6;
  TextureSpec texture;
  friend bool operator==(const Wall&, const Wall&) = default;
};

/// An upright box; size is (x extent, z extent, height) before the yaw.
struct Box {
  Vec2 center;
  double size_x_m = 0.5;
  double size_z_m = 0.5;
  double height_m = 1.0;
  double yaw_deg = 0.0;
  TextureSpec texture;
  friend bool operator==(const Box&, const Box&) = default;
};

/// A moving obstacle, e.g. a person: an upright cylinder walking along a polyline.
struct Actor {
  QString kind = QStringLiteral("person");
  std::vector<Vec2> path;
  double speed_mps = 1.2;
  double start_s = 0.0;  ///< stands at path[0] until then
  bool loop = false;     ///< walk back and forth forever; else stop at the end
  double radius_m = 0.25;
  double height_m = 1.7;
  TextureSpec texture;
  /// Position at time t_s.
  Vec2 positionAt(double t_s) const;
  friend bool operator==(const Actor&, const Actor&) = default;
};

/// A door in a wall: closed (a panel flush with the wall) until opens_at_s, then an opening.
struct Door {
  int wall = 0;       ///< index into World::walls
  double at_m = 0.0;  ///< distance from the wall's `from` end to the door's near edge
  double width_m = 0.9;
  double height_m = 2.1;
  double opens_at_s = -1.0;  ///< < 0: never opens
  TextureSpec texture{TextureKind::Wood, 0, {}, 0.0, -1};
  bool isOpenAt(double t_s) const { return opens_at_s >= 0.0 && t_s >= opens_at_s; }
  friend bool operator==(const Door&, const Door&) = default;
};

/// A small high-contrast disc at a known 3D point (x, y up, z), always facing the camera; used to
/// check the camera geometry against the pinhole model.
struct Marker {
  double x_m = 0.0;
  double y_m = 0.0;  ///< height above the floor
  double z_m = 0.0;
  double radius_m = 0.02;
  friend bool operator==(const Marker&, const Marker&) = default;
};

/// Exposure gain at a time; gains between keys are interpolated linearly.
struct LightingKey {
  double t_s = 0.0;
  double gain = 1.0;
  friend bool operator==(const LightingKey&, const LightingKey&) = default;
};

/// The taught route for scripted teaching: a start pose and the waypoints in order.
struct RouteSpec {
  Pose2D start;
  std::vector<Vec2> waypoints;
  /// Length of the polyline start -> waypoints, metres.
  double length_m() const;
  friend bool operator==(const RouteSpec&, const RouteSpec&) = default;
};

struct SurfaceSpec {
  double height_m = 0.0;  ///< 0 for the floor; the ceiling's height above it
  TextureSpec texture;
  friend bool operator==(const SurfaceSpec&, const SurfaceSpec&) = default;
};

/// A simulated world, as loaded from a world file (docs/world-format.md).
struct World {
  QString name;
  QString sourcePath;  ///< the file it was loaded from, or "builtin:NAME"
  std::uint32_t seed = 0;
  CameraSpec camera;
  RobotSpec robot;
  SurfaceSpec floor{0.0, {TextureKind::Carpet, 1, {}, 0.0, -1}};
  SurfaceSpec ceiling{2.6, {TextureKind::CeilingTiles, 2, {}, 0.0, -1}};
  std::vector<Wall> walls;
  std::vector<Box> boxes;
  std::vector<Actor> actors;
  std::vector<Door> doors;
  std::vector<LightingKey> lighting;
  std::vector<Marker> markers;
  std::optional<RouteSpec> route;

  /// Exposure gain at t_s (1 when there is no lighting schedule).
  double gainAt(double t_s) const;
  friend bool operator==(const World&, const World&) = default;
};

}  // namespace retrace::sim
