#pragma once

#include <utility>
#include <vector>
// Checks shared by the pty tests of each serial protocol: a driver (SerialRobot) against that
// protocol's firmware emulator on a pseudo-terminal, both in simulated time. The test moves one
// stepped clock 20 ms at a time; each step integrates the emulated base and sends its stream,
// runs one period of the driver, then pumps the event loop until every byte either side wrote
// has been read by the other. Waiting is for events only: nothing sleeps on the wall clock, and
// every duration below (watchdog, timeouts, stop times) is simulated time.

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <memory>
#include <optional>

#include "hardware/serial/ArduinoDialect.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/KobukiDialect.h"
#include "hardware/serial/SerialRobot.h"
#include "hardware/serial/emulators/ArduinoEmulator.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "hardware/serial/emulators/KobukiEmulator.h"
#include "tests/hardware/serial/SerialDialects.h"
#include "tests/support/EventPump.h"

namespace retrace::test {

using namespace retrace::hw;
using namespace retrace::hw::serial;

/// The emulator and the driver on one stepped clock. Members are destroyed in reverse order: the
/// driver closes before the emulator goes, and the clock outlives both.
struct SerialRig {
  static constexpr double kStep_s = 0.02;

  QTemporaryDir dir;
  SteppedClock clock;
  double t_s = 0.0;
  std::unique_ptr<FirmwareEmulator> emulator;
  std::unique_ptr<SerialRobot> robot;
  /// Set by plugIn(): the driver's open count and the emulator's byte counts at the new pty's
  /// start. Bytes written into the old pty after the unplug are lost, as on a pulled cable.
  struct Replug {
    int driverOpens = 0;
    long long emulatorSent = 0;
    long long emulatorReceived = 0;
  };
  std::optional<Replug> replug;

  /// Every byte written on either side has been read by the other, or a side is closed (an
  /// unplugged pty, a port the driver closed after a lost link, a driver still on the old pty).
  bool exchanged() const {
    if (!emulator->pluggedIn()) return true;
    const SerialCounters c = robot->counters();
    if (!c.portOpen) return true;
    long long driverWrote = c.bytesWritten, driverRead = c.bytesRead;
    long long emulatorSent = emulator->bytesSent(), emulatorReceived = emulator->bytesReceived();
    if (replug) {
      if (c.opens == replug->driverOpens) return true;
      driverWrote -= c.bytesWrittenAtOpen;
      driverRead -= c.bytesReadAtOpen;
      emulatorSent -= replug->emulatorSent;
      emulatorReceived -= replug->emulatorReceived;
    }
    return emulatorReceived == driverWrote && driverRead == emulatorSent;
  }

  /// Puts the cable back: a new pty behind the same link path.
  bool plugIn(QString* error) {
    replug = Replug{robot->counters().opens, emulator->bytesSent(), emulator->bytesReceived()};
    return emulator->plugIn(error);
  }

  /// Pumps events until the bytes in flight have crossed the pty, then delivers the driver's
  /// queued signals (faults, status).
  bool settle() const {
    if (!pumpUntil([this] { return exchanged(); })) {
      const SerialCounters c = robot->counters();
      qWarning(
          "bytes still in flight: the driver wrote %lld, the emulator read %lld; the "
          "emulator wrote %lld, the driver read %lld",
          c.bytesWritten, emulator->bytesReceived(), emulator->bytesSent(), c.bytesRead);
      return false;
    }
    QCoreApplication::processEvents();
    return true;
  }

  /// One step of simulated time: the base moves and streams, the driver runs one period.
  bool step() {
    t_s += kStep_s;
    clock.set(t_s);
    emulator->step();
    robot->step();
    return settle();
  }

  /// Steps until `done()` holds; false when it does not within max_s of simulated time.
  template <class Condition>
  bool stepUntil(Condition done, double max_s) {
    const double until_s = t_s + max_s;
    while (!done()) {
      if (t_s >= until_s || !step()) return false;
    }
    return true;
  }

  /// Steps for `seconds` of simulated time.
  bool runFor(double seconds) {
    const double until_s = t_s + seconds - 1e-9;
    while (t_s < until_s) {
      if (!step()) return false;
    }
    return true;
  }
};

inline SerialRobotSettings fastSettings(const QString& port, const Clock* clock) {
  SerialRobotSettings s;
  s.uri = "test:" + port;
  s.portName = port;
  s.watchdog_ms = 150;
  s.link_timeout_ms = 400;
  s.reconnect_period_ms = 50;
  s.clock = clock;
  return s;
}

/// Starts the emulator behind a stable symlink and opens a driver on it; the driver is connected
/// (has seen valid data) on return.
inline bool startRig(SerialRig& rig, const QString& protocol) {
  if (!rig.dir.isValid()) return false;
  rig.emulator = makeFirmwareEmulator(protocol, {});
  if (!rig.emulator) return false;
  rig.emulator->setLinkPath(rig.dir.filePath("robot"));
  rig.emulator->setClock(&rig.clock);
  QString error;
  if (!rig.emulator->start(&error)) {
    qWarning() << error;
    return false;
  }
  rig.robot = std::make_unique<SerialRobot>(dialectFor(protocol),
                                            fastSettings(rig.emulator->linkPath(), &rig.clock));
  if (!rig.robot->open(&error)) {
    qWarning() << error;
    return false;
  }
  return rig.stepUntil([&rig] { return rig.robot->status().connected; }, 10.0);
}

/// Simulated milliseconds from construction until the emulator's wheels are set to zero.
struct StopTimer {
  const SteppedClock& clock;
  double start_s;
  double stopped_ms = -1;
  QMetaObject::Connection connection;
  explicit StopTimer(SerialRig& rig) : StopTimer(rig, rig.clock.now_s()) {}
  StopTimer(SerialRig& rig, double from_s) : clock(rig.clock), start_s(from_s) {
    connection = QObject::connect(rig.emulator.get(), &FirmwareEmulator::wheelSpeedsChanged,
                                  [this](double l, double r) {
                                    if (l == 0.0 && r == 0.0 && stopped_ms < 0)
                                      stopped_ms = (clock.now_s() - start_s) * 1000.0;
                                  });
  }
  ~StopTimer() { QObject::disconnect(connection); }
};

/// Sends (v, w) every step for `ms` of simulated time.
inline bool driveFor(SerialRig& rig, double v_mps, double w_dps, int ms) {
  const double until_s = rig.t_s + ms / 1000.0 - 1e-9;
  while (rig.t_s < until_s) {
    rig.robot->command(v_mps, w_dps);
    if (!rig.settle() || !rig.step()) return false;
  }
  return true;
}

inline bool wheelsStopped(const FirmwareEmulator& e) {
  return e.leftWheel_mps() == 0.0 && e.rightWheel_mps() == 0.0;
}

/// A protocol's stop on the wire, written out by hand (not by the driver's encoder, so that a
/// wrong encoding shows): Create 2 Drive Direct `145 0 0 0 0`, Kobuki Base Control speed 0
/// radius 0, ros_arduino_bridge `m 0 0`.
inline QByteArray stopBytes(const QString& protocol) {
  if (protocol == "create2") return QByteArray("\x91\x00\x00\x00\x00", 5);
  if (protocol == "kobuki") return QByteArray("\xAA\x55\x06\x01\x04\x00\x00\x00\x00\x03", 10);
  return QByteArrayLiteral("m 0 0\r");
}

/// The last bytes a lost link leaves on the wire: the stop, after `131` (Safe) on the Create 2.
inline QByteArray linkLostBytes(const QString& protocol) {
  if (protocol == "create2") return QByteArray(1, char(131)) + stopBytes(protocol);
  return stopBytes(protocol);
}

/// The faults of a link that make it lost: nothing valid arrives while they are on.
/// Every way the emulator makes a link look lost, with a row name.
inline std::vector<std::pair<const char*, EmulatorFault>> lostLinkFaults() {
  return {{"silence", EmulatorFault::Silence},
          {"noise only", EmulatorFault::Noise},
          {"bad checksums", EmulatorFault::BadChecksum},
          {"truncated frames", EmulatorFault::Truncated},
          {"header bytes only", EmulatorFault::HeaderOnly},
          {"oversized lengths", EmulatorFault::OversizedLength},
          {"flood", EmulatorFault::Flood}};
}

/// Issue 14: on a lost link the Create 2 driver closed the port before writing the stop, and the
/// robot drove on at its last command. Whatever makes the link look lost, the stop (and the
/// protocol's safe mode) must be the last bytes the robot hears before the port closes.
inline void checkLostLinkStopsBeforeClosing(const QString& protocol, EmulatorFault fault) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy faults(rig.robot.get(), &Robot::faultRaised);
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QVERIFY(!wheelsStopped(*rig.emulator));
  rig.emulator->setFault(fault, true);
  // The application goes on commanding motion, as `retrace drive` and a replay do.
  const double until_s = rig.t_s + 5.0;
  while (faults.isEmpty() && rig.t_s < until_s) {
    rig.robot->command(0.2, 0.0);
    QVERIFY(rig.step());
  }
  QCOMPARE(faults.size(), 1);
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::LinkLost);
  QVERIFY(!rig.robot->counters().portOpen);
  // Wait until what the driver wrote before it closed has reached the robot: every byte, or the
  // expected end (bytes still in flight when the driver cleared its output are dropped by the
  // flush, so the counts need not meet). Bytes arrive in order, and nothing is written after it.
  const QByteArray expected = linkLostBytes(protocol);
  pumpUntil([&] {
    return rig.emulator->receivedTail().endsWith(expected) ||
           rig.emulator->bytesReceived() == rig.robot->counters().bytesWritten;
  });
  const QByteArray tail = rig.emulator->receivedTail();
  QVERIFY2(tail.endsWith(expected),
           qPrintable("the robot heard last: " + tail.right(24).toHex(' ')));
  QVERIFY(wheelsStopped(*rig.emulator));
  QVERIFY(rig.robot->counters().stopWasLast);
}

/// Issue 14: encoder readings with valid checksums but absurd jumps were integrated. They are
/// rejected and counted, and the odometry stays with the truth.
inline void checkImplausibleEncoderReadingsAreRejected(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy odometry(rig.robot.get(), &Robot::odometryChanged);
  const Pose2D truth0 = rig.emulator->truth();
  const Pose2D odom0 = rig.robot->odometry().pose;
  rig.emulator->setFault(EmulatorFault::EncoderJump, true);
  QVERIFY(driveFor(rig, 0.2, 0.0, 1500));
  rig.robot->stop();
  QVERIFY(rig.stepUntil([&] { return wheelsStopped(*rig.emulator); }, 5.0));
  QVERIFY(rig.runFor(0.2));
  double fastest_mps = 0.0;
  for (const auto& sample : odometry)
    fastest_mps = std::max(fastest_mps, std::abs(sample.at(0).value<OdometrySample>().v_mps));
  QVERIFY2(fastest_mps < 0.5, qPrintable(QString("odometry at %1 m/s").arg(fastest_mps)));
  const Pose2D truth = rig.emulator->truth();
  const Pose2D odom = rig.robot->odometry().pose;
  const double path_m = (rig.emulator->leftTravel_m() + rig.emulator->rightTravel_m()) / 2.0;
  QVERIFY2(path_m > 0.2, qPrintable(QString("only %1 m driven").arg(path_m)));
  const double error_m = std::hypot((odom.x_m - odom0.x_m) - (truth.x_m - truth0.x_m),
                                    (odom.z_m - odom0.z_m) - (truth.z_m - truth0.z_m));
  QVERIFY2(error_m <= 0.02 * path_m, qPrintable(QString("error %1 m").arg(error_m)));
  QVERIFY(rig.robot->counters().implausibleReadings > 0);
}

inline void checkOdometryMatchesTruth(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  const Pose2D truth0 = rig.emulator->truth();
  const Pose2D odom0 = rig.robot->odometry().pose;
  QVERIFY(driveFor(rig, 0.2, 0.0, 1000));
  QVERIFY(driveFor(rig, 0.15, 40.0, 1200));
  QVERIFY(driveFor(rig, 0.1, -25.0, 800));
  rig.robot->stop();
  QVERIFY(rig.stepUntil([&] { return wheelsStopped(*rig.emulator); }, 5.0));
  // Let the last frames after the stop arrive.
  QVERIFY(rig.runFor(0.2));
  rig.robot->stop();
  QVERIFY(rig.runFor(0.1));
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
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QVERIFY(!wheelsStopped(*rig.emulator));
  // The application goes silent now; its last command went out one step ago.
  StopTimer sinceLast(rig, rig.t_s - SerialRig::kStep_s);
  QVERIFY(rig.stepUntil([&] { return wheelsStopped(*rig.emulator); }, 3.0));
  const double stoppedAfter_ms = sinceLast.stopped_ms;
  qInfo("%s: stopped %.0f ms (simulated) after the last command", qPrintable(protocol),
        stoppedAfter_ms);
  QVERIFY2(stoppedAfter_ms > 0 && stoppedAfter_ms < 300,
           qPrintable(QString::number(stoppedAfter_ms)));
  // The firmware's own 2 s timeout did not do it: the driver did.
  QVERIFY(rig.robot->counters().commandsSent > 0);
}

inline void checkBumpStops(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy faults(rig.robot.get(), &Robot::faultRaised);
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QVERIFY(!wheelsStopped(*rig.emulator));
  rig.emulator->setFault(EmulatorFault::Bump, true);
  QVERIFY(rig.stepUntil([&] { return faults.size() >= 1; }, 5.0));
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::Collision);
  QVERIFY(rig.stepUntil([&] { return wheelsStopped(*rig.emulator); }, 2.0));
  // Still commanded forward: the fault holds the robot until the operator clears it.
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QVERIFY(wheelsStopped(*rig.emulator));
  QCOMPARE(rig.robot->status().fault, RobotFault::Collision);
  QCOMPARE(faults.size(), 1);  // once, not once per frame
  rig.emulator->setFault(EmulatorFault::Bump, false);
  rig.robot->clearFault();
  QVERIFY(rig.stepUntil([&] { return rig.robot->status().fault == RobotFault::None; }, 2.0));
  QVERIFY(driveFor(rig, 0.2, 0.0, 200));
  QVERIFY(!wheelsStopped(*rig.emulator));
  rig.robot->close();
}

inline void checkUnplugAndReconnect(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QSignalSpy faults(rig.robot.get(), &Robot::faultRaised);
  QVERIFY(driveFor(rig, 0.2, 0.0, 200));
  rig.emulator->unplug();
  QVERIFY(wheelsStopped(*rig.emulator));
  QVERIFY(rig.stepUntil([&] { return faults.size() >= 1; }, 5.0));
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::LinkLost);
  QVERIFY(rig.stepUntil([&] { return !rig.robot->status().connected; }, 2.0));
  // Unplugged for a while: reopen attempts fail quietly, the loss is reported once.
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QString error;
  QVERIFY(rig.plugIn(&error));
  QVERIFY(rig.stepUntil([&] { return rig.robot->status().connected; }, 5.0));
  QCOMPARE(faults.size(), 1);
  // Back, but waiting for the operator: commands do not move it.
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QVERIFY(wheelsStopped(*rig.emulator));
  QCOMPARE(rig.robot->status().fault, RobotFault::LinkLost);
  rig.robot->clearEmergencyStop();
  QVERIFY(rig.stepUntil([&] { return rig.robot->status().fault == RobotFault::None; }, 2.0));
  QVERIFY(driveFor(rig, 0.2, 0.0, 200));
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
  QVERIFY(rig.runFor(0.6));
  rig.emulator->setFault(EmulatorFault::BadChecksum, true);
  QVERIFY(rig.runFor(0.2));
  rig.emulator->setFault(EmulatorFault::BadChecksum, false);
  QVERIFY(rig.runFor(0.2));
  for (const auto& w : wheels) QCOMPARE(w.at(0).toDouble(), 0.0);
  QCOMPARE(rig.emulator->truth(), truth0);
  QVERIFY(std::abs(rig.robot->odometry().pose.x_m) < 1e-9);
  QVERIFY(std::abs(rig.robot->odometry().pose.z_m) < 1e-9);
  QVERIFY(rig.robot->counters().badData > 0);
  // Only garbage for longer than the link timeout: the link is lost, reported once.
  rig.emulator->setFault(EmulatorFault::Silence, true);
  QVERIFY(rig.stepUntil([&] { return faults.size() >= 1; }, 5.0));
  QVERIFY(rig.runFor(0.4));
  QCOMPARE(faults.size(), 1);
  QCOMPARE(faults.first().at(0).value<RobotFault>(), RobotFault::LinkLost);
  rig.emulator->setFault(EmulatorFault::Silence, false);
  QVERIFY(rig.stepUntil([&] { return rig.robot->status().connected; }, 5.0));
  // With garbage still on, driving works and odometry follows.
  rig.robot->clearEmergencyStop();
  QVERIFY(rig.stepUntil([&] { return rig.robot->status().fault == RobotFault::None; }, 2.0));
  QVERIFY(driveFor(rig, 0.2, 0.0, 500));
  QVERIFY(!wheelsStopped(*rig.emulator));
  QVERIFY(rig.stepUntil([&] { return rig.robot->odometry().pose.z_m > 0.03; }, 2.0));
}

inline void checkEmergencyStop(const QString& protocol) {
  SerialRig rig;
  QVERIFY(startRig(rig, protocol));
  QVERIFY(driveFor(rig, 0.2, 0.0, 300));
  QVERIFY(!wheelsStopped(*rig.emulator));
  // Moving, and nothing in flight (a command written but unread when the stop clears the port's
  // output would be dropped by the flush, and then the byte counts could not settle).
  QVERIFY(rig.settle());
  StopTimer t(rig);
  rig.robot->emergencyStop();
  // No step runs in between: the stop goes out at once, not at the driver's next period.
  QVERIFY(pumpUntil([&] { return wheelsStopped(*rig.emulator); }));
  QVERIFY(rig.settle());
  const double ms = t.stopped_ms;
  qInfo("%s: emergency stop took %.0f ms (simulated)", qPrintable(protocol), ms);
  QVERIFY2(ms >= 0 && ms < SerialRig::kStep_s * 1000.0, qPrintable(QString::number(ms)));
  QVERIFY(driveFor(rig, 0.2, 0.0, 200));
  QVERIFY(wheelsStopped(*rig.emulator));
  QVERIFY(rig.robot->status().emergencyStopped);
  rig.robot->clearEmergencyStop();
  QVERIFY(rig.stepUntil([&] { return !rig.robot->status().emergencyStopped; }, 2.0));
  QVERIFY(driveFor(rig, 0.2, 0.0, 200));
  QVERIFY(!wheelsStopped(*rig.emulator));
}

}  // namespace retrace::test
