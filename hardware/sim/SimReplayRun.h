#pragma once

#include <cstdint>
#include <functional>

#include "core/Pose.h"
#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "core/run/ReplayRun.h"
#include "hardware/sim/World.h"

namespace retrace::route {
struct Route;
}

namespace retrace::sim {

/// A replay's settings (run::ReplayRunSettings) and the simulator's seed. The start defaults to
/// defaultReplayStart().
struct SimReplaySettings : run::ReplayRunSettings {
  std::uint64_t seed = 1;  ///< odometry and sensor noise
};

using TelemetrySink = std::function<void(const homing::TelemetryRow&)>;

/// Where a replay of `route` starts by default: the teaching start stored in the route, else the
/// world's route start, else the first waypoint's taught pose.
Pose2D defaultReplayStart(const World& world, const route::Route& route);

/// Replays `route` in `world` by `settings.method` in simulated time, as fast as the host can: a
/// SimulatedRig and a run::ReplayRun stepped to its end (run::runToEnd); every step's telemetry
/// goes to `sink`. The report's errors are measured by ground truth in each waypoint's taught
/// frame, with the robot at rest. `retrace replay`, the experiments and the tests replay so.
homing::ReplayReport runSimReplay(const World& world, const route::Route& route,
                                  const SimReplaySettings& settings,
                                  const TelemetrySink& sink = {});

}  // namespace retrace::sim
