// Record a simulated replay with `retrace replay --record`, run `retrace replay-offline` on the
// dataset, and find the arrivals at the same frames as in the live run; a recording that fails
// (a full disk) stops the recording, never the replay.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "core/dataset/Dataset.h"
#include "core/dataset/DatasetRecorder.h"
#include "core/route/RouteStorage.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/ArenaRoute.h"
#include "tests/support/RetraceProcess.h"

using namespace retrace;

namespace {
struct Arrival {
  int waypoint;
  std::uint64_t seq;
  double t_s;
};

QString poseText(const Pose2D& p) {
  return QStringLiteral("%1,%2,%3").arg(p.x_m, 0, 'f', 3).arg(p.z_m, 0, 'f', 3).arg(p.heading_deg);
}

int lineCount(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return -1;
  return int(f.readAll().count('\n'));
}
}  // namespace

class TestRecordedReplay : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  sim::World world_;
  route::Route route_;
  QString routePath_;
  Pose2D start_;

 private slots:
  void initTestCase() {
    sim::WorldError worldError;
    const auto world = sim::loadWorld("builtin:homing-arena", &worldError);
    QVERIFY2(world, qPrintable(worldError.message()));
    world_ = *world;
    routePath_ = dir_.filePath("arena.retrace");
    const auto route = test::loadArenaRoute(routePath_);
    QVERIFY(route);
    route_ = *route;
    // 1.2 m behind the final waypoint, 0.3 m to its left, turned 8 degrees.
    const Pose2D goal = *route_.waypoints.back().groundTruth;
    const double h = goal.heading_deg * std::numbers::pi / 180.0;
    start_ = {goal.x_m - 0.3 * std::cos(h) - 1.2 * std::sin(h),
              goal.z_m + 0.3 * std::sin(h) - 1.2 * std::cos(h), goal.heading_deg + 8.0};
  }

  void offlineArrivalsMatchTheLiveRun() {
    // The live run, recorded.
    const QString live = dir_.filePath("live");
    const QString datasetPath = dir_.filePath("run");
    const auto r = test::runRetrace({"replay", "--route", routePath_, "--start", poseText(start_),
                                     "--out", live, "--record", datasetPath},
                                    600000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("(0 dropped)"), r.out.constData());
    QString error;
    const auto recorded = dataset::readDataset(datasetPath, &error);
    QVERIFY2(recorded, qPrintable(error));
    QCOMPARE(recorded->info.source, QStringLiteral("sim-replay"));
    QCOMPARE(recorded->info.camera_uri, QStringLiteral("sim:"));
    QCOMPARE(recorded->info.camera, route_.camera);
    QVERIFY(!recorded->frames.empty());
    QCOMPARE(recorded->odometry.size(), recorded->frames.size());
    QCOMPARE(recorded->groundTruth.size(), recorded->frames.size());
    QCOMPARE(recorded->commands.size(), recorded->frames.size());
    QCOMPARE(recorded->telemetry.size(), recorded->frames.size());

    // The live arrivals, from the live telemetry, at the recorded frames.
    const auto liveTelemetry =
        homing::readTelemetryCsv(QDir(live).filePath("telemetry.csv"), &error);
    QVERIFY2(liveTelemetry, qPrintable(error));
    QCOMPARE(liveTelemetry->size(), recorded->frames.size());
    std::vector<Arrival> arrivals;
    for (size_t i = 0; i < liveTelemetry->size(); ++i) {
      const homing::TelemetryRecord& rec = (*liveTelemetry)[i].record;
      QCOMPARE(recorded->frames[i].t_s, rec.t_s);
      // What was commanded is what the live run decided.
      QCOMPARE(recorded->commands[i].v_mps, rec.v_mps);
      QCOMPARE(recorded->commands[i].w_dps, rec.w_dps);
      if (rec.arrived) arrivals.push_back({rec.waypoint, recorded->frames[i].seq, rec.t_s});
    }
    QCOMPARE(arrivals.size(), route_.waypoints.size());

    // Offline, over the recorded images only.
    const QString out = dir_.filePath("offline");
    const auto o = test::runRetrace(
        {"replay-offline", "--dataset", datasetPath, "--route", routePath_, "--out", out}, 600000);
    QVERIFY2(o.exitCode == 0, o.err.constData());
    QVERIFY(o.out.contains("arrived at waypoint 1"));
    QFile file(QDir(out).filePath("arrivals.csv"));
    QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
    QCOMPARE(file.readLine().trimmed(), QByteArray("waypoint,frame_seq,t_s"));
    for (const Arrival& a : arrivals) {
      const QList<QByteArray> cells = file.readLine().trimmed().split(',');
      QCOMPARE(cells.size(), 3);
      QCOMPARE(cells[0].toInt(), a.waypoint);
      QCOMPARE(cells[1].toULongLong(), a.seq);
      QCOMPARE(cells[2].toDouble(), a.t_s);
    }
    QVERIFY(file.readLine().trimmed().isEmpty());
    const auto telemetry = homing::readTelemetryCsv(QDir(out).filePath("telemetry.csv"), &error);
    QVERIFY2(telemetry, qPrintable(error));
    QCOMPARE(telemetry->size(), recorded->telemetry.size());
    QVERIFY(telemetry->back().groundTruth.has_value());
    // The trajectories in TUM format: a header, then one line per sample.
    QCOMPARE(lineCount(QDir(out).filePath("odometry.tum")), int(recorded->odometry.size()) + 1);
    QCOMPARE(lineCount(QDir(out).filePath("ground_truth.tum")),
             int(recorded->groundTruth.size()) + 1);

    // Recording again into the same folder is refused, before anything runs.
    const auto again =
        test::runRetrace({"replay", "--route", routePath_, "--out", live, "--record", datasetPath});
    QCOMPARE(again.exitCode, 2);
    QVERIFY2(again.err.contains("already holds a dataset"), again.err.constData());

    // A route taught at another resolution is refused, unless rescaling is allowed.
    route::Route other = route_;
    other.camera = other.camera.scaledTo(other.camera.width * 2, other.camera.height * 2);
    for (auto& w : other.waypoints) cv::resize(w.image, w.image, {}, 2.0, 2.0);
    for (auto& w : other.waypoints) w.imageOrigin.reset();
    const QString otherPath = dir_.filePath("other.retrace");
    QVERIFY(route::RouteStorage::save(other, otherPath).ok());
    const auto refused = test::runRetrace(
        {"replay-offline", "--dataset", datasetPath, "--route", otherPath, "--out", out});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains("allow rescaling"), refused.err.constData());
    // Explicitly rescaled, the same dataset runs (the frames are scaled to the route's size).
    const QString rescaledOut = dir_.filePath("rescaled");
    const auto rescaled = test::runRetrace({"replay-offline", "--dataset", datasetPath, "--route",
                                            otherPath, "--out", rescaledOut, "--allow-rescale"},
                                           600000);
    QVERIFY2(rescaled.exitCode == 0 || rescaled.exitCode == 1, rescaled.err.constData());
    const auto rescaledTelemetry =
        homing::readTelemetryCsv(QDir(rescaledOut).filePath("telemetry.csv"), &error);
    QVERIFY2(rescaledTelemetry, qPrintable(error));
    QVERIFY(!rescaledTelemetry->empty());
  }

  void aFullDiskStopsTheRecordingNotTheReplay() {
    dataset::DatasetRecorderSettings limits;
    limits.max_bytes = 400000;  // a few frames' worth, then "the disk is full"
    limits.wait_when_full = true;
    dataset::DatasetRecorder recorder(limits);
    dataset::DatasetInfo info;
    info.source = "sim-replay";
    info.camera_uri = "sim:";
    info.camera = route_.camera;
    QString error;
    QVERIFY2(recorder.open(dir_.filePath("full"), info, &error), qPrintable(error));
    sim::SimReplaySettings settings;
    settings.start = start_;
    settings.recorder = &recorder;
    int steps = 0;
    const homing::ReplayReport report = sim::runSimReplay(
        world_, route_, settings, [&steps](const homing::TelemetryRow&) { ++steps; });
    QVERIFY2(report.success, qPrintable(report.failure));
    QVERIFY(!recorder.finish(&error));
    QVERIFY2(error.contains("limit"), qPrintable(error));
    QVERIFY(recorder.framesWritten() > 0);
    QVERIFY(recorder.framesWritten() < std::uint64_t(steps));
    // What was written before the disk filled reads back.
    const auto partial = dataset::readDataset(dir_.filePath("full"), &error);
    QVERIFY2(partial, qPrintable(error));
    QCOMPARE(partial->frames.size(), size_t(recorder.framesWritten()));
  }
};

QTEST_GUILESS_MAIN(TestRecordedReplay)
#include "tst_recorded_replay.moc"
