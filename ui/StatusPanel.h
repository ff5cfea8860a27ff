#pragma once

#include <QObject>
#include <QString>

#include "ui/controllers/RigTypes.h"

class QLabel;
class QStatusBar;

namespace retrace::ui {

/// The main window's status bar: the robot as connected (its URI, battery where known,
/// emergency stop, or why it is not connected), the camera (its URI, resolution and the frame
/// rate it really delivers, or how long it has delivered nothing), the homing loop rate and the
/// clock (the rig's time, simulated or since the hardware connected, and the time of day).
///
/// The camera's watchdog runs on the rig's clock, from the snapshots: when the worker has asked
/// for frames for cameraStallTimeout_s() without getting a new one, the camera reads "no frames".
class StatusPanel : public QObject {
  Q_OBJECT

 public:
  StatusPanel(QStatusBar* bar, QObject* parent);

  /// A camera that gave no new frame for this long (rig time) is shown as not delivering.
  static double cameraStallTimeout_s();

  void showSnapshot(const RobotSnapshot& snapshot);
  void showCamera(const CameraInfo& camera);
  /// The homing loop's rate; < 0: no loop runs.
  void showLoopRate(double hz);
  /// The rig could not be built: nothing is connected, for `reason`.
  void showConnectionFailed(const QString& reason);

  bool cameraStalled() const { return cameraStalled_; }

 private:
  void updateClock();
  void updateCamera(const RobotSnapshot& snapshot);
  void setCameraText(const QString& text, bool problem);

  QLabel *robot_, *camera_, *loop_, *clock_;
  double rigTime_s_ = 0.0;
  bool simulated_ = true;
  bool connected_ = false;
  QString robotUri_;       ///< of the snapshots shown
  bool linkSeen_ = false;  ///< that robot's link was up once (else it is still coming up)
  CameraInfo cameraInfo_;
  bool cameraStalled_ = false;
  // The delivered frame rate, measured over about a second of rig time.
  double rateStart_s_ = -1.0;
  std::uint64_t rateStartFrames_ = 0;
  double deliveredFps_ = -1.0;
};

}  // namespace retrace::ui
