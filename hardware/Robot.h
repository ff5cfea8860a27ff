#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>

#include "core/Pose.h"

namespace retrace::hw {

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

/// A wheeled robot that takes unicycle commands. Every backend (the simulator and the serial
/// drivers) implements it; `makeRobot()` builds one from a URI.
class Robot : public QObject {
  Q_OBJECT

 public:
  ~Robot() override;

  virtual QString uri() const = 0;
  /// Opens the link; on failure returns false and sets *error to a one-line reason.
  virtual bool open(QString* error) = 0;
  virtual void close() = 0;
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

 signals:
  void odometryChanged(const retrace::hw::OdometrySample& sample);
  void statusChanged(const retrace::hw::RobotStatus& status);
  /// A fault stops the robot; `message` says what happened, once per occurrence.
  void faultRaised(retrace::hw::RobotFault fault, const QString& message);

 protected:
  explicit Robot(QObject* parent = nullptr);
};

}  // namespace retrace::hw

Q_DECLARE_METATYPE(retrace::hw::OdometrySample)
Q_DECLARE_METATYPE(retrace::hw::RobotStatus)
