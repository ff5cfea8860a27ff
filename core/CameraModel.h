#pragma once

namespace retrace {

/// Pinhole intrinsics with optional radial distortion. Pixel centres are at integer coordinates
/// (OpenCV's convention), so a symmetric camera has cx = (width - 1) / 2.
struct CameraModel {
  int width = 320;
  int height = 240;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  double k1 = 0.0;  ///< radial distortion (OpenCV k1, k2)
  double k2 = 0.0;

  /// An exact pinhole camera of the given resolution and full fields of view.
  static CameraModel fromFov(int width, int height, double hfov_deg, double vfov_deg);

  /// The same camera at another resolution (intrinsics scaled).
  CameraModel scaledTo(int newWidth, int newHeight) const;

  friend bool operator==(const CameraModel&, const CameraModel&) = default;
};

}  // namespace retrace
