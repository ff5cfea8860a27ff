// Replays through ReplayController in the simulator (homing-arena, taught headlessly first):
// every waypoint is reached, the files are written beside the route, and pause, resume and the
// emergency stop act on the robot within one control step. The baselines EVH and QVN (on a route
// taught for QVN) replay through the controller as the headless replay does, and a route that
// does not suit the method is refused with a message saying how to make one.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "core/homing/TelemetryCsv.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/QvnTeachRun.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/ArenaRoute.h"
#include "tests/ui/controllers/ControllerStepping.h"
#include "ui/controllers/ReplayController.h"

using namespace retrace;

namespace {
bool moving(const ui::RobotSnapshot& s) {
  return std::abs(s.actual_v_mps) > 1e-3 || std::abs(s.actual_w_dps) > 0.05;
}
}  // namespace

class TestReplayController : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void replayReachesEveryWaypoint();
  void pauseStopsTheRobotAndResumeKeepsTheTarget();
  void emergencyStopActsWithinOneStep();
  void quitDuringAReplayStopsTheRobotAndSavesTheReport();
  void replayByBaseline_data();
  void replayByBaseline();
  void routeThatDoesNotSuitTheMethodIsRefused();

 private:
  bool loadAndWait(ui::ReplayController& replay, ui::RigSettings rig, QString outputFolder = {});
  bool stepUntilMoving(ui::ReplayController& replay);
  route::Route route_;
  QTemporaryDir routeDir_;
  route::Route oneWaypoint_;  ///< the arena's own route (one leg), taught for MVH
  route::Route qvnRoute_;     ///< the same, taught for QVN (milestones)
};

void TestReplayController::initTestCase() {
  auto world = sim::loadWorld(QStringLiteral("builtin:homing-arena"));
  QVERIFY(world && world->route);
  // Two legs in the arena (its own route has one): a stop waypoint, then straight on to the final.
  world->route->waypoints = {{3.0, 4.5}, {2.91, 5.0}};
  QString error;
  const auto route = sim::runMvhTeach(*world, {}, QStringLiteral("arena"), &error);
  QVERIFY2(route, qPrintable(error));
  route_ = *route;
  QVERIFY(route_.waypoints.size() >= 2);

  const auto arena = sim::loadWorld(QStringLiteral("builtin:homing-arena"));
  QVERIFY(arena);
  const auto one = test::loadArenaRoute(routeDir_.filePath(QStringLiteral("arena.retrace")));
  QVERIFY(one);
  oneWaypoint_ = *one;
  const auto qvn = sim::runQvnTeach(*arena, {}, QStringLiteral("arena-qvn"), &error);
  QVERIFY2(qvn, qPrintable(error));
  qvnRoute_ = *qvn;
  QVERIFY(qvnRoute_.teaching.contains("qvn_segments"));
}

bool TestReplayController::loadAndWait(ui::ReplayController& replay, ui::RigSettings rig,
                                       QString outputFolder) {
  QSignalSpy ready(&replay, &ui::ReplayController::ready);
  ui::ReplayOptions options;
  options.outputFolder = outputFolder;
  options.drawEvery = 5;
  replay.load(rig, route_, options);
  return ready.wait(60000);
}

bool TestReplayController::stepUntilMoving(ui::ReplayController& replay) {
  for (int i = 0; i < 100; ++i) {
    if (!test::stepAndWait(replay, 1)) return false;
    if (moving(replay.lastSnapshot())) return true;
  }
  return false;
}

void TestReplayController::replayReachesEveryWaypoint() {
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("arena.replays/run"));
  ui::ReplayController replay;
  ui::RigSettings rig;
  rig.world = QStringLiteral("builtin:homing-arena");
  rig.rate = 0.0;  // as fast as the host can, in simulated time
  QVERIFY(loadAndWait(replay, rig, out));
  QSignalSpy finished(&replay, &ui::ReplayController::finished);
  QSignalSpy telemetry(&replay, &ui::ReplayController::telemetry);
  QSignalSpy pictures(&replay, &ui::ReplayController::matchPicture);
  sim::SimReplaySettings headlessSettings;
  const homing::ReplayReport headless = sim::runSimReplay(
      *sim::loadWorld(QStringLiteral("builtin:homing-arena")), route_, headlessSettings);
  qInfo("headless: %s %s, %d waypoints", headless.success ? "success" : "failed",
        qPrintable(headless.failure), int(headless.waypoints.size()));
  replay.start();
  QVERIFY(finished.wait(240000));
  const auto report = finished.first().at(0).value<homing::ReplayReport>();
  QVERIFY2(report.success, qPrintable(report.failure));
  QCOMPARE(report.waypoints.size(), route_.waypoints.size());
  for (const homing::WaypointResult& w : report.waypoints) QVERIFY(w.reached);
  // The controller replays as the headless replay does (same world, start, seed and timing).
  QVERIFY(headless.success);
  for (size_t i = 0; i < report.waypoints.size(); ++i) {
    const auto& a = report.waypoints[i];
    const auto& b = headless.waypoints[i];
    qInfo("waypoint %d: lateral %.3f / %.3f m, forward %.3f / %.3f m", int(i),
          a.lateral_error_m.value_or(-9), b.lateral_error_m.value_or(-9),
          a.forward_error_m.value_or(-9), b.forward_error_m.value_or(-9));
    QVERIFY(std::abs(a.lateral_error_m.value_or(9) - b.lateral_error_m.value_or(-9)) < 0.02);
    QVERIFY(std::abs(a.forward_error_m.value_or(9) - b.forward_error_m.value_or(-9)) < 0.02);
  }
  QVERIFY(report.maxPositionError_m().value_or(1.0) < 0.5);
  QCOMPARE(replay.state(), ui::RunState::Finished);
  QVERIFY(telemetry.size() > 10);
  QVERIFY(!pictures.isEmpty());
  QVERIFY(!pictures.first().at(0).value<QImage>().isNull());
  // The files of the run, beside the route.
  QString error;
  const auto rows = homing::readTelemetryCsv(QDir(out).filePath("telemetry.csv"), &error);
  QVERIFY2(rows, qPrintable(error));
  QCOMPARE(int(rows->size()), int(telemetry.size()));
  QVERIFY(QFile::exists(QDir(out).filePath("report.json")));
}

void TestReplayController::pauseStopsTheRobotAndResumeKeepsTheTarget() {
  ui::ReplayController replay;
  QVERIFY(loadAndWait(replay, test::manualRig(QStringLiteral("builtin:homing-arena"))));
  replay.start();
  QVERIFY(stepUntilMoving(replay));
  QVERIFY(test::stepAndWait(replay, 5));
  const int target = replay.lastTarget();
  replay.pause();
  QVERIFY(test::stepAndWait(replay, 1));
  QCOMPARE(replay.state(), ui::RunState::Paused);
  // The step after the pause commands zero; the base then brakes at its limits.
  QCOMPARE(replay.lastSnapshot().commanded_v_mps, 0.0);
  QCOMPARE(replay.lastSnapshot().commanded_w_dps, 0.0);
  QVERIFY(test::stepAndWait(replay, 10));
  QVERIFY(!moving(replay.lastSnapshot()));
  const Pose2D pausedAt = replay.lastSnapshot().groundTruth;
  QVERIFY(test::stepAndWait(replay, 20));
  QCOMPARE(replay.lastSnapshot().groundTruth, pausedAt);  // paused means standing still

  QSignalSpy telemetry(&replay, &ui::ReplayController::telemetry);
  replay.resume();
  QVERIFY(test::stepAndWait(replay, 1));
  QCOMPARE(replay.state(), ui::RunState::Running);
  QCOMPARE(telemetry.size(), 1);
  QCOMPARE(telemetry.first().at(0).value<homing::TelemetryRow>().record.waypoint, target);
  QVERIFY(stepUntilMoving(replay));
}

void TestReplayController::emergencyStopActsWithinOneStep() {
  ui::ReplayController replay;
  QVERIFY(loadAndWait(replay, test::manualRig(QStringLiteral("builtin:homing-arena"))));
  replay.start();
  QVERIFY(stepUntilMoving(replay));
  replay.emergencyStop();
  QVERIFY(test::stepAndWait(replay, 1));
  QCOMPARE(replay.state(), ui::RunState::EmergencyStopped);
  QVERIFY(replay.lastSnapshot().emergencyStopped);
  QCOMPARE(replay.lastSnapshot().actual_v_mps, 0.0);
  QCOMPARE(replay.lastSnapshot().actual_w_dps, 0.0);
  const Pose2D stoppedAt = replay.lastSnapshot().groundTruth;
  QVERIFY(test::stepAndWait(replay, 10));
  QCOMPARE(replay.lastSnapshot().groundTruth, stoppedAt);
  replay.resume();  // releases the stop and goes on
  QVERIFY(stepUntilMoving(replay));
  QVERIFY(!replay.lastSnapshot().emergencyStopped);
}

void TestReplayController::quitDuringAReplayStopsTheRobotAndSavesTheReport() {
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("quit"));
  ui::ReplayController replay;
  QVERIFY(loadAndWait(replay, test::manualRig(QStringLiteral("builtin:homing-arena")), out));
  QSignalSpy finished(&replay, &ui::ReplayController::finished);
  replay.start();
  QVERIFY(stepUntilMoving(replay));
  QVERIFY(replay.shutdown(10000));
  QVERIFY(!replay.isLoaded());
  QVERIFY(finished.wait(5000) || !finished.isEmpty());
  const auto report = finished.first().at(0).value<homing::ReplayReport>();
  QVERIFY(!report.success);
  QVERIFY(report.failure.contains(QStringLiteral("quit")));
  QVERIFY(QFile::exists(QDir(out).filePath("report.json")));
  QVERIFY(QFile::exists(QDir(out).filePath("telemetry.csv")));
}

void TestReplayController::replayByBaseline_data() {
  QTest::addColumn<QString>("method");
  QTest::newRow("evh") << QStringLiteral("evh");
  QTest::newRow("qvn") << QStringLiteral("qvn");
}

void TestReplayController::replayByBaseline() {
  QFETCH(QString, method);
  const route::Route& route = method == QLatin1String("qvn") ? qvnRoute_ : oneWaypoint_;
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("arena.replays/") + method);
  ui::ReplayController replay;
  ui::RigSettings rig;
  rig.world = QStringLiteral("builtin:homing-arena");
  rig.rate = 0.0;
  QSignalSpy ready(&replay, &ui::ReplayController::ready);
  QSignalSpy failed(&replay, &ui::ReplayController::failed);
  ui::ReplayOptions options;
  options.method = method;
  options.outputFolder = out;
  options.drawEvery = 5;
  replay.load(rig, route, options);
  QVERIFY2(ready.wait(60000),
           failed.isEmpty() ? "no ready()" : qPrintable(failed.first().at(0).toString()));
  QSignalSpy finished(&replay, &ui::ReplayController::finished);
  QSignalSpy telemetry(&replay, &ui::ReplayController::telemetry);
  QSignalSpy pictures(&replay, &ui::ReplayController::matchPicture);
  replay.start();
  QVERIFY(finished.wait(240000));
  const auto report = finished.first().at(0).value<homing::ReplayReport>();
  QVERIFY2(report.success, qPrintable(report.failure));
  QCOMPARE(report.method, method);
  QCOMPARE(report.waypoints.size(), route.waypoints.size());
  QVERIFY(report.waypoints.back().reached);

  // The same replay headless: the controller's set-up is the headless one.
  sim::SimReplaySettings headlessSettings;
  headlessSettings.method = method;
  // The controller's 0.5 m/s cap leaves each method's own default speed, as headless.
  const homing::ReplayReport headless = sim::runSimReplay(
      *sim::loadWorld(QStringLiteral("builtin:homing-arena")), route, headlessSettings);
  QVERIFY2(headless.success, qPrintable(headless.failure));
  const auto& a = report.waypoints.back();
  const auto& b = headless.waypoints.back();
  qInfo("%s final waypoint: lateral %.3f / %.3f m, forward %.3f / %.3f m, %d steps",
        qPrintable(method), a.lateral_error_m.value_or(-9), b.lateral_error_m.value_or(-9),
        a.forward_error_m.value_or(-9), b.forward_error_m.value_or(-9), int(telemetry.size()));
  QVERIFY(std::abs(a.lateral_error_m.value_or(9) - b.lateral_error_m.value_or(-9)) < 0.02);
  QVERIFY(std::abs(a.forward_error_m.value_or(9) - b.forward_error_m.value_or(-9)) < 0.02);
  QVERIFY(report.maxPositionError_m().value_or(1.0) < 0.5);

  QVERIFY(telemetry.size() > 10);
  const auto last = telemetry.last().at(0).value<homing::TelemetryRow>();
  QCOMPARE(last.record.state, homing::HomingState::Finished);
  QVERIFY(!pictures.isEmpty());
  QString error;
  const auto rows = homing::readTelemetryCsv(QDir(out).filePath("telemetry.csv"), &error);
  QVERIFY2(rows, qPrintable(error));
  QCOMPARE(int(rows->size()), int(telemetry.size()));
  QFile reportFile(QDir(out).filePath("report.json"));
  QVERIFY(reportFile.open(QIODevice::ReadOnly));
  QVERIFY(reportFile.readAll().contains(QByteArray("\"") + method.toUtf8() + "\""));
}

void TestReplayController::routeThatDoesNotSuitTheMethodIsRefused() {
  // The widget's check, before anything starts.
  const QString noMilestones = ui::replayRouteProblem("qvn", oneWaypoint_, "arena.retrace");
  QVERIFY(noMilestones.contains("arena.retrace"));
  QVERIFY(noMilestones.contains("retrace teach --method qvn"));
  QVERIFY(ui::replayRouteProblem("mvh", qvnRoute_, "q.retrace").contains("q.retrace"));
  QVERIFY(ui::replayRouteProblem("evh", qvnRoute_, "q.retrace").contains("QVN"));
  for (const QString& m : {"mvh", "mvh-disp", "evh"})
    QVERIFY(ui::replayRouteProblem(m, oneWaypoint_, "a").isEmpty());
  QVERIFY(ui::replayRouteProblem("qvn", qvnRoute_, "q").isEmpty());
  QVERIFY(!ui::replayRouteProblem("nonsense", oneWaypoint_, "a").isEmpty());

  // The worker refuses it too: failed(), and the robot never moves.
  ui::ReplayController replay;
  QSignalSpy ready(&replay, &ui::ReplayController::ready);
  QSignalSpy failed(&replay, &ui::ReplayController::failed);
  ui::ReplayOptions options;
  options.method = QStringLiteral("qvn");
  replay.load(test::manualRig(QStringLiteral("builtin:homing-arena")), oneWaypoint_, options);
  QVERIFY(failed.wait(60000));
  QVERIFY(ready.isEmpty());
  QVERIFY(failed.first().at(0).toString().contains("retrace teach --method qvn"));
}

QTEST_GUILESS_MAIN(TestReplayController)
#include "tst_replay_controller.moc"
