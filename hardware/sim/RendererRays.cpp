// Casting the ray of one image column: where it meets the walls (and their doors), the boxes and
// the people, sorted far to near for painting.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hardware/sim/RendererImpl.h"

namespace retrace::sim {

using render::BoxGeom;
using render::CylinderPart;
using render::DoorGeom;
using render::Hit;
using render::kNear_m;
using render::Segment;
using render::WallGeom;

namespace {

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

}  // namespace retrace::sim
