#pragma once

#include <QString>
#include <memory>
#include <optional>

#include "hardware/Camera.h"
#include "hardware/sim/Kinematics.h"
#include "ui/controllers/RigTypes.h"

namespace retrace::sim {
class Simulation;
class SimRobot;
}  // namespace retrace::sim
namespace retrace::hw {
class Robot;
}

namespace retrace::ui {

/// The robot and camera a worker drives, with the simulated time they live in. Built and used on
/// the worker's thread only. Today only the simulator (`sim:` robot and camera) is wired; the
/// serial robots of hardware/RobotFactory plug in here (create() refuses them with a clear
/// message until then).
class SimRig {
 public:
  ~SimRig();
  /// Loads the world and opens the robot and camera; null with *error on failure.
  static std::unique_ptr<SimRig> create(const RigSettings& settings, QString* error);

  hw::Robot& robot();
  sim::SimRobot& simRobot();
  hw::Camera& camera();
  const sim::Simulation& simulation() const { return *sim_; }
  const RigSettings& settings() const { return settings_; }
  CameraInfo cameraInfo() const;
  double time_s() const;

  /// Moves the robot (ground truth and odometry) to `pose`, at rest.
  void placeRobot(const Pose2D& pose);
  /// The frame at the present simulated time.
  std::optional<hw::Frame> grab();
  /// Sends a command now (remembered for the snapshot).
  void command(double v_mps, double w_dps);
  /// Completes the control step that began at t0_s: waits the processing latency, sends `command`
  /// when given, and runs to the end of the period.
  void finishStep(double t0_s, std::optional<sim::Twist> command);
  /// True when the base is not moving.
  bool atRest() const;
  RobotSnapshot snapshot(int step) const;

 private:
  SimRig() = default;
  RigSettings settings_;
  std::unique_ptr<sim::Simulation> sim_;
  sim::Twist commanded_;
};

}  // namespace retrace::ui
