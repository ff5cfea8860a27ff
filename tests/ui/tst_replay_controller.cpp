// Replays through ReplayController in the simulator (homing-arena, taught headlessly first):
// every waypoint is reached, the files are written beside the route, and pause, resume and the
// emergency stop act on the robot within one control step.
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "ControllerTestSupport.h"
#include "core/homing/TelemetryCsv.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimTeachRun.h"
#include "hardware/sim/WorldLoader.h"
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

 private:
  bool loadAndWait(ui::ReplayController& replay, ui::RigSettings rig, QString outputFolder = {});
  bool stepUntilMoving(ui::ReplayController& replay);
  route::Route route_;
};

void TestReplayController::initTestCase() {
  auto world = sim::loadWorld(QStringLiteral("builtin:homing-arena"));
  QVERIFY(world && world->route);
  // Two legs in the arena (its own route has one): a stop waypoint, then straight on to the final.
  world->route->waypoints = {{3.0, 4.5}, {2.91, 5.0}};
  QString error;
  const auto route = sim::runSimTeach(*world, {}, QStringLiteral("arena"), &error);
  QVERIFY2(route, qPrintable(error));
  route_ = *route;
  QVERIFY(route_.waypoints.size() >= 2);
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

QTEST_GUILESS_MAIN(TestReplayController)
#include "tst_replay_controller.moc"
