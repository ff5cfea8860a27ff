#pragma once

#include <memory>

#include "core/Clock.h"
#include "hardware/sim/SimRobot.h"
#include "hardware/sim/World.h"

namespace retrace::hw {
class Camera;
}

namespace retrace::sim {

/// A simulated run: a World, the simulated clock and the robot driving in it, plus an optional
/// camera (usually a SimCamera looking from robot().groundTruth()). Time moves only in step().
/// The robot starts open (connected) at the world's route start, if any. Not copyable: the robot
/// and the camera refer to the world and the clock held here.
class Simulation {
 public:
  explicit Simulation(World world, SimRobotSettings robotSettings = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  const World& world() const { return world_; }
  const SimulatedClock& clock() const { return clock_; }
  SimRobot& robot() { return *robot_; }
  const SimRobot& robot() const { return *robot_; }
  double time_s() const { return clock_.now_s(); }

  /// Advances the clock by dt_s (> 0) and integrates the robot's motion to the new time.
  void step(double dt_s);
  /// Steps by at most max_step_s until the clock reads t_s.
  void runUntil(double t_s, double max_step_s = 0.01);

  /// Installs the camera (replacing any previous one); it may refer to world(), clock() and
  /// robot(), which outlive it.
  void setCamera(std::unique_ptr<hw::Camera> camera);
  hw::Camera* camera() const { return camera_.get(); }
  /// What every simulated run does first: puts the robot at `start` (odometry too), mounts the
  /// world's camera on it and opens it. The camera on success; nothing with *error (the
  /// camera's reason) when it did not open.
  hw::Camera* startAt(const Pose2D& start, QString* error);

 private:
  World world_;
  SimulatedClock clock_;
  std::unique_ptr<SimRobot> robot_;
  std::unique_ptr<hw::Camera> camera_;  // declared last: destroyed first
};

}  // namespace retrace::sim
