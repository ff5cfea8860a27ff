#pragma once

namespace retrace {

/// A pose on the floor plane. Coordinates are metres on (x, z) with y up; heading 0° looks along
/// +z and +90° looks along +x, so the heading grows clockwise on a top-down map drawn with +x to
/// the right and +z up. A positive turn rate (w_dps > 0) turns right and increases the heading.
struct Pose2D {
  double x_m = 0.0;
  double z_m = 0.0;
  double heading_deg = 0.0;

  friend bool operator==(const Pose2D&, const Pose2D&) = default;
};

/// Wraps an angle to (-180, 180].
double wrapDeg(double angle_deg);

/// Expresses `pose` in the frame of `reference`: x along the reference's right (lateral), z along
/// its heading (forward), heading relative to it.
Pose2D poseInFrameOf(const Pose2D& pose, const Pose2D& reference);

}  // namespace retrace
