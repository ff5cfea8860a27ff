#pragma once

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "core/baselines/EvhParameters.h"
#include "core/baselines/QvnParameters.h"
#include "core/homing/MvhEngine.h"
#include "core/homing/ReplayMethod.h"

namespace retrace::route {
struct Route;
}

namespace retrace::run {

/// Everything any method may need; each method reads its own part.
struct ReplayMethodSettings {
  homing::MvhEngineSettings engine;  ///< mvh, mvh-disp (and the vision settings EVH shares)
  baselines::EvhParameters evh;
  baselines::QvnParameters qvn;
  /// The replay's maximal speed (MVH, EVH) or fixed speed (QVN), m/s; < 0: each method's default.
  double speed_mps = -1.0;
  /// MVH's reference features, one per waypoint, computed elsewhere (the route's feature cache,
  /// see homing::cachedReferences()); empty: extracted from the route's images when the method
  /// is made.
  std::vector<vision::ReferenceFeatures> references;
};

/// Which telemetry fields a method fills; the plots leave the others empty.
struct TelemetryFields {
  bool inliers = true;           ///< geometric inliers (QVN tracks features, it has no inliers)
  bool phi = true;               ///< a heading of motion φ (QVN has none)
  bool arrivalThreshold = true;  ///< arrival at a local minimum of mean |Δv| below a threshold
};

/// The speeds a method can be replayed at, m/s: MVH and EVH take a maximal speed, QVN a fixed one.
/// The range ends at the method's own speed (a larger cap would not change what it does) and
/// starts at the slowest speed at which it still moves.
struct ReplayMethodSpeed {
  double min_mps = 0.0;
  double max_mps = 0.0;
  bool fixed = false;  ///< QVN: the speed it drives at, not a cap
};

/// What a replay method is, for whoever runs one (the command line, the window, the
/// experiments): what route it needs, what it fills in the telemetry, whether it homes to
/// reference features extracted once per waypoint (the route's feature cache), its speeds.
struct ReplayMethodInfo {
  QString name;
  /// A route taught by `retrace teach --method qvn` (milestones); false: a route taught for MVH.
  bool needsQvnRoute = false;
  /// Homes to each waypoint's reference features (ReplayMethodSettings::references), which the
  /// route's feature cache keeps between replays.
  bool usesReferenceFeatures = false;
  TelemetryFields fields;
  ReplayMethodSpeed speed;
};

/// The names makeReplayMethod() knows: "mvh", "mvh-disp", "evh", "qvn".
QStringList replayMethodNames();
/// The method `name`; null for an unknown name.
const ReplayMethodInfo* replayMethodInfo(const QString& name);
/// One line describing a method (translated), for help texts and the GUI.
QString replayMethodDescription(const QString& name);

/// Why `route` cannot be replayed by the methods it was taught for (a QVN route: its milestones
/// are missing, malformed, have a duration <= 0 or do not match its waypoints); empty when it
/// can. The same checks makeReplayMethod() makes, so that `route check` refuses what `replay`
/// would.
QString replayRouteProblem(const route::Route& route);

/// Builds the method `name` for `route`; nothing with *error when the name is unknown or the
/// route does not suit the method (e.g. a QVN replay of a route without QVN milestones).
std::unique_ptr<homing::ReplayMethod> makeReplayMethod(const QString& name,
                                                       const route::Route& route,
                                                       const ReplayMethodSettings& settings,
                                                       QString* error);

/// Sets one parameter of the named method from "name=value" (--param); false with *error.
bool setReplayMethodParameter(ReplayMethodSettings& settings, const QString& method,
                              const QString& assignment, QString* error);

}  // namespace retrace::run
