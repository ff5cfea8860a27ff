#pragma once

#include <QImage>
#include <QObject>
#include <memory>

#include "core/route/Route.h"
#include "ui/controllers/ReplayWorker.h"
#include "ui/controllers/RigTypes.h"

namespace retrace::ui {

class WorkerThread;

/// The Replay mode's controller, without widgets: owns the replay worker on its thread and relays
/// its value-type signals (queued) to the GUI thread. Tests drive it directly; with
/// RigSettings::manualStepping they decide every control step through advance().
class ReplayController : public QObject {
  Q_OBJECT

 public:
  explicit ReplayController(QObject* parent = nullptr);
  ~ReplayController() override;

  /// Prepares a replay of `route` (the previous worker, if any, is shut down first).
  void load(const RigSettings& rig, const route::Route& route, const ReplayOptions& options);
  bool isLoaded() const;
  const route::Route& route() const { return route_; }
  const ReplayOptions& options() const { return options_; }
  RunState state() const { return state_; }
  const RobotSnapshot& lastSnapshot() const { return lastSnapshot_; }
  int lastTarget() const { return lastTarget_; }

  void start();
  void pause();
  void resume();
  void stop();
  void emergencyStop();
  /// The operator released the emergency stop: the robot may move again, but a replay stopped
  /// by it stays stopped until resume().
  void clearEmergencyStop();
  /// Manual stepping: run `steps` more control steps.
  void advance(int steps);
  void setRate(double rate);
  /// Stops the robot, then the worker thread (bounded wait); false if it did not end in time.
  bool shutdown(int timeout_ms = 5000);

 signals:
  void ready(const retrace::ui::CameraInfo& camera);
  void failed(const QString& message);
  void stateChanged(retrace::ui::RunState state);
  void telemetry(const retrace::homing::TelemetryRow& row);
  void snapshot(const retrace::ui::RobotSnapshot& snapshot);
  void matchPicture(const QImage& picture, int target);
  /// The replay paused on a robot fault (see ReplayWorker::pausedByFault).
  void pausedByFault(const QString& message);
  void finished(const retrace::homing::ReplayReport& report, const QString& outputFolder);

 private:
  template <typename Slot>
  void queue(Slot slot);

  std::unique_ptr<WorkerThread> thread_;
  ReplayWorker* worker_ = nullptr;
  route::Route route_;
  ReplayOptions options_;
  RunState state_ = RunState::Idle;
  RobotSnapshot lastSnapshot_;
  int lastTarget_ = 0;
};

}  // namespace retrace::ui
