#pragma once

#include <QString>
#include <QStringList>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "hardware/sim/World.h"

namespace cv {
class Mat;
}

namespace retrace::sim {

/// One texture tile prepared for filtered sampling: a rip-map (every combination of halving the
/// width lx times and the height ly times), so that the filter footprint can differ along the two
/// texture axes (walls seen at grazing angles stay sharp vertically without shimmering
/// horizontally). Internal to the renderer; sampling is inline for speed.
class RipTexture {
 public:
  /// `bgr` is a square CV_8UC3 tile whose side is a power of two.
  RipTexture(const cv::Mat& bgr, int channels, double tile_m, int mirrorMask, std::uint64_t seed);

  int channels() const { return channels_; }
  int levels() const { return levels_; }
  float tileMetres() const { return tile_m_; }
  float texelsPerMetre() const { return texelsPerMetre_; }
  int mirrorMask() const { return mirrorMask_; }
  std::uint32_t seed() const { return seed_; }
  int side() const { return side_; }
  const std::uint8_t* level(int lx, int ly) const {
    return data_.data() + offsets_[std::size_t(lx * levels_ + ly)];
  }

 private:
  int channels_;
  int side_;
  int levels_;  ///< per axis: log2(side) + 1
  float tile_m_;
  float texelsPerMetre_;
  int mirrorMask_;
  std::uint32_t seed_;
  std::vector<std::uint8_t> data_;
  std::vector<std::size_t> offsets_;
};

/// The textures of one world, generated once and shared by the surfaces that use them (a wall
/// with "repeat_of" gets its model's texture).
class TextureBank {
 public:
  TextureBank(std::uint32_t worldSeed, int channels);
  ~TextureBank();

  /// The prepared texture of a surface; generated on first use.
  const RipTexture* get(const TextureSpec& spec);
  /// The texture of a walking person.
  const RipTexture* person(std::uint64_t seed, double height_m);
  /// Problems met while generating (an image that could not be read), one line each.
  const QStringList& errors() const { return errors_; }

 private:
  using Key = std::tuple<int, std::uint32_t, QString, double>;
  std::uint32_t worldSeed_;
  int channels_;
  std::map<Key, std::unique_ptr<RipTexture>> textures_;
  std::map<std::uint64_t, std::unique_ptr<RipTexture>> people_;
  QStringList errors_;
};

// ---- Sampling (inline: the inner loop of the renderer) -------------------------------------

/// The two rip-map levels that bracket a footprint along one axis and the blend between them.
struct AxisLevel {
  int l0 = 0;
  int l1 = 0;
  float f = 0.0f;
};

/// log2 approximation (continuous and monotonic, error < 0.01), enough to choose mip levels.
inline float fastLog2(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  const float e = float(int(bits >> 23) - 127);
  bits = (bits & 0x007FFFFFu) | 0x3F800000u;
  float m;
  std::memcpy(&m, &bits, sizeof m);
  m -= 1.0f;
  return e + m * (1.3465553f - 0.34655533f * m);
}

/// Level for a footprint of `texels` texels of level 0 along one axis.
inline AxisLevel axisLevel(float texels, int levels) {
  AxisLevel a;
  if (!(texels > 1.0f)) return a;  // magnification (or NaN): level 0
  const float lod = fastLog2(texels);
  const int maxLevel = levels - 1;
  const int l = int(lod);
  if (l >= maxLevel) {
    a.l0 = a.l1 = maxLevel;
    return a;
  }
  // "Brilinear": blend the two levels only in the middle half of the interval; the result is
  // still continuous in the footprint (no popping), and most samples read a single level.
  const float f = 2.0f * (lod - float(l)) - 0.5f;
  if (f <= 0.0f) {
    a.l0 = a.l1 = l;
  } else if (f >= 1.0f) {
    a.l0 = a.l1 = l + 1;
  } else {
    a.l0 = l;
    a.l1 = l + 1;
    a.f = f;
  }
  return a;
}

/// Integer floor for values well inside the int range.
inline int floorInt(float v) {
  const int i = int(v);
  return i - (v < float(i) ? 1 : 0);
}

inline std::uint32_t tileHash(int i, int j, std::uint32_t seed) {
  std::uint32_t h = std::uint32_t(i) * 0x8DA6B343u ^ std::uint32_t(j) * 0xD8163841u ^ seed;
  h ^= h >> 13;
  h *= 0x5BD1E995u;
  return h ^ (h >> 15);
}

/// Reduces tile coordinates to [0, 1), mirroring tiles as the texture's mirror mask asks.
inline void wrapTile(const RipTexture& t, float& u, float& v) {
  const int i = floorInt(u);
  const int j = floorInt(v);
  u -= float(i);
  v -= float(j);
  if (t.mirrorMask()) {
    const std::uint32_t h = tileHash(i, j, t.seed());
    if ((t.mirrorMask() & 1) && (h & 1)) u = 1.0f - u;
    if ((t.mirrorMask() & 2) && (h & 2)) v = 1.0f - v;
    if (u >= 1.0f) u = 0.0f;
    if (v >= 1.0f) v = 0.0f;
  }
}

/// Bilinear sample of one level at tile coordinates (u, v) in [0, 1), added with `weight`.
template <int C>
inline void bilinearAdd(const RipTexture& t, int lx, int ly, float u, float v, float weight,
                        float* out) {
  const int w = t.side() >> lx;
  const int h = t.side() >> ly;
  const std::uint8_t* img = t.level(lx, ly);
  const float fx = u * float(w) + (float(w) - 0.5f);
  const float fy = v * float(h) + (float(h) - 0.5f);
  const int ix = int(fx);
  const int iy = int(fy);
  const float ax = fx - float(ix);
  const float ay = fy - float(iy);
  const int x0 = ix & (w - 1), x1 = (ix + 1) & (w - 1);
  const int y0 = iy & (h - 1), y1 = (iy + 1) & (h - 1);
  const std::uint8_t* r0 = img + std::size_t(y0) * std::size_t(w) * C;
  const std::uint8_t* r1 = img + std::size_t(y1) * std::size_t(w) * C;
  const float w00 = (1.0f - ax) * (1.0f - ay) * weight, w10 = ax * (1.0f - ay) * weight;
  const float w01 = (1.0f - ax) * ay * weight, w11 = ax * ay * weight;
  for (int c = 0; c < C; ++c) {
    out[c] +=
        w00 * r0[x0 * C + c] + w10 * r0[x1 * C + c] + w01 * r1[x0 * C + c] + w11 * r1[x1 * C + c];
  }
}

/// Filtered sample at tile coordinates (u, v) (any real values: the tile repeats) with the
/// footprint of one pixel given in level-0 texels along each axis.
template <int C>
inline void sampleTexture(const RipTexture& t, float u, float v, float footprintU, float footprintV,
                          float* out) {
  wrapTile(t, u, v);
  const AxisLevel ax = axisLevel(footprintU, t.levels());
  const AxisLevel ay = axisLevel(footprintV, t.levels());
  for (int c = 0; c < C; ++c) out[c] = 0.0f;
  bilinearAdd<C>(t, ax.l0, ay.l0, u, v, (1.0f - ax.f) * (1.0f - ay.f), out);
  if (ax.f > 0.0f) bilinearAdd<C>(t, ax.l1, ay.l0, u, v, ax.f * (1.0f - ay.f), out);
  if (ay.f > 0.0f) {
    bilinearAdd<C>(t, ax.l0, ay.l1, u, v, (1.0f - ax.f) * ay.f, out);
    if (ax.f > 0.0f) bilinearAdd<C>(t, ax.l1, ay.l1, u, v, ax.f * ay.f, out);
  }
}

}  // namespace retrace::sim
