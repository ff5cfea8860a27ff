// `retrace drive` against a firmware emulator on a pseudo-terminal, ended by a termination
// signal while the robot drives: the last bytes the robot hears are a stop. Issue 14: only
// SIGINT was handled, and after `kill -TERM` the emulated robot drove on at its last command.
// Waiting is for events (pty bytes, the process's end) with bounded timeouts only.
#include <signal.h>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTest>

#include "hardware/serial/emulators/FirmwareEmulator.h"
#include "tests/support/EventPump.h"

using namespace retrace;
using retrace::test::pumpUntil;

namespace {

/// What a driver's close leaves last on the wire, written out by hand: the stop (Create 2 Drive
/// Direct `145 0 0 0 0`, then `150 0` pause stream and `173` Stop OI; Kobuki Base Control 0 0;
/// ros_arduino_bridge `m 0 0`).
QByteArray closingBytes(const QString& protocol) {
  if (protocol == "create2") return QByteArray("\x91\x00\x00\x00\x00\x96\x00\xad", 8);
  if (protocol == "kobuki") return QByteArray("\xAA\x55\x06\x01\x04\x00\x00\x00\x00\x03", 10);
  return QByteArrayLiteral("m 0 0\r");
}

}  // namespace

class TestDriveSignals : public QObject {
  Q_OBJECT

 private slots:
  void terminationSignalStopsTheRobot_data() {
    QTest::addColumn<QString>("protocol");
    QTest::addColumn<int>("signalNumber");
    const std::pair<int, const char*> terminations[] = {
        {SIGTERM, "SIGTERM"}, {SIGHUP, "SIGHUP"}, {SIGQUIT, "SIGQUIT"}, {SIGINT, "SIGINT"}};
    for (const char* protocol : {"create2", "kobuki", "arduino"}) {
      for (const auto& [number, name] : terminations) {
        QTest::addRow("%s, %s", protocol, name) << QString(protocol) << number;
      }
    }
  }

  void terminationSignalStopsTheRobot() {
    QFETCH(QString, protocol);
    QFETCH(int, signalNumber);
    const QString exe = qEnvironmentVariable("RETRACE_EXE");
    QVERIFY2(!exe.isEmpty(), "RETRACE_EXE is not set; register the test with NEEDS_APP");
    auto emulator = hw::serial::makeFirmwareEmulator(protocol, {});
    QVERIFY(emulator);
    QString error;
    QVERIFY2(emulator->start(&error), qPrintable(error));
    QString uri = protocol + ':' + emulator->slavePath();
    if (protocol == "arduino") uri += "?ticks_per_m=1000&base_m=0.3";

    QProcess drive;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
    drive.setProcessEnvironment(env);
    drive.start(exe, {"drive", "--robot", uri, "--v-mps", "0.2", "--seconds", "120"});
    QVERIFY2(drive.waitForStarted(30000), qPrintable(drive.errorString()));
    // Driving: the emulated wheels turn at the commanded speed.
    QVERIFY2(pumpUntil([&] { return emulator->leftWheel_mps() > 0.1; }, 60000),
             drive.readAllStandardError().constData());
    QCOMPARE(::kill(pid_t(drive.processId()), signalNumber), 0);
    QVERIFY2(pumpUntil([&] { return drive.state() == QProcess::NotRunning; }, 60000),
             "retrace drive did not end");
    // What the driver wrote before it exited, as it crosses the pty.
    const QByteArray expected = closingBytes(protocol);
    emulator->drain();
    pumpUntil([&] { return emulator->receivedTail().endsWith(expected); });

    const QByteArray out = drive.readAllStandardOutput();
    const QByteArray err = drive.readAllStandardError();
    // What the robot heard last is a stop, and its wheels stand still.
    const QByteArray tail = emulator->receivedTail();
    QVERIFY2(tail.endsWith(expected),
             qPrintable("the robot heard last: " + tail.right(24).toHex(' ') + "\n" + err));
    QCOMPARE(emulator->leftWheel_mps(), 0.0);
    QCOMPARE(emulator->rightWheel_mps(), 0.0);
    // The program ended on its own, having said so.
    QCOMPARE(drive.exitStatus(), QProcess::NormalExit);
    QCOMPARE(drive.exitCode(), 1);  // interrupted: the task did not run its course
    QVERIFY2(out.contains("stopping"), out.constData());
    QVERIFY2(out.endsWith("stopped\n"), out.constData());
  }
};

QTEST_GUILESS_MAIN(TestDriveSignals)
#include "tst_drive_signals.moc"
