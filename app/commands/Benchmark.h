// What the benchmarks of `retrace bench` share: their input, their result rows, the poses they
// sample along a world's route and the thread's CPU clock.
#pragma once

#include <QString>
#include <vector>

#include "core/Pose.h"
#include "hardware/sim/World.h"

namespace retrace::app {

/// What every benchmark gets from the command line.
struct BenchInput {
  sim::World world;
  int frames = 200;
  int waypoints = 1000;  ///< the route's length, for benchmarks of routes (route-check)
};

/// A further per-sample quantity of a benchmark (e.g. a stage's time, a count), reported by its
/// median in a second table.
struct BenchDetail {
  QString name;  ///< column header, with its unit (e.g. "extract_ms", "inliers")
  std::vector<double> values;
};

/// One line of the result table: a configuration and its timings in milliseconds.
struct BenchRow {
  QString configuration;
  std::vector<double> samples_ms;  ///< wall-clock time
  std::vector<double> cpu_ms;      ///< CPU time of the thread (robust against a loaded machine)
  double setup_ms = 0.0;           ///< one-off preparation (not in the samples)
  std::vector<BenchDetail> details;
};

/// A camera pose on the route and a reference pose ahead of it on the same leg.
struct PosePair {
  Pose2D current;
  Pose2D reference;
};

/// Poses along the world's route (start, then towards each waypoint in turn), evenly spaced by
/// distance, each looking towards the next waypoint; around the middle of the walls when the
/// world has no route.
std::vector<Pose2D> posesAlongRoute(const sim::World& world, int count);

/// `count` poses spread evenly over the legs of the world's route, each paired with the pose
/// `ahead_m` further along the same leg (the target waypoint of a replay on that leg). Legs shorter
/// than `ahead_m` are skipped. The current pose is displaced sideways by up to ±`lateral_m` and
/// turned by up to ±`turn_deg` (deterministically, varying from pose to pose), as a replaying robot
/// is never exactly on the taught line. Empty when the world has no route long enough.
std::vector<PosePair> posePairsAlongRoute(const sim::World& world, int count, double ahead_m,
                                          double lateral_m, double turn_deg);

/// The CPU time consumed by the calling thread, in milliseconds.
double threadCpu_ms();

}  // namespace retrace::app
