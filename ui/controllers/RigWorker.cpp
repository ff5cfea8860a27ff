#include "ui/controllers/RigWorker.h"

#include <QThread>
#include <QTimer>
#include <cmath>

#include "core/run/Rig.h"
#include "hardware/RigFactory.h"
#include "ui/Logging.h"

namespace retrace::ui {

RigWorker::RigWorker(RigSettings settings, QObject* parent)
    : QObject(parent), settings_(std::move(settings)) {}

RigWorker::~RigWorker() = default;

void RigWorker::initialize() {
  QString error;
  rig_ = hw::makeRig(rigSpecOf(settings_), &error);
  if (rig_ && !setUp(&error)) rig_.reset();
  if (!rig_) {
    emit failed(error);
    return;
  }
  if (!rig_->simulated()) {  // real hardware runs in real time, paced by the timer
    settings_.rate = 1.0;
    settings_.manualStepping = false;
  }
  timer_ = new QTimer(this);
  timer_->setTimerType(Qt::PreciseTimer);
  connect(timer_, &QTimer::timeout, this, &RigWorker::onTick);
  updateTimer();
  emit ready(cameraInfoOf(*rig_, settings_));
  emit snapshot(snapshotOf(*rig_, settings_, steps_));
}

bool RigWorker::setUp(QString*) { return true; }

void RigWorker::advance(int steps) {
  budget_ += std::max(0, steps);
  updateTimer();
}

void RigWorker::setRate(double rate) {
  if (rig_ && !rig_->simulated()) return;  // the wall clock sets the pace
  settings_.rate = rate;
  updateTimer();
}

void RigWorker::updateTimer() {
  if (!timer_) return;
  if (settings_.manualStepping) {
    timer_->setInterval(0);
    if (budget_ > 0 && !timer_->isActive()) timer_->start();
    if (budget_ <= 0) timer_->stop();
    return;
  }
  const double period_ms = settings_.timing.control_period_s * 1000.0;
  timer_->setInterval(settings_.rate > 0 ? int(std::lround(period_ms / settings_.rate)) : 0);
  if (!timer_->isActive()) timer_->start();
}

void RigWorker::onTick() {
  if (!rig_) return;
  if (!wantsSteps()) {
    timer_->stop();
    return;
  }
  if (settings_.manualStepping) {
    if (budget_ <= 0) {
      timer_->stop();
      return;
    }
    --budget_;
  }
  controlStep();
  ++steps_;
  if (rig_) emit snapshot(snapshotOf(*rig_, settings_, steps_));
  if (settings_.manualStepping && budget_ <= 0 && timer_) timer_->stop();
}

void RigWorker::emergencyStop() {
  if (!rig_) return;
  rig_->robot().emergencyStop();
  rig_->command(0.0, 0.0);
  onEmergencyStop();
  emit snapshot(snapshotOf(*rig_, settings_, steps_));
}

void RigWorker::clearEmergencyStop() {
  if (!rig_) return;
  rig_->robot().clearEmergencyStop();
  emit snapshot(snapshotOf(*rig_, settings_, steps_));  // the status bar no longer shows the stop
}

void RigWorker::shutdown(QThread* home) {
  if (timer_) timer_->stop();
  if (rig_) {
    rig_->robot().emergencyStop();  // the robot stops before anything else goes away
    tearDown();
    rig_.reset();
  }
  delete timer_;
  timer_ = nullptr;
  qCDebug(lcUi) << "worker shut down after" << steps_ << "steps";
  moveToThread(home);
}

}  // namespace retrace::ui
