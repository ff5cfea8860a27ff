#pragma once

#include <QString>
#include <optional>

#include "core/baselines/QvnParameters.h"
#include "core/route/Route.h"
#include "hardware/sim/SimTiming.h"
#include "hardware/sim/World.h"

namespace retrace::sim {

struct QvnTeachSettings {
  baselines::QvnParameters qvn;  ///< teach_speed_mps, teach_turn_dps, corner_radius_m, ...
  SimTiming timing;
  std::uint64_t seed = 1;  ///< odometry noise
  double timeout_s = 0.0;  ///< 0: from the route's length
};

/// Teaches the world's route for QVN headlessly: the operator drives the legs at the teaching
/// speed and rounds each corner on an arc at the teaching turn rate (QVN cannot turn on the
/// spot), and a QvnTeacher takes a milestone every period. Nothing on failure, with *error.
std::optional<route::Route> runQvnTeach(const World& world, const QvnTeachSettings& settings,
                                        const QString& routeName, QString* error);

}  // namespace retrace::sim
