#pragma once

#include <QMetaType>
#include <QObject>
#include <QString>
#include <memory>

#include "core/Pose.h"
#include "core/run/RobotPort.h"

namespace retrace::hw {

using run::OdometrySample;
using run::RobotFault;
using run::RobotStatus;

/// A wheeled robot that takes unicycle commands. Every backend (the simulator and the serial
/// drivers) implements it; `makeRobot()` builds one from a URI.
class Robot : public QObject, public run::RobotPort {
  Q_OBJECT

 public:
  ~Robot() override;

  virtual QString uri() const = 0;
  /// Opens the link; on failure returns false and sets *error to a one-line reason.
  virtual bool open(QString* error) = 0;
  virtual void close() = 0;
  // command(), stop(), emergencyStop(), clearEmergencyStop(), odometry() and status(): see
  // run::RobotPort.

 signals:
  void odometryChanged(const retrace::run::OdometrySample& sample);
  void statusChanged(const retrace::run::RobotStatus& status);
  /// A fault stops the robot; `message` says what happened, once per occurrence.
  void faultRaised(retrace::run::RobotFault fault, const QString& message);

 protected:
  explicit Robot(QObject* parent = nullptr);
};

}  // namespace retrace::hw

Q_DECLARE_METATYPE(retrace::run::OdometrySample)
Q_DECLARE_METATYPE(retrace::run::RobotStatus)
