#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <optional>
#include <utility>
#include <vector>

#include "core/route/Route.h"
#include "ui/route/RouteChecks.h"

namespace retrace::ui {

/// Runs checkRoute() off the GUI thread (on the global thread pool) for the Route mode: the
/// first check of a long route extracts every image's features (about half a second for 37
/// waypoints), which must not freeze the window. The job works on copies (the route shares its
/// pixels, which nothing writes in place); its memo is merged back when it ends, so the next
/// check, and the features the mode draws, reuse what it computed. A request while a check runs
/// waits for it; only the latest waiting request is kept.
class RouteCheckRunner : public QObject {
  Q_OBJECT

 public:
  explicit RouteCheckRunner(QObject* parent = nullptr);

  /// Checks `route` (of document revision `revision`) in the background; checked() follows.
  void request(const route::Route& route, int revision);
  /// Checks `route` now, on this thread (after a running check ends).
  void runNow(const route::Route& route, int revision);
  /// Waits until no check runs or waits, delivering each result (tests; closing).
  void waitForIdle();
  /// A check runs, or has ended without its result adopted yet, or waits.
  bool isBusy() const { return !handled_ || queued_.has_value(); }

  const std::vector<RouteWarning>& warnings() const { return warnings_; }
  /// The document revision the warnings are of (-1: none yet).
  int revision() const { return revision_; }
  const RouteCheckSettings& settings() const { return settings_; }
  /// What the checks computed so far (GUI thread only).
  RouteCheckMemo& memo() { return memo_; }
  void clearMemo() { memo_ = {}; }

 signals:
  void checked();

 private:
  struct Outcome {
    std::vector<RouteWarning> warnings;
    RouteCheckMemo memo;
    int revision = -1;
  };
  void start(route::Route route, int revision);
  void onFinished();
  void adopt(Outcome outcome);

  RouteCheckSettings settings_;
  RouteCheckMemo memo_;
  std::vector<RouteWarning> warnings_;
  int revision_ = -1;
  QFutureWatcher<Outcome> watcher_;
  bool handled_ = true;  ///< the watched job's result has been adopted
  std::optional<std::pair<route::Route, int>> queued_;
};

}  // namespace retrace::ui
