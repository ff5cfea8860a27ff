#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <opencv2/core/mat.hpp>
#include <optional>

#include "core/baselines/EvhParameters.h"
#include "core/baselines/QvnParameters.h"
#include "core/homing/HomingEngine.h"
#include "core/homing/MvhStateMachine.h"
#include "core/homing/Telemetry.h"

namespace retrace::route {
struct Route;
}

namespace retrace::homing {

/// What a replay method decided for one frame, and the telemetry record of that step.
struct ReplayMethodStep {
  HomingDecision decision;
  TelemetryRecord record;
};

/// One replay method's per-frame work (MVH, its ablation, or a baseline): the same seam for the
/// headless simulator run, the experiments and the GUI's worker. A method owns no robot and no
/// clock: it turns a frame taken at t_s into a drive command and a telemetry record.
class ReplayMethod {
 public:
  virtual ~ReplayMethod() = default;

  /// The factory name, e.g. "mvh", "qvn".
  virtual QString name() const = 0;
  virtual ReplayMethodStep step(const cv::Mat& frame, double t_s) = 0;
  virtual HomingState state() const = 0;
  /// The target waypoint (milestone for QVN).
  virtual int target() const = 0;
  /// The operator stopped the replay: the method stays stopped and commands zero.
  virtual void stop() = 0;
  virtual int waypointCount() const = 0;
  /// The parameters in use, for reports.
  virtual QJsonObject parameters() const = 0;

 protected:
  ReplayMethod() = default;
};

/// Everything any method may need; each method reads its own part.
struct ReplayMethodSettings {
  HomingEngineSettings engine;  ///< mvh, mvh-disp (and the vision settings EVH shares)
  baselines::EvhParameters evh;
  baselines::QvnParameters qvn;
  /// The replay's maximal speed (MVH, EVH) or fixed speed (QVN), m/s; < 0: each method's default.
  double speed_mps = -1.0;
  /// MVH's reference features, one per waypoint, computed elsewhere (the route's feature cache,
  /// see cachedReferences()); empty: extracted from the route's images when the method is made.
  std::vector<vision::ReferenceFeatures> references;
};

/// The names makeReplayMethod() knows: "mvh", "mvh-disp", "evh", "qvn".
QStringList replayMethodNames();
/// One line describing a method (translated), for help texts and the GUI.
QString replayMethodDescription(const QString& name);
/// True when the method replays routes taught by `retrace teach --method qvn` (milestones),
/// false for routes taught for MVH.
bool replayMethodNeedsQvnRoute(const QString& name);

/// The speeds a method can be replayed at, m/s: MVH and EVH take a maximal speed, QVN a fixed one.
/// The range ends at the method's own speed (a larger cap would not change what it does) and
/// starts at the slowest speed at which it still moves.
struct ReplayMethodSpeed {
  double min_mps = 0.0;
  double max_mps = 0.0;
  bool fixed = false;  ///< QVN: the speed it drives at, not a cap
};
/// Nothing for an unknown name.
std::optional<ReplayMethodSpeed> replayMethodSpeed(const QString& name);

/// Why `route` cannot be replayed by the methods it was taught for (a QVN route: its milestones
/// are missing, malformed, have a duration <= 0 or do not match its waypoints); empty when it
/// can. The same checks makeReplayMethod() makes, so that `route check` refuses what `replay`
/// would.
QString replayRouteProblem(const route::Route& route);

/// Builds the method `name` for `route`; nothing with *error when the name is unknown or the
/// route does not suit the method (e.g. a QVN replay of a route without QVN milestones).
std::unique_ptr<ReplayMethod> makeReplayMethod(const QString& name, const route::Route& route,
                                               const ReplayMethodSettings& settings,
                                               QString* error);

/// Sets one parameter of the named method from "name=value" (--param); false with *error.
bool setReplayMethodParameter(ReplayMethodSettings& settings, const QString& method,
                              const QString& assignment, QString* error);

}  // namespace retrace::homing
