#pragma once

#include <QImage>
#include <QObject>
#include <QString>
#include <memory>

#include "ui/controllers/RigTypes.h"

namespace retrace::ui {

class TeachWorker;
class WorkerThread;

/// The Teach mode's controller, without widgets: owns the teach worker on its thread. The drive
/// command is the operator's (joystick, keyboard); letting go sends zero. While teaching, every
/// waypoint is journaled to journalFolder(), which the next start can recover.
class TeachController : public QObject {
  Q_OBJECT

 public:
  /// `journalFolder`: where the autosave of a route being taught lives.
  explicit TeachController(QString journalFolder, QObject* parent = nullptr);
  ~TeachController() override;

  /// Connects to the robot and camera (the previous worker, if any, is shut down first).
  void connectRig(const RigSettings& rig);
  bool isConnected() const;
  bool isTeaching() const { return teaching_; }
  const QString& journalFolder() const { return journalFolder_; }
  const RobotSnapshot& lastSnapshot() const { return lastSnapshot_; }
  int waypointCount() const { return waypoints_; }

  void setDrive(double v_mps, double w_dps);
  /// True while the operator's last command moves the robot, or the robot still moves.
  bool isDriving() const;
  void startTeaching(const QString& routeName);
  void markWaypoint();
  void finish(const QString& destination);
  void discard();
  void emergencyStop();
  void clearEmergencyStop();
  void advance(int steps);
  bool shutdown(int timeout_ms = 5000);

  /// True when the journal holds waypoints of a route whose teaching was interrupted.
  bool hasRecoverableRoute() const;
  /// Saves the interrupted route to `destination` and removes the journal; false with *error.
  bool recoverRoute(const QString& destination, QString* error);
  /// Removes the journal of an interrupted route.
  void dropRecoverableRoute();

 signals:
  void ready(const retrace::ui::CameraInfo& camera);
  void failed(const QString& message);
  void snapshot(const retrace::ui::RobotSnapshot& snapshot);
  void frame(const QImage& image, int matches);
  void referenceChanged(const QImage& image);
  void waypointCaptured(int index, const QImage& image, const QString& kind);
  void viewWarning(int index, const QString& text);
  void teachingChanged(bool teaching);
  void saved(const QString& destination, int waypoints);
  void saveFailed(const QString& message);

 private:
  QString journalFolder_;
  std::unique_ptr<WorkerThread> thread_;
  TeachWorker* worker_ = nullptr;
  bool teaching_ = false;
  int waypoints_ = 0;
  RobotSnapshot lastSnapshot_;
  double drive_v_mps_ = 0.0;
  double drive_w_dps_ = 0.0;
};

}  // namespace retrace::ui
