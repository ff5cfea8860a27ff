// End to end through the serial path: a taught route of the homing arena is replayed by MVH with
// the motion going through the Create 2 driver, over a pseudo-terminal, to the Create 2 firmware
// emulator, whose base moves the simulator's camera. The replay is the run::ReplayRun that
// `retrace replay` and the window step; this test only supplies the rig. Everything runs in
// simulated time: the emulator and the driver read one stepped clock, and each advance of the
// rig's time pumps the Qt event loop (bounded) until its bytes have been exchanged. Nothing
// sleeps on the wall clock.
#include <QCoreApplication>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <numbers>

#include "core/Clock.h"
#include "core/homing/ReplayReport.h"
#include "core/route/Route.h"
#include "core/run/ReplayRun.h"
#include "core/run/Rig.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/Create2Protocol.h"
#include "hardware/serial/SerialRobot.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "hardware/sim/SimCamera.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimTiming.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/ArenaRoute.h"
#include "tests/support/EventPump.h"

using namespace retrace;
using namespace retrace::hw::serial;
using retrace::test::pumpUntil;
using retrace::test::SteppedClock;

namespace {

struct WheelSpeeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
};

/// The wheel speeds the driver's bytes set for (v, w): what the emulator must show once the
/// command has crossed the pty.
WheelSpeeds expectedWheels(double v_mps, double w_dps) {
  Create2Dialect dialect;
  QString clamped;
  const bool moving = std::abs(v_mps) > 0.0 || std::abs(w_dps) > 0.0;
  const QByteArray b =
      moving ? dialect.driveCommand(v_mps, w_dps, &clamped) : dialect.stopCommand();
  auto int16 = [&b](int at) {
    return std::int16_t((std::uint8_t(b[at]) << 8) | std::uint8_t(b[at + 1]));
  };
  if (b.size() != 5 || std::uint8_t(b[0]) != create2::kDriveDirect) return {};
  return {int16(3) / 1000.0, int16(1) / 1000.0};  // Drive Direct: right wheel first
}

/// The driver, checked: every command must reach the emulator's wheels over the pty.
class CheckedCreate2 final : public run::RobotPort {
 public:
  CheckedCreate2(SerialRobot& robot, Create2Emulator& emulator)
      : robot_(robot), emulator_(emulator) {}
  void command(double v_mps, double w_dps) override {
    robot_.command(v_mps, w_dps);
    const WheelSpeeds wheels = expectedWheels(v_mps, w_dps);
    ++commands_;
    const bool arrived = pumpUntil([&] {
      return std::abs(emulator_.leftWheel_mps() - wheels.left_mps) < 1e-9 &&
             std::abs(emulator_.rightWheel_mps() - wheels.right_mps) < 1e-9;
    });
    if (!arrived && firstMismatch_.isEmpty()) {
      firstMismatch_ = QString("command %1: the emulator's wheels are %2/%3 m/s, not %4/%5")
                           .arg(commands_)
                           .arg(emulator_.leftWheel_mps())
                           .arg(emulator_.rightWheel_mps())
                           .arg(wheels.left_mps)
                           .arg(wheels.right_mps);
    }
  }
  void emergencyStop() override { robot_.emergencyStop(); }
  void clearEmergencyStop() override { robot_.clearEmergencyStop(); }
  run::OdometrySample odometry() const override { return robot_.odometry(); }
  run::RobotStatus status() const override { return robot_.status(); }
  int commands() const { return commands_; }
  const QString& firstMismatch() const { return firstMismatch_; }

 private:
  SerialRobot& robot_;
  Create2Emulator& emulator_;
  int commands_ = 0;
  QString firstMismatch_;
};

/// The serial robot with the simulator's camera riding on the emulated base, on a stepped clock:
/// letting time pass steps the emulator and the driver and waits until the sensor stream has
/// reached the driver. Ground truth is the emulator's base.
class EmulatorRig final : public run::Rig {
 public:
  EmulatorRig(CheckedCreate2& robot, SerialRobot& driver, Create2Emulator& emulator,
              sim::SimCamera& camera, SteppedClock& clock)
      : robot_(robot), driver_(driver), emulator_(emulator), camera_(camera), clock_(clock) {}
  run::RobotPort& robot() override { return robot_; }
  const run::RobotPort& robot() const override { return robot_; }
  CameraModel cameraModel() const override { return camera_.model(); }
  double time_s() const override { return clock_.now_s(); }
  bool simulated() const override { return true; }
  std::optional<Pose2D> groundTruth() const override { return emulator_.truth(); }
  void advanceTo(double t_s) override {
    if (t_s <= clock_.now_s()) return;
    const Pose2D before = emulator_.truth();
    clock_.set(t_s);
    emulator_.step();
    driver_.step();  // the driver's period: repeat, watchdog, link timeout
    if (!pumpUntil([&] { return driver_.odometry().t_s + 1e-9 >= t_s; })) ++missedFrames_;
    path_m_ += std::hypot(emulator_.truth().x_m - before.x_m, emulator_.truth().z_m - before.z_m);
  }
  int missedFrames() const { return missedFrames_; }
  double path_m() const { return path_m_; }

 protected:
  std::optional<run::Frame> grabFrame() override { return camera_.grab(); }

 private:
  CheckedCreate2& robot_;
  SerialRobot& driver_;
  Create2Emulator& emulator_;
  sim::SimCamera& camera_;
  SteppedClock& clock_;
  int missedFrames_ = 0;
  double path_m_ = 0.0;
};

}  // namespace

class TestCreate2Replay : public QObject {
  Q_OBJECT

 private slots:
  void replaysThroughTheEmulator() {
    sim::WorldError worldError;
    const auto world = sim::loadWorld("builtin:homing-arena", &worldError);
    QVERIFY2(world, qPrintable(worldError.message()));
    QTemporaryDir routeDir;
    QVERIFY(routeDir.isValid());
    const auto route = test::loadArenaRoute(routeDir.filePath("arena.retrace"));
    QVERIFY(route);
    QVERIFY(!route->waypoints.empty());
    QVERIFY(route->waypoints.back().groundTruth.has_value());
    QString error;

    // Start 1.2 m behind the final waypoint, 0.3 m to its left, turned 8 degrees.
    const Pose2D goal = *route->waypoints.back().groundTruth;
    const double h = goal.heading_deg * std::numbers::pi / 180.0;
    const double lateral_m = -0.3, behind_m = 1.2;
    const Pose2D start{goal.x_m + lateral_m * std::cos(h) - behind_m * std::sin(h),
                       goal.z_m - lateral_m * std::sin(h) - behind_m * std::cos(h),
                       goal.heading_deg + 8.0};

    SteppedClock clock;
    Create2Emulator emulator(start);
    emulator.setClock(&clock);
    QVERIFY2(emulator.start(&error), qPrintable(error));
    SerialRobotSettings settings;
    settings.portName = emulator.slavePath();
    settings.uri = "create2:" + settings.portName;
    settings.clock = &clock;
    SerialRobot robot(std::make_unique<Create2Dialect>(), settings);
    QVERIFY2(robot.open(&error), qPrintable(error));

    // Start and Safe mode, then the stream: the link is up once a frame has crossed.
    const sim::SimTiming timing;
    double t = 0.0;
    for (int i = 0; i < 50 && !robot.status().connected; ++i) {
      QVERIFY(pumpUntil([&] { return emulator.mode() == create2::OiMode::Safe; }));
      t += timing.control_period_s;
      clock.set(t);
      emulator.step();
      pumpUntil([&] { return robot.status().connected; }, 2000);
    }
    QVERIFY(robot.status().connected);

    sim::SimCamera camera(*world, clock, [&emulator] { return emulator.truth(); });
    QVERIFY2(camera.open(&error), qPrintable(error));
    CheckedCreate2 checked(robot, emulator);
    EmulatorRig rig(checked, robot, emulator, camera, clock);
    run::ReplayRunSettings replaySettings;  // MVH as `retrace replay` runs it; no start: here
    replaySettings.timing = timing;
    replaySettings.timeout_s = 90.0;
    run::ReplayRun replay(rig, *route, replaySettings);
    QVERIFY2(replay.ready(), qPrintable(replay.error()));
    int steps = 0;
    replay.start();
    while (!replay.ended()) {
      const run::ReplayStep step = replay.step();
      QVERIFY2(step.fault.isEmpty(), qPrintable(step.fault));
      QVERIFY2(checked.firstMismatch().isEmpty(), qPrintable(checked.firstMismatch()));
      QCOMPARE(rig.missedFrames(), 0);
      steps += step.telemetry ? 1 : 0;
    }
    const homing::ReplayReport& report = replay.report();
    QVERIFY2(report.success, qPrintable(report.failure));
    for (const homing::WaypointResult& w : report.waypoints) {
      QVERIFY2(w.reached, qPrintable(QString("waypoint %1 not reached").arg(w.index)));
    }
    QVERIFY(checked.commands() > steps);

    // Where the emulated base stopped, against the taught pose (the paper's error measure).
    const homing::WaypointResult& result = report.waypoints.back();
    QVERIFY(result.lateral_error_m && result.forward_error_m && result.heading_error_deg);
    qInfo("%d steps, %.1f s simulated; final lateral %.3f m, forward %.3f m, heading %.1f deg",
          steps, report.duration_s, *result.lateral_error_m, *result.forward_error_m,
          *result.heading_error_deg);
    QVERIFY(std::abs(*result.lateral_error_m) < 0.25);
    QVERIFY(std::abs(*result.forward_error_m) < 0.35);
    QVERIFY(std::abs(*result.heading_error_deg) < 10.0);
    const double path_m = rig.path_m();

    // The driver's odometry, from the encoder counts over the pty, followed the base.
    // Odometry starts at zero where the robot started, so compare it in the start's frame.
    const Pose2D odometry = robot.odometry().pose;
    const Pose2D truth = poseInFrameOf(emulator.truth(), start);
    const double odometryError_m = std::hypot(odometry.x_m - truth.x_m, odometry.z_m - truth.z_m);
    qInfo("path %.2f m, odometry off by %.4f m, %.2f deg", path_m, odometryError_m,
          wrapDeg(odometry.heading_deg - truth.heading_deg));
    QVERIFY(path_m > 0.8);
    QVERIFY(odometryError_m < 0.02 * path_m);
    QVERIFY(std::abs(wrapDeg(odometry.heading_deg - truth.heading_deg)) < 2.0);
    QCOMPARE(robot.counters().badData, 0);

    robot.emergencyStop();
    QVERIFY(pumpUntil([&] { return emulator.leftWheel_mps() == 0.0; }));
    robot.close();
  }
};

QTEST_GUILESS_MAIN(TestCreate2Replay)
#include "tst_create2_replay.moc"
