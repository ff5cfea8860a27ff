// Teaching keeps what the operator saw captured: a waypoint captured while reversing, then an
// emergency stop, its release, a turn in place and Finish, is in the saved route (it used to be
// dropped as "too close" to the final waypoint). And Discard asks before it throws a route away.
#include <QSignalSpy>
#include <QTemporaryDir>

#include "core/route/RouteStorage.h"
#include "tests/support/SyntheticRoutes.h"
#include "tests/ui/MainWindowDriver.h"

using namespace retrace;

class TestSafetyTeach : public QObject {
  Q_OBJECT

 private slots:
  void init() { test::isolateSettings(); }
  void aWaypointCapturedBeforeAStopAndATurnIsKept();
  void discardAsksFirst();
};

void TestSafetyTeach::aWaypointCapturedBeforeAStopAndATurnIsKept() {
  QTemporaryDir dir;
  ui::TeachController teach(dir.filePath(QStringLiteral("journal")));
  QSignalSpy ready(&teach, &ui::TeachController::ready);
  QSignalSpy captured(&teach, &ui::TeachController::waypointCaptured);
  QSignalSpy saved(&teach, &ui::TeachController::saved);
  teach.connectRig(test::manualRig(QStringLiteral("builtin:homing-arena")));
  QVERIFY(ready.wait(30000));
  teach.startTeaching(QStringLiteral("reversing"));
  // Forward, then backwards until the view has changed enough for a waypoint to be captured.
  // Backing straight away keeps the whole reference in view (the arena's wall came first, 3 m
  // back, once poor views were detected again at a lower SIFT threshold): back in an arc.
  teach.setDrive(0.2, 0.0);
  QVERIFY(test::stepAndWait(teach, 40));
  const int forward = int(captured.size());
  teach.setDrive(-0.2, 15.0);
  for (int i = 0; i < 600 && captured.size() == forward; ++i) QVERIFY(test::stepAndWait(teach, 1));
  QVERIFY2(captured.size() > forward, "no waypoint was captured while reversing");
  const QImage reversing = captured.last().at(1).value<QImage>();
  // At once: emergency stop, release, a turn in place, then Finish a few cm from it.
  teach.emergencyStop();
  QVERIFY(test::stepAndWait(teach, 3));
  teach.clearEmergencyStop();
  teach.setDrive(0.0, 20.0);
  QVERIFY(test::stepAndWait(teach, 30));
  teach.setDrive(0.0, 0.0);
  const QString destination = dir.filePath(QStringLiteral("reversing.retrace"));
  teach.finish(destination);
  for (int i = 0; i < 200 && saved.isEmpty(); ++i) QVERIFY(test::stepAndWait(teach, 1));
  QCOMPARE(saved.size(), 1);
  QCOMPARE(saved.first().at(1).toInt(), int(captured.size()) + 1);  // "Saved N waypoints"
  const route::LoadResult loaded = route::RouteStorage::load(destination);
  QVERIFY(loaded.ok());
  const route::Route& route = *loaded.route;
  QCOMPARE(int(route.waypoints.size()), int(captured.size()) + 1);
  QCOMPARE(route.waypoints.back().kind, route::WaypointKind::Final);
  // The reversing capture is the one before the final waypoint, image and all.
  const cv::Mat& kept = route.waypoints[route.waypoints.size() - 2].image;
  QCOMPARE(kept.cols, reversing.width());
  QCOMPARE(kept.rows, reversing.height());
  QVERIFY(teach.shutdown());
}

void TestSafetyTeach::discardAsksFirst() {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("synthetic.retrace"));
  route::Route synthetic = test::syntheticRoute(3, 320, 240);
  synthetic.world.clear();
  QVERIFY(route::RouteStorage::save(synthetic, path).ok());
  auto window = test::openWindow(path);
  ui::MainWindow& w = *window;
  test::clickMode(w, QStringLiteral("modeTeach"));
  ui::TeachController& teach = *w.teachController();
  QVERIFY(teach.isConnected());
  QSignalSpy teaching(&teach, &ui::TeachController::teachingChanged);
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("teachStart")), Qt::LeftButton);
  QVERIFY(teaching.wait(30000));
  QVERIFY(test::stepAndWait(teach, 3));
  auto* discard = test::child<QPushButton>(&w, QStringLiteral("teachDiscard"));
  const auto answer = [](QMessageBox::StandardButton button, bool* asked) {
    *asked = false;
    QTimer::singleShot(0, [button, asked] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box || box->objectName() != QLatin1String("discardTeachingBox")) return;
      *asked = true;
      box->button(button)->click();
    });
  };
  bool asked = false;
  answer(QMessageBox::Cancel, &asked);
  QTest::mouseClick(discard, Qt::LeftButton);
  QVERIFY(asked);
  QVERIFY(test::stepAndWait(teach, 2));
  QVERIFY(teach.isTeaching());  // Cancel keeps the route being taught
  answer(QMessageBox::Discard, &asked);
  QTest::mouseClick(discard, Qt::LeftButton);
  QVERIFY(asked);
  QVERIFY(teaching.wait(30000));
  QVERIFY(!teach.isTeaching());
}

QTEST_MAIN(TestSafetyTeach)
#include "tst_safety_teach.moc"
