#include "hardware/sim/Renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <vector>

#include "core/vision/MatBufferPool.h"
#include "hardware/sim/SensorModel.h"
#include "hardware/sim/TextureBank.h"
#include "hardware/sim/TextureGenerator.h"

namespace retrace::sim {

namespace {

constexpr double kNear_m = 0.02;
constexpr double kJoin_m = 1e-3;
constexpr float kMaxDepth_m = 1000.0f;
constexpr float kSkyGrey = 190.0f;
constexpr double kDegToRad = std::numbers::pi / 180.0;

/// A vertical rectangle's footprint on the floor: from a along the unit direction w for len.
struct Segment {
  double ax = 0, az = 0;
  double wx = 0, wz = 0;
  double nx = 0, nz = 0;
  double len = 0;
  bool joinedA = false;  ///< another surface continues at this end: no antialiased edge there
  bool joinedB = false;
};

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

bool intersectSegment(const Segment& g, double cx, double cz, double dx, double dz, double ex,
                      double ez, Hit& hit) {
  const double denom = g.nx * dx + g.nz * dz;
  if (std::abs(denom) < 1e-12) return false;
  const double t = (g.nx * (g.ax - cx) + g.nz * (g.az - cz)) / denom;
  if (t < kNear_m) return false;
  const double s = g.wx * (cx + t * dx - g.ax) + g.wz * (cz + t * dz - g.az);
  if ((g.joinedA && s < 0.0) || (g.joinedB && s > g.len)) return false;
  const double dtdu = -t * (g.nx * ex + g.nz * ez) / denom;
  const double dsdu = g.wx * (dtdu * dx + t * ex) + g.wz * (dtdu * dz + t * ez);
  const double ds = std::clamp(std::abs(dsdu), 1e-6, 50.0);
  double a0 = s - 0.5 * ds, a1 = s + 0.5 * ds;
  if (!g.joinedA) a0 = std::max(a0, 0.0);
  if (!g.joinedB) a1 = std::min(a1, g.len);
  const double cov = (a1 - a0) / ds;
  if (cov <= 1e-4) return false;
  hit.depth = t;
  hit.s = float(std::clamp(s, 0.0, g.len));
  hit.ds = float(ds);
  hit.cov = float(std::min(cov, 1.0));
  return true;
}

}  // namespace

struct Renderer::Impl {
  World world;
  RenderOptions options;
  CameraModel model;
  int channels = 1;
  TextureBank bank;
  SensorModel sensor;
  float camH = 0.45f;
  bool hasCeiling = true;
  float ceilH = 2.6f;
  const RipTexture* floorTex = nullptr;
  const RipTexture* ceilTex = nullptr;
  std::vector<WallGeom> walls;
  std::vector<BoxGeom> boxes;
  std::vector<const RipTexture*> actorTex;
  std::vector<float> xn;          ///< (u - cx) / fx per column
  std::vector<float> planeDepth;  ///< floor (below the horizon) or ceiling depth per row
  // Per frame.
  std::vector<CylinderPart> people;
  std::vector<std::array<bool, 4>> frontFacing;
  std::vector<Hit> hits;
  std::vector<std::vector<DepthSpan>> spans;
  cv::Mat columns;  ///< the scene, one row per image column (reused: no allocation per frame)
  cv::Mat ideal;    ///< the scene as an image

  const cv::Mat& renderIdealInto(const Pose2D& pose, double t_s);

  Impl(World w, RenderOptions o);
  void prepareWorld();
  template <int C>
  void renderScene(const Pose2D& pose, double t_s, cv::Mat& columns);
  void collectHits(double cx, double cz, double dx, double dz, double ex, double ez, double t_s);
  template <int C>
  void paintPlane(float* col, int r0, int r1, const RipTexture& t, double cx, double cz, double dx,
                  double dz, float planeHeight_m, float lateral_m) const;
  template <int C>
  void paintHit(float* col, const Hit& h, double cx, double cz, double dx, double dz,
                float lateral_m) const;
  template <int C>
  void drawMarkers(const Pose2D& pose, cv::Mat& columns) const;
  float sceneDepth(int u, int v) const;
};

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

void Renderer::Impl::collectHits(double cx, double cz, double dx, double dz, double ex, double ez,
                                 double t_s) {
  hits.clear();
  Hit hit;
  for (const WallGeom& wall : walls) {
    if (!intersectSegment(wall.seg, cx, cz, dx, dz, ex, ez, hit)) continue;
    hit.y0 = 0.0f;
    hit.y1 = float(wall.height);
    hit.tex = wall.tex;
    hit.bandTop = -1.0f;
    hit.doorCov = 0.0f;
    hit.doorTex = nullptr;
    hit.topY = -1.0f;
    const double a0 = hit.s - 0.5 * hit.ds, a1 = hit.s + 0.5 * hit.ds;
    for (const DoorGeom& door : wall.doors) {
      const double overlap = std::min(a1, door.s1) - std::max(a0, door.s0);
      if (overlap <= 0.0) continue;
      hit.bandTop = float(door.height);
      hit.doorCov = float(std::min(1.0, overlap / hit.ds));
      hit.doorTex = door.door->isOpenAt(t_s) ? nullptr : door.tex;
      hit.doorS = float(std::clamp<double>(hit.s, door.s0, door.s1) - door.s0);
      break;
    }
    hits.push_back(hit);
  }
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const BoxGeom& box = boxes[b];
    int nearest = -1;
    for (int k = 0; k < 4; ++k) {
      if (!frontFacing[b][k]) continue;
      Segment face = box.faces[k];
      face.joinedA = frontFacing[b][(k + 3) % 4];
      face.joinedB = frontFacing[b][(k + 1) % 4];
      if (!intersectSegment(face, cx, cz, dx, dz, ex, ez, hit)) continue;
      hit.y0 = 0.0f;
      hit.y1 = float(box.height);
      hit.tex = box.tex;
      hit.bandTop = -1.0f;
      hit.doorCov = 0.0f;
      hit.topY = -1.0f;
      hits.push_back(hit);
      if (nearest < 0 || hit.depth < hits[std::size_t(nearest)].depth)
        nearest = int(hits.size() - 1);
    }
    if (nearest >= 0 && box.height < camH) {
      // Where the ray leaves the footprint: the far end of the visible top.
      const double ox = cx - box.cx, oz = cz - box.cz;
      const double o[2] = {ox * box.ux + oz * box.uz, ox * box.vx + oz * box.vz};
      const double r[2] = {dx * box.ux + dz * box.uz, dx * box.vx + dz * box.vz};
      const double half[2] = {box.hx, box.hz};
      double tFar = 1e30;
      for (int a = 0; a < 2; ++a) {
        if (std::abs(r[a]) < 1e-12) continue;
        tFar = std::min(tFar, std::max((-half[a] - o[a]) / r[a], (half[a] - o[a]) / r[a]));
      }
      Hit& front = hits[std::size_t(nearest)];
      if (tFar > front.depth && tFar < 1e29) {
        front.topY = float(box.height);
        front.topFar = tFar;
        front.topTex = box.tex;
      }
    }
  }
  const double lateral = std::hypot(ex, ez);
  for (const CylinderPart& p : people) {
    const double qx = p.px - cx, qz = p.pz - cz;
    const double dd = dx * dx + dz * dz;
    const double tc = (qx * dx + qz * dz) / dd;
    if (tc < kNear_m) continue;
    const double perpX = qx - tc * dx, perpZ = qz - tc * dz;
    const double dist = std::hypot(perpX, perpZ);
    const double w = tc * lateral;
    const double cov = std::clamp((p.radius - dist) / w + 0.5, 0.0, 1.0);
    if (cov <= 1e-4) continue;
    double hx, hz, t;
    if (dist < p.radius) {
      t = tc - std::sqrt(p.radius * p.radius - dist * dist) / std::sqrt(dd);
      hx = cx + t * dx;
      hz = cz + t * dz;
    } else {
      t = tc;
      hx = p.px - perpX / dist * p.radius;
      hz = p.pz - perpZ / dist * p.radius;
    }
    if (t < kNear_m) continue;
    double angle = std::atan2(hx - p.px, hz - p.pz) - p.facing_rad;
    angle = std::remainder(angle, 2.0 * std::numbers::pi);
    const double tile = p.tex->tileMetres();
    const double grazing =
        std::sqrt(std::max(0.0625, 1.0 - std::pow(std::min(1.0, dist / p.radius), 2)));
    hit.depth = t;
    hit.s = float((angle / (2.0 * std::numbers::pi) + 0.5) * tile);
    hit.ds = float(w / grazing * tile / (2.0 * std::numbers::pi * p.radius));
    hit.cov = float(cov);
    hit.y0 = float(p.y0);
    hit.y1 = float(p.y1);
    hit.tex = p.tex;
    hit.bandTop = -1.0f;
    hit.doorCov = 0.0f;
    hit.topY = -1.0f;
    hits.push_back(hit);
  }
  // Far to near, for painting.
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.depth > b.depth; });
}

template <int C>
void Renderer::Impl::paintPlane(float* col, int r0, int r1, const RipTexture& t, double cx,
                                double cz, double dx, double dz, float planeHeight_m,
                                float lateral_m) const {
  const float invTile = 1.0f / t.tileMetres();
  const float tpm = t.texelsPerMetre();
  const float adx = float(std::abs(dx)), adz = float(std::abs(dz));
  const float invHf = float(1.0 / (planeHeight_m * model.fy_px));
  const float lx = lateral_m * float(std::abs(dz)), lz = lateral_m * float(std::abs(dx));
  for (int v = r0; v <= r1; ++v) {
    const float z = planeDepth[std::size_t(v)];
    const float along = z * z * invHf;  // metres per row along the ray
    const float u = float(cx + z * dx) * invTile;
    const float w = float(cz + z * dz) * invTile;
    // Footprint: one column step moves along the camera's right, one row step along the ray.
    const float fu = (z * lx + along * adx) * tpm;
    const float fw = (z * lz + along * adz) * tpm;
    sampleTexture<C>(t, u, w, fu, fw, col + v * C);
  }
}

template <int C>
void Renderer::Impl::paintHit(float* col, const Hit& h, double cx, double cz, double dx, double dz,
                              float lateral_m) const {
  const int H = model.height;
  const float cy = float(model.cy_px), fy = float(model.fy_px);
  float tmp[C];
  if (h.topY >= 0.0f) {
    // The box top, exact per pixel like the floor.
    const float drop = camH - h.topY;
    const float vFar = cy + fy * drop / float(h.topFar);
    const float vNear = cy + fy * drop / float(h.depth);
    const int r0 = std::max(0, int(std::ceil(vFar - 0.5f)));
    const int r1 = std::min(H - 1, int(std::floor(vNear + 0.5f)));
    const RipTexture& t = *h.topTex;
    const float invTile = 1.0f / t.tileMetres(), tpm = t.texelsPerMetre();
    for (int v = r0; v <= r1; ++v) {
      const float dv = float(v) - cy;
      if (dv <= 0.0f) continue;
      const float z = drop * fy / dv;
      const float covV = std::clamp(
          std::min(float(v) + 0.5f, vNear) - std::max(float(v) - 0.5f, vFar), 0.0f, 1.0f);
      const float alpha = covV * h.cov;
      const float fp = (z * lateral_m + z * z / (drop * fy)) * tpm;
      sampleTexture<C>(t, float(cx + z * dx) * invTile, float(cz + z * dz) * invTile, fp, fp, tmp);
      float* p = col + v * C;
      if (alpha >= 1.0f) {
        for (int c = 0; c < C; ++c) p[c] = tmp[c];
      } else {
        for (int c = 0; c < C; ++c) p[c] += alpha * (tmp[c] - p[c]);
      }
    }
  }
  const float z = float(h.depth);
  const float y1 = std::min(h.y1, ceilH);
  const float zf = z / fy;  // metres per row
  const float vTop = cy + (camH - y1) / zf;
  const float vBot = cy + (camH - h.y0) / zf;
  const int r0 = std::max(0, int(std::ceil(vTop - 0.5f)));
  const int r1 = std::min(H - 1, int(std::floor(vBot + 0.5f)));
  const RipTexture& t = *h.tex;
  const float invTile = 1.0f / t.tileMetres();
  const float su = h.s * invTile;
  const float fu = h.ds * t.texelsPerMetre();
  const float fv = zf * t.texelsPerMetre();
  const RipTexture* door = h.doorTex;
  const float doorU = door ? h.doorS / door->tileMetres() : 0.0f;
  const float doorFu = door ? h.ds * door->texelsPerMetre() : 0.0f;
  const float doorFv = door ? zf * door->texelsPerMetre() : 0.0f;
  for (int v = r0; v <= r1; ++v) {
    const float fv0 = float(v);
    const float covV = std::min(fv0 + 0.5f, vBot) - std::max(fv0 - 0.5f, vTop);
    if (covV <= 0.0f) continue;
    float alpha = h.cov * std::min(covV, 1.0f);
    const float y = camH - (fv0 - cy) * zf;
    sampleTexture<C>(t, su, -y * invTile, fu, fv, tmp);
    if (y < h.bandTop) {
      if (door) {
        float panel[C];
        sampleTexture<C>(*door, doorU, -y / door->tileMetres(), doorFu, doorFv, panel);
        for (int c = 0; c < C; ++c) tmp[c] += h.doorCov * (panel[c] - tmp[c]);
      } else {
        alpha *= 1.0f - h.doorCov;
      }
    }
    float* p = col + v * C;
    if (alpha >= 1.0f) {
      // Opaque: overwrite (rows hidden by the nearest opaque hit were never painted before).
      for (int c = 0; c < C; ++c) p[c] = tmp[c];
    } else {
      for (int c = 0; c < C; ++c) p[c] += alpha * (tmp[c] - p[c]);
    }
  }
}

template <int C>
void Renderer::Impl::renderScene(const Pose2D& pose, double t_s, cv::Mat& columns) {
  const int W = model.width, H = model.height;
  columns.create(W, H, CV_32FC(C));
  const double heading = pose.heading_deg * kDegToRad;
  const double fx = std::sin(heading), fz = std::cos(heading);   // forward
  const double rx = std::cos(heading), rz = -std::sin(heading);  // right
  const double cx = pose.x_m, cz = pose.z_m;
  const double ex = rx / model.fx_px, ez = rz / model.fx_px;  // ray change per column
  const float lateral = float(1.0 / model.fx_px);
  const float cyF = float(model.cy_px), fyF = float(model.fy_px);

  for (std::size_t b = 0; b < boxes.size(); ++b) {
    for (int k = 0; k < 4; ++k) {
      const Segment& f = boxes[b].faces[k];
      const double mx = f.ax + 0.5 * f.len * f.wx - cx, mz = f.az + 0.5 * f.len * f.wz - cz;
      frontFacing[b][k] = boxes[b].normals[k][0] * mx + boxes[b].normals[k][1] * mz < 0.0;
    }
  }
  people.clear();
  for (std::size_t i = 0; i < world.actors.size(); ++i) {
    const Actor& a = world.actors[i];
    const Vec2 p = a.positionAt(t_s);
    const Vec2 before = a.positionAt(t_s - 0.25);
    double facing = 0.0;
    if (std::hypot(p.x - before.x, p.z - before.z) > 1e-6) {
      facing = std::atan2(p.x - before.x, p.z - before.z);
    } else if (a.path.size() >= 2) {
      facing = std::atan2(a.path[1].x - a.path[0].x, a.path[1].z - a.path[0].z);
    }
    const double head = 0.15 * a.height_m;
    people.push_back({p.x, p.z, a.radius_m, 0.0, a.height_m - head, facing, actorTex[i]});
    people.push_back(
        {p.x, p.z, 0.42 * a.radius_m, a.height_m - head, a.height_m, facing, actorTex[i]});
  }
  const bool wantSpans = !world.markers.empty();
  if (wantSpans) {
    spans.resize(std::size_t(W));
    for (auto& list : spans) list.clear();
  }

  // The first row of the floor (the horizon row goes to the floor when cy is a pixel centre).
  const int firstFloorRow = std::clamp(int(std::ceil(model.cy_px - 1e-9)), 0, H);
  for (int u = 0; u < W; ++u) {
    float* col = columns.ptr<float>(u);
    const double dx = fx + xn[std::size_t(u)] * rx, dz = fz + xn[std::size_t(u)] * rz;
    collectHits(cx, cz, dx, dz, ex, ez, t_s);

    // The nearest hit that hides everything behind it from the floor to the ceiling.
    int first = 0;
    int ceilEnd = firstFloorRow - 1, floorStart = firstFloorRow;
    for (int i = int(hits.size()) - 1; i >= 0 && hasCeiling; --i) {
      const Hit& h = hits[std::size_t(i)];
      const bool opaque = h.cov >= 1.0f && h.y0 <= 0.0f && h.y1 >= ceilH &&
                          !(h.doorCov > 0.0f && h.doorTex == nullptr);
      if (!opaque) continue;
      first = i;
      const float zf = float(h.depth) / fyF;
      ceilEnd = std::min(ceilEnd, int(std::floor(cyF + (camH - ceilH) / zf + 0.5f)));
      floorStart = std::max(floorStart, int(std::ceil(cyF + camH / zf - 0.5f)));
      break;
    }
    if (hasCeiling) {
      paintPlane<C>(col, 0, std::min(ceilEnd, H - 1), *ceilTex, cx, cz, dx, dz, ceilH - camH,
                    lateral);
    } else {
      for (int v = 0; v < firstFloorRow * C; ++v) col[v] = kSkyGrey;
    }
    paintPlane<C>(col, std::max(floorStart, 0), H - 1, *floorTex, cx, cz, dx, dz, camH, lateral);
    for (std::size_t i = std::size_t(first); i < hits.size(); ++i) {
      paintHit<C>(col, hits[i], cx, cz, dx, dz, lateral);
    }
    if (wantSpans) {
      auto& list = spans[std::size_t(u)];
      for (std::size_t i = hits.size(); i-- > std::size_t(first);) {  // near to far
        const Hit& h = hits[i];
        if (h.cov < 0.5f) continue;
        const float zf = float(h.depth) / fyF;
        const float top = h.topY >= 0.0f ? cyF + fyF * (camH - h.topY) / float(h.topFar)
                                         : cyF + (camH - std::min(h.y1, ceilH)) / zf;
        list.push_back({float(h.depth), top, cyF + (camH - h.y0) / zf});
      }
    }
  }
  drawMarkers<C>(pose, columns);
}

float Renderer::Impl::sceneDepth(int u, int v) const {
  for (const DepthSpan& s : spans[std::size_t(u)]) {
    if (float(v) >= s.vTop && float(v) <= s.vBot) return s.depth;
  }
  return planeDepth[std::size_t(v)];
}

template <int C>
void Renderer::Impl::drawMarkers(const Pose2D& pose, cv::Mat& columns) const {
  const double heading = pose.heading_deg * kDegToRad;
  const double fx = std::sin(heading), fz = std::cos(heading);
  const double rx = std::cos(heading), rz = -std::sin(heading);
  for (const Marker& m : world.markers) {
    const double px = m.x_m - pose.x_m, pz = m.z_m - pose.z_m;
    const double zc = px * fx + pz * fz;
    if (zc < kNear_m) continue;
    const double xc = px * rx + pz * rz;
    const double yc = camH - m.y_m;
    // A disc facing the camera (parallel to the image plane) projects to an exact ellipse.
    const double u0 = model.cx_px + model.fx_px * xc / zc;
    const double v0 = model.cy_px + model.fy_px * yc / zc;
    const double ru = model.fx_px * m.radius_m / zc, rv = model.fy_px * m.radius_m / zc;
    const double rMean = 0.5 * (ru + rv);
    const int u1 = std::max(0, int(std::floor(u0 - ru - 1.5)));
    const int u2 = std::min(model.width - 1, int(std::ceil(u0 + ru + 1.5)));
    const int v1 = std::max(0, int(std::floor(v0 - rv - 1.5)));
    const int v2 = std::min(model.height - 1, int(std::ceil(v0 + rv + 1.5)));
    for (int u = u1; u <= u2; ++u) {
      float* col = const_cast<float*>(columns.ptr<float>(u));
      for (int v = v1; v <= v2; ++v) {
        const double e = std::hypot((u - u0) / ru, (v - v0) / rv);
        const double cov = std::clamp(0.5 - (e - 1.0) * rMean, 0.0, 1.0);
        if (cov <= 0.0) continue;
        if (zc > sceneDepth(u, v) + 0.01) continue;  // hidden (a marker on a wall is visible)
        for (int c = 0; c < C; ++c) col[v * C + c] *= float(1.0 - cov);
      }
    }
  }
}

Renderer::Renderer(World world, RenderOptions options)
    : d(std::make_unique<Impl>(std::move(world), options)) {
  vision::installMatBufferPool();
}

Renderer::~Renderer() = default;

const cv::Mat& Renderer::Impl::renderIdealInto(const Pose2D& pose, double t_s) {
  if (channels == 1) {
    renderScene<1>(pose, t_s, columns);
  } else {
    renderScene<3>(pose, t_s, columns);
  }
  cv::transpose(columns, ideal);
  return ideal;
}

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
