// `retrace world check|list|map` as a user runs it.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hardware/sim/WorldLoader.h"
#include "hardware/sim/WorldMap.h"
#include "tests/support/RetraceProcess.h"

using retrace::test::runRetrace;
using namespace retrace::sim;

class TestWorldCli : public QObject {
  Q_OBJECT

 private slots:
  void everyBuiltinWorldPassesCheck_data() {
    QTest::addColumn<QString>("name");
    const QStringList names = builtinWorldNames();
    QVERIFY(names.size() >= 5);
    for (const QString& name : names) QTest::newRow(qPrintable(name)) << name;
  }

  void everyBuiltinWorldPassesCheck() {
    QFETCH(QString, name);
    const auto world = loadWorld("builtin:" + name);
    QVERIFY(world);
    const auto r = runRetrace({"world", "check", "builtin:" + name});
    QVERIFY(!r.crashed);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.err.isEmpty());
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.contains(world->name), qPrintable(out));
    QVERIFY(out.contains(QStringLiteral("walls: %1,").arg(world->walls.size())));
    QVERIFY(out.contains(QStringLiteral("route: %1 m, waypoints: %2,")
                             .arg(world->route->length_m(), 0, 'f', 2)
                             .arg(world->route->waypoints.size())));
    QVERIFY(out.contains(QStringLiteral("bounding box: x ")));
  }

  void checkOfAFileSummarisesIt() {
    const QString file = retrace::test::sourceDir() + "/tests/data/worlds/valid-room.json";
    const auto r = runRetrace({"world", "check", file});
    QCOMPARE(r.exitCode, 0);
    const QString out = QString::fromUtf8(r.out);
    QVERIFY2(out.contains("walls: 4, boxes: 1, actors: 1, doors: 1, markers: 1, lighting keys: 2"),
             qPrintable(out));
    QVERIFY(out.contains("route: 5.00 m, waypoints: 2,"));
    QVERIFY(out.contains("bounding box: x 0.00 .. 6.00 m, z 0.00 .. 4.00 m"));
  }

  void brokenWorldFailsWithOneLineAndExitTwo_data() {
    QTest::addColumn<QString>("fixture");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("truncated") << "truncated.json"
                               << "not valid JSON at line";
    QTest::newRow("missing image") << "image-missing.json"
                                   << "walls[0].texture.path: ";
    QTest::newRow("not a world") << "route-file.json"
                                 << "format: ";
  }

  void brokenWorldFailsWithOneLineAndExitTwo() {
    QFETCH(QString, fixture);
    QFETCH(QString, mentions);
    const QString file = retrace::test::sourceDir() + "/tests/data/worlds/" + fixture;
    const auto r = runRetrace({"world", "check", file});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.out.isEmpty());
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.startsWith("retrace world: " + file.toUtf8() + ": "), r.err.constData());
    QVERIFY2(r.err.contains(mentions.toUtf8()), r.err.constData());
  }

  void usageErrorsExitTwo_data() {
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("mentions");
    QTest::newRow("no action") << QStringList{"world"} << "action";
    QTest::newRow("unknown action") << QStringList{"world", "draw"} << "'draw'";
    QTest::newRow("check without world") << QStringList{"world", "check"} << "builtin:NAME";
    QTest::newRow("missing file") << QStringList{"world", "check", "/nonexistent/w.json"}
                                  << "/nonexistent/w.json: no such file";
    QTest::newRow("unknown builtin")
        << QStringList{"world", "check", "builtin:moon"} << "builtin:moon";
    QTest::newRow("map without --out")
        << QStringList{"world", "map", "--world", "builtin:office-u"} << "--out";
    QTest::newRow("map into a missing folder") << QStringList{"world",   "map",
                                                              "--world", "builtin:office-u",
                                                              "--out",   "/nonexistent/dir/map.png"}
                                               << "/nonexistent/dir/map.png";
    QTest::newRow("map not png") << QStringList{"world", "map",    "--world", "builtin:office-u",
                                                "--out", "map.jpg"}
                                 << "PNG";
    QTest::newRow("map bad scale")
        << QStringList{"world", "map",   "--world",          "builtin:office-u",
                       "--out", "m.png", "--scale-px-per-m", "zero"}
        << "--scale-px-per-m";
  }

  void usageErrorsExitTwo() {
    QFETCH(QStringList, arguments);
    QFETCH(QString, mentions);
    const auto r = runRetrace(arguments);
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(r.err.count('\n'), 1);
    QVERIFY2(r.err.contains(mentions.toUtf8()), r.err.constData());
  }

  void listNamesEveryBuiltinWorld() {
    const auto r = runRetrace({"world", "list"});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = QString::fromUtf8(r.out).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), builtinWorldNames().size());
    for (const QString& name : builtinWorldNames()) {
      QVERIFY2(r.out.contains(("builtin:" + name + " ").toUtf8()), r.out.constData());
    }
  }

  void mapWritesAPictureOfTheWorld_data() {
    QTest::addColumn<QString>("world");
    QTest::addColumn<double>("scale");
    QTest::newRow("hallway-l35-similar, 40 px/m") << "builtin:hallway-l35-similar" << 40.0;
    QTest::newRow("office-u, 100 px/m") << "builtin:office-u" << 100.0;
  }

  void mapWritesAPictureOfTheWorld() {
    QFETCH(QString, world);
    QFETCH(double, scale);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath("map.png");
    const auto r = runRetrace({"world", "map", "--world", world, "--out", out, "--scale-px-per-m",
                               QString::number(scale)});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.err.isEmpty());
    // Written through a temporary file renamed into place: nothing else is left in the folder.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"map.png"});

    const cv::Mat image = cv::imread(out.toStdString(), cv::IMREAD_COLOR);
    QVERIFY(!image.empty());
    const auto loaded = loadWorld(world);
    QVERIFY(loaded);
    WorldMapOptions options;
    options.scale_px_per_m = scale;
    const cv::Size expected = worldMapSize(*loaded, options);
    QCOMPARE(image.cols, expected.width);
    QCOMPARE(image.rows, expected.height);

    // Not blank: a good part of the picture is drawn, and the route's blue is in it.
    cv::Mat grey;
    cv::extractChannel(image, grey, 1);
    const double drawn = cv::countNonZero(grey < 200) / double(image.total());
    QVERIFY2(drawn > 0.01, qPrintable(QString::number(drawn)));
    int routePixels = 0;
    for (int y = 0; y < image.rows; ++y) {
      for (int x = 0; x < image.cols; ++x) {
        const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
        if (p[0] > 150 && p[1] < 120 && p[2] < 60) ++routePixels;
      }
    }
    QVERIFY2(routePixels > 100, qPrintable(QString::number(routePixels)));
  }

  void mapReplacesAnExistingFile() {
    QTemporaryDir dir;
    const QString out = dir.filePath("map.png");
    QFile old(out);
    QVERIFY(old.open(QIODevice::WriteOnly));
    old.write("not a png");
    old.close();
    const auto r = runRetrace({"world", "map", "--world", "builtin:homing-arena", "--out", out});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(!cv::imread(out.toStdString()).empty());
  }
};

QTEST_GUILESS_MAIN(TestWorldCli)
#include "tst_world_cli.moc"
