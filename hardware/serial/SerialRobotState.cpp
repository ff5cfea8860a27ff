#include <QCoreApplication>
#include <QMutexLocker>
#include <numbers>

#include "hardware/Logging.h"
#include "hardware/serial/SerialRobotWorker.h"
#include "hardware/sim/Kinematics.h"

// The state side of the worker: what the robot's events do to the odometry, the status and the
// latched faults, the operator's clearing of a fault, and publishing all of it to the robot.
namespace retrace::hw::serial {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(SerialRobot)
};
}  // namespace

void SerialRobot::Worker::clearFault(bool clearEmergency) {
  if (clearEmergency) status_.emergencyStopped = false;
  if (status_.fault == RobotFault::LinkLost && !linkUp_) {
    qCInfo(lcSerial) << "the link is still down; the fault stays";
    publish(false);
    return;
  }
  if (status_.fault != RobotFault::None) {
    qCInfo(lcSerial) << "operator cleared" << status_.faultMessage;
    status_.fault = RobotFault::None;
    status_.faultMessage.clear();
    held_ = false;
    if (port_->isOpen()) write(dialect_->resumeSequence());
  }
  publish(false);
}

void SerialRobot::Worker::latch(RobotFault fault, const QString& message, bool override) {
  if (status_.fault != RobotFault::None && !override) return;
  status_.fault = fault;
  status_.faultMessage = message;
  held_ = true;
  if (port_->isOpen()) {
    discardUnwritten();
    port_->clear(QSerialPort::Output);
    writeMotion(dialect_->stopCommand(), true);
  }
  qCWarning(lcSerial).noquote() << message;
  QMetaObject::invokeMethod(
      robot_, [r = robot_, fault, message] { emit r->faultRaised(fault, message); },
      Qt::QueuedConnection);
}

void SerialRobot::Worker::process(const std::vector<SerialEvent>& events, double now) {
  bool moved = false;
  for (const SerialEvent& e : events) {
    switch (e.kind) {
      case SerialEvent::Kind::ValidData:
        ++counters_.validFrames;
        lastValidData_s_ = now;
        if (!linkUp_) {
          linkUp_ = true;
          status_.connected = true;
          if (lostReported_) {
            lostReported_ = false;
            status_.faultMessage =
                Tr::tr("the robot on %1 answers again; stopped until the operator resumes")
                    .arg(settings_.portName);
            qCInfo(lcSerial).noquote() << status_.faultMessage;
          }
        }
        break;
      case SerialEvent::Kind::WheelTravel: {
        const double ds = (e.left_m + e.right_m) / 2.0;
        const double dh_deg =
            (e.left_m - e.right_m) / dialect_->wheelBase_m() * 180.0 / std::numbers::pi;
        odometry_.pose = sim::integrateArc(odometry_.pose, ds, dh_deg);
        odometry_.pose.heading_deg = wrapDeg(odometry_.pose.heading_deg);
        if (lastTravel_s_ > 0 && now > lastTravel_s_) {
          odometry_.v_mps = ds / (now - lastTravel_s_);
          odometry_.w_dps = dh_deg / (now - lastTravel_s_);
        }
        lastTravel_s_ = now;
        odometry_.t_s = now - startedAt_s_;
        moved = true;
        break;
      }
      case SerialEvent::Kind::Fault:
        latch(e.fault, e.message, false);
        break;
      case SerialEvent::Kind::FaultGone:
        break;
      case SerialEvent::Kind::BadData:
        ++counters_.badData;
        if (!badDataReported_) {
          badDataReported_ = true;
          qCWarning(lcSerial).noquote()
              << Tr::tr("bad data from the robot on %1 (%2); skipped, reported once per connection")
                     .arg(settings_.portName, e.message);
        }
        break;
      case SerialEvent::Kind::Battery:
        status_.battery_pct = e.battery_pct;
        break;
      case SerialEvent::Kind::ImplausibleTravel:
        ++counters_.implausibleReadings;
        if (!implausibleReported_) {
          implausibleReported_ = true;
          qCWarning(lcSerial).noquote() << Tr::tr("robot on %1: %2 (reported once per connection)")
                                               .arg(settings_.portName, e.message);
        }
        break;
    }
  }
  if (!events.empty()) publish(moved);
}

void SerialRobot::Worker::publishCounters() {
  {
    QMutexLocker lock(&shared_->mutex);
    shared_->counters = counters_;
  }
  if (settings_.clock) {
    QMetaObject::invokeMethod(
        robot_, [r = robot_] { emit r->bytesExchanged(); }, Qt::QueuedConnection);
  }
}

void SerialRobot::Worker::publish(bool moved) {
  bool statusChanged = false;
  {
    QMutexLocker lock(&shared_->mutex);
    if (moved) shared_->odometry = odometry_;
    const RobotStatus& old = shared_->status;
    statusChanged = old.connected != status_.connected || old.fault != status_.fault ||
                    old.faultMessage != status_.faultMessage ||
                    old.emergencyStopped != status_.emergencyStopped ||
                    old.battery_pct != status_.battery_pct;
    shared_->status = status_;
    shared_->counters = counters_;
  }
  if (moved) {
    QMetaObject::invokeMethod(
        robot_, [r = robot_, o = odometry_] { emit r->odometryChanged(o); }, Qt::QueuedConnection);
  }
  if (statusChanged) {
    QMetaObject::invokeMethod(
        robot_, [r = robot_, s = status_] { emit r->statusChanged(s); }, Qt::QueuedConnection);
  }
}

}  // namespace retrace::hw::serial
