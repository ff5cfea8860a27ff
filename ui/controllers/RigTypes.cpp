#include "ui/controllers/RigTypes.h"

namespace retrace::ui {

void registerRigMetaTypes() {
  qRegisterMetaType<RobotSnapshot>();
  qRegisterMetaType<CameraInfo>();
  qRegisterMetaType<RunState>();
  qRegisterMetaType<homing::TelemetryRow>();
  qRegisterMetaType<homing::ReplayReport>();
}

}  // namespace retrace::ui
