// End to end through the serial path: a taught route of the homing arena is replayed by MVH with
// the motion going through the Create 2 driver, over a pseudo-terminal, to the Create 2 firmware
// emulator, whose base moves the simulator's camera. Everything runs in simulated time: the
// emulator and the driver read one stepped clock, and each control step pumps the Qt event loop
// (bounded) until its bytes have been exchanged. Nothing sleeps on the wall clock.
#include <QCoreApplication>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <numbers>

#include "core/Clock.h"
#include "core/homing/HomingEngine.h"
#include "core/homing/ReplayReport.h"
#include "core/route/Route.h"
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
    homing::HomingEngine engine(*route, homing::HomingEngineSettings{});
    std::vector<bool> reached(route->waypoints.size(), false);
    bool finished = false;
    int steps = 0;
    double path_m = 0.0;
    const double latency = timing.processing_latency_s;
    const double timeout_s = t + 90.0;
    while (t < timeout_s && !finished) {
      const Pose2D before = emulator.truth();
      const auto frame = camera.grab();
      QVERIFY(frame.has_value());
      const homing::HomingStep step = engine.step(frame->image, t);
      ++steps;
      if (step.decision.arrived) reached[size_t(step.decision.arrivedWaypoint)] = true;
      QVERIFY2(step.decision.state != homing::HomingState::Lost, step.decision.reason);
      finished = step.decision.state == homing::HomingState::Finished;
      const double v = finished ? 0.0 : step.decision.command.v_mps;
      const double w = finished ? 0.0 : step.decision.command.w_dps;

      // The command leaves after the processing latency and crosses the pty.
      clock.set(t + latency);
      emulator.step();
      robot.command(v, w);
      const WheelSpeeds wheels = expectedWheels(v, w);
      QVERIFY2(pumpUntil([&] {
                 return std::abs(emulator.leftWheel_mps() - wheels.left_mps) < 1e-9 &&
                        std::abs(emulator.rightWheel_mps() - wheels.right_mps) < 1e-9;
               }),
               qPrintable(QString("step %1: the emulator's wheels are %2/%3 m/s, not %4/%5")
                              .arg(steps)
                              .arg(emulator.leftWheel_mps())
                              .arg(emulator.rightWheel_mps())
                              .arg(wheels.left_mps)
                              .arg(wheels.right_mps)));

      // The base moves until the next frame; the sensor stream it sends reaches the driver.
      t += timing.control_period_s;
      clock.set(t);
      emulator.step();
      robot.step();  // the driver's period: repeat, watchdog, link timeout
      path_m += std::hypot(emulator.truth().x_m - before.x_m, emulator.truth().z_m - before.z_m);
      const double expected_s = t;
      QVERIFY2(pumpUntil([&] { return robot.odometry().t_s + 1e-9 >= expected_s; }),
               qPrintable(QString("step %1: no sensor frame reached the driver").arg(steps)));
      QCOMPARE(robot.status().fault, hw::RobotFault::None);
    }
    QVERIFY2(finished, qPrintable(QString("not finished after %1 s").arg(t)));
    for (size_t i = 0; i < reached.size(); ++i) {
      QVERIFY2(reached[i], qPrintable(QString("waypoint %1 not reached").arg(i)));
    }

    // Where the emulated base stopped, against the taught pose (the paper's error measure).
    homing::WaypointResult result;
    homing::measureWaypointError(result, emulator.truth(), goal);
    qInfo("%d steps, %.1f s simulated; final lateral %.3f m, forward %.3f m, heading %.1f deg",
          steps, t, *result.lateral_error_m, *result.forward_error_m, *result.heading_error_deg);
    QVERIFY(std::abs(*result.lateral_error_m) < 0.25);
    QVERIFY(std::abs(*result.forward_error_m) < 0.35);
    QVERIFY(std::abs(*result.heading_error_deg) < 10.0);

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
