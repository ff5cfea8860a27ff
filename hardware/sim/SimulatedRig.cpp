#include "hardware/sim/SimulatedRig.h"

#include "hardware/Camera.h"
#include "hardware/sim/Simulation.h"

namespace retrace::sim {

SimulatedRig::SimulatedRig(World world, SimRobotSettings robotSettings)
    : sim_(std::make_unique<Simulation>(std::move(world), robotSettings)) {}

SimulatedRig::~SimulatedRig() { sim_->robot().emergencyStop(); }

bool SimulatedRig::open(QString* error) {
  if (!sim_->startAt(sim_->robot().groundTruth(), error)) return false;
  startCounting();
  return true;
}

run::RobotPort& SimulatedRig::robot() { return sim_->robot(); }
const run::RobotPort& SimulatedRig::robot() const { return sim_->robot(); }
SimRobot& SimulatedRig::simRobot() { return sim_->robot(); }

CameraModel SimulatedRig::cameraModel() const {
  return sim_->camera() ? sim_->camera()->model() : sim_->world().camera.model();
}

double SimulatedRig::time_s() const { return sim_->time_s(); }

void SimulatedRig::advanceTo(double t_s) {
  if (t_s > sim_->time_s()) sim_->runUntil(t_s);
}

std::optional<Pose2D> SimulatedRig::groundTruth() const { return sim_->robot().groundTruth(); }

int SimulatedRig::collisionCount() const { return sim_->robot().collisionCount(); }

QString SimulatedRig::worldPath() const { return sim_->world().sourcePath; }

Twist SimulatedRig::measuredTwist() const { return sim_->robot().actualTwist(); }

bool SimulatedRig::placeRobot(const Pose2D& pose, QString* error) {
  run::Rig::placeRobot(pose, error);
  return sim_->startAt(pose, error) != nullptr;
}

std::optional<run::Frame> SimulatedRig::grabFrame() {
  if (!sim_->camera()) return std::nullopt;
  return sim_->camera()->grab();
}

}  // namespace retrace::sim
