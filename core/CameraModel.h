#pragma once

namespace retrace {

/// The largest pitch or roll of a camera mount that files may give (degrees).
inline constexpr double kMaxMountAngle_deg = 45.0;

/// How the camera sits on the robot: the rotation from the robot's level frame (x right, y down,
/// z along the heading) to the camera. Pitch first, about the camera's x axis; then roll, about
/// its optical axis.
struct CameraMount {
  /// Where the mount came from.
  enum class Source {
    Assumed,      ///< nobody said: level (pitch 0, roll 0) is assumed
    Calibration,  ///< the calibration file (camera_pitch_deg, camera_roll_deg)
    Estimated,    ///< estimated from the teaching run's images
    World,        ///< the simulated world's camera (exact)
  };
  double pitch_deg = 0.0;  ///< positive looks down
  double roll_deg = 0.0;  ///< positive turns the camera clockwise seen from behind: right side down
  Source source = Source::Assumed;
  /// For an estimate: the spread of the constraints it came from (0 otherwise).
  double uncertainty_deg = 0.0;

  bool isLevel() const { return pitch_deg == 0.0 && roll_deg == 0.0; }
  friend bool operator==(const CameraMount&, const CameraMount&) = default;
};

/// Pinhole intrinsics with OpenCV's five-coefficient lens model (k1, k2, p1, p2, k3) and the
/// camera's mount on the robot. Pixel centres are at integer coordinates (OpenCV's convention), so
/// a symmetric camera has cx = (width - 1) / 2.
struct CameraModel {
  int width = 320;
  int height = 240;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  double k1 = 0.0;  ///< radial distortion (OpenCV k1, k2, k3)
  double k2 = 0.0;
  double p1 = 0.0;  ///< tangential distortion (OpenCV p1, p2)
  double p2 = 0.0;
  double k3 = 0.0;
  CameraMount mount;

  /// An exact pinhole camera of the given resolution and full fields of view.
  static CameraModel fromFov(int width, int height, double hfov_deg, double vfov_deg);

  /// The same camera at another resolution (intrinsics scaled).
  CameraModel scaledTo(int newWidth, int newHeight) const;

  /// True when a lens coefficient is non-zero.
  bool distorted() const { return k1 != 0.0 || k2 != 0.0 || p1 != 0.0 || p2 != 0.0 || k3 != 0.0; }

  friend bool operator==(const CameraModel&, const CameraModel&) = default;
};

/// The mount's name in files: "assumed", "calibration", "estimated" or "world".
const char* mountSourceName(CameraMount::Source source);
/// The inverse of mountSourceName(); false for an unknown name.
bool parseMountSource(const char* name, CameraMount::Source* source);

}  // namespace retrace
