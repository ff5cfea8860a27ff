#include "hardware/sim/TextureDrawing.h"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

namespace retrace::sim::texture {

namespace {

const char* const kWords[] = {"EXIT",    "LAB 3",   "ROBOTICS", "SEMINAR", "NOTICE", "ROOM 214",
                              "VISION",  "TALK",    "OPEN DAY", "PARKING", "CAFE",   "LIBRARY",
                              "MEETING", "SAFETY",  "PHYSICS",  "2024",    "HOMING", "FIRE DOOR",
                              "STAIRS",  "LECTURE", "WELCOME",  "B-12",    "QUIET",  "PRINTER"};

}  // namespace

cv::Mat fractalNoise(cv::RNG& rng, int side, int cellsX, int cellsY, int octaves,
                     double persistence) {
  cv::Mat sum(side, side, CV_32F, cv::Scalar(0));
  double amplitude = 1.0;
  double total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    const int cx = std::min(side, cellsX << o);
    const int cy = std::min(side, cellsY << o);
    cv::Mat grid(cy, cx, CV_32F);
    rng.fill(grid, cv::RNG::UNIFORM, 0.0, 1.0);
    const int pad = 2;
    cv::Mat padded;
    cv::copyMakeBorder(grid, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
    // Cubic upsampling of the wrapped grid straight into the tile (cheaper than resizing the
    // padded grid and cropping it).
    const double kx = double(side) / cx, ky = double(side) / cy;
    const cv::Matx23d toGrid(1.0 / kx, 0.0, 0.5 / kx - 0.5 + pad, 0.0, 1.0 / ky,
                             0.5 / ky - 0.5 + pad);
    cv::Mat big;
    cv::warpAffine(padded, big, toGrid, cv::Size(side, side),
                   cv::INTER_CUBIC | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
    sum += amplitude * big;
    total += amplitude;
    amplitude *= persistence;
  }
  sum /= total;
  return sum;
}

cv::Vec3b jitter(cv::RNG& rng, cv::Vec3b c, int amount) {
  cv::Vec3b out;
  const int common = rng.uniform(-amount, amount + 1);
  for (int i = 0; i < 3; ++i) {
    out[i] = cv::saturate_cast<uchar>(c[i] + common + rng.uniform(-amount / 3, amount / 3 + 1));
  }
  return out;
}

cv::Vec3b randomColour(cv::RNG& rng, int lo, int hi) {
  return cv::Vec3b(uchar(rng.uniform(lo, hi)), uchar(rng.uniform(lo, hi)),
                   uchar(rng.uniform(lo, hi)));
}

void modulate(cv::Mat& img, const cv::Mat& noise, double amplitude) {
  for (int y = 0; y < img.rows; ++y) {
    auto* p = img.ptr<cv::Vec3b>(y);
    const float* n = noise.ptr<float>(y);
    for (int x = 0; x < img.cols; ++x) {
      const double f = 1.0 + amplitude * (2.0 * n[x] - 1.0);
      for (int c = 0; c < 3; ++c) p[x][c] = cv::saturate_cast<uchar>(p[x][c] * f);
    }
  }
}

cv::Mat paint(cv::RNG& rng, int side, cv::Vec3b colour, double mottle) {
  cv::Mat img(side, side, CV_8UC3, cv::Scalar(colour[0], colour[1], colour[2]));
  modulate(img, fractalNoise(rng, side, 2, 2, 3), mottle);
  return img;
}

cv::Vec3b paintColour(cv::RNG& rng) {
  static const std::array<cv::Vec3b, 6> palette = {
      cv::Vec3b(200, 210, 215), cv::Vec3b(170, 200, 210), cv::Vec3b(190, 190, 180),
      cv::Vec3b(150, 170, 185), cv::Vec3b(205, 200, 190), cv::Vec3b(160, 180, 160)};
  return jitter(rng, palette[rng.uniform(0, int(palette.size()))], 12);
}

void drawText(cv::Mat& img, cv::RNG& rng, cv::Rect area, cv::Vec3b ink) {
  const int lines = rng.uniform(2, 7);
  const int lineHeight = std::max(8, area.height / (lines + 1));
  for (int i = 0; i < lines; ++i) {
    const char* word = kWords[rng.uniform(0, int(std::size(kWords)))];
    const int font = rng.uniform(0, 2) == 0 ? cv::FONT_HERSHEY_SIMPLEX : cv::FONT_HERSHEY_DUPLEX;
    int baseline = 0;
    const cv::Size unit = cv::getTextSize(word, font, 1.0, 2, &baseline);
    double scale = std::min(0.85 * area.width / unit.width, 0.7 * lineHeight / unit.height);
    scale *= rng.uniform(0.5, 1.0);
    const int thickness = std::max(1, int(scale * rng.uniform(1.5, 3.0)));
    const cv::Point org(area.x + rng.uniform(2, std::max(3, area.width / 6)),
                        area.y + (i + 1) * lineHeight);
    cv::putText(img, word, org, font, scale, cv::Scalar(ink[0], ink[1], ink[2]), thickness,
                cv::LINE_AA);
  }
}

void drawShapes(cv::Mat& img, cv::RNG& rng, cv::Rect area) {
  const int n = rng.uniform(3, 9);
  for (int i = 0; i < n; ++i) {
    const cv::Vec3b c = randomColour(rng);
    const cv::Scalar colour(c[0], c[1], c[2]);
    const cv::Point centre(area.x + rng.uniform(0, area.width),
                           area.y + rng.uniform(0, area.height));
    const int r = rng.uniform(4, std::max(5, std::min(area.width, area.height) / 3));
    switch (rng.uniform(0, 3)) {
      case 0:
        cv::circle(img, centre, r, colour, cv::FILLED, cv::LINE_AA);
        break;
      case 1:
        cv::rectangle(img, centre - cv::Point(r, r / 2), centre + cv::Point(r, r / 2), colour,
                      cv::FILLED, cv::LINE_AA);
        break;
      default: {
        const std::array<cv::Point, 3> tri = {centre + cv::Point(0, -r), centre + cv::Point(r, r),
                                              centre + cv::Point(-r, r)};
        cv::fillConvexPoly(img, tri.data(), 3, colour, cv::LINE_AA);
      }
    }
  }
}

void drawPhoto(cv::Mat& img, cv::RNG& rng, cv::Rect area) {
  const int side = 64;
  cv::Mat n1 = fractalNoise(rng, side, 2, 2, 4, 0.6);
  cv::Mat n2 = fractalNoise(rng, side, 4, 4, 3, 0.6);
  const cv::Vec3b a = randomColour(rng), b = randomColour(rng), c = randomColour(rng);
  cv::Mat photo(side, side, CV_8UC3);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const float u = n1.at<float>(y, x), v = n2.at<float>(y, x);
      cv::Vec3b p;
      for (int k = 0; k < 3; ++k)
        p[k] = cv::saturate_cast<uchar>(a[k] * u + b[k] * (1 - u) * v + c[k] * (1 - v) * 0.5);
      photo.at<cv::Vec3b>(y, x) = p;
    }
  }
  // Some blobs that read as objects in a photograph.
  for (int i = rng.uniform(2, 6); i > 0; --i) {
    const cv::Vec3b col = randomColour(rng);
    cv::ellipse(photo, cv::Point(rng.uniform(0, side), rng.uniform(0, side)),
                cv::Size(rng.uniform(3, 16), rng.uniform(3, 16)), rng.uniform(0, 180), 0, 360,
                cv::Scalar(col[0], col[1], col[2]), cv::FILLED, cv::LINE_AA);
  }
  cv::Mat resized;
  cv::resize(photo, resized, area.size(), 0, 0, cv::INTER_CUBIC);
  resized.copyTo(img(area));
}

}  // namespace retrace::sim::texture
