#include "hardware/sim/SimReplayRun.h"

#include <QJsonObject>

#include "core/route/Route.h"
#include "hardware/sim/SimulatedRig.h"

namespace retrace::sim {

Pose2D defaultReplayStart(const World& world, const route::Route& route) {
  if (const auto start = route::teachingStart(route)) return *start;
  if (world.route) return world.route->start;
  if (!route.waypoints.empty()) {
    return route.waypoints.front().groundTruth.value_or(route.waypoints.front().odometry);
  }
  return {};
}

homing::ReplayReport runSimReplay(const World& world, const route::Route& route,
                                  const SimReplaySettings& settings, const TelemetrySink& sink) {
  SimRobotSettings robotSettings;
  robotSettings.odometry_seed = settings.seed;
  SimulatedRig rig(world, robotSettings);
  run::ReplayRunSettings s = settings;
  s.start = settings.start.value_or(defaultReplayStart(world, route));
  run::ReplayRun replay(rig, route, s);
  run::runToEnd(replay, sink);
  return replay.report();
}

}  // namespace retrace::sim
