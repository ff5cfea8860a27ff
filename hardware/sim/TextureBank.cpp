#include "hardware/sim/TextureBank.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hardware/Logging.h"
#include "hardware/sim/TextureGenerator.h"

namespace retrace::sim {

namespace {

cv::Mat halveX(const cv::Mat& src) {
  cv::Mat dst(src.rows, std::max(1, src.cols / 2), src.type());
  const int cn = src.channels();
  for (int y = 0; y < src.rows; ++y) {
    const uchar* s = src.ptr<uchar>(y);
    uchar* d = dst.ptr<uchar>(y);
    for (int x = 0; x < dst.cols; ++x) {
      for (int c = 0; c < cn; ++c) {
        d[x * cn + c] = uchar((s[2 * x * cn + c] + s[(2 * x + 1) * cn + c] + 1) / 2);
      }
    }
  }
  return dst;
}

cv::Mat halveY(const cv::Mat& src) {
  cv::Mat dst(std::max(1, src.rows / 2), src.cols, src.type());
  const int n = src.cols * src.channels();
  for (int y = 0; y < dst.rows; ++y) {
    const uchar* a = src.ptr<uchar>(2 * y);
    const uchar* b = src.ptr<uchar>(2 * y + 1);
    uchar* d = dst.ptr<uchar>(y);
    for (int i = 0; i < n; ++i) d[i] = uchar((a[i] + b[i] + 1) / 2);
  }
  return dst;
}

}  // namespace

RipTexture::RipTexture(const cv::Mat& bgr, int channels, double tile_m, int mirrorMask,
                       std::uint64_t seed)
    : channels_(channels),
      side_(bgr.cols),
      tile_m_(float(tile_m)),
      texelsPerMetre_(float(bgr.cols / tile_m)),
      mirrorMask_(mirrorMask),
      seed_(std::uint32_t(seed ^ (seed >> 32))) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.cols == bgr.rows && (bgr.cols & (bgr.cols - 1)) == 0);
  levels_ = 1;
  while ((1 << (levels_ - 1)) < side_) ++levels_;
  cv::Mat base;
  if (channels == 1) {
    cv::cvtColor(bgr, base, cv::COLOR_BGR2GRAY);
  } else {
    base = bgr.clone();
  }
  offsets_.resize(std::size_t(levels_ * levels_));
  std::size_t total = 0;
  for (int lx = 0; lx < levels_; ++lx) {
    for (int ly = 0; ly < levels_; ++ly) {
      offsets_[std::size_t(lx * levels_ + ly)] = total;
      total += std::size_t(side_ >> lx) * std::size_t(side_ >> ly) * std::size_t(channels);
    }
  }
  data_.resize(total);
  cv::Mat column = base;
  for (int lx = 0; lx < levels_; ++lx) {
    if (lx > 0) column = halveX(column);
    cv::Mat level = column;
    for (int ly = 0; ly < levels_; ++ly) {
      if (ly > 0) level = halveY(level);
      CV_Assert(level.isContinuous());
      std::memcpy(data_.data() + offsets_[std::size_t(lx * levels_ + ly)], level.data,
                  level.total() * level.elemSize());
    }
  }
}

TextureBank::TextureBank(std::uint32_t worldSeed, int channels)
    : worldSeed_(worldSeed), channels_(channels) {}

TextureBank::~TextureBank() = default;

const RipTexture* TextureBank::get(const TextureSpec& spec) {
  const double tile_m = spec.tile_m > 0.0 ? spec.tile_m : defaultTileMetres(spec.kind);
  const Key key{int(spec.kind), spec.seed,
                spec.kind == TextureKind::Image ? spec.imagePath : QString(), tile_m};
  auto it = textures_.find(key);
  if (it != textures_.end()) return it->second.get();
  QString error;
  const cv::Mat tile = generateTexture(spec, worldSeed_, &error);
  if (!error.isEmpty()) {
    qCWarning(lcSim).noquote() << error;
    errors_ << error;
  }
  auto texture = std::make_unique<RipTexture>(tile, channels_, tile_m, tileMirrorMask(spec.kind),
                                              mixSeed(worldSeed_, spec.seed));
  const RipTexture* result = texture.get();
  textures_.emplace(key, std::move(texture));
  return result;
}

const RipTexture* TextureBank::person(std::uint64_t seed, double height_m) {
  auto it = people_.find(seed);
  if (it != people_.end()) return it->second.get();
  const cv::Mat tile = generatePersonTexture(mixSeed(worldSeed_, seed), height_m);
  auto texture = std::make_unique<RipTexture>(tile, channels_, height_m, 0, seed);
  const RipTexture* result = texture.get();
  people_.emplace(seed, std::move(texture));
  return result;
}

}  // namespace retrace::sim
