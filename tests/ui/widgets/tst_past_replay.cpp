// A past replay opened again: report.json and telemetry.csv, as a replay writes them beside the
// route, read back by the viewer, which shows the summary and puts the samples (every arrival
// among them) into the plots, thinning a run longer than the plots hold. Broken files are named
// in the error, and nothing is shown.
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "ui/widgets/PastReplayDialog.h"
#include "ui/widgets/TelemetryPlots.h"

using namespace retrace;

namespace {

/// A replay of `rows` steps at 10 Hz with an arrival every `arrivalEvery` steps, as the
/// replay writes it.
void writeRun(const QString& folder, int rows, int arrivalEvery) {
  homing::TelemetryCsvWriter csv;
  QString error;
  QVERIFY2(csv.open(QDir(folder).filePath("telemetry.csv"), &error), qPrintable(error));
  homing::ReplayReport report;
  report.method = "mvh";
  report.route = "hall.retrace";
  report.success = true;
  for (int i = 0; i < rows; ++i) {
    homing::TelemetryRow row;
    row.record.t_s = 0.1 * i;
    row.record.state = homing::HomingState::Approach;
    row.record.matches = 100 + i % 50;
    row.record.inliers = 80;
    row.record.mean_dv_px = 5.0 + (i % arrivalEvery) * 0.01;
    row.record.arrived = i % arrivalEvery == arrivalEvery - 1;
    if (row.record.arrived) {
      homing::WaypointResult w;
      w.index = int(report.waypoints.size());
      w.kind = "intermediate";
      w.reached = true;
      w.arrival_time_s = row.record.t_s;
      w.lateral_error_m = 0.021;
      w.forward_error_m = -0.013;
      report.waypoints.push_back(w);
    }
    csv.write(row);
  }
  QVERIFY2(csv.close(&error), qPrintable(error));
  report.waypoints.back().kind = "final";
  report.duration_s = 0.1 * rows;
  report.distance_m = 12.5;
  QFile json(QDir(folder).filePath("report.json"));
  QVERIFY(json.open(QIODevice::WriteOnly));
  json.write(QJsonDocument(report.toJson()).toJson());
}

}  // namespace

class TestPastReplay : public QObject {
  Q_OBJECT

 private slots:
  void showsTheSummaryAndEverySample() {
    QTemporaryDir dir;
    writeRun(dir.path(), 1200, 300);
    QString error;
    const auto dialog = ui::PastReplayDialog::open(dir.path(), nullptr, &error);
    QVERIFY2(dialog, qPrintable(error));
    QCOMPARE(dialog->plots()->sampleCount(), size_t(1200));
    const QString summary = dialog->summaryText();
    QVERIFY2(summary.contains("Route finished") && summary.contains("4 of 4 waypoints reached") &&
                 summary.contains("4: 2.1/-1.3 cm"),
             qPrintable(summary));
    QVERIFY(dialog->windowTitle().contains("hall.retrace"));
    QVERIFY(dialog->windowTitle().contains("mvh"));
  }

  void aLongRunIsThinnedToWhatThePlotsHold() {
    QTemporaryDir dir;
    const int rows = 20000;  // over half an hour at 10 Hz: beyond what the plots hold
    writeRun(dir.path(), rows, 997);
    QString error;
    const auto dialog = ui::PastReplayDialog::open(dir.path(), nullptr, &error);
    QVERIFY2(dialog, qPrintable(error));
    const size_t shown = dialog->plots()->sampleCount();
    QVERIFY2(shown <= dialog->plots()->capacity() && shown >= dialog->plots()->capacity() / 4,
             qPrintable(QString::number(shown)));
    QVERIFY(dialog->summaryText().contains(QString("%1 of %1 waypoints").arg(rows / 997)));
  }

  void aBrokenTelemetryFileIsNamed() {
    QTemporaryDir broken;
    writeRun(broken.path(), 10, 5);
    QVERIFY(QFile::remove(broken.filePath("telemetry.csv")));
    QFile csv(broken.filePath("telemetry.csv"));
    QVERIFY(csv.open(QIODevice::WriteOnly));
    csv.write("not,a,telemetry,file\n");
    csv.close();
    QString error;
    QVERIFY(!ui::PastReplayDialog::open(broken.path(), nullptr, &error));
    QVERIFY2(error.contains(broken.filePath("telemetry.csv")), qPrintable(error));
  }

  void aMissingReportIsNamed() {
    QTemporaryDir empty;
    QString error;
    QVERIFY(!ui::PastReplayDialog::open(empty.path(), nullptr, &error));
    QVERIFY2(error.contains(empty.filePath("report.json")), qPrintable(error));
  }
};

QTEST_MAIN(TestPastReplay)
#include "tst_past_replay.moc"
