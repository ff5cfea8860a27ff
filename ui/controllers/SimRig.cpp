#include "ui/controllers/SimRig.h"

#include <QCoreApplication>
#include <cmath>

#include "core/Clock.h"
#include "hardware/Robot.h"
#include "hardware/RobotFactory.h"
#include "hardware/camera/CameraFactory.h"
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

SimRig::~SimRig() {
  if (hwRobot_) {
    hwRobot_->emergencyStop();  // a real robot stops before its link goes away
    hwRobot_->close();
  }
  if (hwCamera_) hwCamera_->close();
}

std::unique_ptr<SimRig> SimRig::create(const RigSettings& settings, QString* error) {
  const auto fail = [&](const QString& why) -> std::unique_ptr<SimRig> {
    if (error) *error = why;
    return nullptr;
  };
  QString uriError;
  const auto uri = hw::parseRobotUri(settings.robotUri, &uriError);
  if (!uri) return fail(Tr::tr("robot: %1").arg(uriError));
  const bool simRobot = uri->scheme == QLatin1String("sim");
  const bool simCamera = settings.cameraUri.startsWith(QLatin1String("sim:"));
  if (simRobot != simCamera) {
    return fail(Tr::tr("robot %1 with camera %2: the simulator's camera only sees the simulated "
                       "robot; use sim: for both, or a real robot with a real camera")
                    .arg(settings.robotUri, settings.cameraUri));
  }
  if (!simRobot) return createHardware(settings, Opening{}, error);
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
    return fail(Tr::tr("camera %1 did not open: %2").arg(settings.cameraUri, cameraError));
  }
  rig->startCounting();
  return rig;
}

bool SimRig::probe(const RigSettings& chosen, const RigSettings& inUse, QString* error) {
  const auto uri = hw::parseRobotUri(chosen.robotUri, nullptr);
  if (uri && uri->scheme != QLatin1String("sim") &&
      !chosen.cameraUri.startsWith(QLatin1String("sim:"))) {
    // Real hardware: what the running connection holds stays closed (a port opens only once).
    const bool hardwareInUse = !inUse.robotUri.startsWith(QLatin1String("sim:"));
    Opening opening;
    opening.robot = !(hardwareInUse && chosen.robotUri == inUse.robotUri);
    opening.camera = !(hardwareInUse && chosen.cameraUri == inUse.cameraUri);
    return createHardware(chosen, opening, error) != nullptr;
  }
  return create(chosen, error) != nullptr;  // the pairing, the world and the simulator's camera
}

void SimRig::startCounting() {
  lastGrab_s_ = lastFrame_s_ = time_s();
  frames_ = 0;
  lastSeq_.reset();
}

std::unique_ptr<SimRig> SimRig::createHardware(const RigSettings& settings, Opening opening,
                                               QString* error) {
  const auto fail = [&](const QString& why) -> std::unique_ptr<SimRig> {
    if (error) *error = why;
    return nullptr;
  };
  std::unique_ptr<SimRig> rig(new SimRig);
  rig->settings_ = settings;
  rig->settings_.rate = 1.0;  // real hardware runs in real time
  rig->settings_.manualStepping = false;
  rig->wallClock_ = std::make_unique<WallClock>();
  QString why;
  rig->hwRobot_ = hw::makeRobot(settings.robotUri, hw::RobotContext{}, &why);
  if (!rig->hwRobot_) return fail(Tr::tr("robot %1: %2").arg(settings.robotUri, why));
  hw::CameraContext cameraContext;
  cameraContext.clock = rig->wallClock_.get();
  rig->hwCamera_ = hw::makeCamera(settings.cameraUri, cameraContext, &why);
  if (!rig->hwCamera_) return fail(Tr::tr("camera %1: %2").arg(settings.cameraUri, why));
  if (opening.robot && !rig->hwRobot_->open(&why)) {
    return fail(Tr::tr("robot %1 did not open: %2").arg(settings.robotUri, why));
  }
  if (opening.camera && !rig->hwCamera_->open(&why)) {
    rig->hwRobot_->close();
    return fail(Tr::tr("camera %1 did not open: %2").arg(settings.cameraUri, why));
  }
  rig->startCounting();
  return rig;
}

hw::Robot& SimRig::robot() { return sim_ ? static_cast<hw::Robot&>(sim_->robot()) : *hwRobot_; }
sim::SimRobot& SimRig::simRobot() { return sim_->robot(); }
hw::Camera& SimRig::camera() { return sim_ ? *sim_->camera() : *hwCamera_; }
double SimRig::time_s() const { return sim_ ? sim_->time_s() : wallClock_->now_s(); }

std::optional<Pose2D> SimRig::groundTruth() const {
  if (!sim_) return std::nullopt;
  return sim_->robot().groundTruth();
}

QString SimRig::worldPath() const { return sim_ ? sim_->world().sourcePath : QString(); }

int SimRig::collisionCount() const { return sim_ ? sim_->robot().collisionCount() : 0; }

CameraInfo SimRig::cameraInfo() const {
  CameraInfo info;
  const CameraModel model = sim_ ? sim_->camera()->model() : hwCamera_->model();
  info.uri = settings_.cameraUri;
  info.width_px = model.width;
  info.height_px = model.height;
  info.fps = 1.0 / settings_.timing.control_period_s;
  return info;
}

void SimRig::placeRobot(const Pose2D& pose) {
  if (sim_) {
    sim_->robot().setPose(pose);
    sim_->robot().resetOdometry(pose);
  }
  commanded_ = {};
}

std::optional<hw::Frame> SimRig::grab() {
  lastGrab_s_ = time_s();
  std::optional<hw::Frame> frame = camera().grab();
  // A frozen camera hands out its last frame again: that is no new frame.
  if (frame && lastSeq_ && *lastSeq_ == frame->seq && lastFrameStamp_s_ == frame->t_s) {
    return frame;
  }
  if (frame) {
    lastSeq_ = frame->seq;
    lastFrameStamp_s_ = frame->t_s;
    lastFrame_s_ = lastGrab_s_;
    ++frames_;
  }
  return frame;
}

void SimRig::command(double v_mps, double w_dps) {
  commanded_ = {v_mps, w_dps};
  robot().command(v_mps, w_dps);
}

void SimRig::finishStep(double t0_s, std::optional<sim::Twist> next) {
  if (!sim_) {
    if (next) command(next->v_mps, next->w_dps);
    return;
  }
  const double period = settings_.timing.control_period_s;
  const double latency = std::min(settings_.timing.processing_latency_s, period);
  if (next) {
    sim_->runUntil(t0_s + latency);
    command(next->v_mps, next->w_dps);
  }
  sim_->runUntil(t0_s + period);
}

bool SimRig::atRest() const {
  double v_mps = 0.0, w_dps = 0.0;
  if (sim_) {
    const sim::Twist twist = sim_->robot().actualTwist();
    v_mps = twist.v_mps;
    w_dps = twist.w_dps;
  } else {
    const hw::OdometrySample odometry = hwRobot_->odometry();  // the wheels' measured speeds
    v_mps = odometry.v_mps;
    w_dps = odometry.w_dps;
  }
  return std::abs(v_mps) < 1e-4 && std::abs(w_dps) < 1e-3;
}

RobotSnapshot SimRig::snapshot(int step) const {
  const hw::Robot& robot = sim_ ? static_cast<const hw::Robot&>(sim_->robot()) : *hwRobot_;
  RobotSnapshot s;
  s.step = step;
  s.t_s = time_s();
  if (const auto truth = groundTruth()) {
    s.groundTruth = *truth;
    s.hasGroundTruth = true;
  }
  const hw::OdometrySample odometry = robot.odometry();
  s.odometry = odometry.pose;
  s.commanded_v_mps = commanded_.v_mps;
  s.commanded_w_dps = commanded_.w_dps;
  if (sim_) {
    const sim::Twist actual = sim_->robot().actualTwist();
    s.actual_v_mps = actual.v_mps;
    s.actual_w_dps = actual.w_dps;
  } else {
    s.actual_v_mps = odometry.v_mps;
    s.actual_w_dps = odometry.w_dps;
  }
  const hw::RobotStatus status = robot.status();
  s.emergencyStopped = status.emergencyStopped;
  s.connected = status.connected;
  s.protocol = status.protocol;
  s.battery_pct = status.battery_pct;
  s.robotUri = settings_.robotUri;
  s.cameraUri = settings_.cameraUri;
  s.lastGrab_t_s = lastGrab_s_;
  s.lastFrame_t_s = lastFrame_s_;
  s.frames = frames_;
  return s;
}

}  // namespace retrace::ui
