#pragma once

#include <QPointer>

#include "hardware/sim/SimRobot.h"

namespace retrace::sim {

/// A hw::Robot handle onto a SimRobot that someone else owns (a Simulation), so code that owns
/// its robot through makeRobot("sim:") can drive the simulation's robot. Calls go to the robot,
/// its signals are relayed. If the robot is destroyed first, the link reports disconnected and
/// ignores commands. Destroying the link closes the robot, as unplugging a real one stops it.
class SimRobotLink final : public hw::Robot {
  Q_OBJECT

 public:
  SimRobotLink(SimRobot& robot, QString uri, QObject* parent = nullptr);
  ~SimRobotLink() override;

  QString uri() const override { return uri_; }
  bool open(QString* error) override;
  void close() override;
  void command(double v_mps, double w_dps) override;
  void emergencyStop() override;
  void clearEmergencyStop() override;
  hw::OdometrySample odometry() const override;
  hw::RobotStatus status() const override;

  /// The robot behind the link (null once it is gone).
  SimRobot* simRobot() const { return robot_.data(); }

 private:
  QPointer<SimRobot> robot_;
  QString uri_;
  bool opened_ = false;
};

}  // namespace retrace::sim
