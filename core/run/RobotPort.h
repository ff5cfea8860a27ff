#pragma once

#include <QString>

#include "core/Pose.h"

namespace retrace::run {

/// Odometry as the robot reports it.
struct OdometrySample {
  double t_s = 0.0;
  Pose2D pose;         ///< integrated from the robot's own sensors (drifts)
  double v_mps = 0.0;  ///< measured forward speed
  double w_dps = 0.0;  ///< measured turn rate (> 0 turns right)
};

enum class RobotFault {
  None,
  Collision,  ///< hit a wall, box, door or actor (simulator) / bumper (real robots)
  WheelDrop,
  Stall,     ///< a wheel does not turn although commanded
  LinkLost,  ///< the serial link or cable is gone
  ModeLost,  ///< the robot left the mode that accepts drive commands
};

struct RobotStatus {
  bool connected = false;
  QString protocol;         ///< "sim", "create2", "kobuki", "arduino"
  double battery_pct = -1;  ///< < 0 when unknown
  bool emergencyStopped = false;
  RobotFault fault = RobotFault::None;
  QString faultMessage;
};

/// What a teach or replay run needs of a robot: command a twist, stop, read odometry and faults.
/// hw::Robot (the simulator's robot and the serial drivers) implements it.
class RobotPort {
 public:
  virtual ~RobotPort() = default;
  /// Commands a forward speed and a turn rate; w_dps > 0 turns right (heading increases).
  /// Values beyond the robot's limits are clamped. A watchdog stops the robot when commands
  /// stop arriving.
  virtual void command(double v_mps, double w_dps) = 0;
  /// Commands zero speed through the normal path.
  virtual void stop() { command(0.0, 0.0); }
  /// Stops at once, bypassing any queue or latency, and refuses motion until clearEmergencyStop().
  virtual void emergencyStop() = 0;
  virtual void clearEmergencyStop() = 0;
  virtual OdometrySample odometry() const = 0;
  virtual RobotStatus status() const = 0;

 protected:
  RobotPort() = default;
  RobotPort(const RobotPort&) = default;
  RobotPort& operator=(const RobotPort&) = default;
};

}  // namespace retrace::run
