#include "ui/StatusPanel.h"

#include <QLabel>
#include <QStatusBar>
#include <QTime>
#include <QTimer>

#include "hardware/camera/CameraWatchdog.h"
#include "ui/Logging.h"

namespace retrace::ui {

namespace {
constexpr double kRateWindow_s = 1.0;
constexpr int kMaxReason_px = 520;  // the whole reason is in the tooltip
const QString kProblemStyle = QStringLiteral("QLabel { color: #b71c1c; font-weight: bold; }");
}  // namespace

StatusPanel::StatusPanel(QStatusBar* bar, QObject* parent) : QObject(parent) {
  robot_ = new QLabel(tr("Robot: not connected"));
  robot_->setObjectName(QStringLiteral("statusRobot"));
  camera_ = new QLabel(tr("Camera: not connected"));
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

double StatusPanel::cameraStallTimeout_s() {
  return hw::CameraWatchdogSettings{}.stall_timeout_s;  // the hardware watchdog's, within 1 s
}

void StatusPanel::showSnapshot(const RobotSnapshot& s) {
  rigTime_s_ = s.t_s;
  simulated_ = s.hasGroundTruth;  // only the simulator knows the true pose
  connected_ = true;
  const QString uri = s.robotUri.isEmpty() ? s.protocol : s.robotUri;
  if (uri != robotUri_) {
    robotUri_ = uri;  // another connection
    linkSeen_ = false;
  }
  linkSeen_ = linkSeen_ || s.connected;
  QString text = s.connected ? tr("Robot: %1 connected").arg(uri)
                 : linkSeen_ ? tr("Robot: %1, link lost").arg(uri)
                             : tr("Robot: %1, waiting for the link").arg(uri);
  if (s.battery_pct >= 0) text += tr(", battery %1 %").arg(s.battery_pct, 0, 'f', 0);
  if (s.emergencyStopped) text += tr(", EMERGENCY STOP");
  robot_->setText(text);
  robot_->setToolTip(QString());
  robot_->setStyleSheet(s.connected || !linkSeen_ ? QString() : kProblemStyle);
  updateCamera(s);
}

void StatusPanel::updateCamera(const RobotSnapshot& s) {
  if (!s.cameraUri.isEmpty()) cameraInfo_.uri = s.cameraUri;
  if (rateStart_s_ < 0.0 || s.t_s < rateStart_s_ || s.frames < rateStartFrames_) {
    rateStart_s_ = s.t_s;  // a new connection (its clock and count start again)
    rateStartFrames_ = s.frames;
  } else if (s.t_s - rateStart_s_ >= kRateWindow_s) {
    deliveredFps_ = double(s.frames - rateStartFrames_) / (s.t_s - rateStart_s_);
    rateStart_s_ = s.t_s;
    rateStartFrames_ = s.frames;
  }
  const double silent_s = s.lastGrab_t_s - s.lastFrame_t_s;
  const bool stalled = silent_s >= cameraStallTimeout_s();
  if (stalled) {
    if (!cameraStalled_) {
      qCWarning(lcUi).noquote() << QStringLiteral("camera %1 delivers no frames (none for %2 s)")
                                       .arg(cameraInfo_.uri)
                                       .arg(silent_s, 0, 'f', 2);
    }
    deliveredFps_ = -1.0;
    setCameraText(
        s.frames == 0
            ? tr("Camera: %1, no frames since connecting (%2 s)")
                  .arg(cameraInfo_.uri)
                  .arg(silent_s, 0, 'f', 1)
            : tr("Camera: %1, no frames for %2 s").arg(cameraInfo_.uri).arg(silent_s, 0, 'f', 1),
        true);
  } else {
    if (cameraStalled_)
      qCInfo(lcUi).noquote() << QStringLiteral("camera %1 delivers again").arg(cameraInfo_.uri);
    QString text = tr("Camera: %1").arg(cameraInfo_.uri);
    if (cameraInfo_.width_px > 0) {
      text += tr(", %1×%2").arg(cameraInfo_.width_px).arg(cameraInfo_.height_px);
    }
    if (deliveredFps_ >= 0.0) text += tr(" at %1 fps").arg(deliveredFps_, 0, 'f', 0);
    setCameraText(text, false);
  }
  cameraStalled_ = stalled;
}

void StatusPanel::showCamera(const CameraInfo& c) {
  cameraInfo_ = c;
  cameraStalled_ = false;
  deliveredFps_ = -1.0;
  rateStart_s_ = -1.0;
  setCameraText(tr("Camera: %1, %2×%3").arg(c.uri).arg(c.width_px).arg(c.height_px), false);
}

void StatusPanel::showConnectionFailed(const QString& reason) {
  connected_ = false;
  robotUri_.clear();
  cameraStalled_ = false;
  deliveredFps_ = -1.0;
  rateStart_s_ = -1.0;
  const QString text = tr("Robot: not connected: %1").arg(reason);
  robot_->setToolTip(text);
  robot_->setText(robot_->fontMetrics().elidedText(text, Qt::ElideRight, kMaxReason_px));
  robot_->setStyleSheet(kProblemStyle);
  setCameraText(tr("Camera: not connected"), true);
  updateClock();
}

void StatusPanel::setCameraText(const QString& text, bool problem) {
  camera_->setText(text);
  camera_->setStyleSheet(problem ? kProblemStyle : QString());
}

void StatusPanel::showLoopRate(double hz) {
  loop_->setText(hz < 0 ? tr("Homing loop: –") : tr("Homing loop: %1 Hz").arg(hz, 0, 'f', 1));
}

void StatusPanel::updateClock() {
  const QString now = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
  if (!connected_) {
    clock_->setText(now);
    return;
  }
  clock_->setText(simulated_ ? tr("Sim %1 s · %2").arg(rigTime_s_, 0, 'f', 1).arg(now)
                             : tr("Connected %1 s · %2").arg(rigTime_s_, 0, 'f', 1).arg(now));
}

}  // namespace retrace::ui
