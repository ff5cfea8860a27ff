// The commands of issue 14 items 5, 6, 8 and 9 run on crafted files, as a user (or an attacker)
// would: `route check|info` and `replay` on a FIFO route.json or an image linked to /etc/passwd,
// `route check` on a feature cache nested 50,000 deep, `match` with a --camera file nested
// 100,000 deep and images whose headers claim 20000×20000 pixels, `world check|map` and `render`
// of a world with a 4×4 pixel texture. Each ends with a clear refusal (exit code 2) or works;
// none crashes or hangs.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "core/route/FeatureCache.h"
#include "core/route/RouteStorage.h"
#include "tests/support/InputReproducers.h"
#include "tests/support/RetraceProcess.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;
using retrace::test::runRetrace;

namespace {

const QString kLeft = QStringLiteral("/usr/share/doc/opencv-doc/examples/data/aloeL.jpg");

}  // namespace

class TestInputCli : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    QVERIFY(dir_.isValid());
    folder_ = dir_.filePath(QStringLiteral("r%1.retrace").arg(++count_));
    QVERIFY(RouteStorage::save(test::syntheticRoute(3), folder_).ok());
  }

  void aFifoRouteJsonIsRefusedAtOnce() {
    const QString json = folder_ + QStringLiteral("/route.json");
    QVERIFY(QFile::remove(json));
    QVERIFY(test::makeFifo(json));
    for (const char* action : {"check", "info"}) {
      const auto r = runRetrace({"route", action, folder_});
      QVERIFY(!r.crashed);
      QCOMPARE(r.exitCode, 2);
      QCOMPARE(QString::fromUtf8(r.err),
               "retrace route: " + json + ": is a FIFO (named pipe), not a regular file\n");
    }
    const auto r = runRetrace({"replay", "--world", "builtin:homing-arena", "--route", folder_,
                               "--out", dir_.filePath("replay-out")});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(json.toUtf8() + ": is a FIFO (named pipe), not a regular file"),
             r.err.constData());
  }

  void aRouteJsonLinkedToDevZeroIsRefused() {
    const QString json = folder_ + QStringLiteral("/route.json");
    QVERIFY(QFile::remove(json));
    QVERIFY(QFile::link("/dev/zero", json));
    const auto r = runRetrace({"route", "check", folder_});
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(QString::fromUtf8(r.err),
             "retrace route: " + json + ": is a device, not a regular file\n");
  }

  void anImageIsReadOnlyWhenItIsARegularFileInTheFolder_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("message");  // after "retrace route: FOLDER"
    QTest::newRow("link to /etc/passwd")
        << "passwd"
        << "/route.json: waypoints[1].image: the image file \"images/0001.png\" leads outside "
           "the route folder (to /etc/passwd); a route's images must be inside its folder";
    QTest::newRow("FIFO") << "fifo"
                          << "/images/0001.png: waypoints[1].image: is a FIFO (named pipe), not a "
                             "regular file";
    QTest::newRow("folder") << "folder"
                            << "/images/0001.png: waypoints[1].image: is a folder, not a regular "
                               "file";
    QTest::newRow("3 GB sparse file")
        << "sparse"
        << "/images/0001.png: waypoints[1].image: is too large (3221225472 bytes; at most "
           "268435456)";
  }

  void anImageIsReadOnlyWhenItIsARegularFileInTheFolder() {
    QFETCH(QString, breakage);
    QFETCH(QString, message);
    const QString image = folder_ + QStringLiteral("/images/0001.png");
    QVERIFY(QFile::remove(image));
    if (breakage == "passwd") QVERIFY(QFile::link("/etc/passwd", image));
    if (breakage == "fifo") QVERIFY(test::makeFifo(image));
    if (breakage == "folder") QVERIFY(QDir().mkdir(image));
    if (breakage == "sparse") QVERIFY(test::makeSparseFile(image, 3LL << 30));
    for (const char* action : {"check", "info"}) {
      const auto r = runRetrace({"route", action, folder_});
      QVERIFY(!r.crashed);
      QCOMPARE(r.exitCode, 2);
      QCOMPARE(QString::fromUtf8(r.err), "retrace route: " + folder_ + message + "\n");
    }
  }

  void aDeeplyNestedFeatureCacheIsReportedNotFatal() {
    const LoadResult loaded = RouteStorage::load(folder_);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    const QString file =
        folder_ + QLatin1Char('/') +
        FeatureCache::relativeFileName(loaded.route->features,
                                       imageContentHash(loaded.route->waypoints[0].image));
    QVERIFY(QDir().mkpath(QFileInfo(file).path()));
    QVERIFY(QFile::copy(test::reproducerFile("feature-cache/nested-50000.yml.gz"), file));
    const auto r = runRetrace({"route", "check", folder_});
    QVERIFY(!r.crashed);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("feature cache: empty (sift"), r.out.constData());
    QVERIFY2(r.out.contains(("warning: feature cache file " + file +
                             ": nested too deeply: more than 32 levels by line 5; its features "
                             "are computed again on first use")
                                .toUtf8()),
             r.out.constData());
  }

  void matchRefusesADeeplyNestedCameraFile_data() {
    QTest::addColumn<QString>("file");  // a reproducer, or "" for one built here
    QTest::addColumn<QString>("problem");
    QTest::newRow("YAML 100000 deep") << ""
                                      << "nested too deeply: more than 32 levels by line 4";
    QTest::newRow("flow 1000 deep") << "camera-yaml/nested-flow-1000.yml"
                                    << "nested too deeply: more than 32 levels by line 4";
    QTest::newRow("sequence 500 deep") << "camera-yaml/nested-sequence-500.yml"
                                       << "nested too deeply: more than 32 levels by line 4";
    QTest::newRow("JSON 1000 deep") << "camera-yaml/nested-mapping-1000.json"
                                    << "nested too deeply: more than 32 levels by line 1";
  }

  void matchRefusesADeeplyNestedCameraFile() {
    QFETCH(QString, file);
    QFETCH(QString, problem);
    QString path = file.isEmpty() ? dir_.filePath("deep.yml") : test::reproducerFile(file);
    if (file.isEmpty()) {
      QVERIFY(test::writeBytes(path, "%YAML:1.0\n---\nimage_width: 1282\ncamera_matrix: " +
                                         QByteArray(100000, '[') + "\n"));
    }
    const auto r = runRetrace({"match", kLeft, kLeft, "--camera", path});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(QString::fromUtf8(r.err), "retrace match: --camera: " + path +
                                           ": not an OpenCV calibration file: " + problem + "\n");
  }

  void matchRefusesImagesTooLargeFromTheirHeaders_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("format");
    QTest::newRow("PNG") << "image/png-header-20000x20000.png"
                         << "PNG";
    QTest::newRow("JPEG") << "image/jpeg-header-20000x20000.jpg"
                          << "JPEG";
  }

  void matchRefusesImagesTooLargeFromTheirHeaders() {
    QFETCH(QString, file);
    QFETCH(QString, format);
    const QString path = test::reproducerFile(file);
    const auto r = runRetrace({"match", path, path});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(QString::fromUtf8(r.err),
             "retrace match: " + path + ": the " + format +
                 " image of 20000×20000 pixels is too large (at most 20000 pixels wide and high "
                 "and 50 megapixels)\n");
  }

  void matchRefusesAFifoOrAFolderAsAnImage_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("problem");
    QTest::newRow("FIFO") << "fifo"
                          << "is a FIFO (named pipe), not a regular file";
    QTest::newRow("folder") << "folder"
                            << "is a folder, not a regular file";
  }

  void matchRefusesAFifoOrAFolderAsAnImage() {
    QFETCH(QString, kind);
    QFETCH(QString, problem);
    const QString path = dir_.filePath(kind + ".png");
    QVERIFY(kind == "fifo" ? test::makeFifo(path) : QDir().mkdir(path));
    const auto r = runRetrace({"match", kLeft, path});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QCOMPARE(QString::fromUtf8(r.err), "retrace match: " + path + ": " + problem + "\n");
  }

  void aWorldWithATinyTextureChecksMapsAndRenders() {
    const QString world = test::reproducerFile("world-json/tiny-texture.json");
    auto r = runRetrace({"world", "check", world});
    QVERIFY(!r.crashed);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(r.out.contains("walls: 4,"), r.out.constData());
    const QString map = dir_.filePath("map.png");
    r = runRetrace({"world", "map", "--world", world, "--out", map});
    QVERIFY(!r.crashed);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(QFileInfo(map).size() > 0);
    const QString frame = dir_.filePath("frame.png");
    // Facing the wall of the 4×4 texture (y = 0) from the room's middle.
    r = runRetrace({"render", "--world", world, "--pose", "3,2,-90", "--out", frame});
    QVERIFY(!r.crashed);
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(QFileInfo(frame).size() > 0);
  }

  void aFifoWorldFileIsRefused() {
    const QString world = dir_.filePath("world.json");
    QVERIFY(test::makeFifo(world));
    const auto r = runRetrace({"world", "check", world});
    QVERIFY(!r.crashed);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(": is a FIFO (named pipe), not a regular file"), r.err.constData());
  }

 private:
  QTemporaryDir dir_;
  QString folder_;
  int count_ = 0;
};

QTEST_GUILESS_MAIN(TestInputCli)
#include "tst_input_cli.moc"
