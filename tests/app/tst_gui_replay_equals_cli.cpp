// The window and the command line replay through the one run::ReplayRun: for the same world,
// route and seed, `retrace gui --replay-and-quit --rate 0 --out DIR` writes the report.json and
// telemetry.csv that `retrace replay --out DIR2` writes: the same success, the same waypoints
// reached, every waypoint error within 1 mm, as many telemetry rows. For MVH and QVN, on
// homing-arena and office-u (issue 15). CTest runs each row as a test of its own
// (tests/app/CMakeLists.txt, CASES).
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>

#include "core/homing/ReplayReport.h"
#include "tests/support/ArenaRoute.h"
#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;
using namespace retrace;

namespace {

constexpr int kMinutes = 60 * 1000;

std::optional<homing::ReplayReport> readReport(const QString& folder, QString* error) {
  QFile f(QDir(folder).filePath(QStringLiteral("report.json")));
  if (!f.open(QIODevice::ReadOnly)) {
    *error = f.fileName() + QStringLiteral(": ") + f.errorString();
    return std::nullopt;
  }
  return homing::ReplayReport::fromJson(QJsonDocument::fromJson(f.readAll()).object(), error);
}

qsizetype telemetryRows(const QString& folder) {
  QFile f(QDir(folder).filePath(QStringLiteral("telemetry.csv")));
  if (!f.open(QIODevice::ReadOnly)) return -1;
  return f.readAll().count('\n');
}

bool within1mm(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || std::abs(*a - *b) <= 0.001;
}

}  // namespace

class TestGuiReplayEqualsCli : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // The window's settings and data in a fresh folder: no speed or method chosen earlier.
    qputenv("HOME", dir_.path().toUtf8());
    qputenv("XDG_DATA_HOME", dir_.filePath(QStringLiteral("data")).toUtf8());
    qputenv("XDG_CONFIG_HOME", dir_.filePath(QStringLiteral("config")).toUtf8());
  }

  void sameReportBothWays_data() {
    QTest::addColumn<QString>("world");
    QTest::addColumn<QString>("method");
    for (const char* world : {"homing-arena", "office-u"}) {
      for (const char* method : {"mvh", "qvn"}) {
        QTest::addRow("%s-%s", world, method)
            << QString::fromLatin1(world) << QString::fromLatin1(method);
      }
    }
  }

  void sameReportBothWays() {
    QFETCH(QString, world);
    QFETCH(QString, method);
    const QString w = QStringLiteral("builtin:") + world;
    const QString tag = world + QLatin1Char('-') + method;
    // The route `retrace teach --world W --method M` taught once for the suite (the fixtures
    // arena_route and route_NAME), copied: both replays write the feature cache into it.
    const QString route = dir_.filePath(tag + QStringLiteral(".retrace"));
    const QString name =
        (world == QLatin1String("homing-arena") ? QStringLiteral("arena") : world) +
        (method == QLatin1String("qvn") ? QStringLiteral("-qvn") : QString());
    const QString copied = test::copyTaughtRoute(name, route);
    QVERIFY2(copied.isEmpty(), qPrintable(copied));

    const QString cliOut = dir_.filePath(tag + QStringLiteral("-cli"));
    const auto cli =
        runRetrace({"replay", "--world", w, "--route", route, "--method", method, "--out", cliOut},
                   20 * kMinutes);
    QVERIFY2(cli.exitCode == 0 || cli.exitCode == 1, cli.err.constData());

    const QString guiOut = dir_.filePath(tag + QStringLiteral("-gui"));
    const auto gui = runRetrace({"gui", "--world", w, "--route", route, "--replay-and-quit",
                                 "--rate", "0", "--method", method, "--out", guiOut},
                                20 * kMinutes);
    QVERIFY2(gui.exitCode == 0 || gui.exitCode == 1, gui.err.constData());
    QVERIFY2(gui.exitCode == cli.exitCode, (gui.out + gui.err).right(2000).constData());

    QString error;
    const auto a = readReport(cliOut, &error);
    QVERIFY2(a, qPrintable(error));
    const auto b = readReport(guiOut, &error);
    QVERIFY2(b, qPrintable(error));
    QCOMPARE(b->method, a->method);
    QCOMPARE(b->success, a->success);
    QCOMPARE(b->failure, a->failure);
    QCOMPARE(b->waypoints.size(), a->waypoints.size());
    for (size_t i = 0; i < a->waypoints.size(); ++i) {
      const homing::WaypointResult& x = a->waypoints[i];
      const homing::WaypointResult& y = b->waypoints[i];
      const QByteArray where = QStringLiteral("waypoint %1").arg(i + 1).toUtf8();
      QVERIFY2(x.reached == y.reached, where.constData());
      QVERIFY2(within1mm(x.lateral_error_m, y.lateral_error_m), where.constData());
      QVERIFY2(within1mm(x.forward_error_m, y.forward_error_m), where.constData());
    }
    QVERIFY(std::abs(b->duration_s - a->duration_s) < 1e-6);
    QVERIFY(std::abs(b->distance_m - a->distance_m) <= 0.001);
    QVERIFY(telemetryRows(cliOut) > 10);
    QCOMPARE(telemetryRows(guiOut), telemetryRows(cliOut));
    qInfo("%s: %s, %d waypoints, %.1f s, %.2f m", qPrintable(tag),
          a->success ? "success" : qPrintable(a->failure), int(a->waypoints.size()), a->duration_s,
          a->distance_m);
  }

 private:
  QTemporaryDir dir_;
};

QTEST_GUILESS_MAIN(TestGuiReplayEqualsCli)
#include "tst_gui_replay_equals_cli.moc"
