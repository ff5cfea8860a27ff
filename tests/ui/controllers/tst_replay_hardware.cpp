// A replay through the Replay controller on real hardware: a serial robot (the Create 2 firmware
// emulator on a pseudo-terminal) and an image-folder camera showing the route's reference. The
// worker sets up without the simulator (the robot starts where it stands), homes, commands the
// robot over the serial link, and Stop ends the run with a report that has no ground truth.
// Waiting is for events (queued signals, pty bytes) only.
#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

#include "core/route/Route.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "tests/support/ArenaRoute.h"
#include "tests/support/EventPump.h"
#include "ui/controllers/ReplayController.h"

using namespace retrace;
using retrace::test::pumpUntil;

class TestReplayHardware : public QObject {
  Q_OBJECT

 private slots:
  /// The suite's homing-arena route, for every test.
  void initTestCase() {
    QVERIFY(routeDir_.isValid());
    const auto route = test::loadArenaRoute(routeDir_.filePath(QStringLiteral("arena.retrace")));
    QVERIFY(route);
    route_ = *route;
  }

  void replaysOnASerialRobotWithARealCamera_data() {
    QTest::addColumn<QString>("method");
    QTest::newRow("mvh") << QStringLiteral("mvh");
    QTest::newRow("evh") << QStringLiteral("evh");
  }

  void replaysOnASerialRobotWithARealCamera() {
    QFETCH(QString, method);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(writeFrames(dir, 60));  // the folder plays once: enough frames for the test
    const route::Route* route = &route_;
    QString error;
    hw::serial::Create2Emulator emulator(Pose2D{});
    QVERIFY2(emulator.start(&error), qPrintable(error));
    ui::RigSettings rig;
    rig.robotUri = "create2:" + emulator.slavePath();
    rig.cameraUri = "images:" + dir.filePath("frames");
    ui::ReplayController replay;
    QSignalSpy ready(&replay, &ui::ReplayController::ready);
    QSignalSpy failed(&replay, &ui::ReplayController::failed);
    QSignalSpy telemetry(&replay, &ui::ReplayController::telemetry);
    QSignalSpy finished(&replay, &ui::ReplayController::finished);
    ui::ReplayOptions options;
    options.method = method;
    options.outputFolder = dir.filePath("run");
    replay.load(rig, *route, options);
    QVERIFY2(pumpUntil([&] { return !ready.isEmpty() || !failed.isEmpty(); }, 30000),
             "neither ready() nor failed()");
    QVERIFY2(failed.isEmpty(), qPrintable(failed.value(0).value(0).toString()));
    replay.start();
    QVERIFY(pumpUntil([&] { return telemetry.size() >= 3 || !finished.isEmpty(); }, 30000));
    QVERIFY2(finished.isEmpty(),
             qPrintable(finished.value(0).value(0).value<homing::ReplayReport>().failure));
    QVERIFY(telemetry.size() >= 3);
    const auto row = telemetry.first().at(0).value<homing::TelemetryRow>();
    QVERIFY(!row.groundTruth.has_value());
    QVERIFY(row.odometry.has_value());
    QVERIFY(row.record.matches > 50);  // the camera shows the reference itself
    replay.stop();
    QVERIFY(pumpUntil([&] { return !finished.isEmpty(); }, 30000));
    const auto report = finished.first().at(0).value<homing::ReplayReport>();
    QCOMPARE(report.method, method);
    QVERIFY2(report.failure.contains("stopped by the operator"), qPrintable(report.failure));
    QVERIFY(report.world.isEmpty());
    QCOMPARE(report.collisions, 0);
    QVERIFY(!report.waypoints.front().lateral_error_m.has_value());  // no ground truth
    QVERIFY(QFile::exists(dir.filePath("run/report.json")));
    QVERIFY(QFile::exists(dir.filePath("run/telemetry.csv")));
    QVERIFY(replay.shutdown(10000));
    QVERIFY(pumpUntil([&] { return emulator.leftWheel_mps() == 0.0; }));
    QCOMPARE(emulator.rightWheel_mps(), 0.0);
  }

  /// A pulled cable pauses the replay with a message naming the port; the driver reconnects
  /// when the port returns, and the replay waits for the operator's Resume, then goes on.
  void anUnpluggedCablePausesAndResumeGoesOn() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(writeFrames(dir, 300));  // 30 s at 10 frames/s: the folder plays once
    const route::Route* route = &route_;
    QString error;
    hw::serial::Create2Emulator emulator(Pose2D{});
    emulator.setLinkPath(dir.filePath("robot"));  // the port's name survives the replug
    QVERIFY2(emulator.start(&error), qPrintable(error));
    ui::RigSettings rig;
    rig.robotUri = "create2:" + emulator.linkPath();
    rig.cameraUri = "images:" + dir.filePath("frames");
    ui::ReplayController replay;
    QSignalSpy ready(&replay, &ui::ReplayController::ready);
    QSignalSpy failed(&replay, &ui::ReplayController::failed);
    QSignalSpy telemetry(&replay, &ui::ReplayController::telemetry);
    QSignalSpy finished(&replay, &ui::ReplayController::finished);
    QSignalSpy paused(&replay, &ui::ReplayController::pausedByFault);
    QSignalSpy states(&replay, &ui::ReplayController::stateChanged);
    replay.load(rig, *route, {});
    QVERIFY(pumpUntil([&] { return !ready.isEmpty() || !failed.isEmpty(); }, 30000));
    QVERIFY2(failed.isEmpty(), qPrintable(failed.value(0).value(0).toString()));
    replay.start();
    QVERIFY(pumpUntil([&] { return telemetry.size() >= 3 || !finished.isEmpty(); }, 30000));
    QVERIFY(finished.isEmpty());

    emulator.unplug();
    QVERIFY2(pumpUntil([&] { return !paused.isEmpty() || !finished.isEmpty(); }, 30000),
             "the replay did not pause");
    QVERIFY(finished.isEmpty());
    const QString message = paused.first().at(0).toString();
    QVERIFY2(message.contains(emulator.linkPath()), qPrintable(message));
    QCOMPARE(states.last().at(0).value<ui::RunState>(), ui::RunState::Paused);

    // The port returns: the driver reconnects, and the replay still waits for the operator.
    QVERIFY2(emulator.plugIn(&error), qPrintable(error));
    QVERIFY(pumpUntil([&] { return replay.lastSnapshot().connected; }, 30000));
    const qsizetype rowsWhilePaused = telemetry.size();
    QCOMPARE(states.last().at(0).value<ui::RunState>(), ui::RunState::Paused);
    replay.resume();
    QVERIFY2(pumpUntil([&] { return telemetry.size() >= rowsWhilePaused + 3; }, 30000),
             "the replay did not go on after Resume");
    QCOMPARE(states.last().at(0).value<ui::RunState>(), ui::RunState::Running);
    QVERIFY(finished.isEmpty());
    replay.stop();
    QVERIFY(pumpUntil([&] { return !finished.isEmpty(); }, 30000));
    QVERIFY(replay.shutdown(10000));
  }

 private:
  /// The camera's folder: `count` copies of the route's first reference image.
  bool writeFrames(const QTemporaryDir& dir, int count) const {
    if (!QDir(dir.path()).mkpath("frames")) return false;
    for (int i = 0; i < count; ++i) {
      const QString name = QString("frames/img%1.png").arg(i, 3, 10, QChar('0'));
      if (!cv::imwrite(dir.filePath(name).toStdString(), route_.waypoints.front().image))
        return false;
    }
    return true;
  }

  QTemporaryDir routeDir_;
  route::Route route_;
};

QTEST_GUILESS_MAIN(TestReplayHardware)
#include "tst_replay_hardware.moc"
