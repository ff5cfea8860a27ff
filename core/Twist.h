#pragma once

namespace retrace {

/// A unicycle command or motion: forward speed and turn rate (w_dps > 0 turns right, the
/// heading increases; see Pose2D).
struct Twist {
  double v_mps = 0.0;
  double w_dps = 0.0;
  friend bool operator==(const Twist&, const Twist&) = default;
};

}  // namespace retrace
