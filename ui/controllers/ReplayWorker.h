#pragma once

#include <QImage>
#include <QString>
#include <memory>
#include <optional>

#include "core/Pose.h"
#include "core/homing/ReplayMethod.h"
#include "core/homing/ReplayReport.h"
#include "core/route/Route.h"
#include "core/vision/ReferenceFeatures.h"
#include "ui/controllers/RigWorker.h"

namespace retrace::run {
class ReplayRun;
}
namespace retrace::vision {
class MotionEstimator;
}

namespace retrace::ui {

/// How a replay runs.
struct ReplayOptions {
  QString method = QStringLiteral("mvh");  ///< a name replayMethods() lists
  double max_speed_mps = 0.5;              ///< MVH's and EVH's maximal speed, QVN's fixed speed
  /// The route's folder on disk: its feature cache gives the reference features (written back
  /// where missing). Empty: the features are extracted from the route's images.
  QString routeFolder;
  /// Where telemetry.csv and report.json go; empty: nowhere.
  QString outputFolder;
  std::optional<Pose2D> start;  ///< default: where the route was taught from
  int drawEvery = 3;            ///< a match picture every this many steps (0: none)
};

/// The replay methods the application knows (run::replayMethodNames()), default first.
QStringList replayMethods();
/// Why `route` (called `routeName` in the message) cannot be replayed by `method`, translated and
/// saying how to make a route that suits it; empty when it can.
QString replayRouteProblem(const QString& method, const route::Route& route,
                           const QString& routeName);

/// Replays a route on the worker thread by any homing::ReplayMethod (MVH, mvh-disp, EVH, QVN):
/// per step it grabs a frame, runs the method, commands the robot, and emits the telemetry (a
/// value type). Pause commands zero at once and keeps the target; the emergency stop stops the
/// robot at once. The replay itself is a run::ReplayRun, the one `retrace replay` steps: it
/// writes telemetry.csv and report.json to ReplayOptions::outputFolder; this worker keeps only
/// the threading, pause and resume, and the signals.
class ReplayWorker : public RigWorker {
  Q_OBJECT

 public:
  ReplayWorker(RigSettings settings, route::Route route, ReplayOptions options,
               QObject* parent = nullptr);
  ~ReplayWorker() override;

  /// The report's failure when the operator pressed Stop (translated).
  static QString operatorStopText();

 public slots:
  void start();
  void pause();
  void resume();
  /// Ends the replay as stopped by the operator (the report says so).
  void stop();

 signals:
  void stateChanged(retrace::ui::RunState state);
  void telemetry(const retrace::homing::TelemetryRow& row);
  /// The current frame beside the target reference, with inlier and outlier match lines.
  void matchPicture(const QImage& picture, int target);
  void finished(const retrace::homing::ReplayReport& report, const QString& outputFolder);
  /// The robot reported a fault (a lost link, a wheel drop...): the replay paused and the robot
  /// is stopped; resume() clears the fault once the robot answers again and goes on.
  void pausedByFault(const QString& message);

 protected:
  bool setUp(QString* error) override;
  void controlStep() override;
  void onEmergencyStop() override;
  void tearDown() override;
  bool wantsSteps() const override;

 private:
  void setState(RunState state);
  void emitMatchPicture(const cv::Mat& frame, int target);
  void complete(const QString& failure);

  route::Route route_;
  ReplayOptions options_;
  std::unique_ptr<run::ReplayRun> run_;
  std::vector<vision::ReferenceFeatures> references_;  ///< for the match pictures
  std::unique_ptr<vision::MotionEstimator> drawEstimator_;
  RunState state_ = RunState::Idle;
  int sinceDraw_ = 0;
};

}  // namespace retrace::ui
