#pragma once

#include <cstdint>

#include "core/Pose.h"

namespace retrace::sim {

/// A start pose relative to a waypoint's taught pose, in its frame: lateral > 0 to the right,
/// behind > 0 behind it, heading > 0 turned right of it.
struct StartOffset {
  double lateral_m = 0.0;
  double behind_m = 0.0;
  double heading_deg = 0.0;
};

/// The ranges the offsets are drawn from. Defaults: the paper's Table II set-up (lateral within
/// ±0.5 m, forward offset 1.0–2.0 m) plus a heading within ±15°.
struct StartOffsetRange {
  double lateral_m = 0.5;  ///< uniform in [−lateral_m, lateral_m]
  double behind_min_m = 1.0;
  double behind_max_m = 2.0;
  double heading_deg = 15.0;  ///< uniform in [−heading_deg, heading_deg]
};

/// The pose `offset` places relative to `waypoint`.
Pose2D offsetPose(const Pose2D& waypoint, const StartOffset& offset);

/// One offset drawn from `range` by a generator seeded with `seed` alone (so a trial's start
/// depends on its seed only, whatever else runs).
StartOffset drawStartOffset(const StartOffsetRange& range, std::uint64_t seed);

/// A seed for trial `trial` of a run seeded with `runSeed` (splitmix64 of both).
std::uint64_t trialSeed(std::uint64_t runSeed, std::uint64_t trial);

}  // namespace retrace::sim
