#include "ui/controllers/SimRig.h"

#include <QCoreApplication>
#include <cmath>

#include "hardware/RobotFactory.h"
#include "hardware/sim/SimCamera.h"
#include "hardware/sim/Simulation.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::ui {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(SimRig)
};
}  // namespace

SimRig::~SimRig() = default;

std::unique_ptr<SimRig> SimRig::create(const RigSettings& settings, QString* error) {
  const auto fail = [&](const QString& why) -> std::unique_ptr<SimRig> {
    if (error) *error = why;
    return nullptr;
  };
  QString uriError;
  const auto uri = hw::parseRobotUri(settings.robotUri, &uriError);
  if (!uri) return fail(Tr::tr("robot: %1").arg(uriError));
  if (uri->scheme != QLatin1String("sim")) {
    return fail(Tr::tr("robot %1: the application drives simulated robots (sim:) so far; use "
                       "'retrace drive' for serial robots")
                    .arg(settings.robotUri));
  }
  if (!settings.cameraUri.startsWith(QLatin1String("sim:"))) {
    return fail(Tr::tr("camera %1: the application shows simulated cameras (sim:) so far")
                    .arg(settings.cameraUri));
  }
  sim::WorldError worldError;
  auto world = sim::loadWorld(settings.world, &worldError);
  if (!world) return fail(worldError.message());

  std::unique_ptr<SimRig> rig(new SimRig);
  rig->settings_ = settings;
  sim::SimRobotSettings robotSettings;
  robotSettings.odometry_seed = settings.seed;
  robotSettings.uri = settings.robotUri;
  rig->sim_ = std::make_unique<sim::Simulation>(std::move(*world), robotSettings);
  sim::SimRobot& robot = rig->sim_->robot();
  rig->sim_->setCamera(std::make_unique<sim::SimCamera>(rig->sim_->world(), rig->sim_->clock(),
                                                        [&robot] { return robot.groundTruth(); }));
  QString cameraError;
  if (!rig->sim_->camera()->open(&cameraError)) {
    return fail(Tr::tr("the camera did not open: %1").arg(cameraError));
  }
  return rig;
}

hw::Robot& SimRig::robot() { return sim_->robot(); }
sim::SimRobot& SimRig::simRobot() { return sim_->robot(); }
hw::Camera& SimRig::camera() { return *sim_->camera(); }
double SimRig::time_s() const { return sim_->time_s(); }

CameraInfo SimRig::cameraInfo() const {
  CameraInfo info;
  const CameraModel model = sim_->camera()->model();
  info.uri = settings_.cameraUri;
  info.width_px = model.width;
  info.height_px = model.height;
  info.fps = 1.0 / settings_.timing.control_period_s;
  return info;
}

void SimRig::placeRobot(const Pose2D& pose) {
  sim_->robot().setPose(pose);
  sim_->robot().resetOdometry(pose);
  commanded_ = {};
}

std::optional<hw::Frame> SimRig::grab() { return sim_->camera()->grab(); }

void SimRig::command(double v_mps, double w_dps) {
  commanded_ = {v_mps, w_dps};
  sim_->robot().command(v_mps, w_dps);
}

void SimRig::finishStep(double t0_s, std::optional<sim::Twist> next) {
  const double period = settings_.timing.control_period_s;
  const double latency = std::min(settings_.timing.processing_latency_s, period);
  if (next) {
    sim_->runUntil(t0_s + latency);
    command(next->v_mps, next->w_dps);
  }
  sim_->runUntil(t0_s + period);
}

bool SimRig::atRest() const {
  const sim::Twist twist = sim_->robot().actualTwist();
  return std::abs(twist.v_mps) < 1e-4 && std::abs(twist.w_dps) < 1e-3;
}

RobotSnapshot SimRig::snapshot(int step) const {
  const sim::SimRobot& robot = sim_->robot();
  RobotSnapshot s;
  s.step = step;
  s.t_s = sim_->time_s();
  s.groundTruth = robot.groundTruth();
  s.hasGroundTruth = true;
  s.odometry = robot.odometry().pose;
  s.commanded_v_mps = commanded_.v_mps;
  s.commanded_w_dps = commanded_.w_dps;
  const sim::Twist actual = robot.actualTwist();
  s.actual_v_mps = actual.v_mps;
  s.actual_w_dps = actual.w_dps;
  const hw::RobotStatus status = robot.status();
  s.emergencyStopped = status.emergencyStopped;
  s.connected = status.connected;
  s.protocol = status.protocol;
  s.battery_pct = status.battery_pct;
  return s;
}

}  // namespace retrace::ui
