#pragma once

#include <QImage>
#include <QMetaType>
#include <QString>
#include <cstdint>

#include "core/Pose.h"
#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "core/run/StepTiming.h"
#include "hardware/RigFactory.h"

namespace retrace::run {
class Rig;
}

namespace retrace::ui {

/// What the controllers connect to and how fast they run. Copied by value to the workers.
/// The world, robot, camera and seed are the rig's (hw::RigSpec).
struct RigSettings : hw::RigSpec {
  run::StepTiming timing;
  /// Simulated seconds per wall-clock second; <= 0 steps as fast as the host can.
  double rate = 1.0;
  /// Steps only when advance() asks (tests step the simulation themselves).
  bool manualStepping = false;
};

/// What hw::makeRig() connects to for these settings.
hw::RigSpec rigSpecOf(const RigSettings& settings);

/// The robot's state after one control step, with what the camera delivered (a small value type
/// for queued signals).
struct RobotSnapshot {
  int step = 0;
  double t_s = 0.0;  ///< simulated time
  Pose2D groundTruth;
  bool hasGroundTruth = false;
  Pose2D odometry;
  double commanded_v_mps = 0.0;
  double commanded_w_dps = 0.0;
  double actual_v_mps = 0.0;
  double actual_w_dps = 0.0;
  bool emergencyStopped = false;
  bool connected = false;
  QString protocol;
  double battery_pct = -1.0;
  QString robotUri;   ///< the robot as connected
  QString cameraUri;  ///< the camera as connected
  /// On the rig's clock (t_s): the last time a frame was asked for and the last time a new one
  /// came (both the connection's time until then); frames delivered since the connection.
  double lastGrab_t_s = 0.0;
  double lastFrame_t_s = 0.0;
  std::uint64_t frames = 0;
};

/// The camera as the status bar shows it.
struct CameraInfo {
  QString uri;
  int width_px = 0;
  int height_px = 0;
  double fps = 0.0;
};

/// What a run is doing.
enum class RunState { Idle, Running, Paused, EmergencyStopped, Finished };

/// The rig's state for the status bar and the map after `step` control steps.
RobotSnapshot snapshotOf(const run::Rig& rig, const RigSettings& settings, int step);
/// The rig's camera as the status bar shows it.
CameraInfo cameraInfoOf(const run::Rig& rig, const RigSettings& settings);

/// Registers the value types above (and the telemetry and report types) for queued signals.
void registerRigMetaTypes();

}  // namespace retrace::ui

Q_DECLARE_METATYPE(retrace::ui::RobotSnapshot)
Q_DECLARE_METATYPE(retrace::ui::CameraInfo)
Q_DECLARE_METATYPE(retrace::ui::RunState)
Q_DECLARE_METATYPE(retrace::homing::TelemetryRow)
Q_DECLARE_METATYPE(retrace::homing::ReplayReport)
