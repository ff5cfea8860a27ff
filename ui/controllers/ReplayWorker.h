#pragma once

#include <QImage>
#include <QString>
#include <memory>
#include <optional>

#include "core/Pose.h"
#include "core/homing/HomingEngine.h"
#include "core/route/Route.h"
#include "ui/controllers/RigWorker.h"

namespace retrace::homing {
class TelemetryCsvWriter;
}
namespace retrace::vision {
class MotionEstimator;
}

namespace retrace::ui {

/// How a replay runs.
struct ReplayOptions {
  QString method = QStringLiteral("mvh");  ///< a name replayMethods() lists
  double max_speed_mps = 0.5;
  /// Where telemetry.csv and report.json go; empty: nowhere.
  QString outputFolder;
  std::optional<Pose2D> start;  ///< default: where the route was taught from
  int drawEvery = 3;            ///< a match picture every this many steps (0: none)
};

/// The replay methods the application knows, default first.
QStringList replayMethods();
/// The homing settings of a method; false for an unknown name.
bool homingSettingsFor(const QString& method, double max_speed_mps,
                       homing::HomingEngineSettings* settings);

/// Replays a route by visual homing on the worker thread: per step it grabs a frame, runs the
/// HomingEngine, commands the robot, and emits the telemetry (a value type). Pause commands zero
/// at once and keeps the target; the emergency stop stops the robot at once. Every replay writes
/// telemetry.csv and report.json to ReplayOptions::outputFolder.
class ReplayWorker : public RigWorker {
  Q_OBJECT

 public:
  ReplayWorker(RigSettings settings, route::Route route, ReplayOptions options,
               QObject* parent = nullptr);
  ~ReplayWorker() override;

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
  std::unique_ptr<homing::HomingEngine> engine_;
  std::unique_ptr<vision::MotionEstimator> drawEstimator_;
  std::unique_ptr<homing::TelemetryCsvWriter> csv_;
  homing::ReplayReport report_;
  RunState state_ = RunState::Idle;
  double start_s_ = 0.0;
  double timeout_s_ = 0.0;
  int measurePending_ = -1;
  bool homingFinished_ = false;
  int sinceDraw_ = 0;
  Pose2D last_;
};

}  // namespace retrace::ui
