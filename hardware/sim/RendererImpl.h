#pragma once

// Internal to the Renderer: the world's surfaces prepared for ray casting, what a column's ray
// meets, and Renderer::Impl, whose work is spread over Renderer.cpp (preparing the world, the
// public API), RendererRays.cpp (casting a column's ray) and RendererPainting.cpp (painting the
// columns). Not part of the public API (Renderer.h is).

#include <array>
#include <numbers>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "hardware/sim/Renderer.h"
#include "hardware/sim/SensorModel.h"
#include "hardware/sim/TextureBank.h"

namespace retrace::sim {

namespace render {

/// Surfaces nearer than this to the camera are not drawn.
inline constexpr double kNear_m = 0.02;
inline constexpr double kDegToRad = std::numbers::pi / 180.0;

/// A vertical rectangle's footprint on the floor: from a along the unit direction w for len.
struct Segment {
  double ax = 0, az = 0;
  double wx = 0, wz = 0;
  double nx = 0, nz = 0;
  double len = 0;
  bool joinedA = false;  ///< another surface continues at this end: no antialiased edge there
  bool joinedB = false;
};

struct DoorGeom {
  double s0 = 0, s1 = 0, height = 0;
  const RipTexture* tex = nullptr;
  const Door* door = nullptr;
};

struct WallGeom {
  Segment seg;
  double height = 0;
  const RipTexture* tex = nullptr;
  std::vector<DoorGeom> doors;
};

struct BoxGeom {
  double cx = 0, cz = 0;
  double ux = 1, uz = 0, vx = 0, vz = 1;  ///< local x and z axes
  double hx = 0, hz = 0, height = 0;
  Segment faces[4];
  double normals[4][2] = {};
  const RipTexture* tex = nullptr;
};

struct CylinderPart {
  double px = 0, pz = 0, radius = 0, y0 = 0, y1 = 0, facing_rad = 0;
  const RipTexture* tex = nullptr;
};

/// One surface met by the ray of a column.
struct Hit {
  double depth = 0;  ///< camera z, metres
  float s = 0;       ///< horizontal texture coordinate, metres
  float ds = 0;      ///< horizontal footprint of the pixel on the surface, metres
  float y0 = 0, y1 = 0;
  float cov = 1;  ///< horizontal coverage of the pixel
  const RipTexture* tex = nullptr;
  float bandTop = -1;                   ///< below this height a door changes the wall
  float doorCov = 0;                    ///< horizontal coverage of the door in the pixel
  const RipTexture* doorTex = nullptr;  ///< the closed door's panel; null for an opening
  float doorS = 0;
  float topY = -1;  ///< >= 0: a box top at this height is seen up to depth topFar
  double topFar = 0;
  const RipTexture* topTex = nullptr;
};

/// What the depth test of the markers needs from the painted hits of a column.
struct DepthSpan {
  float depth, vTop, vBot;
};

}  // namespace render

struct Renderer::Impl {
  World world;
  RenderOptions options;
  CameraModel model;  ///< the output camera (level as reported; k1 as configured)
  /// The level pinhole camera the scene is cast in: `model` for a level camera; for a tilted one
  /// the same fx, fy with a size and principal point that cover the tilted camera's whole view.
  CameraModel scene;
  bool tilted = false;
  /// For a tilted camera: output pixel (homogeneous) to scene pixel, K_scene · R · K⁻¹ with R the
  /// mount's robotFromCamera().
  cv::Matx33d sceneFromOutput = cv::Matx33d::eye();
  int channels = 1;
  TextureBank bank;
  SensorModel sensor;
  float camH = 0.45f;
  bool hasCeiling = true;
  float ceilH = 2.6f;
  const RipTexture* floorTex = nullptr;
  const RipTexture* ceilTex = nullptr;
  std::vector<render::WallGeom> walls;
  std::vector<render::BoxGeom> boxes;
  std::vector<const RipTexture*> actorTex;
  std::vector<float> xn;          ///< (u - cx) / fx per column
  std::vector<float> planeDepth;  ///< floor (below the horizon) or ceiling depth per row
  // Per frame.
  std::vector<render::CylinderPart> people;
  std::vector<std::array<bool, 4>> frontFacing;
  std::vector<render::Hit> hits;
  std::vector<std::vector<render::DepthSpan>> spans;
  cv::Mat columns;     ///< the scene, one row per image column (reused: no allocation per frame)
  cv::Mat sceneImage;  ///< the scene as an image (a tilted camera's level view)
  cv::Mat ideal;       ///< the output camera's ideal image

  const cv::Mat& renderIdealInto(const Pose2D& pose, double t_s);

  Impl(World w, RenderOptions o);
  /// The scene camera and the warp for the world camera's mount.
  void prepareMount();
  void prepareWorld();
  template <int C>
  void renderScene(const Pose2D& pose, double t_s, cv::Mat& columns);
  void collectHits(double cx, double cz, double dx, double dz, double ex, double ez, double t_s);
  template <int C>
  void paintPlane(float* col, int r0, int r1, const RipTexture& t, double cx, double cz, double dx,
                  double dz, float planeHeight_m, float lateral_m) const;
  template <int C>
  void paintHit(float* col, const render::Hit& h, double cx, double cz, double dx, double dz,
                float lateral_m) const;
  template <int C>
  void drawMarkers(const Pose2D& pose, cv::Mat& columns) const;
  float sceneDepth(int u, int v) const;
};

}  // namespace retrace::sim
