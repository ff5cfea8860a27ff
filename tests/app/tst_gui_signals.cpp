// `retrace gui` replaying a route on a serial robot (the Create 2 firmware emulator on a
// pseudo-terminal, an image-folder camera), ended by a termination signal while the robot drives:
// the window stops the robot before it quits, so the last bytes the robot hears are a stop.
// Issue 14: no signal was handled, and the window died with the robot at its last command.
// Waiting is for events (pty bytes, the process's end) with bounded timeouts only.
#include <signal.h>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QTest>

#include "hardware/serial/emulators/Create2Emulator.h"
#include "tests/support/EventPump.h"
#include "tests/support/RetraceProcess.h"

using namespace retrace;
using retrace::test::pumpUntil;

class TestGuiSignals : public QObject {
  Q_OBJECT

 private slots:
  /// A fresh settings and data folder, a route of the homing arena (one waypoint at 3.0, 4.5) and
  /// a camera folder that shows the arena from 0.6 m behind that waypoint: the replay drives
  /// towards it, and as the view never changes it goes on driving.
  void initTestCase() {
    QVERIFY(home_.isValid());
    qputenv("HOME", home_.path().toUtf8());
    qputenv("XDG_DATA_HOME", home_.filePath(QStringLiteral("data")).toUtf8());
    qputenv("XDG_CONFIG_HOME", home_.filePath(QStringLiteral("config")).toUtf8());
    route_ = home_.filePath(QStringLiteral("arena.retrace"));
    const auto taught =
        test::runRetrace({QStringLiteral("teach"), QStringLiteral("--world"),
                          QStringLiteral("builtin:homing-arena"), QStringLiteral("--out"), route_},
                         600000);
    QVERIFY2(taught.exitCode == 0, taught.err.constData());
    const QString behind = home_.filePath(QStringLiteral("behind.png"));
    const auto rendered =
        test::runRetrace({QStringLiteral("render"), QStringLiteral("--world"),
                          QStringLiteral("builtin:homing-arena"), QStringLiteral("--pose"),
                          QStringLiteral("3.1,3.9,-10"), QStringLiteral("--out"), behind});
    QVERIFY2(rendered.exitCode == 0, rendered.err.constData());
    frames_ = home_.filePath(QStringLiteral("frames"));
    QVERIFY(QDir().mkpath(frames_));
    for (int i = 0; i < 600; ++i) {  // a minute at 10 frames/s: the folder plays once
      QVERIFY(
          QFile::copy(behind, frames_ + QStringLiteral("/img%1.png").arg(i, 3, 10, QChar('0'))));
    }
  }

  void terminationSignalStopsTheRobot_data() {
    QTest::addColumn<int>("signalNumber");
    QTest::newRow("SIGTERM") << SIGTERM;
    QTest::newRow("SIGHUP") << SIGHUP;
    QTest::newRow("SIGQUIT") << SIGQUIT;
    QTest::newRow("SIGINT") << SIGINT;
  }

  void terminationSignalStopsTheRobot() {
    QFETCH(int, signalNumber);
    hw::serial::Create2Emulator emulator;
    QString error;
    QVERIFY2(emulator.start(&error), qPrintable(error));
    QProcess gui;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LC_ALL"), QStringLiteral("C.UTF-8"));
    gui.setProcessEnvironment(env);
    gui.start(qEnvironmentVariable("RETRACE_EXE"),
              {"gui", "--route", route_, "--robot", "create2:" + emulator.slavePath(), "--camera",
               "images:" + frames_, "--replay-and-quit"});
    QVERIFY2(gui.waitForStarted(30000), qPrintable(gui.errorString()));
    // The replay drives: the emulated wheels turn (or the window ended early, which fails).
    const auto moving = [&] {
      return emulator.leftWheel_mps() != 0.0 || emulator.rightWheel_mps() != 0.0;
    };
    pumpUntil([&] { return moving() || gui.state() == QProcess::NotRunning; }, 120000);
    QVERIFY2(moving() && gui.state() == QProcess::Running,
             gui.readAllStandardError().right(2000).constData());
    QCOMPARE(::kill(pid_t(gui.processId()), signalNumber), 0);
    QVERIFY2(pumpUntil([&] { return gui.state() == QProcess::NotRunning; }, 60000),
             "retrace gui did not end");
    // What the driver wrote before the process exited, as it crosses the pty: the driver's close,
    // Drive Direct 0 0, pause stream, Stop OI.
    const QByteArray expected("\x91\x00\x00\x00\x00\x96\x00\xad", 8);
    emulator.drain();
    pumpUntil([&] { return emulator.receivedTail().endsWith(expected); });

    const QByteArray err = gui.readAllStandardError();
    const QByteArray tail = emulator.receivedTail();
    QVERIFY2(tail.endsWith(expected),
             qPrintable("the robot heard last: " + tail.right(24).toHex(' ') + "\n" + err));
    QCOMPARE(emulator.leftWheel_mps(), 0.0);
    QCOMPARE(emulator.rightWheel_mps(), 0.0);
    QCOMPARE(gui.exitStatus(), QProcess::NormalExit);
    QCOMPARE(gui.exitCode(), 1);
    QVERIFY2(err.contains("stopping the robot and quitting"), err.constData());
  }

 private:
  QTemporaryDir home_;
  QString route_;
  QString frames_;
};

QTEST_GUILESS_MAIN(TestGuiSignals)
#include "tst_gui_signals.moc"
