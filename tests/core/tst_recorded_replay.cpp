// Record a simulated replay as a dataset, run `retrace replay-offline` on it, and find the
// arrivals at the same frames as in the live run.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/dataset/Dataset.h"
#include "core/dataset/DatasetRecorder.h"
#include "core/homing/HomingEngine.h"
#include "core/route/RouteStorage.h"
#include "hardware/sim/SimCamera.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimTeachRun.h"
#include "hardware/sim/Simulation.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/TestSupport.h"

using namespace retrace;

namespace {
struct Arrival {
  int waypoint;
  std::uint64_t seq;
  double t_s;
};

/// The loop of sim::runSimReplay, with a DatasetRecorder fed at every step the way the lead's
/// `retrace replay --record DIR` is meant to feed it.
std::vector<Arrival> recordReplay(const sim::World& world, const route::Route& route,
                                  const sim::SimReplaySettings& settings,
                                  dataset::DatasetRecorder& recorder) {
  std::vector<Arrival> arrivals;
  sim::SimRobotSettings robotSettings;
  robotSettings.odometry_seed = settings.seed;
  sim::Simulation sim(world, robotSettings);
  sim::SimRobot& robot = sim.robot();
  const Pose2D start = sim::defaultReplayStart(world, route);
  robot.setPose(start);
  robot.resetOdometry(start);
  sim.setCamera(std::make_unique<sim::SimCamera>(sim.world(), sim.clock(),
                                                 [&robot] { return robot.groundTruth(); }));
  hw::Camera& camera = *sim.camera();
  QString error;
  if (!camera.open(&error)) return arrivals;
  homing::HomingEngine engine(route, settings.engine);
  const double period = settings.timing.control_period_s;
  const double latency = std::min(settings.timing.processing_latency_s, period);
  const double timeout_s =
      120.0 + 60.0 * double(route.waypoints.size()) + 20.0 * route.taughtLength_m();
  while (sim.time_s() < timeout_s) {
    const double t = sim.time_s();
    const auto frame = camera.grab();
    if (!frame) break;
    const homing::HomingStep step = engine.step(frame->image, t);
    homing::TelemetryRow row;
    row.record = step.record;
    row.groundTruth = robot.groundTruth();
    row.odometry = robot.odometry().pose;
    // The recording: image, odometry, ground truth, telemetry and the command.
    recorder.addFrame(frame->image, t, frame->seq);
    recorder.addOdometry(t, *row.odometry);
    recorder.addGroundTruth(t, *row.groundTruth);
    recorder.addTelemetry(row);
    recorder.addCommand(t, step.decision.command.v_mps, step.decision.command.w_dps);
    if (step.decision.arrived) arrivals.push_back({step.decision.arrivedWaypoint, frame->seq, t});
    if (step.decision.state == homing::HomingState::Finished ||
        step.decision.state == homing::HomingState::Lost) {
      break;
    }
    sim.runUntil(t + latency);
    robot.command(step.decision.command.v_mps, step.decision.command.w_dps);
    sim.runUntil(t + period);
    if (robot.status().fault == hw::RobotFault::Collision) break;
  }
  robot.emergencyStop();
  return arrivals;
}
}  // namespace

class TestRecordedReplay : public QObject {
  Q_OBJECT

 private slots:
  void offlineArrivalsMatchTheLiveRun() {
    sim::WorldError worldError;
    const auto world = sim::loadWorld("builtin:hall-rectangle", &worldError);
    QVERIFY2(world, qPrintable(worldError.message()));
    QString error;
    auto route = sim::runSimTeach(*world, {}, "hall", &error);
    QVERIFY2(route, qPrintable(error));
    // The first three waypoints are enough to compare arrivals, and keep the test short.
    QVERIFY(route->waypoints.size() >= 4);
    route->waypoints.resize(3);
    route->waypoints.back().kind = route::WaypointKind::Final;
    QTemporaryDir dir;
    const QString routePath = dir.filePath("hall.retrace");
    const auto saved = route::RouteStorage::save(*route, routePath);
    QVERIFY2(saved.ok(), saved.ok() ? "" : qPrintable(saved.error->toString()));
    const auto loaded = route::RouteStorage::load(routePath);
    QVERIFY(loaded.ok());

    // The live run, recorded.
    sim::SimReplaySettings settings;
    dataset::DatasetRecorder recorder;
    dataset::DatasetInfo info;
    info.source = "sim-replay";
    info.camera_uri = "sim:";
    info.camera = loaded.route->camera;
    info.world = "builtin:hall-rectangle";
    info.route = routePath;
    const QString datasetPath = dir.filePath("run");
    QVERIFY2(recorder.open(datasetPath, info, &error), qPrintable(error));
    const std::vector<Arrival> live = recordReplay(*world, *loaded.route, settings, recorder);
    QVERIFY2(recorder.finish(&error), qPrintable(error));
    QCOMPARE(recorder.framesDropped(), std::uint64_t(0));
    QCOMPARE(live.size(), loaded.route->waypoints.size());

    // The same loop as the production replay: it arrives at the same times.
    std::vector<double> productionArrivals;
    sim::runSimReplay(*world, *loaded.route, settings, [&](const homing::TelemetryRow& row) {
      if (row.record.arrived) productionArrivals.push_back(row.record.t_s);
    });
    QCOMPARE(productionArrivals.size(), live.size());
    for (size_t i = 0; i < live.size(); ++i) QCOMPARE(productionArrivals[i], live[i].t_s);

    // Offline, over the recorded images only.
    const QString out = dir.filePath("offline");
    const auto r = test::runRetrace(
        {"replay-offline", "--dataset", datasetPath, "--route", routePath, "--out", out}, 600000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.contains("arrived at waypoint 0"));
    QFile arrivals(QDir(out).filePath("arrivals.csv"));
    QVERIFY(arrivals.open(QIODevice::ReadOnly | QIODevice::Text));
    QCOMPARE(arrivals.readLine().trimmed(), QByteArray("waypoint,frame_seq,t_s"));
    for (const Arrival& a : live) {
      const QList<QByteArray> cells = arrivals.readLine().trimmed().split(',');
      QCOMPARE(cells.size(), 3);
      QCOMPARE(cells[0].toInt(), a.waypoint);
      QCOMPARE(cells[1].toULongLong(), a.seq);
      QCOMPARE(cells[2].toDouble(), a.t_s);
    }
    QVERIFY(arrivals.readLine().trimmed().isEmpty());
    const auto telemetry = homing::readTelemetryCsv(QDir(out).filePath("telemetry.csv"), &error);
    QVERIFY2(telemetry, qPrintable(error));
    const auto recorded = dataset::readDataset(datasetPath, &error);
    QVERIFY2(recorded, qPrintable(error));
    QCOMPARE(telemetry->size(), recorded->telemetry.size());
    QVERIFY(telemetry->back().groundTruth.has_value());

    // A route taught at another resolution is refused.
    route::Route other = *loaded.route;
    other.camera = other.camera.scaledTo(other.camera.width * 2, other.camera.height * 2);
    for (auto& w : other.waypoints) cv::resize(w.image, w.image, {}, 2.0, 2.0);
    for (auto& w : other.waypoints) w.imageOrigin.reset();
    const QString otherPath = dir.filePath("other.retrace");
    QVERIFY(route::RouteStorage::save(other, otherPath).ok());
    const auto refused = test::runRetrace(
        {"replay-offline", "--dataset", datasetPath, "--route", otherPath, "--out", out});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("allow rescaling"), refused.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestRecordedReplay)
#include "tst_recorded_replay.moc"
