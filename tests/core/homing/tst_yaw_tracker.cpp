// homing::YawTracker: the target's heading in the odometry's frame from each frame's yaw and the
// odometry's heading; its median predicts the next frame's yaw, across ±180°, and one bad frame
// does not move it.
#include <QTest>

#include "core/homing/YawTracker.h"

using namespace retrace::homing;

class TestYawTracker : public QObject {
  Q_OBJECT

 private slots:
  void predictsFromTheOdometryAfterEnoughReadings() {
    YawTracker tracker;
    // The waypoint faces 30° in the odometry's frame; the robot turns from 10° to 14°.
    for (int i = 0; i < YawTracker::kMinReadings - 1; ++i) {
      tracker.add(10.0 + i, 30.0 - (10.0 + i));
      QVERIFY(!tracker.predictYaw_deg(20.0));
    }
    tracker.add(14.0, 16.0);
    QCOMPARE(*tracker.predictYaw_deg(20.0), 10.0);
    QCOMPARE(*tracker.predictYaw_deg(-5.0), 35.0);
  }

  void oneWrongReadingDoesNotMoveTheMedian() {
    YawTracker tracker;
    for (double error : {0.1, -0.2, 0.0, 9.0, 0.2, -0.1}) tracker.add(0.0, 5.0 + error);
    QVERIFY(std::abs(*tracker.predictYaw_deg(0.0) - 5.0) <= 0.1);
  }

  void worksAcrossTheWrapAround() {
    YawTracker tracker;
    // The waypoint faces 179°…−179° (the same direction): readings on both sides of ±180°.
    for (double heading : {178.5, 179.5, -179.5, -178.5, 179.0}) tracker.add(heading, 0.0);
    const double predicted = *tracker.predictYaw_deg(170.0);
    QVERIFY2(std::abs(predicted - 9.5) < 1.01, qPrintable(QString::number(predicted)));
  }

  void keepsTheNewestWindowAndResets() {
    YawTracker tracker;
    for (int i = 0; i < YawTracker::kWindow; ++i) tracker.add(0.0, 1.0);
    for (int i = 0; i < YawTracker::kWindow; ++i) tracker.add(0.0, 2.0);  // odometry drifted 1°
    QCOMPARE(tracker.readings(), YawTracker::kWindow);
    QCOMPARE(*tracker.predictYaw_deg(0.0), 2.0);
    tracker.reset();
    QCOMPARE(tracker.readings(), 0);
    QVERIFY(!tracker.predictYaw_deg(0.0));
  }
};

QTEST_GUILESS_MAIN(TestYawTracker)
#include "tst_yaw_tracker.moc"
