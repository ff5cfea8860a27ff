#pragma once

#include <QObject>

#include "ui/controllers/RigTypes.h"

class QLabel;
class QStatusBar;

namespace retrace::ui {

/// The main window's status bar: the robot link (protocol, battery where known, emergency stop),
/// the camera (resolution, frame rate), the homing loop rate and the clock (the rig's time,
/// simulated or since the hardware connected, and the time of day).
class StatusPanel : public QObject {
  Q_OBJECT

 public:
  StatusPanel(QStatusBar* bar, QObject* parent);

  void showSnapshot(const RobotSnapshot& snapshot);
  void showCamera(const CameraInfo& camera);
  /// The homing loop's rate; < 0: no loop runs.
  void showLoopRate(double hz);

 private:
  void updateClock();

  QLabel *robot_, *camera_, *loop_, *clock_;
  double rigTime_s_ = 0.0;
  bool simulated_ = true;
};

}  // namespace retrace::ui
