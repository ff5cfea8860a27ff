#pragma once

#include <cstdint>

namespace retrace::homing {

/// The replay's state, as the paper's Fig. 5 names them, plus the end states.
enum class HomingState : std::uint8_t {
  Search,    ///< state 1: rotating in steps until the target image matches
  Approach,  ///< state 2: driving along φ until mean |Δv| is at its local minimum
  Align,     ///< state 3: final heading alignment on mean |Δu|
  Odometry,  ///< driving the taught odometry where the view is too poor (MvhParameters)
  Recover,   ///< going back along the odometry to where the target's view last matched
  Finished,  ///< the last waypoint was reached and aligned
  Lost,      ///< the target could not be found again; the robot stopped
  Stopped,   ///< stopped by the operator or a fault
};

/// "search", "approach", "align", "odometry", "recover", "finished", "lost", "stopped".
const char* homingStateName(HomingState state);

/// One record per homing step, emitted by the homing worker (a small value type).
struct TelemetryRecord {
  double t_s = 0.0;
  HomingState state = HomingState::Search;
  int waypoint = 0;  ///< index of the target waypoint
  int matches = 0;
  int inliers = 0;
  double mean_du_px = 0.0;
  double mean_dv_px = 0.0;
  double phi_deg = 0.0;
  double v_mps = 0.0;  ///< commanded
  double w_dps = 0.0;  ///< commanded
  double processing_ms = 0.0;
  bool arrived = false;  ///< this step detected the arrival at `waypoint`
  double yaw_deg = 0.0;  ///< heading of the target's reference view relative to the current one
  /// The signal whose local minimum decides the arrival (mean |Δv|, derotated unless the
  /// parameters say otherwise; mean √(Δu²+Δv²) for mvh-disp), pixels; < 0 when unknown.
  double arrival_signal_px = -1.0;
};

}  // namespace retrace::homing
