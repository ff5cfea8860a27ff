#include "hardware/Robot.h"

namespace retrace::hw {

Robot::Robot(QObject* parent) : QObject(parent) {
  qRegisterMetaType<OdometrySample>();
  qRegisterMetaType<RobotStatus>();
}

Robot::~Robot() = default;

}  // namespace retrace::hw
