// Painting the columns of a frame: ceiling, floor and every surface a column's ray meets (exact
// per-pixel projection, filtered textures, antialiased edges), then the markers.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hardware/sim/RendererImpl.h"

namespace retrace::sim {

using render::DepthSpan;
using render::Hit;
using render::kDegToRad;
using render::kNear_m;
using render::Segment;

namespace {

constexpr float kSkyGrey = 190.0f;

}  // namespace

template <int C>
void Renderer::Impl::paintPlane(float* col, int r0, int r1, const RipTexture& t, double cx,
                                double cz, double dx, double dz, float planeHeight_m,
                                float lateral_m) const {
  const float invTile = 1.0f / t.tileMetres();
  const float tpm = t.texelsPerMetre();
  const float adx = float(std::abs(dx)), adz = float(std::abs(dz));
  const float invHf = float(1.0 / (planeHeight_m * scene.fy_px));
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
  const int H = scene.height;
  const float cy = float(scene.cy_px), fy = float(scene.fy_px);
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
  const int W = scene.width, H = scene.height;
  columns.create(W, H, CV_32FC(C));
  const double heading = pose.heading_deg * kDegToRad;
  const double fx = std::sin(heading), fz = std::cos(heading);   // forward
  const double rx = std::cos(heading), rz = -std::sin(heading);  // right
  const double cx = pose.x_m, cz = pose.z_m;
  const double ex = rx / scene.fx_px, ez = rz / scene.fx_px;  // ray change per column
  const float lateral = float(1.0 / scene.fx_px);
  const float cyF = float(scene.cy_px), fyF = float(scene.fy_px);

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
  const int firstFloorRow = std::clamp(int(std::ceil(scene.cy_px - 1e-9)), 0, H);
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
    const double u0 = scene.cx_px + scene.fx_px * xc / zc;
    const double v0 = scene.cy_px + scene.fy_px * yc / zc;
    const double ru = scene.fx_px * m.radius_m / zc, rv = scene.fy_px * m.radius_m / zc;
    const double rMean = 0.5 * (ru + rv);
    const int u1 = std::max(0, int(std::floor(u0 - ru - 1.5)));
    const int u2 = std::min(scene.width - 1, int(std::ceil(u0 + ru + 1.5)));
    const int v1 = std::max(0, int(std::floor(v0 - rv - 1.5)));
    const int v2 = std::min(scene.height - 1, int(std::ceil(v0 + rv + 1.5)));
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

const cv::Mat& Renderer::Impl::renderIdealInto(const Pose2D& pose, double t_s) {
  if (channels == 1) {
    renderScene<1>(pose, t_s, columns);
  } else {
    renderScene<3>(pose, t_s, columns);
  }
  if (!tilted) {
    cv::transpose(columns, ideal);
    return ideal;
  }
  // A rotation about the optical centre is a homography: the tilted camera's view is the level
  // scene image warped (exact up to the bilinear interpolation).
  cv::transpose(columns, sceneImage);
  cv::warpPerspective(sceneImage, ideal, cv::Mat(sceneFromOutput),
                      cv::Size(model.width, model.height), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                      cv::BORDER_REPLICATE);
  return ideal;
}

}  // namespace retrace::sim
