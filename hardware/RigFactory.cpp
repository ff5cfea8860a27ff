#include "hardware/RigFactory.h"

#include <QCoreApplication>
#include <optional>

#include "core/Clock.h"
#include "hardware/Camera.h"
#include "hardware/HardwareRig.h"
#include "hardware/Robot.h"
#include "hardware/RobotFactory.h"
#include "hardware/camera/CameraFactory.h"
#include "hardware/sim/SimulatedRig.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::hw {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(RigFactory)
};

/// Which parts openHardware() opens.
struct Opening {
  bool robot = true;
  bool camera = true;
};

struct HardwareParts {
  std::unique_ptr<Clock> clock;
  std::unique_ptr<Robot> robot;
  std::unique_ptr<Camera> camera;
};

/// Builds the robot and the camera `spec` names and opens those `opening` says.
std::optional<HardwareParts> openHardware(const RigSpec& spec, Opening opening, QString* error) {
  const auto fail = [&](const QString& why) -> std::optional<HardwareParts> {
    if (error) *error = why;
    return std::nullopt;
  };
  HardwareParts parts;
  parts.clock = std::make_unique<WallClock>();
  QString why;
  parts.robot = makeRobot(spec.robotUri, RobotContext{}, &why);
  if (!parts.robot) return fail(Tr::tr("robot %1: %2").arg(spec.robotUri, why));
  CameraContext cameraContext;
  cameraContext.clock = parts.clock.get();
  parts.camera = makeCamera(spec.cameraUri, cameraContext, &why);
  if (!parts.camera) return fail(Tr::tr("camera %1: %2").arg(spec.cameraUri, why));
  if (opening.robot && !parts.robot->open(&why)) {
    return fail(Tr::tr("robot %1 did not open: %2").arg(spec.robotUri, why));
  }
  if (opening.camera && !parts.camera->open(&why)) {
    if (opening.robot) parts.robot->close();
    return fail(Tr::tr("camera %1 did not open: %2").arg(spec.cameraUri, why));
  }
  return parts;
}

std::unique_ptr<run::Rig> makeHardwareRig(const RigSpec& spec, QString* error) {
  std::optional<HardwareParts> parts = openHardware(spec, Opening{}, error);
  if (!parts) return nullptr;
  return std::make_unique<HardwareRig>(std::move(parts->clock), std::move(parts->robot),
                                       std::move(parts->camera));
}

}  // namespace

std::unique_ptr<run::Rig> makeRig(const RigSpec& spec, QString* error) {
  const auto fail = [&](const QString& why) -> std::unique_ptr<run::Rig> {
    if (error) *error = why;
    return nullptr;
  };
  QString uriError;
  const auto uri = parseRobotUri(spec.robotUri, &uriError);
  if (!uri) return fail(Tr::tr("robot: %1").arg(uriError));
  const bool simRobot = uri->scheme == QLatin1String("sim");
  const bool simCamera = spec.cameraUri.startsWith(QLatin1String("sim:"));
  if (simRobot != simCamera) {
    return fail(Tr::tr("robot %1 with camera %2: the simulator's camera only sees the simulated "
                       "robot; use sim: for both, or a real robot with a real camera")
                    .arg(spec.robotUri, spec.cameraUri));
  }
  if (!simRobot) return makeHardwareRig(spec, error);
  sim::WorldError worldError;
  auto world = sim::loadWorld(spec.world, &worldError);
  if (!world) return fail(worldError.message());
  sim::SimRobotSettings robotSettings;
  robotSettings.odometry_seed = spec.seed;
  robotSettings.uri = spec.robotUri;
  auto rig = std::make_unique<sim::SimulatedRig>(std::move(*world), robotSettings);
  QString cameraError;
  if (!rig->open(&cameraError)) {
    return fail(Tr::tr("camera %1 did not open: %2").arg(spec.cameraUri, cameraError));
  }
  return rig;
}

bool probeRig(const RigSpec& chosen, const RigSpec& inUse, QString* error) {
  const auto uri = parseRobotUri(chosen.robotUri, nullptr);
  if (uri && uri->scheme != QLatin1String("sim") &&
      !chosen.cameraUri.startsWith(QLatin1String("sim:"))) {
    // Real hardware: what the running connection holds stays closed (a port opens only once).
    const bool hardwareInUse = !inUse.robotUri.startsWith(QLatin1String("sim:"));
    Opening opening;
    opening.robot = !(hardwareInUse && chosen.robotUri == inUse.robotUri);
    opening.camera = !(hardwareInUse && chosen.cameraUri == inUse.cameraUri);
    std::optional<HardwareParts> parts = openHardware(chosen, opening, error);
    if (!parts) return false;
    if (opening.robot) {
      parts->robot->emergencyStop();
      parts->robot->close();
    }
    if (opening.camera) parts->camera->close();
    return true;
  }
  return makeRig(chosen, error) != nullptr;  // the pairing, the world and the simulator's camera
}

}  // namespace retrace::hw
