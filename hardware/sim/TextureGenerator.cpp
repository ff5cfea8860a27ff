#include "hardware/sim/TextureGenerator.h"

#include <QCoreApplication>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/ImageDecoder.h"
#include "hardware/sim/TextureDrawing.h"

namespace retrace::sim {

using texture::drawPhoto;
using texture::drawShapes;
using texture::drawText;
using texture::fractalNoise;
using texture::jitter;
using texture::modulate;
using texture::paint;
using texture::paintColour;
using texture::randomColour;

namespace {

constexpr double kTexelsPerMetre = 256.0;
constexpr int kMaxSide = 1024;

int sideFor(double tile_m, int minSide = 64) {
  int side = minSide;
  while (side < kMaxSide && side < tile_m * kTexelsPerMetre) side *= 2;
  return side;
}

cv::Mat posters(cv::RNG& rng, int side, double tile_m) {
  cv::Mat img = paint(rng, side, paintColour(rng), 0.04);
  const double pxPerM = side / tile_m;
  // Row of a height above the floor (the tile's bottom row is the floor).
  auto rowAt = [&](double y_m) { return int(std::lround(side - y_m * pxPerM)); };
  const cv::Rect canvas(0, 0, side, side);
  double x_m = rng.uniform(0.05, 0.3);
  while (x_m < tile_m - 0.3) {
    const double w_m = std::min(rng.uniform(0.3, 1.1), tile_m - 0.05 - x_m);
    const double h_m = rng.uniform(0.35, 1.0);
    const double bottom_m = rng.uniform(0.35, 1.9 - h_m + 0.35);
    cv::Rect r(int(x_m * pxPerM), rowAt(bottom_m + h_m), int(w_m * pxPerM), int(h_m * pxPerM));
    r &= canvas;
    if (r.width > 12 && r.height > 12) {
      const cv::Vec3b frame =
          rng.uniform(0, 2) ? cv::Vec3b(30, 30, 30) : randomColour(rng, 20, 120);
      const cv::Vec3b paper =
          rng.uniform(0, 3) ? cv::Vec3b(235, 240, 240) : randomColour(rng, 120, 250);
      cv::rectangle(img, r, cv::Scalar(frame[0], frame[1], frame[2]), cv::FILLED);
      const int border = std::max(2, int(0.02 * pxPerM));
      cv::Rect inner(r.x + border, r.y + border, r.width - 2 * border, r.height - 2 * border);
      if (inner.width > 8 && inner.height > 8) {
        cv::rectangle(img, inner, cv::Scalar(paper[0], paper[1], paper[2]), cv::FILLED);
        // A poster: a photo on top, text below, or shapes and text.
        const int photoH = inner.height * rng.uniform(30, 60) / 100;
        const cv::Rect top(inner.x + 3, inner.y + 3, inner.width - 6, photoH - 3);
        const cv::Rect bottom(inner.x, inner.y + photoH, inner.width, inner.height - photoH);
        const int layout = rng.uniform(0, 3);
        if (top.width > 4 && top.height > 4) {
          if (layout == 0)
            drawShapes(img, rng, top);
          else
            drawPhoto(img, rng, top);
        }
        const cv::Vec3b ink = rng.uniform(0, 2) ? cv::Vec3b(20, 20, 20) : randomColour(rng, 0, 120);
        if (layout == 2) drawShapes(img, rng, bottom);
        drawText(img, rng, bottom, ink);
      }
    }
    x_m += w_m + rng.uniform(0.1, 0.6);
  }
  // Small fixtures between the posters: light switches, signs, sockets.
  for (int i = rng.uniform(2, 6); i > 0; --i) {
    const cv::Point p(rng.uniform(0, side), rowAt(rng.uniform(0.25, 1.4)));
    const cv::Vec3b c = rng.uniform(0, 2) ? cv::Vec3b(245, 245, 245) : randomColour(rng);
    const int s = int(rng.uniform(0.05, 0.12) * pxPerM);
    cv::rectangle(img, cv::Rect(p.x, p.y, s, s * 3 / 2) & canvas, cv::Scalar(c[0], c[1], c[2]),
                  cv::FILLED, cv::LINE_AA);
    cv::rectangle(img, cv::Rect(p.x, p.y, s, s * 3 / 2) & canvas, cv::Scalar(60, 60, 60), 1,
                  cv::LINE_AA);
  }
  // A skirting board along the floor.
  const cv::Vec3b skirt = jitter(rng, cv::Vec3b(70, 80, 90), 20);
  cv::rectangle(img, cv::Rect(0, rowAt(0.1), side, side - rowAt(0.1)),
                cv::Scalar(skirt[0], skirt[1], skirt[2]), cv::FILLED);
  return img;
}

cv::Mat brick(cv::RNG& rng, int side) {
  const cv::Vec3b mortar = jitter(rng, cv::Vec3b(145, 152, 158), 10);
  cv::Mat img(side, side, CV_8UC3, cv::Scalar(mortar[0], mortar[1], mortar[2]));
  const cv::Vec3b base = jitter(rng, cv::Vec3b(60, 80, 150), 20);
  const int perRow = 8;  // even, so that mirroring a tile in x keeps the bond
  const int rows = 32;
  const int bw = side / perRow;
  const int bh = side / rows;
  const int gap = std::max(2, side / 256);
  for (int r = 0; r < rows; ++r) {
    const int offset = (r % 2) * bw / 2;
    for (int k = -1; k < perRow; ++k) {
      const cv::Vec3b c = jitter(rng, base, 20);
      const int x0 = k * bw + offset;
      for (int y = r * bh + gap / 2; y < (r + 1) * bh - (gap + 1) / 2; ++y) {
        for (int x = x0 + gap / 2; x < x0 + bw - (gap + 1) / 2; ++x) {
          img.at<cv::Vec3b>(y, (x + side) % side) = c;
        }
      }
    }
  }
  modulate(img, fractalNoise(rng, side, 16, 16, 3, 0.5), 0.12);
  // Stains and chips so that bricks differ at every scale.
  for (int i = 0; i < 20; ++i) {
    const cv::Vec3b c = jitter(rng, i % 2 ? cv::Vec3b(40, 45, 60) : cv::Vec3b(170, 180, 200), 20);
    cv::circle(img, cv::Point(rng.uniform(0, side), rng.uniform(0, side)), rng.uniform(1, 5),
               cv::Scalar(c[0], c[1], c[2]), cv::FILLED, cv::LINE_AA);
  }
  return img;
}

cv::Mat wood(cv::RNG& rng, int side) {
  cv::Mat grain = fractalNoise(rng, side, 16, 2, 4, 0.55);
  cv::Mat fine = fractalNoise(rng, side, 64, 4, 2, 0.5);
  const cv::Vec3b base = jitter(rng, cv::Vec3b(60, 105, 150), 20);
  cv::Mat img(side, side, CV_8UC3);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const float g = grain.at<float>(y, x);
      const float rings = 0.5f + 0.5f * std::sin(40.0f * g + 6.0f * fine.at<float>(y, x));
      const float f = 0.65f + 0.5f * rings * g;
      cv::Vec3b p;
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(base[c] * f);
      img.at<cv::Vec3b>(y, x) = p;
    }
  }
  // Plank joints and a few knots.
  const int planks = 4;
  for (int k = 0; k < planks; ++k) {
    cv::line(img, cv::Point(k * side / planks, 0), cv::Point(k * side / planks, side - 1),
             cv::Scalar(25, 40, 60), std::max(1, side / 200));
  }
  for (int i = rng.uniform(3, 8); i > 0; --i) {
    cv::ellipse(img, cv::Point(rng.uniform(0, side), rng.uniform(0, side)),
                cv::Size(rng.uniform(3, 8), rng.uniform(6, 16)), 0, 0, 360, cv::Scalar(30, 50, 80),
                cv::FILLED, cv::LINE_AA);
  }
  return img;
}

cv::Mat noise(cv::RNG& rng, int side) {
  cv::Mat n = fractalNoise(rng, side, 8, 8, 5, 0.5);
  cv::Mat m = fractalNoise(rng, side, 4, 4, 3, 0.5);
  const cv::Vec3b a = randomColour(rng, 10, 120), b = randomColour(rng, 140, 250);
  cv::Mat img(side, side, CV_8UC3);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const float t = std::clamp(
          0.5f + 2.2f * (n.at<float>(y, x) - 0.5f) + 0.3f * (m.at<float>(y, x) - 0.5f), 0.0f, 1.0f);
      cv::Vec3b p;
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<uchar>(a[c] * (1 - t) + b[c] * t);
      img.at<cv::Vec3b>(y, x) = p;
    }
  }
  return img;
}

cv::Mat carpet(cv::RNG& rng, int side) {
  const cv::Vec3b base = jitter(rng, cv::Vec3b(95, 85, 80), 20);
  cv::Mat img(side, side, CV_8UC3, cv::Scalar(base[0], base[1], base[2]));
  modulate(img, fractalNoise(rng, side, 32, 32, 4, 0.8), 0.35);
  modulate(img, fractalNoise(rng, side, 4, 4, 2, 0.5), 0.15);
  cv::Mat speckle(side, side, CV_16SC3);
  rng.fill(speckle, cv::RNG::NORMAL, 0.0, 14.0);
  cv::Mat img16;
  img.convertTo(img16, CV_16SC3);
  img16 += speckle;
  img16.convertTo(img, CV_8UC3);
  return img;
}

cv::Mat ceilingTiles(cv::RNG& rng, int side) {
  const int tiles = 4;  // per side of the texture tile
  const int ts = side / tiles;
  const int bar = std::max(2, side / 200);
  cv::Mat img(side, side, CV_8UC3);
  const cv::Vec3b base = jitter(rng, cv::Vec3b(225, 228, 230), 8);
  for (int ty = 0; ty < tiles; ++ty) {
    for (int tx = 0; tx < tiles; ++tx) {
      const cv::Rect r(tx * ts, ty * ts, ts, ts);
      cv::Mat tile = img(r);
      const int kind = rng.uniform(0, 10);
      if (kind == 0) {  // a light
        tile.setTo(cv::Scalar(250, 250, 250));
        for (int k = 1; k < 4; ++k) {
          cv::line(tile, cv::Point(k * ts / 4, bar * 3), cv::Point(k * ts / 4, ts - bar * 3),
                   cv::Scalar(200, 205, 210), 2, cv::LINE_AA);
        }
      } else if (kind == 1) {  // a vent
        tile.setTo(cv::Scalar(190, 195, 200));
        for (int k = 2; k < 14; ++k) {
          cv::line(tile, cv::Point(ts / 6, k * ts / 16), cv::Point(ts * 5 / 6, k * ts / 16),
                   cv::Scalar(90, 95, 100), 2, cv::LINE_AA);
        }
      } else {  // acoustic tile with fissures, each tile different
        const cv::Vec3b c = jitter(rng, base, 10);
        tile.setTo(cv::Scalar(c[0], c[1], c[2]));
        for (int i = rng.uniform(30, 90); i > 0; --i) {
          const cv::Point p(rng.uniform(0, ts), rng.uniform(0, ts));
          const int shade = rng.uniform(120, 200);
          if (rng.uniform(0, 3) == 0) {
            cv::line(tile, p, p + cv::Point(rng.uniform(-6, 7), rng.uniform(-6, 7)),
                     cv::Scalar(shade, shade, shade + 5), 1, cv::LINE_AA);
          } else {
            cv::circle(tile, p, rng.uniform(1, 3), cv::Scalar(shade, shade, shade + 5), cv::FILLED,
                       cv::LINE_AA);
          }
        }
        if (rng.uniform(0, 6) == 0) {  // a water stain
          cv::ellipse(tile,
                      cv::Point(rng.uniform(ts / 4, ts * 3 / 4), rng.uniform(ts / 4, ts * 3 / 4)),
                      cv::Size(rng.uniform(8, ts / 3), rng.uniform(8, ts / 3)), rng.uniform(0, 180),
                      0, 360, cv::Scalar(170, 190, 200), cv::FILLED, cv::LINE_AA);
        }
      }
      // The T-bar grid: half a bar on each edge, so tiles (and mirrored tiles) join seamlessly.
      const cv::Scalar barColour(150, 150, 150);
      tile.rowRange(0, bar).setTo(barColour);
      tile.rowRange(ts - bar, ts).setTo(barColour);
      tile.colRange(0, bar).setTo(barColour);
      tile.colRange(ts - bar, ts).setTo(barColour);
    }
  }
  return img;
}

// A glazed partition: pale panes between thin mullions, with faint blurred reflections. The
// contrast is a few grey levels, below what SIFT keeps, except at the mullions and the rail.
cv::Mat glass(cv::RNG& rng, int side, double tile_m) {
  const double pxPerM = side / tile_m;
  cv::Mat img = paint(rng, side, jitter(rng, cv::Vec3b(200, 196, 184), 10), 0.01);
  cv::Mat reflections = fractalNoise(rng, side, 3, 2, 2, 0.4);
  cv::GaussianBlur(reflections, reflections, cv::Size(0, 0), side / 40.0);
  modulate(img, reflections, 0.03);
  const cv::Scalar frame(150, 150, 145);
  const int bar = std::max(2, int(0.04 * pxPerM));
  const int panes = std::max(1, int(std::lround(tile_m / rng.uniform(1.0, 1.6))));
  for (int k = 0; k < panes; ++k) {
    const int x = k * side / panes;
    img.colRange(x, std::min(side, x + bar)).setTo(frame);
  }
  const int rail = int(std::lround(side - 0.9 * pxPerM));
  if (rail > bar && rail < side - bar) img.rowRange(rail, rail + bar / 2 + 1).setTo(frame);
  img.rowRange(side - std::max(bar, int(0.08 * pxPerM)), side).setTo(frame);
  return img;
}

cv::Mat imageTexture(const TextureSpec& spec, QString* error) {
  QString problem;
  const cv::Mat img = vision::readImageFile(spec.imagePath, cv::IMREAD_COLOR, &problem);
  if (img.empty()) {
    if (error) {
      *error = QCoreApplication::translate("TextureGenerator", "%1: cannot read the image: %2")
                   .arg(spec.imagePath, problem);
    }
    return cv::Mat(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  }
  int side = 64;
  while (side < kMaxSide && side < std::max(img.cols, img.rows)) side *= 2;
  cv::Mat out;
  cv::resize(img, out, cv::Size(side, side), 0, 0, cv::INTER_AREA);
  return out;
}

}  // namespace

std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t z = a * 0x9E3779B97F4A7C15ull + b + 0x632BE59BD9B4E019ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double defaultTileMetres(TextureKind kind) {
  switch (kind) {
    case TextureKind::Posters:
      return 4.0;
    case TextureKind::Brick:
      return 2.0;
    case TextureKind::Wood:
      return 1.0;
    case TextureKind::Noise:
      return 2.0;
    case TextureKind::Paint:
      return 2.0;
    case TextureKind::Carpet:
      return 2.0;
    case TextureKind::CeilingTiles:
      return 2.4;
    case TextureKind::Image:
      return 2.0;
    case TextureKind::Glass:
      return 3.0;
  }
  return 1.0;
}

int tileMirrorMask(TextureKind kind) {
  switch (kind) {
    case TextureKind::Brick:
      return 1;
    case TextureKind::CeilingTiles:
      return 3;
    default:
      return 0;
  }
}

cv::Mat generateTexture(const TextureSpec& spec, std::uint32_t worldSeed, QString* error) {
  const double tile_m = spec.tile_m > 0.0 ? spec.tile_m : defaultTileMetres(spec.kind);
  cv::RNG rng(mixSeed(mixSeed(worldSeed, spec.seed), std::uint64_t(spec.kind) + 1));
  switch (spec.kind) {
    case TextureKind::Posters:
      return posters(rng, sideFor(tile_m), tile_m);
    case TextureKind::Brick:
      return brick(rng, sideFor(tile_m));
    case TextureKind::Wood:
      return wood(rng, sideFor(tile_m));
    case TextureKind::Noise:
      return noise(rng, sideFor(tile_m));
    case TextureKind::Paint:
      return paint(rng, 128, paintColour(rng), 0.02);
    case TextureKind::Carpet:
      return carpet(rng, sideFor(tile_m));
    case TextureKind::CeilingTiles:
      return ceilingTiles(rng, sideFor(tile_m));
    case TextureKind::Image:
      return imageTexture(spec, error);
    case TextureKind::Glass:
      return glass(rng, sideFor(tile_m), tile_m);
  }
  return paint(rng, 64, cv::Vec3b(128, 128, 128), 0.0);
}

cv::Mat generatePersonTexture(std::uint64_t seed, double height_m) {
  cv::RNG rng(mixSeed(seed, 0xAC7043));
  const int side = 256;
  const double pxPerM = side / height_m;
  auto rowAt = [&](double y_m) {
    return std::clamp(int(std::lround(side - y_m * pxPerM)), 0, side);
  };
  cv::Mat img(side, side, CV_8UC3);
  const cv::Vec3b trousers = jitter(rng, cv::Vec3b(50, 40, 35), 15);
  const cv::Vec3b shirt = randomColour(rng, 40, 230);
  const cv::Vec3b skin = jitter(rng, cv::Vec3b(120, 150, 195), 30);
  const cv::Vec3b hair = jitter(rng, cv::Vec3b(30, 35, 45), 15);
  const int waist = rowAt(0.47 * height_m);
  const int neck = rowAt(height_m - 0.25);
  const int hairline = rowAt(height_m - 0.07);
  img.rowRange(waist, side).setTo(cv::Scalar(trousers[0], trousers[1], trousers[2]));
  img.rowRange(neck, waist).setTo(cv::Scalar(shirt[0], shirt[1], shirt[2]));
  img.rowRange(hairline, neck).setTo(cv::Scalar(skin[0], skin[1], skin[2]));
  img.rowRange(0, hairline).setTo(cv::Scalar(hair[0], hair[1], hair[2]));
  // The back of the head is hair; the face looks along the middle column.
  img(cv::Rect(0, hairline, side / 4, neck - hairline))
      .setTo(cv::Scalar(hair[0], hair[1], hair[2]));
  img(cv::Rect(side * 3 / 4, hairline, side / 4, neck - hairline))
      .setTo(cv::Scalar(hair[0], hair[1], hair[2]));
  // A pattern on the shirt (stripes or a print) and shoes.
  if (rng.uniform(0, 2)) {
    const cv::Vec3b stripe = randomColour(rng);
    for (int y = neck + 6; y < waist; y += 10) {
      cv::line(img, cv::Point(0, y), cv::Point(side - 1, y),
               cv::Scalar(stripe[0], stripe[1], stripe[2]), 3);
    }
  } else {
    drawShapes(img, rng, cv::Rect(side / 3, neck + 10, side / 3, (waist - neck) / 2));
  }
  img.rowRange(rowAt(0.08), side).setTo(cv::Scalar(20, 20, 20));
  modulate(img, fractalNoise(rng, side, 8, 8, 3, 0.5), 0.15);
  return img;
}

}  // namespace retrace::sim
