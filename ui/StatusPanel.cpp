#include "ui/StatusPanel.h"

#include <QLabel>
#include <QStatusBar>
#include <QTime>
#include <QTimer>

namespace retrace::ui {

StatusPanel::StatusPanel(QStatusBar* bar, QObject* parent) : QObject(parent) {
  robot_ = new QLabel(tr("Robot: not connected"));
  robot_->setObjectName(QStringLiteral("statusRobot"));
  camera_ = new QLabel(tr("Camera: –"));
  camera_->setObjectName(QStringLiteral("statusCamera"));
  loop_ = new QLabel(tr("Homing loop: –"));
  loop_->setObjectName(QStringLiteral("statusLoopRate"));
  clock_ = new QLabel;
  clock_->setObjectName(QStringLiteral("statusClock"));
  for (QLabel* l : {robot_, camera_, loop_, clock_}) bar->addPermanentWidget(l);
  auto* timer = new QTimer(this);
  connect(timer, &QTimer::timeout, this, &StatusPanel::updateClock);
  timer->start(500);
  updateClock();
}

void StatusPanel::showSnapshot(const RobotSnapshot& s) {
  rigTime_s_ = s.t_s;
  simulated_ = s.hasGroundTruth;  // only the simulator knows the true pose
  QString text = s.connected ? tr("Robot: %1 connected").arg(s.protocol) : tr("Robot: link lost");
  if (s.battery_pct >= 0) text += tr(", battery %1 %").arg(s.battery_pct, 0, 'f', 0);
  if (s.emergencyStopped) text += tr(", EMERGENCY STOP");
  robot_->setText(text);
}

void StatusPanel::showCamera(const CameraInfo& c) {
  camera_->setText(
      tr("Camera: %1×%2 at %3 fps").arg(c.width_px).arg(c.height_px).arg(c.fps, 0, 'f', 0));
}

void StatusPanel::showLoopRate(double hz) {
  loop_->setText(hz < 0 ? tr("Homing loop: –") : tr("Homing loop: %1 Hz").arg(hz, 0, 'f', 1));
}

void StatusPanel::updateClock() {
  const QString now = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
  clock_->setText(simulated_ ? tr("Sim %1 s · %2").arg(rigTime_s_, 0, 'f', 1).arg(now)
                             : tr("Connected %1 s · %2").arg(rigTime_s_, 0, 'f', 1).arg(now));
}

}  // namespace retrace::ui
