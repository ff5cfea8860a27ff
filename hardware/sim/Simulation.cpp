#include "hardware/sim/Simulation.h"

#include <cmath>

#include "hardware/Camera.h"
#include "hardware/Logging.h"
#include "hardware/sim/SimCamera.h"

namespace retrace::sim {

Simulation::Simulation(World world, SimRobotSettings robotSettings)
    : world_(std::move(world)),
      robot_(std::make_unique<SimRobot>(world_, clock_, std::move(robotSettings))) {
  robot_->open(nullptr);  // the simulated robot is always there: no link to bring up
}

Simulation::~Simulation() = default;

void Simulation::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    qCWarning(lcSim) << "simulation step of" << dt_s << "s ignored";
    return;
  }
  clock_.advance(dt_s);
  robot_->advanceTo(clock_.now_s());
}

void Simulation::runUntil(double t_s, double max_step_s) {
  if (!(max_step_s > 0.0)) max_step_s = 0.01;
  while (clock_.now_s() < t_s) {
    // Set rather than add, so the run ends exactly at t_s.
    clock_.set(std::min(clock_.now_s() + max_step_s, t_s));
    robot_->advanceTo(clock_.now_s());
  }
}

void Simulation::setCamera(std::unique_ptr<hw::Camera> camera) { camera_ = std::move(camera); }

hw::Camera* Simulation::startAt(const Pose2D& start, QString* error) {
  robot_->setPose(start);
  robot_->resetOdometry(start);
  SimRobot* robot = robot_.get();
  setCamera(std::make_unique<SimCamera>(world_, clock_, [robot] { return robot->groundTruth(); }));
  return camera_->open(error) ? camera_.get() : nullptr;
}

}  // namespace retrace::sim
