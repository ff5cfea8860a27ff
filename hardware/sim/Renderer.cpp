#include "hardware/sim/Renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/vision/CameraGeometry.h"
#include "core/vision/MatBufferPool.h"
#include "hardware/sim/RendererImpl.h"
#include "hardware/sim/TextureGenerator.h"

namespace retrace::sim {

using render::BoxGeom;
using render::DoorGeom;
using render::kDegToRad;
using render::Segment;
using render::WallGeom;

namespace {

constexpr double kJoin_m = 1e-3;
constexpr float kMaxDepth_m = 1000.0f;

Segment makeSegment(double ax, double az, double bx, double bz) {
  Segment s;
  s.ax = ax;
  s.az = az;
  s.len = std::hypot(bx - ax, bz - az);
  s.wx = s.len > 0 ? (bx - ax) / s.len : 1.0;
  s.wz = s.len > 0 ? (bz - az) / s.len : 0.0;
  s.nx = -s.wz;
  s.nz = s.wx;
  return s;
}

double pointSegmentDistance(double px, double pz, const Segment& s) {
  const double t = std::clamp((px - s.ax) * s.wx + (pz - s.az) * s.wz, 0.0, s.len);
  return std::hypot(px - (s.ax + t * s.wx), pz - (s.az + t * s.wz));
}

}  // namespace

Renderer::Impl::Impl(World w, RenderOptions o)
    : world(std::move(w)),
      options(o),
      model([&] {
        CameraSpec spec = world.camera;
        if (options.width > 0 && options.height > 0) {
          spec.width = options.width;
          spec.height = options.height;
        }
        CameraModel m = spec.model();
        if (!options.distortion) m.k1 = 0.0;
        return m;
      }()),
      channels(options.color.value_or(world.camera.color) ? 3 : 1),
      bank(world.seed, channels),
      sensor(model) {
  prepareMount();
  prepareWorld();
}

void Renderer::Impl::prepareMount() {
  scene = model;
  scene.k1 = 0.0;
  const CameraMount mount = world.camera.mount();
  tilted = !mount.isLevel();
  if (!tilted) return;
  // Where the corners of the output image fall in a level camera with the same K: the view of a
  // rotated pinhole camera is a convex quadrilateral there (every corner's ray points forward
  // within the mount limits), so its bounding box, plus a border for the bilinear warp, is the
  // scene to cast.
  const cv::Matx33d K(model.fx_px, 0, model.cx_px, 0, model.fy_px, model.cy_px, 0, 0, 1);
  const cv::Matx33d levelFromOutput = K * vision::robotFromCamera(mount) * K.inv();
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (const double u : {-0.5, model.width - 0.5}) {
    for (const double v : {-0.5, model.height - 0.5}) {
      const cv::Vec3d p = levelFromOutput * cv::Vec3d(u, v, 1.0);
      u0 = std::min(u0, p[0] / p[2]);
      u1 = std::max(u1, p[0] / p[2]);
      v0 = std::min(v0, p[1] / p[2]);
      v1 = std::max(v1, p[1] / p[2]);
    }
  }
  constexpr int kBorder_px = 2;
  const int left = int(std::floor(u0)) - kBorder_px, top = int(std::floor(v0)) - kBorder_px;
  scene.width = int(std::ceil(u1)) + kBorder_px - left + 1;
  scene.height = int(std::ceil(v1)) + kBorder_px - top + 1;
  scene.cx_px = model.cx_px - left;
  scene.cy_px = model.cy_px - top;
  const cv::Matx33d shift(1, 0, -left, 0, 1, -top, 0, 0, 1);
  sceneFromOutput = shift * levelFromOutput;
}

void Renderer::Impl::prepareWorld() {
  camH = float(world.camera.height_m);
  hasCeiling = world.ceiling.height_m > world.camera.height_m;
  ceilH = hasCeiling ? float(world.ceiling.height_m) : 1e6f;
  floorTex = bank.get(world.floor.texture);
  ceilTex = bank.get(world.ceiling.texture);

  walls.resize(world.walls.size());
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    const Wall& wall = world.walls[i];
    WallGeom& g = walls[i];
    g.seg = makeSegment(wall.from.x, wall.from.z, wall.to.x, wall.to.z);
    g.height = wall.height_m;
    TextureSpec spec = wall.texture;
    // Follow "repeat_of" chains (bounded, in case of a cycle the loader did not catch).
    for (int hops = 0; spec.repeatOfWall >= 0 && hops < 16; ++hops) {
      if (std::size_t(spec.repeatOfWall) >= world.walls.size()) break;
      spec = world.walls[std::size_t(spec.repeatOfWall)].texture;
    }
    spec.repeatOfWall = -1;
    g.tex = bank.get(spec);
  }
  for (std::size_t i = 0; i < walls.size(); ++i) {
    Segment& s = walls[i].seg;
    const double bx = s.ax + s.len * s.wx, bz = s.az + s.len * s.wz;
    for (std::size_t j = 0; j < walls.size(); ++j) {
      if (i == j) continue;
      if (pointSegmentDistance(s.ax, s.az, walls[j].seg) < kJoin_m) s.joinedA = true;
      if (pointSegmentDistance(bx, bz, walls[j].seg) < kJoin_m) s.joinedB = true;
    }
  }
  for (const Door& door : world.doors) {
    if (door.wall < 0 || std::size_t(door.wall) >= walls.size()) continue;
    DoorGeom g;
    g.s0 = door.at_m;
    g.s1 = door.at_m + door.width_m;
    g.height = door.height_m;
    g.tex = bank.get(door.texture);
    g.door = &door;
    walls[std::size_t(door.wall)].doors.push_back(g);
  }

  const std::size_t boxCount = world.boxes.size();
  boxes.resize(boxCount);
  frontFacing.resize(boxCount);
  for (std::size_t i = 0; i < boxCount; ++i) {
    const Box& box = world.boxes[i];
    BoxGeom& g = boxes[i];
    const double yaw = box.yaw_deg * kDegToRad;
    g.cx = box.center.x;
    g.cz = box.center.z;
    g.ux = std::cos(yaw);
    g.uz = -std::sin(yaw);
    g.vx = std::sin(yaw);
    g.vz = std::cos(yaw);
    g.hx = 0.5 * box.size_x_m;
    g.hz = 0.5 * box.size_z_m;
    g.height = box.height_m;
    const double lx[4] = {-g.hx, g.hx, g.hx, -g.hx};
    const double lz[4] = {-g.hz, -g.hz, g.hz, g.hz};
    double px[4], pz[4];
    for (int k = 0; k < 4; ++k) {
      px[k] = g.cx + lx[k] * g.ux + lz[k] * g.vx;
      pz[k] = g.cz + lx[k] * g.uz + lz[k] * g.vz;
    }
    const double outward[4][2] = {{-g.vx, -g.vz}, {g.ux, g.uz}, {g.vx, g.vz}, {-g.ux, -g.uz}};
    for (int k = 0; k < 4; ++k) {
      g.faces[k] = makeSegment(px[k], pz[k], px[(k + 1) % 4], pz[(k + 1) % 4]);
      g.normals[k][0] = outward[k][0];
      g.normals[k][1] = outward[k][1];
    }
    g.tex = bank.get(box.texture);
  }
  for (std::size_t i = 0; i < world.actors.size(); ++i) {
    const Actor& a = world.actors[i];
    actorTex.push_back(bank.person(mixSeed(a.texture.seed, i + 1), a.height_m));
  }

  const int w = scene.width, h = scene.height;
  xn.resize(std::size_t(w));
  for (int u = 0; u < w; ++u) xn[std::size_t(u)] = float((u - scene.cx_px) / scene.fx_px);
  planeDepth.resize(std::size_t(h));
  for (int v = 0; v < h; ++v) {
    const double dv = v - scene.cy_px;
    double z = kMaxDepth_m;
    if (dv > 1e-9)
      z = camH * scene.fy_px / dv;
    else if (dv < -1e-9 && hasCeiling)
      z = (ceilH - camH) * scene.fy_px / -dv;
    planeDepth[std::size_t(v)] = float(std::min<double>(z, kMaxDepth_m));
  }
  hits.reserve(128);
}

Renderer::Renderer(World world, RenderOptions options)
    : d(std::make_unique<Impl>(std::move(world), options)) {
  vision::installMatBufferPool();
}

Renderer::~Renderer() = default;

cv::Mat Renderer::renderIdeal(const Pose2D& pose, double t_s) {
  return d->renderIdealInto(pose, t_s).clone();
}

cv::Mat Renderer::render(const Pose2D& pose, double t_s, const CameraMotion& motion) {
  const cv::Mat& ideal = d->renderIdealInto(pose, t_s);
  const CameraSpec& cam = d->world.camera;
  SensorSettings s;
  s.gain = d->options.gain ? d->world.gainAt(t_s) : 1.0;
  s.noise_sigma = d->options.noise ? cam.noise_sigma : 0.0;
  s.noiseSeed = SensorModel::noiseSeedFor(d->world.seed, t_s);
  s.radial_k1 = d->model.k1;
  if (d->options.motionBlur && cam.motion_blur > 0.0) {
    // Image motion during the exposure: turning moves every column by fx (1 + xn^2) dθ; driving
    // forward moves a point at depth Z by xn fx v dt / Z (a typical depth of 3 m is assumed).
    const double exposure = cam.motion_blur * std::max(0.0, motion.period_s);
    s.blurTurn_px = std::abs(motion.turn_dps * kDegToRad) * exposure * d->model.fx_px;
    s.blurForward_px = std::abs(motion.forward_mps) * exposure / 3.0 * d->model.fx_px;
  }
  return d->sensor.apply(ideal, s);
}

const CameraModel& Renderer::model() const { return d->model; }

const World& Renderer::world() const { return d->world; }

QStringList Renderer::textureErrors() const { return d->bank.errors(); }

}  // namespace retrace::sim
