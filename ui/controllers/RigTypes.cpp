#include "ui/controllers/RigTypes.h"

#include "core/run/Rig.h"

namespace retrace::ui {

void registerRigMetaTypes() {
  qRegisterMetaType<RobotSnapshot>();
  qRegisterMetaType<CameraInfo>();
  qRegisterMetaType<RunState>();
  qRegisterMetaType<homing::TelemetryRow>();
  qRegisterMetaType<homing::ReplayReport>();
}

hw::RigSpec rigSpecOf(const RigSettings& settings) { return settings; }

RobotSnapshot snapshotOf(const run::Rig& rig, const RigSettings& settings, int step) {
  RobotSnapshot s;
  s.step = step;
  s.t_s = rig.time_s();
  if (const auto truth = rig.groundTruth()) {
    s.groundTruth = *truth;
    s.hasGroundTruth = true;
  }
  s.odometry = rig.robot().odometry().pose;
  s.commanded_v_mps = rig.commanded().v_mps;
  s.commanded_w_dps = rig.commanded().w_dps;
  const Twist actual = rig.measuredTwist();
  s.actual_v_mps = actual.v_mps;
  s.actual_w_dps = actual.w_dps;
  const run::RobotStatus status = rig.robot().status();
  s.emergencyStopped = status.emergencyStopped;
  s.connected = status.connected;
  s.protocol = status.protocol;
  s.battery_pct = status.battery_pct;
  s.robotUri = settings.robotUri;
  s.cameraUri = settings.cameraUri;
  s.lastGrab_t_s = rig.delivery().lastGrab_s;
  s.lastFrame_t_s = rig.delivery().lastFrame_s;
  s.frames = rig.delivery().frames;
  return s;
}

CameraInfo cameraInfoOf(const run::Rig& rig, const RigSettings& settings) {
  CameraInfo info;
  const CameraModel model = rig.cameraModel();
  info.uri = settings.cameraUri;
  info.width_px = model.width;
  info.height_px = model.height;
  info.fps = 1.0 / settings.timing.control_period_s;
  return info;
}

}  // namespace retrace::ui
