#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "core/Pose.h"
#include "core/homing/HomingEngine.h"
#include "core/homing/ReplayMethod.h"
#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "hardware/sim/SimTiming.h"
#include "hardware/sim/World.h"

namespace retrace::route {
struct Route;
}
namespace retrace::dataset {
class DatasetRecorder;
}
namespace retrace::hw {
class Camera;
}

namespace retrace::sim {

/// The method's settings (engine, evh, qvn, speed_mps) and the run's.
struct SimReplaySettings : homing::ReplayMethodSettings {
  QString method = QStringLiteral("mvh");  ///< a name of homing::replayMethodNames()
  SimTiming timing;
  std::optional<Pose2D> start;  ///< default: where the route was taught from
  std::uint64_t seed = 1;       ///< odometry and sensor noise
  double timeout_s = 0.0;       ///< 0: from the route's length
  /// When set (and opened by the caller), every step is recorded: the frame, odometry, ground
  /// truth, telemetry and the command. A recorder that fails only stops recording, never the run.
  dataset::DatasetRecorder* recorder = nullptr;
};

using TelemetrySink = std::function<void(const homing::TelemetryRow&)>;

/// Where a replay of `route` starts by default: the teaching start stored in the route, else the
/// world's route start, else the first waypoint's taught pose.
Pose2D defaultReplayStart(const World& world, const route::Route& route);

class Simulation;

/// A replay, set up: the report's skeleton (world, route, method, one result per waypoint), the
/// method built and, in the simulator, the camera mounted on the robot at its start. `method` is
/// null, with report.failure saying why, when the method refused the route or the camera did not
/// open.
struct SimReplaySetUp {
  homing::ReplayReport report;
  hw::Camera* camera = nullptr;
  std::unique_ptr<homing::ReplayMethod> method;
  Pose2D start;
  double timeout_s = 0.0;  ///< the given one, else from the route's length
};

/// The part of the set-up every replay shares, in the simulator or on a real robot (the
/// application's replay worker): the report's skeleton, the timeout and the method. No camera,
/// no start pose.
SimReplaySetUp setUpReplay(const QString& worldPath, const route::Route& route,
                           const QString& methodName, const homing::ReplayMethodSettings& settings,
                           double timeout_s = 0.0);

/// What every simulated replay does first (runSimReplay and the application's replay worker):
/// puts the robot at `start` (default: defaultReplayStart()) with Simulation::startAt and builds
/// the method `methodName` for `route` from `settings` (setUpReplay()).
SimReplaySetUp setUpSimReplay(Simulation& sim, const route::Route& route, const QString& methodName,
                              const homing::ReplayMethodSettings& settings,
                              const std::optional<Pose2D>& start, double timeout_s = 0.0);

/// What one step means for the replay's report (runSimReplay and the replay worker): an arrival
/// marks its waypoint reached at `elapsed_s`, with the error of `groundTruth` in the waypoint's
/// taught frame when the route has ground truth.
void noteReplayStep(homing::ReplayReport& report, const route::Route& route,
                    const homing::ReplayMethodStep& step, const std::optional<Pose2D>& groundTruth,
                    double elapsed_s);

/// Replays `route` in `world` by `settings.method` in simulated time; every step goes to `sink`.
/// The report's errors are measured by ground truth in each waypoint's taught frame, with the robot
/// at rest.
homing::ReplayReport runSimReplay(const World& world, const route::Route& route,
                                  const SimReplaySettings& settings,
                                  const TelemetrySink& sink = {});

}  // namespace retrace::sim
