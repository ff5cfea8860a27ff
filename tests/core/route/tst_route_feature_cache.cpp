// The feature cache: built on first use, reused while fresh (the extractor is not called again),
// rebuilt when the image, the feature type or the extractor's parameters change, and kept across
// saves of the route.
#include <QDirIterator>
#include <QTemporaryDir>
#include <QTest>

#include "core/homing/CachedReferences.h"
#include "core/route/FeatureCache.h"
#include "core/route/RouteStorage.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;

namespace {

/// A stand-in extractor whose output depends on every pixel it samples: a keypoint per bright
/// cell with a float descriptor of the cell's pixels. Counts its calls.
struct CountingExtractor {
  int calls = 0;
  vision::FeatureSet operator()(const cv::Mat& image) {
    ++calls;
    cv::Mat grey;
    if (image.channels() == 3) {
      cv::extractChannel(image, grey, 1);
    } else {
      grey = image;
    }
    vision::FeatureSet set;
    std::vector<float> rows;
    for (int y = 4; y + 4 < grey.rows; y += 8) {
      for (int x = 4; x + 4 < grey.cols; x += 8) {
        const uchar v = grey.at<uchar>(y, x);
        if (v < 100) continue;
        set.keypoints.emplace_back(cv::Point2f(x + v / 255.0f, float(y) / 3.0f), 7.5f,
                                   float(v) * 1.4f, v / 1000.0f, v % 4, int(v) - 200);
        for (int k = 0; k < 8; ++k) rows.push_back(float(grey.at<uchar>(y - 4 + k, x)) / 7.0f);
      }
    }
    if (!set.keypoints.empty()) {
      set.descriptors = cv::Mat(int(set.keypoints.size()), 8, CV_32F, rows.data()).clone();
    }
    return set;
  }
};

FeatureCache::Compute counting(CountingExtractor& extractor) {
  return [&extractor](const cv::Mat& image) { return extractor(image); };
}

void compareFeatures(const vision::FeatureSet& a, const vision::FeatureSet& b) {
  QCOMPARE(a.type, b.type);
  QCOMPARE(a.keypoints.size(), b.keypoints.size());
  for (size_t i = 0; i < a.keypoints.size(); ++i) {
    const cv::KeyPoint& p = a.keypoints[i];
    const cv::KeyPoint& q = b.keypoints[i];
    QCOMPARE(p.pt.x, q.pt.x);
    QCOMPARE(p.pt.y, q.pt.y);
    QCOMPARE(p.size, q.size);
    QCOMPARE(p.angle, q.angle);
    QCOMPARE(p.response, q.response);
    QCOMPARE(p.octave, q.octave);
    QCOMPARE(p.class_id, q.class_id);
  }
  QCOMPARE(a.descriptors.type(), b.descriptors.type());
  QVERIFY(sameImage(a.descriptors, b.descriptors));
}

int cacheFiles(const QString& folder) {
  int n = 0;
  QDirIterator it(folder + QStringLiteral("/features"), {QStringLiteral("*.yml.gz")}, QDir::Files,
                  QDirIterator::Subdirectories);
  while (it.hasNext()) {
    it.next();
    ++n;
  }
  return n;
}

}  // namespace

class TestRouteFeatureCache : public QObject {
  Q_OBJECT

 private slots:
  void builtOnFirstUseAndReusedWhileFresh() {
    QTemporaryDir dir;
    const cv::Mat image = test::patternImage(64, 48, 3);
    CountingExtractor extractor;
    vision::FeatureSet first;
    {
      FeatureCache cache(dir.path(), vision::FeatureType::Sift, "contrast=0.04",
                         counting(extractor));
      QCOMPARE(cache.state(image), FeatureCache::State::Missing);
      first = cache.features(image);
      QCOMPARE(extractor.calls, 1);
      QVERIFY(!first.empty());
      QCOMPARE(cache.state(image), FeatureCache::State::Fresh);
    }
    // Another run (a new cache object) reads the file instead of extracting.
    FeatureCache cache(dir.path(), vision::FeatureType::Sift, "contrast=0.04", counting(extractor));
    const vision::FeatureSet again = cache.features(image);
    QCOMPARE(extractor.calls, 1);
    QCOMPARE(cache.loadedCount(), 1);
    QCOMPARE(cache.computedCount(), 0);
    compareFeatures(again, first);
    QVERIFY(QFileInfo::exists(
        dir.path() + QLatin1Char('/') +
        FeatureCache::relativeFileName(vision::FeatureType::Sift, imageContentHash(image))));
  }

  void rebuiltWhenStale_data() {
    QTest::addColumn<QString>("change");
    QTest::addColumn<int>("stateBefore");  // FeatureCache::State of the changed lookup
    QTest::newRow("image changed") << "image" << int(FeatureCache::State::Missing);
    QTest::newRow("feature type differs") << "type" << int(FeatureCache::State::Missing);
    QTest::newRow("parameters differ") << "parameters" << int(FeatureCache::State::Stale);
    QTest::newRow("file corrupt") << "corrupt" << int(FeatureCache::State::Stale);
  }

  void rebuiltWhenStale() {
    QFETCH(QString, change);
    QFETCH(int, stateBefore);
    QTemporaryDir dir;
    cv::Mat image = test::patternImage(64, 48, 5, 3);
    CountingExtractor extractor;
    FeatureCache original(dir.path(), vision::FeatureType::Sift, "a", counting(extractor));
    original.features(image);
    QCOMPARE(extractor.calls, 1);

    vision::FeatureType type = vision::FeatureType::Sift;
    QString parameters = QStringLiteral("a");
    if (change == "image") image.at<cv::Vec3b>(10, 10)[0] ^= 1;
    if (change == "type") type = vision::FeatureType::Orb;
    if (change == "parameters") parameters = QStringLiteral("b");
    if (change == "corrupt") {
      QVERIFY(test::writeAll(dir.path() + QLatin1Char('/') +
                                 FeatureCache::relativeFileName(type, imageContentHash(image)),
                             "\x1f\x8b garbage"));
    }
    FeatureCache cache(dir.path(), type, parameters, counting(extractor));
    QCOMPARE(int(cache.state(image)), stateBefore);
    const vision::FeatureSet rebuilt = cache.features(image);
    QCOMPARE(extractor.calls, 2);
    QCOMPARE(rebuilt.type, type);
    QCOMPARE(cache.state(image), FeatureCache::State::Fresh);
    compareFeatures(rebuilt, [&] {
      vision::FeatureSet expected = CountingExtractor()(image);
      expected.type = type;
      return expected;
    }());
    // Fresh now: a third lookup reads the rewritten file.
    cache.features(image);
    QCOMPARE(extractor.calls, 2);
  }

  void imageWithoutFeaturesIsCachedToo() {
    QTemporaryDir dir;
    const cv::Mat dark(48, 64, CV_8UC1, cv::Scalar(10));
    CountingExtractor extractor;
    FeatureCache cache(dir.path(), vision::FeatureType::Akaze, "", counting(extractor));
    QVERIFY(cache.features(dark).empty());
    QVERIFY(cache.features(dark).empty());
    QCOMPARE(extractor.calls, 1);
  }

  void buildCoversARouteAndSurvivesSavingItReordered() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(4), folder).ok());
    Route route = *RouteStorage::load(folder).route;
    QCOMPARE(FeatureCache::inspect(folder, route).cached, 0);
    QCOMPARE(FeatureCache::inspect(folder, route).missing, 4);

    CountingExtractor extractor;
    {
      FeatureCache cache(folder, route.features, "p", counting(extractor));
      QCOMPARE(cache.build(route), 4);
      QCOMPARE(cache.build(route), 0);
    }
    FeatureCache::Summary summary = FeatureCache::inspect(folder, route);
    QCOMPARE(summary.cached, 4);
    QCOMPARE(summary.parameters, QStringList{QStringLiteral("p")});

    // Edit: drop one waypoint, reorder the rest, save over the folder.
    route.waypoints.erase(route.waypoints.begin() + 1);
    std::swap(route.waypoints[0], route.waypoints[1]);
    route.waypoints[0].kind = WaypointKind::Intermediate;
    route.waypoints[1].kind = WaypointKind::Intermediate;
    route.waypoints[1].t_s = route.waypoints[0].t_s;
    QVERIFY(RouteStorage::save(route, folder).ok());
    const Route reloaded = *RouteStorage::load(folder).route;
    QCOMPARE(FeatureCache::inspect(folder, reloaded).cached, 3);
    QCOMPARE(cacheFiles(folder), 3);  // the dropped image's features went with it
    FeatureCache cache(folder, route.features, "p", counting(extractor));
    QCOMPARE(cache.build(reloaded), 0);
    QCOMPARE(extractor.calls, 4);
  }

  void replayReferencesComeFromTheCacheOnTheSecondRun() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(3), folder).ok());
    const Route route = *RouteStorage::load(folder).route;
    int computed = -1;
    const auto first = homing::cachedReferences(folder, route, {}, &computed);
    QCOMPARE(computed, 3);
    QCOMPARE(first.size(), size_t(3));
    const auto second = homing::cachedReferences(folder, route, {}, &computed);
    QCOMPARE(computed, 0);
    for (size_t i = 0; i < first.size(); ++i) {
      QCOMPARE(second[i].points(), first[i].points());
      QCOMPARE(second[i].imageSize(), route.waypoints[i].image.size());
    }
    // Other extractor settings make the files stale: computed again.
    vision::FeatureExtractorParams other;
    other.siftContrastThreshold = 0.02;
    homing::cachedReferences(folder, route, other, &computed);
    QCOMPARE(computed, 3);
  }
};

QTEST_GUILESS_MAIN(TestRouteFeatureCache)
#include "tst_route_feature_cache.moc"
