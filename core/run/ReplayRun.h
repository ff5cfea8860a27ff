#pragma once

#include <QString>
#include <functional>
#include <memory>
#include <optional>

#include "core/Pose.h"
#include "core/Twist.h"
#include "core/homing/ReplayMethod.h"
#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "core/run/CameraPort.h"
#include "core/run/ReplayMethods.h"
#include "core/run/StepTiming.h"

namespace retrace::route {
struct Route;
}
namespace retrace::dataset {
class DatasetRecorder;
}

namespace retrace::run {

class Rig;

/// How a replay runs: the method and its settings (engine, evh, qvn, speed_mps, references), the
/// loop's timing and what it writes.
struct ReplayRunSettings : ReplayMethodSettings {
  QString method = QStringLiteral("mvh");  ///< a name of replayMethodNames()
  StepTiming timing;
  /// Where the robot is put before the run (Rig::placeRobot: the simulator); nothing: where it
  /// stands.
  std::optional<Pose2D> start;
  double timeout_s = 0.0;  ///< from start(); 0: from the route's length
  QString world;           ///< report.json's "world"; empty: the rig's world
  QString routeName;       ///< report.json's "route"; empty: the route's name
  /// Where telemetry.csv and report.json are written; empty: nowhere.
  QString outputFolder;
  /// When set (and opened by the caller), every step is recorded: the frame, odometry, ground
  /// truth, telemetry and the command. A recorder that fails only stops recording, never the run.
  dataset::DatasetRecorder* recorder = nullptr;
};

/// What one control step did.
struct ReplayStep {
  /// The run is over (report() is complete).
  bool ended = false;
  /// The robot reported a fault (a lost link, a wheel drop) or the camera delivered nothing: the
  /// robot was stopped and the step skipped; the run goes on when stepped again. Translated.
  QString fault;
  /// The method's step, when it ran: its telemetry, and the frame it saw with the target it
  /// aimed at before the step (for match pictures).
  std::optional<homing::TelemetryRow> telemetry;
  std::optional<Frame> frame;
  int target = -1;
};

/// One replay of a route by a homing::ReplayMethod on a Rig, stepped by whoever owns the thread:
/// `retrace replay` and the experiments (simulated time, as fast as possible), the window's
/// worker (wall clock, or simulated time at a rate), the tests. A step grabs a frame, runs the
/// method, records the telemetry (telemetry.csv, the dataset), sends the command after the
/// processing latency and lets the rig's time run to the end of the period. The run owns every
/// ending: finished (the last waypoint aligned and measured at rest), lost, collision, timeout,
/// and end() for the owner's (operator stop, quitting). When it ends the robot is stopped and
/// report.json is written. Errors are measured by ground truth in each waypoint's taught frame
/// where the rig has it.
class ReplayRun {
 public:
  /// Builds the method for `route` and puts the robot at the start; ready() is false, with error(),
  /// when the method refuses the route or the robot could not be put at the start. `rig` and
  /// `route` must outlive the run.
  ReplayRun(Rig& rig, const route::Route& route, ReplayRunSettings settings);
  ~ReplayRun();
  ReplayRun(const ReplayRun&) = delete;
  ReplayRun& operator=(const ReplayRun&) = delete;

  bool ready() const { return method_ != nullptr; }
  QString error() const { return error_; }
  /// Why telemetry.csv or report.json could not be written (the run goes on without them).
  QString outputError() const { return outputError_; }

  /// The run's clock starts: elapsed times, the duration and the timeout count from here; the
  /// output folder is created and telemetry.csv opened (outputError() tells if not).
  void start();
  /// One control period (see the class comment). After the end it does nothing.
  ReplayStep step();
  /// A control period in which the method does not run (paused, emergency-stopped): with
  /// `sendStop` a zero command goes out after the latency; time runs to the period's end.
  void hold(bool sendStop);
  /// Ends the run with `failure` (empty: as if the route were done): stops the robot, completes
  /// the report and writes report.json. Nothing once ended.
  void end(const QString& failure);

  bool started() const { return started_; }
  bool ended() const { return ended_; }
  /// Seconds since start().
  double elapsed_s() const;
  const homing::ReplayReport& report() const { return report_; }
  homing::ReplayMethod& method() { return *method_; }
  const homing::ReplayMethod& method() const { return *method_; }
  const ReplayRunSettings& settings() const { return settings_; }

  /// "stopped by the operator", translated: the report's failure after the operator's Stop.
  static QString operatorStopText();

 private:
  void noteArrival(const homing::ReplayMethodStep& step, const std::optional<Pose2D>& truth);
  /// Waypoint i's error at the ground-truth pose `truth` (nothing without either).
  void measure(int i, const std::optional<Pose2D>& truth);
  void record(double t_s, const Frame& frame, const homing::TelemetryRow& row,
              const homing::DriveCommand& command);
  Pose2D where() const;

  Rig& rig_;
  const route::Route& route_;
  ReplayRunSettings settings_;
  std::unique_ptr<homing::ReplayMethod> method_;
  std::unique_ptr<homing::TelemetryCsvWriter> csv_;
  homing::ReplayReport report_;
  QString error_;
  QString outputError_;
  double timeout_s_ = 0.0;
  double start_s_ = 0.0;
  bool started_ = false;
  bool ended_ = false;
  bool homingFinished_ = false;
  int measurePending_ = -1;  ///< waypoint whose error is measured once the robot is at rest
  Pose2D last_;
};

/// Steps `run` (started if it was not) until it ends; each step's telemetry goes to `sink`. A
/// fault ends the run (nobody is there to resume it): the headless runs' loop.
void runToEnd(ReplayRun& run, const std::function<void(const homing::TelemetryRow&)>& sink = {});

}  // namespace retrace::run
