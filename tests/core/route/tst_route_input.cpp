// Routes built from crafted files (issue 14): route.json or an image that is a FIFO, a folder, a
// link to /dev/zero or out of the route folder, a 3 GB sparse image, an image whose header claims
// 20000×20000 pixels; and feature cache files that are nested 50,000 deep, FIFOs or links out of
// the folder, which are stale: rebuilt with a warning.
#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "core/homing/CachedReferences.h"
#include "core/route/FeatureCache.h"
#include "core/route/RouteStorage.h"
#include "tests/support/InputReproducers.h"
#include "tests/support/RetraceProcess.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;

namespace {

/// A feature set that depends on the image only through its size: enough to tell a cached set.
vision::FeatureSet fakeFeatures(const cv::Mat& image) {
  vision::FeatureSet set;
  set.keypoints.emplace_back(cv::Point2f(float(image.cols) / 2, float(image.rows) / 2), 3.f);
  set.descriptors = cv::Mat(1, 4, CV_32F, cv::Scalar(1.5));
  return set;
}

}  // namespace

class TestRouteInput : public QObject {
  Q_OBJECT

 private slots:
  void init() {
    QVERIFY(dir_.isValid());
    folder_ = dir_.filePath(QStringLiteral("r%1.retrace").arg(++count_));
    QVERIFY(RouteStorage::save(test::syntheticRoute(3), folder_).ok());
  }

  void craftedFilesAreRefusedWithoutHanging_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("message");  // after the route folder
    const QString image1 = QStringLiteral("/images/0001.png: waypoints[1].image: ");
    QTest::newRow("route.json is a FIFO") << "json fifo"
                                          << "/route.json: is a FIFO (named pipe), not a regular "
                                             "file";
    QTest::newRow("route.json links to /dev/zero")
        << "json zero"
        << "/route.json: is a device, not a regular file";
    QTest::newRow("route.json is a 3 GB sparse file")
        << "json sparse"
        << "/route.json: is too large (3221225472 bytes; at most 67108864)";
    QTest::newRow("image is a FIFO")
        << "image fifo" << image1 + "is a FIFO (named pipe), not a regular file";
    QTest::newRow("image is a folder")
        << "image folder" << image1 + "is a folder, not a regular file";
    QTest::newRow("image links to /dev/zero")
        << "image zero"
        << "/route.json: waypoints[1].image: the image file \"images/0001.png\" leads outside "
           "the route folder (to /dev/zero); a route's images must be inside its folder";
    QTest::newRow("image is a 3 GB sparse file")
        << "image sparse" << image1 + "is too large (3221225472 bytes; at most 268435456)";
    QTest::newRow("image claims 20000x20000")
        << "image huge"
        << image1 +
               "the PNG image of 20000×20000 pixels is too large (at most 20000 pixels wide and "
               "high and 50 megapixels)";
    QTest::newRow("image links to /etc/passwd")
        << "image passwd"
        << "/route.json: waypoints[1].image: the image file \"images/0001.png\" leads outside "
           "the route folder (to /etc/passwd); a route's images must be inside its folder";
    QTest::newRow("images folder links out")
        << "images folder out"
        << "/route.json: waypoints[0].image: the image file \"images/0000.png\" leads outside "
           "the route folder (to " +
               QFileInfo(dir_.path()).canonicalFilePath() +
               "/elsewhere/0000.png); a route's images must be inside its folder";
  }

  void craftedFilesAreRefusedWithoutHanging() {
    QFETCH(QString, breakage);
    QFETCH(QString, message);
    const QString json = folder_ + QStringLiteral("/route.json");
    const QString image = folder_ + QStringLiteral("/images/0001.png");
    const QString target = breakage.startsWith("json") ? json : image;
    if (breakage != "images folder out") QVERIFY(QFile::remove(target));
    if (breakage.endsWith("fifo")) QVERIFY(test::makeFifo(target));
    if (breakage.endsWith("zero")) QVERIFY(QFile::link("/dev/zero", target));
    if (breakage.endsWith("sparse")) QVERIFY(test::makeSparseFile(target, 3LL << 30));
    if (breakage.endsWith("folder")) QVERIFY(QDir().mkdir(target));
    if (breakage.endsWith("passwd")) QVERIFY(QFile::link("/etc/passwd", target));
    if (breakage.endsWith("huge")) QVERIFY(test::writeBytes(target, test::pngHeader(20000, 20000)));
    if (breakage == "images folder out") {
      QVERIFY(QDir().rename(folder_ + "/images", dir_.filePath("elsewhere")));
      QVERIFY(QFile::link(dir_.filePath("elsewhere"), folder_ + "/images"));
    }
    const LoadResult loaded = RouteStorage::load(folder_);
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.error->toString(), folder_ + message);
  }

  void aLinkInsideTheFolderIsFollowed() {
    const QString image = folder_ + QStringLiteral("/images/0001.png");
    QVERIFY(QFile::remove(image));
    QVERIFY(QFile::link(QStringLiteral("0000.png"), image));
    const LoadResult loaded = RouteStorage::load(folder_);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    QCOMPARE(loaded.route->waypoints.size(), size_t(3));
  }

  void aBadCacheFileIsStaleAndRebuiltWithAWarning_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("problem");
    QTest::newRow("nested 50000 deep") << "nested"
                                       << "nested too deeply: more than 32 levels by line 5";
    QTest::newRow("FIFO") << "fifo"
                          << "is a FIFO (named pipe), not a regular file";
    QTest::newRow("link to /dev/zero") << "zero"
                                       << "it leads outside the route folder, to /dev/zero";
    QTest::newRow("gzip cut short") << "cut"
                                    << "is damaged gzip data (cut short)";
    QTest::newRow("link out of the folder") << "outside"
                                            << "it leads outside the route folder, to ";
  }

  void aBadCacheFileIsStaleAndRebuiltWithAWarning() {
    QFETCH(QString, breakage);
    QFETCH(QString, problem);
    LoadResult loaded = RouteStorage::load(folder_);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    const Route& route = *loaded.route;
    int calls = 0;
    FeatureCache cache(folder_, route.features, QStringLiteral("fake"), [&](const cv::Mat& image) {
      ++calls;
      return fakeFeatures(image);
    });
    QCOMPARE(cache.build(route), 3);
    const cv::Mat& image = route.waypoints[1].image;
    const QString file = folder_ + QLatin1Char('/') +
                         FeatureCache::relativeFileName(route.features, imageContentHash(image));
    QCOMPARE(cache.state(image), FeatureCache::State::Fresh);

    const QByteArray good = test::readAll(file);
    QVERIFY(QFile::remove(file));
    if (breakage == "nested") {
      QVERIFY(QFile::copy(test::reproducerFile("feature-cache/nested-50000.yml.gz"), file));
    } else if (breakage == "fifo") {
      QVERIFY(test::makeFifo(file));
    } else if (breakage == "zero") {
      QVERIFY(QFile::link("/dev/zero", file));
    } else if (breakage == "cut") {
      QVERIFY(test::writeBytes(file, good.left(good.size() / 2)));
    } else {
      // A cache file of this very image, but outside the route folder: not read.
      const QString outside = dir_.filePath(QStringLiteral("outside-%1.yml.gz").arg(count_));
      QVERIFY(test::writeBytes(outside, good));
      QVERIFY(QFile::link(outside, file));
      problem += QFileInfo(outside).canonicalFilePath();
    }

    QCOMPARE(cache.state(image), FeatureCache::State::Stale);
    const FeatureCache::Summary summary = FeatureCache::inspect(folder_, route);
    QCOMPARE(summary.cached, 2);
    QCOMPARE(summary.missing, 1);
    QCOMPARE(summary.damaged, QStringList{file + QStringLiteral(": ") + problem});

    QTest::ignoreMessage(
        QtWarningMsg,
        qPrintable(file + QStringLiteral(": the feature cache file cannot be used (") + problem +
                   QStringLiteral("); its features are computed again "
                                  "and the file rewritten")));
    const vision::FeatureSet set = cache.features(image);
    QCOMPARE(calls, 4);
    QCOMPARE(set.keypoints.size(), size_t(1));
    QCOMPARE(cache.state(image), FeatureCache::State::Fresh);
    QVERIFY(QFileInfo(file).isFile() && !QFileInfo(file).isSymLink());
  }

  void replayReferencesRebuildACacheFileNested50000Deep() {
    // What `retrace replay` does before it starts: the references of every waypoint, through the
    // cache. A crafted cache file killed it (signal 11); now that image's features are computed.
    const LoadResult loaded = RouteStorage::load(folder_);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    int computed = -1;
    QCOMPARE(homing::cachedReferences(folder_, *loaded.route, {}, &computed).size(), size_t(3));
    QCOMPARE(computed, 3);
    const QString file =
        folder_ + QLatin1Char('/') +
        FeatureCache::relativeFileName(loaded.route->features,
                                       imageContentHash(loaded.route->waypoints[2].image));
    QVERIFY(QFile::remove(file));
    QVERIFY(QFile::copy(test::reproducerFile("feature-cache/nested-50000.yml.gz"), file));
    QTest::ignoreMessage(QtWarningMsg,
                         qPrintable(file + QStringLiteral(": the feature cache file cannot be used "
                                                          "(nested too deeply: more than 32 "
                                                          "levels by line 5); its features are "
                                                          "computed again and the file "
                                                          "rewritten")));
    QCOMPARE(homing::cachedReferences(folder_, *loaded.route, {}, &computed).size(), size_t(3));
    QCOMPARE(computed, 1);
  }

  void aCacheFolderLinkedOutIsNotWritten() {
    const LoadResult loaded = RouteStorage::load(folder_);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    const QString outside = dir_.filePath(QStringLiteral("features-outside-%1").arg(count_));
    QVERIFY(QDir().mkdir(outside));
    QVERIFY(QFile::link(outside, folder_ + QStringLiteral("/features")));
    FeatureCache cache(folder_, loaded.route->features, QStringLiteral("fake"), fakeFeatures);
    QTest::ignoreMessage(QtWarningMsg,
                         QRegularExpression(QStringLiteral("the feature cache is not written: it "
                                                           "leads outside the route folder")));
    QCOMPARE(cache.features(loaded.route->waypoints[0].image).keypoints.size(), size_t(1));
    QVERIFY(QDir(outside).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty());
  }

 private:
  QTemporaryDir dir_;
  QString folder_;
  int count_ = 0;
};

QTEST_GUILESS_MAIN(TestRouteInput)
#include "tst_route_input.moc"
