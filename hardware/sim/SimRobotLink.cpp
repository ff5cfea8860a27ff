#include "hardware/sim/SimRobotLink.h"

namespace retrace::sim {

SimRobotLink::SimRobotLink(SimRobot& robot, QString uri, QObject* parent)
    : hw::Robot(parent), robot_(&robot), uri_(std::move(uri)) {
  connect(&robot, &hw::Robot::odometryChanged, this, &hw::Robot::odometryChanged);
  connect(&robot, &hw::Robot::statusChanged, this, &hw::Robot::statusChanged);
  connect(&robot, &hw::Robot::faultRaised, this, &hw::Robot::faultRaised);
}

SimRobotLink::~SimRobotLink() {
  if (opened_) close();
}

bool SimRobotLink::open(QString* error) {
  if (!robot_) {
    if (error) *error = tr("the simulation behind %1 is gone").arg(uri_);
    return false;
  }
  opened_ = robot_->open(error);
  return opened_;
}

void SimRobotLink::close() {
  opened_ = false;
  if (robot_) robot_->close();
}

void SimRobotLink::command(double v_mps, double w_dps) {
  if (robot_) robot_->command(v_mps, w_dps);
}

void SimRobotLink::emergencyStop() {
  if (robot_) robot_->emergencyStop();
}

void SimRobotLink::clearEmergencyStop() {
  if (robot_) robot_->clearEmergencyStop();
}

hw::OdometrySample SimRobotLink::odometry() const {
  return robot_ ? robot_->odometry() : hw::OdometrySample{};
}

hw::RobotStatus SimRobotLink::status() const {
  if (robot_) return robot_->status();
  hw::RobotStatus s;
  s.protocol = QStringLiteral("sim");
  return s;
}

}  // namespace retrace::sim
