#pragma once

#include <memory>

#include "core/run/Rig.h"
#include "hardware/sim/SimRobot.h"
#include "hardware/sim/World.h"

namespace retrace::sim {

class Simulation;

/// The simulator as a run::Rig: a Simulation (world, simulated clock, robot with its odometry
/// noise) with the world's camera mounted on the robot. Time moves only in advanceTo(); ground
/// truth is known; placeRobot() puts the robot anywhere and mounts a fresh camera there.
class SimulatedRig final : public run::Rig {
 public:
  /// The robot starts at the world's route start (or the origin), the camera open.
  SimulatedRig(World world, SimRobotSettings robotSettings = {});
  ~SimulatedRig() override;
  /// False with *error when the camera did not open.
  bool open(QString* error);

  run::RobotPort& robot() override;
  const run::RobotPort& robot() const override;
  CameraModel cameraModel() const override;
  double time_s() const override;
  void advanceTo(double t_s) override;
  bool simulated() const override { return true; }
  std::optional<Pose2D> groundTruth() const override;
  int collisionCount() const override;
  QString worldPath() const override;
  Twist measuredTwist() const override;
  bool placeRobot(const Pose2D& pose, QString* error) override;

  Simulation& simulation() { return *sim_; }
  const Simulation& simulation() const { return *sim_; }
  SimRobot& simRobot();

 protected:
  std::optional<run::Frame> grabFrame() override;

 private:
  std::unique_ptr<Simulation> sim_;
};

}  // namespace retrace::sim
