// The paper's experiments as a user runs them: a reduced Table II (MVH homes in every trial,
// within the paper's mean errors; the files exist and parse; --jobs does not change the JSON),
// and one speed of Table III per method with a complete report and telemetry.
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "core/homing/ReplayReport.h"
#include "core/homing/TelemetryCsv.h"
#include "tests/support/ArenaRoute.h"
#include "tests/support/RetraceProcess.h"
#include "tests/support/SyntheticRoutes.h"

using retrace::test::runRetrace;

namespace {
QJsonObject row(const QJsonArray& rows, const QString& method) {
  for (const QJsonValue& r : rows) {
    if (r.toObject().value("method").toString() == method) return r.toObject();
  }
  return {};
}
bool isPng(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) && f.read(8) == QByteArray("\x89PNG\r\n\x1a\n", 8);
}
constexpr int kMinutes = 60 * 1000;
}  // namespace

class TestExperiments : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

 private slots:
  void fig6IsIdenticalWhateverTheJobs() {
    // A tiny config: three landmark sets, each a trial of its own seed.
    const QString one = dir_.filePath("f6-jobs1"), two = dir_.filePath("f6-jobs2");
    const auto a = runRetrace(
        {"experiment", "fig6", "--trials", "3", "--seed", "7", "--jobs", "1", "--out", one});
    QVERIFY2(a.exitCode == 0, a.err.constData());
    const auto b = runRetrace(
        {"experiment", "fig6", "--trials", "3", "--seed", "7", "--jobs", "2", "--out", two});
    QVERIFY2(b.exitCode == 0, b.err.constData());
    QFile fa(QDir(one).filePath("fig6.json")), fb(QDir(two).filePath("fig6.json"));
    QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
    const QByteArray ja = fa.readAll();
    QVERIFY(ja.size() > 1000);
    QCOMPARE(ja, fb.readAll());
    const auto c = runRetrace({"experiment", "fig6", "--trials", "3", "--seed", "8", "--jobs", "2",
                               "--out", dir_.filePath("f6-seed8")});
    QVERIFY2(c.exitCode == 0, c.err.constData());
    QFile fc(QDir(dir_.filePath("f6-seed8")).filePath("fig6.json"));
    QVERIFY(fc.open(QIODevice::ReadOnly));
    QVERIFY2(fc.readAll() != ja, "another seed gave the same landmarks");
  }

  void reducedTable2() {
    const QString two = dir_.filePath("t2");
    const auto b = runRetrace(
        {"experiment", "table2", "--trials", "2", "--seed", "7", "--jobs", "2", "--out", two},
        25 * kMinutes);
    QVERIFY2(b.exitCode == 0, b.err.constData());
    const QJsonObject json = retrace::test::readJsonObject(QDir(two).filePath("table2.json"));
    const QJsonArray rows = json.value("rows").toArray();
    QCOMPARE(rows.size(), 3);
    QVERIFY(json.value("paper").isObject());
    const QJsonObject mvh = row(rows, "mvh");
    QCOMPARE(mvh.value("trials").toInt(), 2);
    QCOMPARE(mvh.value("success_rate").toDouble(), 1.0);
    QVERIFY2(mvh.value("mean_lateral_error_m").toDouble() < 0.0576,
             "MVH's mean lateral error is beyond the paper's 5.76 cm");
    QVERIFY2(mvh.value("mean_forward_error_m").toDouble() < 0.0736,
             "MVH's mean forward error is beyond the paper's 7.36 cm");
    for (const QString& method : {QString("evh"), QString("mvh-disp")}) {
      const QJsonObject r = row(rows, method);
      QCOMPARE(r.value("trials").toInt(), 2);
      QVERIFY(r.contains("success_rate"));
    }
    QFile md(QDir(two).filePath("table2.md"));
    QVERIFY(md.open(QIODevice::ReadOnly));
    const QByteArray text = md.readAll();
    QVERIFY(text.contains("| mvh |"));
    QVERIFY2(text.contains("5.76"), "the paper's figures are not beside ours");
    QVERIFY(isPng(QDir(two).filePath("table2-errors.png")));
  }

  void table3OneSpeedPerMethodHasCompleteOutput_data() {
    QTest::addColumn<QString>("method");
    QTest::addColumn<bool>("mustArrive");
    // Both must arrive at 10 cm/s (Table III: 0 failures in 3 trials for each).
    QTest::newRow("mvh") << "mvh" << true;
    QTest::newRow("qvn") << "qvn" << true;
  }

  void table3OneSpeedPerMethodHasCompleteOutput() {
    QFETCH(QString, method);
    QFETCH(bool, mustArrive);
    // office-u taught for the method once for the suite (`retrace teach --world builtin:office-u
    // --method M`, the fixture route_office-u[-qvn]).
    const QString route = dir_.filePath(method + ".retrace");
    const QString copied = retrace::test::copyTaughtRoute(
        method == "qvn" ? QStringLiteral("office-u-qvn") : QStringLiteral("office-u"), route);
    QVERIFY2(copied.isEmpty(), qPrintable(copied));
    const QString out = dir_.filePath(method + "-replay");
    const auto replayed = runRetrace(
        {"replay", "--route", route, "--method", method, "--max-speed-mps", "0.1", "--out", out},
        20 * kMinutes);
    if (mustArrive) QVERIFY2(replayed.exitCode == 0, (replayed.out + replayed.err).constData());
    QVERIFY2(replayed.exitCode == 0 || replayed.exitCode == 1, replayed.err.constData());

    QString error;
    const auto report = retrace::homing::ReplayReport::fromJson(
        retrace::test::readJsonObject(QDir(out).filePath("report.json")), &error);
    QVERIFY2(report, qPrintable(error));
    QCOMPARE(report->method, method);
    QCOMPARE(report->success, replayed.exitCode == 0);
    QVERIFY(report->success || !report->failure.isEmpty());
    QVERIFY(report->waypoints.size() >= 3);
    int reached = 0;
    for (const auto& w : report->waypoints) {
      QCOMPARE(w.reached, bool(w.lateral_error_m && w.forward_error_m));
      reached += w.reached ? 1 : 0;
    }
    if (mustArrive) QCOMPARE(reached, int(report->waypoints.size()));
    const auto rows =
        retrace::homing::readTelemetryCsv(QDir(out).filePath("telemetry.csv"), &error);
    QVERIFY2(rows, qPrintable(error));
    QVERIFY(rows->size() > 100);
    int arrivals = 0;
    for (const auto& r : *rows) {
      QVERIFY(r.groundTruth.has_value());
      arrivals += r.record.arrived ? 1 : 0;
    }
    QCOMPARE(arrivals, reached);
    QVERIFY(rows->back().record.t_s <= report->duration_s + 1e-6);
    if (mustArrive) {
      QVERIFY2(std::abs(*report->waypoints.back().lateral_error_m) < 0.17,
               "final lateral error beyond 17 cm at 10 cm/s");
    }
  }

  void refusesAMethodTheRouteWasNotTaughtFor() {
    const QString route = dir_.filePath("qvn.retrace");
    QVERIFY2(QDir(route).exists(), "needs the QVN route of the previous test");
    const auto r = runRetrace(
        {"replay", "--route", route, "--method", "mvh", "--out", dir_.filePath("refused")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("QVN"), r.err.constData());
  }

  void fig6FieldHasItsMinimumAtTheWaypoint() {
    const QString out = dir_.filePath("fig6");
    const auto r = runRetrace({"experiment", "fig6", "--out", out, "--jobs", "2"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject json = retrace::test::readJsonObject(QDir(out).filePath("fig6.json"));
    const QJsonObject minimum = json.value("minimum").toObject();
    QVERIFY(std::abs(minimum.value("lateral_m").toDouble()) < 0.05);
    QVERIFY(std::abs(minimum.value("forward_m").toDouble()) < 0.05);
    QVERIFY(json.value("mean_dv_1m_ahead_px").toDouble() >
            json.value("mean_dv_1m_right_px").toDouble());
    QCOMPARE(json.value("lateral_cut").toArray().size(), 101);
    QFile csv(QDir(out).filePath("fig6.csv"));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QCOMPARE(csv.readAll().count('\n'), 101 * 101 + 1);
    QVERIFY(isPng(QDir(out).filePath("fig6-field.png")));
    QVERIFY(isPng(QDir(out).filePath("fig6-cuts.png")));
  }
};

QTEST_GUILESS_MAIN(TestExperiments)
#include "tst_experiments.moc"
