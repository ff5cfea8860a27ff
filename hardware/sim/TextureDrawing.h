#pragma once

// Internal to the texture generator: the seeded drawing that several kinds of texture share
// (fractal noise, colours, paint, text, shapes, photos). Every function draws from `rng`, so the
// same seed gives the same texture. Not part of the public API (TextureGenerator.h is).

#include <opencv2/core.hpp>

namespace retrace::sim::texture {

/// Seamless fractal value noise in [0, 1]: `cells` random values per side, resized cubically with
/// wrap-around borders, one octave per doubling of `cells` up to `octaves`.
cv::Mat fractalNoise(cv::RNG& rng, int side, int cellsX, int cellsY, int octaves,
                     double persistence = 0.5);

cv::Vec3b jitter(cv::RNG& rng, cv::Vec3b c, int amount);

cv::Vec3b randomColour(cv::RNG& rng, int lo = 20, int hi = 235);

/// Multiplies each pixel of `img` by (1 + amplitude * (noise - 0.5) * 2).
void modulate(cv::Mat& img, const cv::Mat& noise, double amplitude);

cv::Mat paint(cv::RNG& rng, int side, cv::Vec3b colour, double mottle);

cv::Vec3b paintColour(cv::RNG& rng);

void drawText(cv::Mat& img, cv::RNG& rng, cv::Rect area, cv::Vec3b ink);

void drawShapes(cv::Mat& img, cv::RNG& rng, cv::Rect area);

void drawPhoto(cv::Mat& img, cv::RNG& rng, cv::Rect area);

}  // namespace retrace::sim::texture
