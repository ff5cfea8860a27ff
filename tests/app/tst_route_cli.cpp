// `retrace route check` and `retrace route info` as a user runs them, and `retrace teach --out`
// refusing to replace a folder that is not a route.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "core/route/RouteStorage.h"
#include "tests/support/RetraceProcess.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;
using retrace::test::runRetrace;

class TestRouteCli : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    Route route = test::syntheticRoute(3);
    route.name = QStringLiteral("hall");
    route.waypoints[0].odometry = Pose2D{0.0, 0.0, 0.0};
    route.waypoints[1].odometry = Pose2D{0.0, 2.0, 90.0};
    route.waypoints[2].odometry = Pose2D{1.5, 2.0, 90.0};
    good_ = dir_.filePath(QStringLiteral("hall.retrace"));
    QVERIFY(RouteStorage::save(route, good_).ok());
  }

  void checkSummarisesAGoodRoute_data() {
    QTest::addColumn<QString>("suffix");
    QTest::newRow("plain") << "";
    QTest::newRow("trailing slash") << "/";
  }

  void checkSummarisesAGoodRoute() {
    QFETCH(QString, suffix);
    const auto r = runRetrace({"route", "check", good_ + suffix});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.isEmpty(), r.err.constData());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.contains("route:         hall ("), qPrintable(out));
    QVERIFY2(out.contains("created:       2024-05-01T12:34:56Z"), qPrintable(out));
    QVERIFY2(out.contains("camera:        64x48 px, fx "), qPrintable(out));
    QVERIFY2(out.contains("features:      sift"), qPrintable(out));
    QVERIFY2(out.contains("world:         builtin:hall-rectangle"), qPrintable(out));
    QVERIFY2(out.contains("waypoints:     3 (1 intermediate, 1 stop, 1 final)"), qPrintable(out));
    QVERIFY2(out.contains("taught length: 3.50 m (odometry)"), qPrintable(out));
    QVERIFY2(out.contains("feature cache: empty (sift"), qPrintable(out));
    QVERIFY2(!out.contains("warning"), qPrintable(out));
  }

  void mountAndLensAreShown_data() {
    QTest::addColumn<int>("source");
    QTest::addColumn<QString>("expected");
    QTest::newRow("estimated")
        << int(CameraMount::Source::Estimated)
        << "camera mount:  pitch 9.8°, roll -3.1° (estimated from the teaching run, ±0.3°)";
    QTest::newRow("calibration") << int(CameraMount::Source::Calibration)
                                 << "camera mount:  pitch 9.8°, roll -3.1° (from the calibration "
                                    "file)";
  }

  /// `route check` and `route info` show the camera mount, and p1, p2, k3 when they are not zero.
  void mountAndLensAreShown() {
    QFETCH(int, source);
    QFETCH(QString, expected);
    Route route = test::syntheticRoute(2);
    route.camera.p1 = 0.001;
    route.camera.p2 = -0.002;
    route.camera.k3 = 0.05;
    route.camera.mount = {9.81, -3.12, CameraMount::Source(source), 0.31};
    const QString folder = dir_.filePath(QStringLiteral("mounted-%1.retrace").arg(source));
    QVERIFY(RouteStorage::save(route, folder).ok());
    const auto info = runRetrace({"route", "info", folder});
    QCOMPARE(info.exitCode, 0);
    const QStringList lines = QString::fromUtf8(info.out).split('\n', Qt::SkipEmptyParts);
    QVERIFY2(lines.size() > 1, info.out.constData());
    QCOMPARE(lines[1], expected);
    const auto check = runRetrace({"route", "check", folder});
    QCOMPARE(check.exitCode, 0);
    const QString out = QString::fromUtf8(check.out);
    QVERIFY2(out.contains(expected + '\n'), qPrintable(out));
    QVERIFY2(out.contains(", p1 0.001, p2 -0.002, k3 0.05\n"), qPrintable(out));
    // A route without them shows neither.
    const QString plain = QString::fromUtf8(runRetrace({"route", "check", good_}).out);
    QVERIFY2(plain.contains("camera mount:  level (assumed)\n"), qPrintable(plain));
    QVERIFY2(!plain.contains("p1 "), qPrintable(plain));
  }

  void infoListsEveryWaypoint() {
    const auto r = runRetrace({"route", "info", good_});
    QCOMPARE(r.exitCode, 0);
    QStringList lines = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
    // Heading, camera mount, 3 waypoints, legend.
    QVERIFY2(lines.size() == 6, r.out.constData());
    QCOMPARE(lines[1], QStringLiteral("camera mount:  level (assumed)"));
    lines.removeAt(1);
    QVERIFY2(lines[1].contains(QRegularExpression(
                 "^\\s+0\\s+intermediate\\s+odometry \\(0\\.000, 0\\.000, 0\\.0\\)\\s+truth \\(")),
             qPrintable(lines[1]));
    QVERIFY2(lines[1].contains("images/0000.png"), qPrintable(lines[1]));
    QVERIFY2(lines[2].contains(QRegularExpression("^\\s+1\\s+stop\\s+odometry \\(0\\.000, 2\\.000, "
                                                  "90\\.0\\)")),
             qPrintable(lines[2]));
    QVERIFY2(lines[2].contains("door on the left"), qPrintable(lines[2]));
    QVERIFY2(lines[3].contains("final") && lines[3].contains("images/0002.png"),
             qPrintable(lines[3]));
  }

  void brokenRouteIsOneLineAndExitTwo_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("message");
    QTest::newRow("wrong version") << "version"
                                   << "/route.json: version: version 7 is not "
                                      "supported; this build reads version 1";
    QTest::newRow("missing image") << "image"
                                   << "/route.json: waypoints[1].image: the image file";
    QTest::newRow("truncated") << "truncated"
                               << "/route.json: not valid JSON at line";
  }

  void brokenRouteIsOneLineAndExitTwo() {
    QFETCH(QString, breakage);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("broken.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(3), folder).ok());
    const QString json = folder + QStringLiteral("/route.json");
    if (breakage == "version") {
      QJsonObject o = test::readJsonObject(json);
      o.insert("version", 7);
      QVERIFY(test::writeJsonObject(json, o));
    } else if (breakage == "image") {
      QVERIFY(QFile::remove(folder + QStringLiteral("/images/0001.png")));
    } else {
      QVERIFY(test::writeAll(json, test::readAll(json).left(100)));
    }
    for (const char* action : {"check", "info"}) {
      const auto r = runRetrace({"route", action, folder});
      QVERIFY(!r.crashed);
      QCOMPARE(r.exitCode, 2);
      QVERIFY(r.out.isEmpty());
      QCOMPARE(r.err.count('\n'), 1);
      const QString err = QString::fromUtf8(r.err);
      QVERIFY2(err.startsWith("retrace route: " + folder + message), qPrintable(err));
    }
  }

  void checkSaysWhenTheRouteHasNoFinalWaypoint() {
    QTemporaryDir dir;
    Route route = test::syntheticRoute(2);
    route.waypoints.back().kind = WaypointKind::Stop;
    const QString folder = dir.filePath(QStringLiteral("open.retrace"));
    QVERIFY(RouteStorage::save(route, folder).ok());
    const auto r = runRetrace({"route", "check", folder});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains("warning: the route has no final waypoint"), r.out.constData());
  }

  void replayRefusesAWorldWhoseCameraIsNotTheRoutes() {
    // The synthetic route was taught with a 64×48 camera; the homing arena's is 320×240.
    const QString out = dir_.filePath(QStringLiteral("replay-out"));
    const auto r =
        runRetrace({"replay", "--world", "builtin:homing-arena", "--route", good_, "--out", out});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("camera"), r.err.constData());
    QVERIFY2(r.err.contains("builtin:homing-arena"), r.err.constData());
    QVERIFY(!QFile::exists(out + QStringLiteral("/report.json")));
  }

  void usageErrorsExitTwo_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("no action") << QStringList{"route"} << "expected 'check ROUTE' or 'info ROUTE'";
    QTest::newRow("unknown action") << QStringList{"route", "fix", "x.retrace"} << "'fix'";
    QTest::newRow("no such route") << QStringList{"route", "check", "/nonexistent/x.retrace"}
                                   << "/nonexistent/x.retrace: the route folder does not exist";
  }

  void usageErrorsExitTwo() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    const auto r = runRetrace(arguments);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains(mentions.toUtf8()), r.err.constData());
  }

  /// Issue 14: `teach --out DIR` replaced a folder that was not a route (and `--out .` the
  /// working directory) and exited 0. It is refused with exit 2, before teaching, and the folder
  /// is untouched.
  void teachRefusesAFolderThatIsNotARoute_data() {
    QTest::addColumn<bool>("asWorkingDirectory");
    QTest::newRow("--out x/important") << false;
    QTest::newRow("--out . in x/important") << true;
  }

  void teachRefusesAFolderThatIsNotARoute() {
    QFETCH(bool, asWorkingDirectory);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString folder = dir.filePath(QStringLiteral("x/important"));
    QVERIFY(QDir().mkpath(folder));
    QVERIFY(test::writeAll(folder + QStringLiteral("/thesis.txt"), "precious\n"));
    const QStringList arguments{QStringLiteral("teach"), QStringLiteral("--world"),
                                QStringLiteral("builtin:homing-arena"), QStringLiteral("--out"),
                                asWorkingDirectory ? QStringLiteral(".") : folder};
    const auto r = runRetrace(arguments, 600000, asWorkingDirectory ? folder : QString());
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.startsWith("retrace teach: --out: "), r.err.constData());
    QVERIFY2(r.err.contains(QDir::toNativeSeparators(folder).toUtf8() + ": not a route folder"),
             r.err.constData());
    QCOMPARE(QDir(folder).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{QStringLiteral("thesis.txt")});
    QCOMPARE(test::readAll(folder + QStringLiteral("/thesis.txt")), QByteArray("precious\n"));
    QCOMPARE(QDir(dir.filePath(QStringLiteral("x")))
                 .entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{QStringLiteral("important")});
  }

 private:
  QTemporaryDir dir_;
  QString good_;
};

QTEST_GUILESS_MAIN(TestRouteCli)
#include "tst_route_cli.moc"
