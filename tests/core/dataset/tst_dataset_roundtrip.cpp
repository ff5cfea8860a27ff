// A recorded dataset reads back exactly as written; a full disk stops the recording, not the
// caller; trajectories export in the TUM format.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <opencv2/core.hpp>

#include "core/dataset/Dataset.h"
#include "core/dataset/DatasetRecorder.h"

using namespace retrace;

namespace {
dataset::DatasetInfo info() {
  dataset::DatasetInfo i;
  i.source = "test";
  i.camera_uri = "images:/somewhere";
  i.camera = CameraModel::fromFov(64, 48, 62.2, 48.0);
  i.camera.p1 = 0.001;  // the whole lens model and the mount survive
  i.camera.k3 = -0.02;
  i.camera.mount = {9.5, -2.25, CameraMount::Source::Estimated, 0.3};
  i.world = "builtin:hall-rectangle";
  i.route = "hall.retrace";
  i.notes = "round trip";
  return i;
}

cv::Mat image(int i, bool colour) {
  cv::Mat m(48, 64, colour ? CV_8UC3 : CV_8UC1);
  cv::randu(m, cv::Scalar::all(0), cv::Scalar::all(256));
  m.at<uchar>(0, 0) = uchar(i);
  return m;
}

homing::TelemetryRow telemetryRow(int i) {
  homing::TelemetryRow r;
  r.record.t_s = 0.1 * i;
  r.record.state = i < 5 ? homing::HomingState::Search : homing::HomingState::Approach;
  r.record.waypoint = i / 4;
  r.record.matches = 100 + i;
  r.record.inliers = 50 + i;
  r.record.mean_du_px = 1.0 / (i + 3);
  r.record.mean_dv_px = 2.0 / (i + 7);
  r.record.phi_deg = -12.345678901234 * i;
  r.record.v_mps = 0.1 * i;
  r.record.w_dps = -3.3 * i;
  r.record.processing_ms = 7.25;
  r.record.arrived = i == 6;
  r.groundTruth = Pose2D{0.1 * i, 0.2 * i, 3.0 * i};
  if (i % 2) r.odometry = Pose2D{0.11 * i, 0.19 * i, 2.9 * i};
  return r;
}
}  // namespace

class TestDatasetRoundtrip : public QObject {
  Q_OBJECT

 private slots:
  void roundTrip() {
    QTemporaryDir dir;
    const QString path = dir.filePath("run");
    dataset::DatasetRecorder recorder;
    QString error;
    QVERIFY2(recorder.open(path, info(), &error), qPrintable(error));
    std::vector<cv::Mat> images;
    for (int i = 0; i < 10; ++i) {
      const double t = 0.1 * i + 1.0 / 3.0;
      images.push_back(image(i, i % 2 == 0));
      recorder.addFrame(images.back(), t, std::uint64_t(2 * i));
      recorder.addOdometry(t, {0.01 * i, 0.02 * i, std::sqrt(2.0) * i});
      recorder.addCommand(t, 0.05 * i, -1.5 * i);
      recorder.addGroundTruth(t, {0.011 * i, 0.021 * i, M_PI * i});
      recorder.addTelemetry(telemetryRow(i));
    }
    QVERIFY2(recorder.finish(&error), qPrintable(error));
    QCOMPARE(recorder.framesWritten(), std::uint64_t(10));
    QCOMPARE(recorder.framesDropped(), std::uint64_t(0));

    const auto d = dataset::readDataset(path, &error);
    QVERIFY2(d, qPrintable(error));
    QCOMPARE(d->info, info());
    QCOMPARE(d->frames.size(), size_t(10));
    QCOMPARE(d->odometry.size(), size_t(10));
    QCOMPARE(d->commands.size(), size_t(10));
    QCOMPARE(d->groundTruth.size(), size_t(10));
    QCOMPARE(d->telemetry.size(), size_t(10));
    for (int i = 0; i < 10; ++i) {
      const double t = 0.1 * i + 1.0 / 3.0;
      QCOMPARE(d->frames[i].seq, std::uint64_t(2 * i));
      QCOMPARE(d->frames[i].t_s, t);  // exactly: shortest round-trip numbers
      const cv::Mat back = d->loadImage(size_t(i), &error);
      QCOMPARE(back.type(), images[i].type());
      QCOMPARE(cv::norm(back, images[i], cv::NORM_INF), 0.0);
      QCOMPARE(d->odometry[i], (dataset::PoseSample{t, {0.01 * i, 0.02 * i, std::sqrt(2.0) * i}}));
      QCOMPARE(d->commands[i], (dataset::CommandSample{t, 0.05 * i, -1.5 * i}));
      QCOMPARE(d->groundTruth[i], (dataset::PoseSample{t, {0.011 * i, 0.021 * i, M_PI * i}}));
      const homing::TelemetryRow expected = telemetryRow(i);
      const homing::TelemetryRow& got = d->telemetry[i];
      QCOMPARE(got.record.t_s, expected.record.t_s);
      QCOMPARE(got.record.state, expected.record.state);
      QCOMPARE(got.record.waypoint, expected.record.waypoint);
      QCOMPARE(got.record.matches, expected.record.matches);
      QCOMPARE(got.record.inliers, expected.record.inliers);
      QCOMPARE(got.record.mean_du_px, expected.record.mean_du_px);
      QCOMPARE(got.record.mean_dv_px, expected.record.mean_dv_px);
      QCOMPARE(got.record.phi_deg, expected.record.phi_deg);
      QCOMPARE(got.record.v_mps, expected.record.v_mps);
      QCOMPARE(got.record.w_dps, expected.record.w_dps);
      QCOMPARE(got.record.arrived, expected.record.arrived);
      QCOMPARE(got.groundTruth, expected.groundTruth);
      QCOMPARE(got.odometry, expected.odometry);
    }
    // A second recording into the same folder is refused.
    dataset::DatasetRecorder again;
    QVERIFY(!again.open(path, info(), &error));
    QVERIFY(error.contains("already holds a dataset"));
  }

  void sizeLimitStopsTheRecordingNotTheCaller() {
    QTemporaryDir dir;
    dataset::DatasetRecorderSettings settings;
    settings.max_bytes = 30000;  // about three random 64×48 colour frames
    dataset::DatasetRecorder recorder(settings);
    QString error;
    QVERIFY(recorder.open(dir.filePath("run"), info(), &error));
    for (int i = 0; i < 40; ++i) {
      recorder.addFrame(image(i, true), 0.1 * i, std::uint64_t(i));  // never blocks, never throws
      recorder.addOdometry(0.1 * i, {});
    }
    QVERIFY(!recorder.finish(&error));
    QVERIFY2(error.contains("limit of 30000 bytes"), qPrintable(error));
    QVERIFY(!recorder.recording());
    QVERIFY(recorder.framesWritten() >= 1 && recorder.framesWritten() < 10);
    // What was written before the failure still reads back.
    const auto d = dataset::readDataset(dir.filePath("run"), &error);
    QVERIFY2(d, qPrintable(error));
    QCOMPARE(d->frames.size(), size_t(recorder.framesWritten()));
    QFile json(dir.filePath("run/dataset.json"));
    QVERIFY(json.open(QIODevice::ReadOnly));
    const QByteArray text = json.readAll();
    QVERIFY(text.contains("\"complete\": false"));
    QVERIFY(text.contains("limit of 30000 bytes"));
  }

  void fullDiskStopsTheRecording() {
    // /dev/full fails every write with ENOSPC, as a full disk does.
    if (!QFile::exists("/dev/full")) QFAIL("/dev/full is needed to simulate a full disk");
    QTemporaryDir dir;
    const QString path = dir.filePath("run");
    QVERIFY(QDir().mkpath(path));
    QVERIFY(QFile::link("/dev/full", QDir(path).filePath("odometry.csv")));
    dataset::DatasetRecorder recorder;
    QString error;
    if (!recorder.open(path, info(), &error)) {
      QVERIFY2(error.contains("odometry.csv"), qPrintable(error));  // the header already failed
      return;
    }
    for (int i = 0; i < 200; ++i) recorder.addOdometry(0.1 * i, {0.1 * i, 0.0, 0.0});
    QVERIFY(!recorder.finish(&error));
    QVERIFY2(error.contains("odometry.csv"), qPrintable(error));
    QVERIFY(!recorder.recording());
  }

  void badDatasetsAreNamed_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("json") << "dataset.json" << QByteArray("{") << "dataset.json: not JSON";
    QTest::newRow("format") << "dataset.json" << QByteArray("{\"format\":\"x\"}") << "'format'";
    QTest::newRow("header") << "frames.csv" << QByteArray("a,b\n") << "frames.csv:1: the header";
    QTest::newRow("number") << "odometry.csv" << QByteArray("t_s,x_m,z_m,heading_deg\n0,1,x,2\n")
                            << "odometry.csv:2: value 3 'x'";
    QTest::newRow("path") << "frames.csv" << QByteArray("seq,t_s,file\n0,0,../x.png\n")
                          << "frames.csv:2: '../x.png'";
  }
  void badDatasetsAreNamed() {
    QFETCH(QString, file);
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    QTemporaryDir dir;
    dataset::DatasetRecorder recorder;
    QString error;
    QVERIFY(recorder.open(dir.filePath("run"), info(), &error));
    QVERIFY(recorder.finish(&error));
    QFile f(dir.filePath("run/" + file));
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(content);
    f.close();
    QVERIFY(!dataset::readDataset(dir.filePath("run"), &error));
    QVERIFY2(error.contains(message), qPrintable(error));
  }

  void tumExport() {
    QTemporaryDir dir;
    const QString path = dir.filePath("gt.tum");
    QString error;
    QVERIFY(dataset::writeTumTrajectory(path, {{0.5, {1.0, 2.0, 0.0}}, {1.5, {3.0, 4.0, 90.0}}},
                                        &error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly | QIODevice::Text));
    QCOMPARE(f.readLine().trimmed(), QByteArray("# timestamp tx ty tz qx qy qz qw"));
    QList<QByteArray> first = f.readLine().simplified().split(' ');
    QList<QByteArray> second = f.readLine().simplified().split(' ');
    QCOMPARE(first.size(), 8);
    QCOMPARE(first[0].toDouble(), 0.5);
    QCOMPARE(first[1].toDouble(), 1.0);
    QCOMPARE(first[3].toDouble(), 2.0);
    QCOMPARE(first[7].toDouble(), 1.0);  // identity rotation
    // Heading 90° (looking along +x) is a quarter turn about +y: (0, sin 45°, 0, cos 45°).
    QVERIFY(std::abs(second[5].toDouble() - std::sqrt(0.5)) < 1e-8);
    QVERIFY(std::abs(second[7].toDouble() - std::sqrt(0.5)) < 1e-8);
    QCOMPARE(second[4].toDouble(), 0.0);
  }
};

QTEST_GUILESS_MAIN(TestDatasetRoundtrip)
#include "tst_dataset_roundtrip.moc"
