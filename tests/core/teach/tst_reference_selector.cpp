// Reference selection while teaching, as the paper's section 3.1 describes it.
#include <QTest>

#include "core/teach/ReferenceSelector.h"

using namespace retrace::teach;

class TestReferenceSelector : public QObject {
  Q_OBJECT

 private slots:
  void capturesAnIntermediateWaypointWhenMatchesFallLow() {
    ReferenceSelectionParameters p;
    p.min_matches = 60;
    p.fraction = 0.35;
    ReferenceSelector s(p);
    QCOMPARE(s.start(0.0), ReferenceAction::CaptureDeparting);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 300, 0.05), ReferenceAction::None);  // first: 300
    QCOMPARE(s.onFrame(TeachMotion::Driving, 200, 0.5), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 106, 1.0), ReferenceAction::None);
    // 35 % of 300 = 105 is the limit.
    QCOMPARE(s.onFrame(TeachMotion::Driving, 104, 1.5), ReferenceAction::CaptureIntermediate);
    // Compared with the new reference now.
    QCOMPARE(s.onFrame(TeachMotion::Driving, 250, 1.6), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 80, 2.5), ReferenceAction::CaptureIntermediate);
  }

  void absoluteFloorAppliesToPoorViews() {
    ReferenceSelectionParameters p;
    p.min_matches = 60;
    ReferenceSelector s(p);
    s.start(0.0);
    s.onFrame(TeachMotion::Driving, 100, 0.1);  // 35 % would be 35; the floor of 60 rules
    QCOMPARE(s.onFrame(TeachMotion::Driving, 61, 1.0), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 59, 1.1), ReferenceAction::CaptureIntermediate);
  }

  void referencesAreNotTakenTooClose() {
    ReferenceSelector s;
    s.start(0.0);
    s.onFrame(TeachMotion::Driving, 300, 0.0);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 10, 0.2), ReferenceAction::None);  // < 0.3 m
    QCOMPARE(s.onFrame(TeachMotion::Driving, 10, 0.31), ReferenceAction::CaptureIntermediate);
  }

  void stopThenTurnThenDepartingImage() {
    ReferenceSelector s;
    s.start(0.0);
    s.onFrame(TeachMotion::Driving, 300, 0.1);
    QCOMPARE(s.markStop(2.0), ReferenceAction::CaptureStop);
    // No references while rotating on the spot, whatever the matches.
    QCOMPARE(s.onFrame(TeachMotion::Halted, 5, 2.0), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Rotating, 5, 2.0), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Rotating, 0, 2.0), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Halted, 0, 2.0), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 0, 2.01), ReferenceAction::CaptureDeparting);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 280, 2.1), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 50, 4.0), ReferenceAction::CaptureIntermediate);
  }

  void finishCapturesTheFinalWaypointOnce() {
    ReferenceSelector s;
    s.start(0.0);
    QCOMPARE(s.finish(), ReferenceAction::CaptureFinal);
    QCOMPARE(s.finish(), ReferenceAction::None);
    QCOMPARE(s.onFrame(TeachMotion::Driving, 1, 9.0), ReferenceAction::None);
  }

  void comparisonsOnlyWhileDriving() {
    ReferenceSelector s;
    QVERIFY(s.wantsComparison(TeachMotion::Driving));
    QVERIFY(!s.wantsComparison(TeachMotion::Rotating));
    QVERIFY(!s.wantsComparison(TeachMotion::Halted));
  }
};

QTEST_GUILESS_MAIN(TestReferenceSelector)
#include "tst_reference_selector.moc"
