// report.json and telemetry.csv: errors in the waypoint's frame, and exact round trips.
#include <QFile>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>

#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"

using namespace retrace;
using namespace retrace::homing;

class TestReplayOutput : public QObject {
  Q_OBJECT

 private slots:
  void errorsAreInTheWaypointFrame_data() {
    QTest::addColumn<double>("taughtHeading");
    QTest::addColumn<double>("dx");
    QTest::addColumn<double>("dz");
    QTest::addColumn<double>("lateral");
    QTest::addColumn<double>("forward");
    // Heading 0 looks along +z: right is +x.
    QTest::newRow("heading 0, past it") << 0.0 << 0.0 << 0.05 << 0.0 << 0.05;
    QTest::newRow("heading 0, right of it") << 0.0 << 0.03 << 0.0 << 0.03 << 0.0;
    // Heading 90 looks along +x: right is -z.
    QTest::newRow("heading 90, past it") << 90.0 << 0.04 << 0.0 << 0.0 << 0.04;
    QTest::newRow("heading 90, right of it") << 90.0 << 0.0 << -0.02 << 0.02 << 0.0;
    QTest::newRow("heading 180, short of it") << 180.0 << 0.0 << 0.07 << 0.0 << -0.07;
  }

  void errorsAreInTheWaypointFrame() {
    QFETCH(double, taughtHeading);
    QFETCH(double, dx);
    QFETCH(double, dz);
    QFETCH(double, lateral);
    QFETCH(double, forward);
    const Pose2D taught{3.0, 4.0, taughtHeading};
    WaypointResult r;
    measureWaypointError(r, Pose2D{3.0 + dx, 4.0 + dz, taughtHeading + 2.0}, taught);
    QVERIFY(std::abs(*r.lateral_error_m - lateral) < 1e-12);
    QVERIFY(std::abs(*r.forward_error_m - forward) < 1e-12);
    QVERIFY(std::abs(*r.heading_error_deg - 2.0) < 1e-12);
  }

  void reportRoundTripsAndHasTheDocumentedKeys() {
    ReplayReport report;
    report.world = "builtin:hall-rectangle";
    report.route = "hall.retrace";
    report.success = false;
    report.failure = "lost at waypoint 1";
    report.duration_s = 12.5;
    report.distance_m = 3.25;
    report.collisions = 1;
    WaypointResult w0{0, "intermediate", true, 4.0, 0.01, -0.02, 1.5};
    WaypointResult w1{1, "final", false, 0.0, std::nullopt, std::nullopt, std::nullopt};
    report.waypoints = {w0, w1};
    const QJsonObject json = report.toJson();
    for (const char* key : {"method", "world", "route", "success", "failure", "duration_s",
                            "distance_m", "collisions", "waypoints"}) {
      QVERIFY2(json.contains(QLatin1String(key)), key);
    }
    const QJsonObject first = json["waypoints"].toArray()[0].toObject();
    for (const char* key : {"index", "kind", "lateral_error_m", "forward_error_m",
                            "heading_error_deg", "arrival_time_s"}) {
      QVERIFY2(first.contains(QLatin1String(key)), key);
    }
    QString error;
    const auto back = ReplayReport::fromJson(json, &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->toJson(), json);
    QCOMPARE(*report.maxPositionError_m(), 0.02);
  }

  void telemetryCsvRoundTripsWithUnitsInTheHeader() {
    QTemporaryDir dir;
    const QString path = dir.filePath("telemetry.csv");
    TelemetryCsvWriter writer;
    QString error;
    QVERIFY2(writer.open(path, &error), qPrintable(error));
    std::vector<TelemetryRow> rows;
    for (int i = 0; i < 25; ++i) {
      TelemetryRow row;
      row.record = {0.1 * i, i < 20 ? HomingState::Approach : HomingState::Align,
                    i / 10,  100 + i,
                    80 + i,  1.0 / 3.0,
                    4.25,    -2.5,
                    0.3,     -1.0,
                    12.0,    i == 19};
      if (i % 2) row.groundTruth = Pose2D{1.0 + i, 2.0, 90.0};
      row.odometry = Pose2D{1.1 + i, 2.1, 89.0};
      rows.push_back(row);
      writer.write(row);
    }
    QVERIFY(writer.close(&error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray header = file.readLine();
    QVERIFY(header.startsWith("t_s,state,waypoint,matches,inliers,mean_du_px,mean_dv_px,phi_deg"));
    QVERIFY(header.contains("v_mps,w_dps,processing_ms") && header.contains("gt_x_m"));
    const auto back = readTelemetryCsv(path, &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->size(), rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      QCOMPARE((*back)[i].record.t_s, rows[i].record.t_s);
      QCOMPARE((*back)[i].record.state, rows[i].record.state);
      QCOMPARE((*back)[i].record.arrived, rows[i].record.arrived);
      QCOMPARE((*back)[i].record.mean_du_px, rows[i].record.mean_du_px);
      QCOMPARE((*back)[i].groundTruth, rows[i].groundTruth);
      QCOMPARE((*back)[i].odometry, rows[i].odometry);
    }
  }

  void brokenTelemetryNamesTheLine() {
    QTemporaryDir dir;
    const QString path = dir.filePath("t.csv");
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write((telemetryCsvHeader() + "\n1,approach,0\n").toUtf8());
    file.close();
    QString error;
    QVERIFY(!readTelemetryCsv(path, &error));
    QVERIFY2(error.contains("line 2") && error.contains("columns"), qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(TestReplayOutput)
#include "tst_replay_output.moc"
