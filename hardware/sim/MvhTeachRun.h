#pragma once

#include <QString>
#include <functional>
#include <optional>

#include "core/route/Route.h"
#include "core/teach/TeachSession.h"
#include "hardware/sim/ScriptedOperator.h"
#include "hardware/sim/SimTiming.h"
#include "hardware/sim/World.h"

namespace retrace::sim {

struct MvhTeachSettings {
  ScriptedOperatorSettings driving;
  teach::TeachSessionSettings session;
  SimTiming timing;
  std::uint64_t seed = 1;  ///< odometry noise
  double timeout_s = 0.0;  ///< 0: from the route's length and turns
  /// Called (on the teaching thread) each time the operator reaches a waypoint of the route:
  /// how many of how many.
  std::function<void(int reached, int total)> progress;
};

/// Teaches the world's `route` headlessly: the scripted operator drives it in the simulator and a
/// TeachSession records the waypoints. Nothing on failure, with *error saying why.
std::optional<route::Route> runMvhTeach(const World& world, const MvhTeachSettings& settings,
                                        const QString& routeName, QString* error);

}  // namespace retrace::sim
