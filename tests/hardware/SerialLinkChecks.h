#pragma once
// Checks shared by the pty tests of each serial protocol: a driver (SerialRobot with short
// periods) against that protocol's firmware emulator on a pseudo-terminal. Waiting is for
// events (QTRY_*, QSignalSpy::wait) with generous timeouts; commands are paced by qWait.

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <memory>

#include "hardware/serial/ArduinoDialect.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/KobukiDialect.h"
#include "hardware/serial/SerialRobot.h"
#include "hardware/serial/emulators/ArduinoEmulator.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "hardware/serial/emulators/KobukiEmulator.h"

namespace retrace::test {

using namespace retrace::hw;
using namespace retrace::hw::serial;

struct SerialRig {
  QTemporaryDir dir;
  std::unique_ptr<FirmwareEmulator> emulator;
  std::unique_ptr<SerialRobot> robot;
};

inline std::unique_ptr<SerialDialect> dialectFor(const QString& protocol) {
  if (protocol == "create2") return std::make_unique<Create2Dialect>();
  if (protocol == "kobuki") return std::make_unique<KobukiDialect>();
  ArduinoBaseSettings base;
  base.ticks_per_m = 1000;
  base.base_m = 0.3;
  return std::make_unique<ArduinoDialect>(base);
}

inline SerialRobotSettings fastSettings(const QString& port) {
  SerialRobotSettings s;
  s.uri = "test:" + port;
  s.portName = port;
  s.repeat_period_ms = 20;
  s.watchdog_ms = 150;
  s.link_timeout_ms = 400;
  s.reconnect_period_ms = 50;
  return s;
}

/// Starts the emulator behind a stable symlink and opens a driver on it; the driver is connected
/// (has seen valid data) on return.
inline bool startRig(SerialRig& rig, const QString& protocol) {
  if (!rig.dir.isValid()) return false;
  rig.emulator = makeFirmwareEmulator(protocol, {});
  if (!rig.emulator) return false;
  rig.emulator->setLinkPath(rig.dir.filePath("robot"));
  QString error;
  if (!rig.emulator->start(&error)) {
    qWarning() << error;
    return false;
  }
  rig.robot =
      std::make_unique<SerialRobot>(dialectFor(protocol), fastSettings(rig.emulator->linkPath()));
  if (!rig.robot->open(&error)) {
    qWarning() << error;
    return false;
  }
  QElapsedTimer t;
  t.start();
  while (!rig.robot->status().connected && t.elapsed() < 10000) QTest::qWait(10);
  return rig.robot->status().connected;
}

/// Milliseconds from construction until the emulator's wheels are set to zero.
struct StopTimer {
  QElapsedTimer clock;
  qint64 stopped_ms = -1;
  QMetaObject::Connection connection;
  explicit StopTimer(FirmwareEmulator& e) {
    clock.start();
    connection =
        QObject::connect(&e, &FirmwareEmulator::wheelSpeedsChanged, [this](double l, double r) {
          if (l == 0.0 && r == 0.0 && stopped_ms < 0) stopped_ms = clock.elapsed();
        });
  }
  ~StopTimer() { QObject::disconnect(connection); }
};

/// Sends (v, w) every 20 ms for `ms`.
inline void driveFor(SerialRobot& robot, double v_mps, double w_dps, int ms) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < ms) {
    robot.command(v_mps, w_dps);
    QTest::qWait(20);
  }
}

inline bool wheelsStopped(const FirmwareEmulator& e) {
  return e.leftWheel_mps() == 0.0 && e.rightWheel_mps() == 0.0;
}

inline void checkOdometryMatchesTruth(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  const Pose2D truth0 = rig.emulator->truth();
  const Pose2D odom0 = rig.robot->odometry().pose;
  driveFor(*rig.robot, 0.2, 0.0, 1000);
  driveFor(*rig.robot, 0.15, 40.0, 1200);
  driveFor(*rig.robot, 0.1, -25.0, 800);
  rig.robot->stop();
  QTRY_VERIFY_WITH_TIMEOUT(wheelsStopped(*rig.emulator), 5000);
  // Let the last frames after the stop arrive.
  QTest::qWait(200);
  rig.robot->stop();
  QTest::qWait(100);
  const Pose2D truth = rig.emulator->truth();
  const Pose2D odom = rig.robot->odometry().pose;
  const double path_m = (rig.emulator->leftTravel_m() + rig.emulator->rightTravel_m()) / 2.0;
  QVERIFY2(path_m > 0.3, qPrintable(QString("only %1 m driven").arg(path_m)));
  const double dx = (odom.x_m - odom0.x_m) - (truth.x_m - truth0.x_m);
  const double dz = (odom.z_m - odom0.z_m) - (truth.z_m - truth0.z_m);
  const double error_m = std::hypot(dx, dz);
  const double turned_deg = std::abs(wrapDeg(truth.heading_deg - truth0.heading_deg));
  const double headingError_deg = std::abs(
      wrapDeg((odom.heading_deg - odom0.heading_deg) - (truth.heading_deg - truth0.heading_deg)));
  qInfo("%s: path %.3f m, position error %.4f m (%.2f%%), turned %.1f deg, heading error %.2f deg",
        qPrintable(protocol), path_m, error_m, 100.0 * error_m / path_m, turned_deg,
        headingError_deg);
  QVERIFY2(error_m <= 0.02 * path_m, qPrintable(QString("error %1 m").arg(error_m)));
  QVERIFY(headingError_deg <= 0.02 * std::max(turned_deg, 20.0) + 0.5);
}

inline void checkWatchdogStops(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  driveFor(*rig.robot, 0.2, 0.0, 300);
  QVERIFY(!wheelsStopped(*rig.emulator));
  StopTimer sinceLast(*rig.emulator);  // the application goes silent now
  QTRY_VERIFY_WITH_TIMEOUT(wheelsStopped(*rig.emulator), 3000);
  const qint64 stoppedAfter_ms = sinceLast.stopped_ms;
  qInfo("%s: stopped %lld ms after the last command", qPrintable(protocol), stoppedAfter_ms);
  QVERIFY2(stoppedAfter_ms < 300, qPrintable(QString::number(stoppedAfter_ms)));
  // The firmware's own 2 s timeout did not do it: the driver did.
  QVERIFY(rig.robot->counters().commandsSent > 0);
}

inline void checkBumpStops(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy faults(rig.robot.get(), &Robot::faultRaised);
  driveFor(*rig.robot, 0.2, 0.0, 300);
  QVERIFY(!wheelsStopped(*rig.emulator));
  rig.emulator->setFault(EmulatorFault::Bump, true);
  QTRY_VERIFY_WITH_TIMEOUT(faults.size() >= 1, 5000);
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::Collision);
  QTRY_VERIFY_WITH_TIMEOUT(wheelsStopped(*rig.emulator), 2000);
  // Still commanded forward: the fault holds the robot until the operator clears it.
  driveFor(*rig.robot, 0.2, 0.0, 300);
  QVERIFY(wheelsStopped(*rig.emulator));
  QCOMPARE(rig.robot->status().fault, RobotFault::Collision);
  QCOMPARE(faults.size(), 1);  // once, not once per frame
  rig.emulator->setFault(EmulatorFault::Bump, false);
  rig.robot->clearFault();
  QTRY_VERIFY_WITH_TIMEOUT(rig.robot->status().fault == RobotFault::None, 2000);
  driveFor(*rig.robot, 0.2, 0.0, 200);
  QVERIFY(!wheelsStopped(*rig.emulator));
  rig.robot->close();
}

inline void checkUnplugAndReconnect(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy faults(rig.robot.get(), &Robot::faultRaised);
  driveFor(*rig.robot, 0.2, 0.0, 200);
  rig.emulator->unplug();
  QVERIFY(wheelsStopped(*rig.emulator));
  QTRY_VERIFY_WITH_TIMEOUT(faults.size() >= 1, 5000);
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::LinkLost);
  QTRY_VERIFY_WITH_TIMEOUT(!rig.robot->status().connected, 2000);
  // Unplugged for a while: reopen attempts fail quietly, the loss is reported once.
  driveFor(*rig.robot, 0.2, 0.0, 300);
  QString error;
  QVERIFY(rig.emulator->plugIn(&error));
  QTRY_VERIFY_WITH_TIMEOUT(rig.robot->status().connected, 5000);
  QCOMPARE(faults.size(), 1);
  // Back, but waiting for the operator: commands do not move it.
  driveFor(*rig.robot, 0.2, 0.0, 300);
  QVERIFY(wheelsStopped(*rig.emulator));
  QCOMPARE(rig.robot->status().fault, RobotFault::LinkLost);
  rig.robot->clearEmergencyStop();
  QTRY_VERIFY_WITH_TIMEOUT(rig.robot->status().fault == RobotFault::None, 2000);
  driveFor(*rig.robot, 0.2, 0.0, 200);
  QVERIFY(!wheelsStopped(*rig.emulator));
  QVERIFY(rig.robot->counters().reconnects >= 1);
}

inline void checkGarbage(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy faults(rig.robot.get(), &Robot::faultRaised);
  QSignalSpy wheels(rig.emulator.get(), &FirmwareEmulator::wheelSpeedsChanged);
  const Pose2D truth0 = rig.emulator->truth();
  // Garbage mixed into the stream, and bad checksums: resynchronised, never moves.
  rig.emulator->setFault(EmulatorFault::Garbage, true);
  QTest::qWait(600);
  rig.emulator->setFault(EmulatorFault::BadChecksum, true);
  QTest::qWait(200);
  rig.emulator->setFault(EmulatorFault::BadChecksum, false);
  QTest::qWait(200);
  for (const auto& w : wheels) QCOMPARE(w.at(0).toDouble(), 0.0);
  QCOMPARE(rig.emulator->truth(), truth0);
  QVERIFY(std::abs(rig.robot->odometry().pose.x_m) < 1e-9);
  QVERIFY(std::abs(rig.robot->odometry().pose.z_m) < 1e-9);
  QVERIFY(rig.robot->counters().badData > 0);
  // Only garbage for longer than the link timeout: the link is lost, reported once.
  rig.emulator->setFault(EmulatorFault::Silence, true);
  QTRY_VERIFY_WITH_TIMEOUT(faults.size() >= 1, 5000);
  QTest::qWait(400);
  QCOMPARE(faults.size(), 1);
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::LinkLost);
  rig.emulator->setFault(EmulatorFault::Silence, false);
  QTRY_VERIFY_WITH_TIMEOUT(rig.robot->status().connected, 5000);
  // With garbage still on, driving works and odometry follows.
  rig.robot->clearEmergencyStop();
  QTRY_VERIFY_WITH_TIMEOUT(rig.robot->status().fault == RobotFault::None, 2000);
  driveFor(*rig.robot, 0.2, 0.0, 500);
  QVERIFY(!wheelsStopped(*rig.emulator));
  QTRY_VERIFY_WITH_TIMEOUT(rig.robot->odometry().pose.z_m > 0.03, 2000);
}

inline void checkEmergencyStop(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  driveFor(*rig.robot, 0.2, 0.0, 300);
  QVERIFY(!wheelsStopped(*rig.emulator));
  rig.robot->command(0.2, 0.0);
  StopTimer t(*rig.emulator);
  rig.robot->emergencyStop();
  QTRY_VERIFY_WITH_TIMEOUT(wheelsStopped(*rig.emulator), 2000);
  const qint64 ms = t.stopped_ms;
  qInfo("%s: emergency stop took %lld ms", qPrintable(protocol), ms);
  QVERIFY2(ms < 100, qPrintable(QString::number(ms)));
  driveFor(*rig.robot, 0.2, 0.0, 200);
  QVERIFY(wheelsStopped(*rig.emulator));
  QVERIFY(rig.robot->status().emergencyStopped);
  rig.robot->clearEmergencyStop();
  QTRY_VERIFY_WITH_TIMEOUT(!rig.robot->status().emergencyStopped, 2000);
  driveFor(*rig.robot, 0.2, 0.0, 200);
  QVERIFY(!wheelsStopped(*rig.emulator));
}

}  // namespace retrace::test
