// The controllers' rig on real hardware: a serial robot (the Create 2 firmware emulator on a
// pseudo-terminal) with a real camera (an image folder). The rig opens both, grabs frames,
// sends the commands over the serial link, has no ground truth, and stops the robot when it
// goes away. Mixing the simulator's camera with a real robot is refused. Waiting is for events
// (bytes on the pty) only.
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

#include "core/run/Rig.h"
#include "hardware/RigFactory.h"
#include "hardware/Robot.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "tests/support/EventPump.h"
#include "ui/controllers/RigTypes.h"

using namespace retrace;
using retrace::test::pumpUntil;

class TestHardwareRig : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QDir(dir_.path()).mkpath("frames");
    for (int i = 0; i < 3; ++i) {
      cv::Mat image(240, 320, CV_8UC3, cv::Scalar(40 * i, 90, 200 - 40 * i));
      QVERIFY(cv::imwrite(dir_.filePath(QString("frames/img%1.png").arg(i)).toStdString(), image));
    }
  }

  void drivesASerialRobotWithARealCamera() {
    hw::serial::Create2Emulator emulator(Pose2D{});
    QString error;
    QVERIFY2(emulator.start(&error), qPrintable(error));
    ui::RigSettings settings;
    settings.robotUri = "create2:" + emulator.slavePath();
    settings.cameraUri = "images:" + dir_.filePath("frames");
    settings.rate = 5.0;  // ignored: real hardware runs in real time
    auto rig = hw::makeRig(ui::rigSpecOf(settings), &error);
    QVERIFY2(rig, qPrintable(error));
    QVERIFY(!rig->simulated());
    QVERIFY(!rig->groundTruth().has_value());
    QVERIFY(rig->worldPath().isEmpty());

    const auto frame = rig->grab();  // an image folder is a recording: read on demand
    QVERIFY(frame.has_value());
    QCOMPARE(frame->image.cols, 320);
    QCOMPARE(ui::cameraInfoOf(*rig, settings).width_px, 320);
    QCOMPARE(ui::cameraInfoOf(*rig, settings).height_px, 240);

    // The link comes up (the emulator streams once the driver has sent Start and Safe).
    QVERIFY(pumpUntil([&] { return rig->robot().status().connected; }));
    rig->command(0.1, 0.0);
    QVERIFY(pumpUntil([&] { return emulator.leftWheel_mps() > 0.09; }));
    QVERIFY(std::abs(emulator.rightWheel_mps() - 0.1) < 1e-9);
    const ui::RobotSnapshot snapshot = ui::snapshotOf(*rig, settings, 1);
    QVERIFY(!snapshot.hasGroundTruth);
    QCOMPARE(snapshot.commanded_v_mps, 0.1);
    QVERIFY(snapshot.connected);
    QCOMPARE(snapshot.protocol, QString("create2"));

    // Going away stops the robot first.
    rig.reset();
    QVERIFY(pumpUntil([&] { return emulator.leftWheel_mps() == 0.0; }));
    QCOMPARE(emulator.rightWheel_mps(), 0.0);
  }

  void refusesTheSimulatedCameraWithARealRobot() {
    ui::RigSettings settings;
    settings.robotUri = "create2:/dev/ttyUSB9";
    settings.cameraUri = "sim:";
    QString error;
    QVERIFY(!hw::makeRig(ui::rigSpecOf(settings), &error));
    QVERIFY2(error.contains("create2:/dev/ttyUSB9") && error.contains("sim:"), qPrintable(error));
  }

  void aMissingPortIsNamed() {
    ui::RigSettings settings;
    settings.robotUri = "create2:" + dir_.filePath("no-such-port");
    settings.cameraUri = "images:" + dir_.filePath("frames");
    QString error;
    QVERIFY(!hw::makeRig(ui::rigSpecOf(settings), &error));
    QVERIFY2(error.contains("no-such-port"), qPrintable(error));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestHardwareRig)
#include "tst_hardware_rig.moc"
