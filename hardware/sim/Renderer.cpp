#include "hardware/sim/Renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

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
        m.k1 = options.distortion ? spec.radial_k1 : 0.0;
        return m;
      }()),
      channels(options.color.value_or(world.camera.color) ? 3 : 1),
      bank(world.seed, channels),
      sensor(model) {
  prepareWorld();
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

  const int w = model.width, h = model.height;
  xn.resize(std::size_t(w));
  for (int u = 0; u < w; ++u) xn[std::size_t(u)] = float((u - model.cx_px) / model.fx_px);
  planeDepth.resize(std::size_t(h));
  for (int v = 0; v < h; ++v) {
    const double dv = v - model.cy_px;
    double z = kMaxDepth_m;
    if (dv > 1e-9)
      z = camH * model.fy_px / dv;
    else if (dv < -1e-9 && hasCeiling)
      z = (ceilH - camH) * model.fy_px / -dv;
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
