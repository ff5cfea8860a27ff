#pragma once

#include <QObject>
#include <memory>

#include "ui/controllers/RigTypes.h"

class QTimer;
class QThread;

namespace retrace::run {
class Rig;
}

namespace retrace::ui {

/// The base of the workers that run on a QThread and drive the rig one control step per event:
/// a timer paces the steps in real time (or as fast as the host can, or only when advance() asks),
/// so queued requests (pause, emergency stop, quit) act between two steps, within one control
/// period. Subclasses implement controlStep(). Every slot runs on the worker's thread.
class RigWorker : public QObject {
  Q_OBJECT

 public:
  explicit RigWorker(RigSettings settings, QObject* parent = nullptr);
  ~RigWorker() override;

 public slots:
  /// Builds the rig on the worker's thread and starts pacing; emits ready() or failed().
  void initialize();
  /// With manual stepping: runs `steps` more control steps.
  void advance(int steps);
  /// Simulated seconds per wall second (<= 0: as fast as possible).
  void setRate(double rate);
  /// Stops the robot at once (bypassing latency) and refuses motion until clearEmergencyStop().
  void emergencyStop();
  void clearEmergencyStop();
  /// Stops the robot, releases the rig and moves this object to `home` (the controller's thread),
  /// which may then delete it once the worker thread has finished.
  void shutdown(QThread* home);

 signals:
  void ready(const retrace::ui::CameraInfo& camera);
  void failed(const QString& message);
  /// After every control step.
  void snapshot(const retrace::ui::RobotSnapshot& snapshot);

 protected:
  /// Called once the rig exists; false with *error to fail initialize().
  virtual bool setUp(QString* error);
  /// One control period: grab, decide, command, and run the simulation to the period's end.
  virtual void controlStep() = 0;
  /// The emergency stop was pressed (the robot is already stopped).
  virtual void onEmergencyStop() {}
  /// Before the rig goes away (the robot is stopped).
  virtual void tearDown() {}
  /// False while there is nothing to step (e.g. before a replay starts, after it ends): the timer
  /// then stops until resumeStepping(), and simulated time stands still.
  virtual bool wantsSteps() const { return true; }
  /// Restarts the pacing after wantsSteps() became true again.
  void resumeStepping() { updateTimer(); }

  run::Rig& rig() { return *rig_; }
  bool hasRig() const { return rig_ != nullptr; }
  const RigSettings& settings() const { return settings_; }
  int stepCount() const { return steps_; }

 private:
  void onTick();
  void updateTimer();

  RigSettings settings_;
  std::unique_ptr<run::Rig> rig_;
  QTimer* timer_ = nullptr;
  int budget_ = 0;
  int steps_ = 0;
};

}  // namespace retrace::ui
