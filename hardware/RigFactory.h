#pragma once

#include <QString>
#include <cstdint>
#include <memory>

namespace retrace::run {
class Rig;
}

namespace retrace::hw {

/// What a rig connects to.
struct RigSpec {
  QString world = QStringLiteral("builtin:homing-arena");  ///< "builtin:NAME" or a world file
  QString robotUri = QStringLiteral("sim:");
  QString cameraUri = QStringLiteral("sim:");
  std::uint64_t seed = 1;  ///< the simulator's odometry and sensor noise
};

/// Builds the rig `spec` names and opens it: the simulator (sim: robot and camera, a
/// sim::SimulatedRig in the world) or real hardware (a HardwareRig). The two cannot be mixed: the
/// simulator's camera renders the simulated robot's pose. Null with *error naming the robot or
/// camera and why.
std::unique_ptr<run::Rig> makeRig(const RigSpec& spec, QString* error);

/// Whether makeRig(`chosen`) can work, checked as makeRig() does it and released again: the URIs
/// parse and pair (sim: with sim:), the world loads, the robot and the camera open. A hardware
/// robot or camera whose URI the rig `inUse` already holds is built but not opened again (a
/// port opens only once). False with *error naming the robot or camera and why.
bool probeRig(const RigSpec& chosen, const RigSpec& inUse, QString* error);

}  // namespace retrace::hw
