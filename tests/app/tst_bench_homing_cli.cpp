// `retrace bench homing` from the command line: six configurations, real work in each.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QTemporaryDir>
#include <QTest>

#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;

namespace {

const QStringList kConfigurations{QStringLiteral("sift-320x240"), QStringLiteral("sift-640x480"),
                                  QStringLiteral("orb-320x240"), QStringLiteral("orb-640x480")};

/// The table whose header starts with "configuration" and contains `column`: for each
/// configuration, its values by column name.
QMap<QString, QMap<QString, double>> table(const QString& out, const QString& column) {
  QMap<QString, QMap<QString, double>> rows;
  QStringList header;
  for (const QString& line : out.split(QLatin1Char('\n'))) {
    const QStringList fields = line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (fields.isEmpty()) {
      header.clear();
      continue;
    }
    if (fields.first() == QLatin1String("configuration")) {
      header = fields.contains(column) ? fields : QStringList();
      continue;
    }
    if (header.isEmpty() || fields.size() != header.size()) continue;
    for (int i = 1; i < fields.size(); ++i) {
      bool ok = false;
      const double value = fields[i].toDouble(&ok);
      if (ok) rows[fields.first()][header[i]] = value;
    }
  }
  return rows;
}

}  // namespace

class BenchHomingCliTest : public QObject {
  Q_OBJECT

 private slots:
  void measuresEveryConfigurationWithRealWork() {
    const auto r = runRetrace({QStringLiteral("bench"), QStringLiteral("homing"),
                               QStringLiteral("--frames"), QStringLiteral("5")},
                              300000);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.contains(QLatin1String("builtin:hallway-l35-similar")), qPrintable(out));
    const auto timings = table(out, QStringLiteral("median_ms"));
    const auto details = table(out, QStringLiteral("inliers"));
    // And sift-320x240-one-model (the planar fit alone), sift-320x240-no-floor-alias and
    // sift-320x240-first-pass (no guided matching, no second detection of a poor view).
    QCOMPARE(timings.size(), 7);
    QVERIFY2(timings.contains(QStringLiteral("sift-320x240-one-model")), qPrintable(out));
    QVERIFY2(timings.contains(QStringLiteral("sift-320x240-no-floor-alias")), qPrintable(out));
    QVERIFY2(timings.contains(QStringLiteral("sift-320x240-first-pass")), qPrintable(out));
    // The simulated hallway's views are poor (under 400 SIFT keypoints at OpenCV's threshold):
    // detected again and matched under the first fit's geometry, they give more inliers.
    QVERIFY2(
        details[QStringLiteral("sift-320x240")].value(QStringLiteral("inliers")) >
            details[QStringLiteral("sift-320x240-first-pass")].value(QStringLiteral("inliers")),
        qPrintable(out));
    for (const QString& configuration : kConfigurations) {
      QVERIFY2(timings.contains(configuration),
               qPrintable(configuration + QLatin1Char('\n') + out));
      const auto& t = timings[configuration];
      QCOMPARE(t.value(QStringLiteral("samples")), 5.0);
      QVERIFY2(t.value(QStringLiteral("median_ms")) > 0.0, qPrintable(out));
      QVERIFY2(t.value(QStringLiteral("cpu_median_ms")) > 0.0, qPrintable(out));
      QVERIFY2(details.contains(configuration), qPrintable(out));
      const auto& d = details[configuration];
      // Work was done: features matched, and the geometry kept enough inliers for MVH.
      QVERIFY2(d.value(QStringLiteral("inliers")) >= 8.0, qPrintable(out));
      QVERIFY2(d.value(QStringLiteral("matches")) >= d.value(QStringLiteral("inliers")),
               qPrintable(out));
      QVERIFY2(d.value(QStringLiteral("extract_cpu_ms")) > 0.0, qPrintable(out));
    }
    // Four times the pixels give each detector more to match (a count, not a time: the CPU time
    // of 5 frames was once equal at both sizes on a loaded machine, 106.8 against 107.6 ms).
    for (const char* detector : {"sift", "orb"}) {
      const QString small = QStringLiteral("%1-320x240").arg(QLatin1String(detector));
      const QString large = QStringLiteral("%1-640x480").arg(QLatin1String(detector));
      QVERIFY2(details[large].value(QStringLiteral("matches")) >
                   details[small].value(QStringLiteral("matches")),
               qPrintable(out));
    }
  }

  void refusesAWorldWithoutARoute() {
    QFile file(retrace::test::sourceDir() + QStringLiteral("/resources/worlds/homing-arena.json"));
    QVERIFY(file.open(QIODevice::ReadOnly));
    QJsonObject world = QJsonDocument::fromJson(file.readAll()).object();
    QVERIFY(world.contains(QLatin1String("route")));
    world.remove(QStringLiteral("route"));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("no-route.json"));
    QFile out(path);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write(QJsonDocument(world).toJson());
    out.close();
    const auto r =
        runRetrace({QStringLiteral("bench"), QStringLiteral("homing"), QStringLiteral("--world"),
                    path, QStringLiteral("--frames"), QStringLiteral("5")});
    QCOMPARE(r.exitCode, 2);
    const QString err = QString::fromUtf8(r.err);
    QVERIFY2(err.contains(QLatin1String("--world")) && err.contains(QLatin1String("route")),
             qPrintable(err));
  }
};

QTEST_GUILESS_MAIN(BenchHomingCliTest)
#include "tst_bench_homing_cli.moc"
