#include "core/homing/Telemetry.h"

namespace retrace::homing {

const char* homingStateName(HomingState state) {
  switch (state) {
    case HomingState::Search:
      return "search";
    case HomingState::Approach:
      return "approach";
    case HomingState::Align:
      return "align";
    case HomingState::Odometry:
      return "odometry";
    case HomingState::Recover:
      return "recover";
    case HomingState::Finished:
      return "finished";
    case HomingState::Lost:
      return "lost";
    case HomingState::Stopped:
      return "stopped";
  }
  return "search";
}

}  // namespace retrace::homing
