// Issue 17's experiment as a user runs it, reduced: `retrace experiment unseen` on a generated
// building the method was not tuned on (run seed 110's first world, an L of 12.2 m, chosen for its
// short route before it was ever replayed; one world, as the suite is near its 15 minutes),
// against the bounds: at least 95 % of the
// routes within 17 cm and 90 % within 10 cm at every waypoint in the teaching conditions, 90 %
// within 17 cm under changed conditions. The files exist and parse. (That the rows do not depend
// on --jobs is TrialPool's, tested with fig6 in tst_experiments; a second run here would double
// the suite's longest test.)
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/RetraceProcess.h"
#include "tests/support/SyntheticRoutes.h"

using retrace::test::runRetrace;

namespace {
constexpr int kMinutes = 60 * 1000;
}  // namespace

class TestUnseenWorlds : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

 private slots:
  void generatedBuildingsAreHomedWithinTheBounds() {
    int taught17 = 0, taught10 = 0, changed17 = 0, worlds = 0;
    for (const char* seed : {"110"}) {
      const QString out = dir_.filePath(QStringLiteral("unseen-%1").arg(seed));
      const auto r = runRetrace(
          {"experiment", "unseen", "--worlds", "1", "--seed", seed, "--jobs", "1", "--out", out},
          30 * kMinutes);
      QVERIFY2(r.exitCode == 0, qPrintable(QString::fromUtf8(r.err)));
      for (const char* file : {"unseen.json", "unseen.md", "unseen.png"}) {
        QVERIFY2(QFile::exists(QDir(out).filePath(file)), file);
      }
      const QJsonObject json = retrace::test::readJsonObject(QDir(out).filePath("unseen.json"));
      QCOMPARE(json.value("experiment").toString(), QStringLiteral("unseen"));
      const QJsonArray rows = json.value("rows").toArray();
      QCOMPARE(rows.size(), 2);  // the world taught, and changed
      for (const QJsonValue& v : rows) {
        const QJsonObject row = v.toObject();
        for (const char* key : {"world", "seed", "condition", "success", "failure", "worst_error_m",
                                "mean_error_m", "duration_s"}) {
          QVERIFY2(row.contains(key), key);
        }
        const QString what =
            QStringLiteral("%1 (world seed %2, %3): %4, worst %5 m")
                .arg(row.value("world").toString())
                .arg(row.value("seed").toInteger())
                .arg(row.value("condition").toString(), row.value("failure").toString())
                .arg(row.value("worst_error_m").toDouble());
        qInfo().noquote() << what;
        const bool success = row.value("success").toBool();
        if (row.value("condition").toString() == QLatin1String("taught")) {
          ++worlds;
          taught17 += success;
          taught10 += row.value("within_10cm").toBool();
        } else {
          changed17 += success;
        }
        if (success) QVERIFY(row.value("worst_error_m").toDouble() <= 0.17);
      }
    }
    QCOMPARE(worlds, 1);
    QVERIFY2(taught17 >= 0.95 * worlds, qPrintable(QString::number(taught17)));
    QVERIFY2(taught10 >= 0.90 * worlds, qPrintable(QString::number(taught10)));
    QVERIFY2(changed17 >= 0.90 * worlds, qPrintable(QString::number(changed17)));
  }

  void worldsIsOnlyForUnseen() {
    const auto r = runRetrace(
        {"experiment", "table1", "--worlds", "3", "--out", dir_.filePath("t1")}, kMinutes);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("--worlds"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestUnseenWorlds)
#include "tst_unseen_worlds.moc"
