// Teaching through TeachController in the simulator: the scripted operator's commands go in
// through setDrive()/markWaypoint()/finish(), as the GUI's joystick and buttons send them.
#include <QDir>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "core/route/RouteJournal.h"
#include "core/route/RouteStorage.h"
#include "hardware/sim/ScriptedOperator.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/ui/controllers/ControllerStepping.h"
#include "ui/controllers/TeachController.h"

using namespace retrace;

class TestTeachController : public QObject {
  Q_OBJECT

 private slots:
  void scriptedTeachMakesARoute();
  void interruptedTeachingIsRecovered();
  void emergencyStopHaltsTheRobotWithinOneStep();
};

void TestTeachController::scriptedTeachMakesARoute() {
  QTemporaryDir dir;
  const auto world = sim::loadWorld(QStringLiteral("builtin:homing-arena"));
  QVERIFY(world && world->route);
  ui::TeachController teach(dir.filePath(QStringLiteral("journal")));
  QSignalSpy ready(&teach, &ui::TeachController::ready);
  QSignalSpy saved(&teach, &ui::TeachController::saved);
  QSignalSpy captured(&teach, &ui::TeachController::waypointCaptured);
  teach.connectRig(test::manualRig(QStringLiteral("builtin:homing-arena")));
  QVERIFY(ready.wait(30000));
  teach.startTeaching(QStringLiteral("arena"));

  sim::ScriptedOperator person(*world->route);
  const QString destination = dir.filePath(QStringLiteral("arena.retrace"));
  bool finishing = false;
  bool marked = false;
  for (int i = 0; i < 1500 && saved.isEmpty(); ++i) {
    QVERIFY(test::stepAndWait(teach, 1));
    const ui::RobotSnapshot& s = teach.lastSnapshot();
    const sim::OperatorAction action = person.step(s.groundTruth, s.t_s);
    teach.setDrive(action.v_mps, action.w_dps);
    // Halfway along, the operator presses Mark waypoint: the robot stops and a stop waypoint
    // is captured there; then the operator drives on.
    const bool halfway = s.groundTruth.z_m > 3.6;
    if (action.markStop || (halfway && !marked)) {
      teach.markWaypoint();
      marked = true;
    }
    if (action.finish && !finishing) {
      teach.finish(destination);
      finishing = true;
    }
  }
  QCOMPARE(saved.size(), 1);
  QCOMPARE(saved.first().at(0).toString(), destination);
  const route::LoadResult loaded = route::RouteStorage::load(destination);
  QVERIFY2(loaded.ok(), qPrintable(loaded.error ? loaded.error->toString() : QString()));
  const route::Route& route = *loaded.route;
  QCOMPARE(route.count(route::WaypointKind::Stop), 1);
  QCOMPARE(route.waypoints.back().kind, route::WaypointKind::Final);
  QVERIFY(route.waypoints.front().groundTruth->z_m > 3.5);  // where Mark waypoint was pressed
  QCOMPARE(route.world, QStringLiteral("builtin:homing-arena"));
  // The final waypoint lies where the operator finished: at the world's route end.
  const Pose2D end = *route.waypoints.back().groundTruth;
  QVERIFY(std::hypot(end.x_m - world->route->waypoints.back().x,
                     end.z_m - world->route->waypoints.back().z) < 0.05);
  QVERIFY(captured.size() >= 1);
  QVERIFY(!teach.hasRecoverableRoute());  // the journal went away with the save
  QVERIFY(teach.shutdown());
}

void TestTeachController::interruptedTeachingIsRecovered() {
  QTemporaryDir dir;
  const QString journal = dir.filePath(QStringLiteral("journal"));
  {
    ui::TeachController teach(journal);
    QSignalSpy ready(&teach, &ui::TeachController::ready);
    QSignalSpy captured(&teach, &ui::TeachController::waypointCaptured);
    teach.connectRig(test::manualRig(QStringLiteral("builtin:homing-arena")));
    QVERIFY(ready.wait(30000));
    teach.startTeaching(QStringLiteral("interrupted"));
    teach.setDrive(0.2, 0.0);
    QVERIFY(test::stepAndWait(teach, 10));
    teach.markWaypoint();  // stops, then captures a stop waypoint at rest
    QVERIFY(test::stepAndWait(teach, 15));
    QVERIFY(captured.size() >= 1);
    // Quit in the middle of teaching: the journal stays behind.
    QVERIFY(teach.shutdown());
  }
  ui::TeachController again(journal);
  QVERIFY(again.hasRecoverableRoute());
  const QString destination = dir.filePath(QStringLiteral("recovered.retrace"));
  QString error;
  QVERIFY2(again.recoverRoute(destination, &error), qPrintable(error));
  const route::LoadResult loaded = route::RouteStorage::load(destination);
  QVERIFY(loaded.ok());
  QVERIFY(!loaded.route->waypoints.empty());
  QCOMPARE(loaded.route->waypoints.back().kind, route::WaypointKind::Final);
  QVERIFY(!again.hasRecoverableRoute());
}

void TestTeachController::emergencyStopHaltsTheRobotWithinOneStep() {
  QTemporaryDir dir;
  ui::TeachController teach(dir.filePath(QStringLiteral("journal")));
  QSignalSpy ready(&teach, &ui::TeachController::ready);
  teach.connectRig(test::manualRig(QStringLiteral("builtin:homing-arena")));
  QVERIFY(ready.wait(30000));
  teach.setDrive(0.3, 0.0);
  QVERIFY(test::stepAndWait(teach, 10));
  QVERIFY(teach.lastSnapshot().actual_v_mps > 0.1);
  teach.emergencyStop();
  QVERIFY(test::stepAndWait(teach, 1));
  QVERIFY(teach.lastSnapshot().emergencyStopped);
  QCOMPARE(teach.lastSnapshot().actual_v_mps, 0.0);
  const Pose2D stoppedAt = teach.lastSnapshot().groundTruth;
  teach.setDrive(0.3, 0.0);  // refused until the stop is released
  QVERIFY(test::stepAndWait(teach, 5));
  QCOMPARE(teach.lastSnapshot().groundTruth, stoppedAt);
  teach.clearEmergencyStop();
  QVERIFY(test::stepAndWait(teach, 5));
  QVERIFY(teach.lastSnapshot().actual_v_mps > 0.05);
}

QTEST_GUILESS_MAIN(TestTeachController)
#include "tst_teach_controller.moc"
