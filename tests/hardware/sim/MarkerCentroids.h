#pragma once

// Where the markers of a rendered image are: the centroid of each dark disc near where a camera
// model puts it, for the renderer's geometry tests.

#include <QString>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <vector>

namespace retrace::sim::test {

/// Where a camera model puts a marker: its centre, its depth and its radius in the image.
struct MarkerView {
  double u = 0, v = 0, z = 0, radius_px = 0;
  /// False where the image cannot show the marker faithfully (it is still in the way of others).
  bool measurable = true;
};

/// What checkMarkerCentroids() found.
struct MarkerCheck {
  int checked = 0;
  double worst_px = 0.0;
  QString failure;  ///< the first marker missing or off by more than the tolerance
};

/// Measures the markers of `image` (8-bit grey) that are 1 … 5.5 m away, clear of the border and
/// of other markers: the darkness centroid in a window around the expected centre, against the
/// background on the window's border, must lie within tolerance_px of it and hold at least 60 % of
/// the disc's expected darkness (fyOverFx corrects the disc's area for non-square pixels).
inline MarkerCheck checkMarkerCentroids(const cv::Mat& image, const std::vector<MarkerView>& all,
                                        double fyOverFx, double tolerance_px) {
  MarkerCheck out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const MarkerView& p = all[i];
    if (!p.measurable || p.z < 1.0 || p.z > 5.5) continue;
    const double window = 2.0 * p.radius_px + 4.0;
    if (p.u < window || p.v < window || p.u > image.cols - 1 - window ||
        p.v > image.rows - 1 - window) {
      continue;
    }
    bool crowded = false;
    for (std::size_t j = 0; j < all.size(); ++j) {
      if (j != i && all[j].z > 0.02 &&
          std::hypot(all[j].u - p.u, all[j].v - p.v) < 1.5 * window + 2.0 * all[j].radius_px) {
        crowded = true;
      }
    }
    if (crowded) continue;
    const int u0 = int(std::floor(p.u - window)), u1 = int(std::ceil(p.u + window));
    const int v0 = int(std::floor(p.v - window)), v1 = int(std::ceil(p.v + window));
    std::vector<uchar> border;
    for (int u = u0; u <= u1; ++u) {
      border.push_back(image.at<uchar>(v0, u));
      border.push_back(image.at<uchar>(v1, u));
    }
    std::nth_element(border.begin(), border.begin() + long(border.size() / 2), border.end());
    const double background = border[border.size() / 2];
    double mass = 0, su = 0, sv = 0;
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const double w = std::max(0.0, background - image.at<uchar>(v, u) - 2.0);
        mass += w;
        su += w * u;
        sv += w * v;
      }
    }
    const double expectedMass =
        background * std::numbers::pi * p.radius_px * p.radius_px * fyOverFx;
    if (mass <= 0.6 * expectedMass) {
      out.failure = QStringLiteral("marker %1 at (%2, %3) is missing: mass %4 of %5")
                        .arg(i)
                        .arg(p.u)
                        .arg(p.v)
                        .arg(mass)
                        .arg(expectedMass);
      return out;
    }
    const double error = std::hypot(su / mass - p.u, sv / mass - p.v);
    out.worst_px = std::max(out.worst_px, error);
    if (error >= tolerance_px) {
      out.failure = QStringLiteral("marker %1: expected (%2, %3), found (%4, %5)")
                        .arg(i)
                        .arg(p.u)
                        .arg(p.v)
                        .arg(su / mass)
                        .arg(sv / mass);
      return out;
    }
    ++out.checked;
  }
  return out;
}

}  // namespace retrace::sim::test
