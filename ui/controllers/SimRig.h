#pragma once

#include <QString>
#include <memory>
#include <optional>

#include "hardware/Camera.h"
#include "hardware/sim/Kinematics.h"
#include "ui/controllers/RigTypes.h"

namespace retrace {
class Clock;
}
namespace retrace::sim {
class Simulation;
class SimRobot;
}  // namespace retrace::sim
namespace retrace::hw {
class Robot;
}

namespace retrace::ui {

/// The robot and camera a worker drives, with the time they live in. Built and used on the
/// worker's thread only. Either the simulator (`sim:` robot and camera, simulated time, ground
/// truth), or real hardware: a robot from hardware/RobotFactory (`create2:`, `kobuki:`,
/// `arduino:`) with a camera from hardware/camera/CameraFactory (`device:`, `file:`, `images:`),
/// on the wall clock, without ground truth. The two cannot be mixed: the simulator's camera
/// renders the simulated robot's pose.
class SimRig {
 public:
  ~SimRig();
  /// Loads the world and opens the robot and camera; null with *error on failure.
  static std::unique_ptr<SimRig> create(const RigSettings& settings, QString* error);
  /// Whether create(`chosen`) can work, checked as create() does it and released again: the URIs
  /// parse and pair (sim: with sim:), the world loads, the robot and the camera open. A hardware
  /// robot or camera whose URI is the one `inUse` already holds is built but not opened again (the
  /// application keeps it busy; the status bar tells how it does). False with *error naming the
  /// robot or camera and why.
  static bool probe(const RigSettings& chosen, const RigSettings& inUse, QString* error);

  hw::Robot& robot();
  hw::Camera& camera();
  /// True for the simulator; false for real hardware.
  bool simulated() const { return sim_ != nullptr; }
  /// The simulation and its robot (simulated() only).
  const sim::Simulation& simulation() const { return *sim_; }
  sim::Simulation& simulation() { return *sim_; }
  sim::SimRobot& simRobot();
  /// The robot's true pose where it is known (the simulator).
  std::optional<Pose2D> groundTruth() const;
  /// The world file of the simulation; empty on real hardware.
  QString worldPath() const;
  /// Collisions with the world so far (0 on real hardware: its bumper is a fault).
  int collisionCount() const;
  const RigSettings& settings() const { return settings_; }
  CameraInfo cameraInfo() const;
  double time_s() const;

  /// Moves the robot (ground truth and odometry) to `pose`, at rest. Real hardware stays where it
  /// is: the command is cleared only.
  void placeRobot(const Pose2D& pose);
  /// The frame at the present simulated time (nothing when the camera has no new one); the
  /// snapshot tells when a new frame last came.
  std::optional<hw::Frame> grab();
  /// Sends a command now (remembered for the snapshot).
  void command(double v_mps, double w_dps);
  /// Completes the control step that began at t0_s: waits the processing latency, sends `command`
  /// when given, and runs to the end of the period. On real hardware the command goes out at
  /// once; the worker's timer paces the periods.
  void finishStep(double t0_s, std::optional<sim::Twist> command);
  /// True when the base is not moving.
  bool atRest() const;
  RobotSnapshot snapshot(int step) const;

 private:
  SimRig() = default;
  /// Which parts createHardware() opens.
  struct Opening {
    bool robot = true;
    bool camera = true;
  };
  static std::unique_ptr<SimRig> createHardware(const RigSettings& settings, Opening opening,
                                                QString* error);
  /// The connection's time, from which the camera's delivery is counted.
  void startCounting();
  RigSettings settings_;
  std::unique_ptr<sim::Simulation> sim_;
  // Real hardware (sim_ null): the camera's frames are stamped on this clock.
  std::unique_ptr<Clock> wallClock_;
  std::unique_ptr<hw::Robot> hwRobot_;
  std::unique_ptr<hw::Camera> hwCamera_;
  sim::Twist commanded_;
  // The camera's delivery, on the rig's clock.
  double lastGrab_s_ = 0.0;
  double lastFrame_s_ = 0.0;
  std::uint64_t frames_ = 0;
  std::optional<std::uint64_t> lastSeq_;
  double lastFrameStamp_s_ = 0.0;
};

}  // namespace retrace::ui
