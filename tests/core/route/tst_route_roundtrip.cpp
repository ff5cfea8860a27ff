// A saved route loads back exactly: every field, the pixels bit for bit, the poses to the double.
#include <QFileInfo>
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>
#include <cstring>
#include <filesystem>

#include "core/route/RouteJson.h"
#include "core/route/RouteStorage.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;

namespace {

/// The same double, bit for bit; JSON has one zero, so -0.0 comes back as 0.0 (an equal value).
bool bitIdentical(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0.0 && b == 0.0);
}

void comparePoses(const Pose2D& a, const Pose2D& b) {
  QVERIFY(bitIdentical(a.x_m, b.x_m));
  QVERIFY(bitIdentical(a.z_m, b.z_m));
  QVERIFY(bitIdentical(a.heading_deg, b.heading_deg));
}

}  // namespace

class TestRouteRoundTrip : public QObject {
  Q_OBJECT

 private slots:
  void saveThenLoadIsIdentical_data() {
    QTest::addColumn<int>("waypoints");
    QTest::addColumn<int>("width");
    QTest::addColumn<int>("height");
    QTest::addColumn<int>("channels");
    QTest::addColumn<bool>("withWorld");
    QTest::newRow("grey 64x48, 5 waypoints") << 5 << 64 << 48 << 1 << true;
    QTest::newRow("BGR 320x240, 3 waypoints") << 3 << 320 << 240 << 3 << true;
    QTest::newRow("one final waypoint, no world") << 1 << 64 << 48 << 1 << false;
  }

  void saveThenLoadIsIdentical() {
    QFETCH(int, waypoints);
    QFETCH(int, width);
    QFETCH(int, height);
    QFETCH(int, channels);
    QFETCH(bool, withWorld);
    QTemporaryDir dir;
    Route route = test::syntheticRoute(waypoints, width, height, channels);
    if (!withWorld) route.world.clear();
    const QString folder = dir.filePath(QStringLiteral("hall.retrace"));

    const SaveResult saved = RouteStorage::save(route, folder);
    QVERIFY2(saved.ok(), test::why(saved).constData());
    QCOMPARE(saved.imagesEncoded, waypoints);
    QCOMPARE(saved.imagesLinked, 0);
    QVERIFY(saved.notices.isEmpty());

    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    QVERIFY(loaded.notices.isEmpty());
    const Route& back = *loaded.route;
    QCOMPARE(back.name, route.name);
    QCOMPARE(back.created, route.created);
    QCOMPARE(back.created.toMSecsSinceEpoch(), route.created.toMSecsSinceEpoch());
    QCOMPARE(back.notes, route.notes);
    QVERIFY(back.camera == route.camera);
    QVERIFY(bitIdentical(back.camera.k1, route.camera.k1));
    QVERIFY(bitIdentical(back.camera.fx_px, route.camera.fx_px));
    QCOMPARE(back.features, route.features);
    QCOMPARE(back.teaching, route.teaching);
    QCOMPARE(back.world, route.world);
    QCOMPARE(back.waypoints.size(), route.waypoints.size());
    for (size_t i = 0; i < route.waypoints.size(); ++i) {
      const Waypoint& a = route.waypoints[i];
      const Waypoint& b = back.waypoints[i];
      QCOMPARE(b.kind, a.kind);
      comparePoses(b.odometry, a.odometry);
      QCOMPARE(b.groundTruth.has_value(), a.groundTruth.has_value());
      if (a.groundTruth) comparePoses(*b.groundTruth, *a.groundTruth);
      QVERIFY(bitIdentical(b.t_s, a.t_s));
      QCOMPARE(b.notes, a.notes);
      QCOMPARE(b.image.type(), a.image.type());
      QVERIFY(sameImage(b.image, a.image));
      QVERIFY(b.imageOrigin.has_value());
      QCOMPARE(b.imageOrigin->pixelSha1, imageContentHash(a.image));
    }
    QVERIFY(back == route);
  }

  void routeJsonHasTheDocumentedLayout() {
    QTemporaryDir dir;
    const Route route = test::syntheticRoute(3);
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(route, folder).ok());
    const QJsonObject json = test::readJsonObject(folder + QStringLiteral("/route.json"));
    QCOMPARE(json.value("format").toString(), QStringLiteral("retrace-route"));
    QCOMPARE(json.value("version").toInt(), 1);
    QCOMPARE(json.value("created").toString(), QStringLiteral("2024-05-01T12:34:56.789Z"));
    QCOMPARE(json.value("features").toString(), QStringLiteral("sift"));
    QCOMPARE(json.value("camera").toObject().value("width").toInt(), 64);
    const QJsonArray waypoints = json.value("waypoints").toArray();
    QCOMPARE(waypoints.size(), 3);
    QCOMPARE(waypoints[2].toObject().value("kind").toString(), QStringLiteral("final"));
    QCOMPARE(waypoints[1].toObject().value("kind").toString(), QStringLiteral("stop"));
    QCOMPARE(waypoints[2].toObject().value("image").toString(), QStringLiteral("images/0002.png"));
    QVERIFY(waypoints[0].toObject().contains("ground_truth"));
    QVERIFY(!waypoints[1].toObject().contains("ground_truth"));
    for (int i = 0; i < 3; ++i) {
      QVERIFY(QFileInfo(folder + QStringLiteral("/images/000%1.png").arg(i)).isFile());
    }
    // Nothing else beside the route: no temporary or backup folder survives a good save.
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::Hidden | QDir::NoDotAndDotDot),
             QStringList{QStringLiteral("r.retrace")});
  }

  void folderMayBeGivenWithATrailingSlashOrAsItsRouteJson() {
    QTemporaryDir dir;
    const Route route = test::syntheticRoute(2);
    QVERIFY(RouteStorage::save(route, dir.filePath(QStringLiteral("a.retrace/"))).ok());
    const LoadResult loaded = RouteStorage::load(dir.filePath(QStringLiteral("a.retrace/")));
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    QVERIFY(*loaded.route == route);
    const LoadResult byFile =
        RouteStorage::load(dir.filePath(QStringLiteral("a.retrace/route.json")));
    QVERIFY2(byFile.ok(), test::why(byFile).constData());
    QVERIFY(*byFile.route == route);
  }

  void savingAgainLinksUnchangedImagesAndEncodesChangedOnes() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(4), folder).ok());
    Route route = *RouteStorage::load(folder).route;
    route.waypoints[1].image = test::patternImage(64, 48, 99);
    std::swap(route.waypoints[0].image, route.waypoints[2].image);  // reordered, still unchanged
    route.name = QStringLiteral("renamed");

    const SaveResult saved = RouteStorage::save(route, folder);
    QVERIFY2(saved.ok(), test::why(saved).constData());
    QCOMPARE(saved.imagesEncoded, 1);
    QCOMPARE(saved.imagesLinked, 3);
    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY(loaded.ok());
    QVERIFY(*loaded.route == route);

    // After adopting the new files, a third save of the same route encodes nothing.
    RouteStorage::adoptSavedImages(route, saved);
    const SaveResult again = RouteStorage::save(route, folder);
    QVERIFY(again.ok());
    QCOMPARE(again.imagesEncoded, 0);
    QCOMPARE(again.imagesLinked, 4);
    QVERIFY(*RouteStorage::load(folder).route == route);
  }

  void saveAsCopiesTheFilesSoThatNoTwoRoutesShareOne() {
    QTemporaryDir dir;
    const QString a = dir.filePath(QStringLiteral("a.retrace"));
    const QString b = dir.filePath(QStringLiteral("b.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(3), a).ok());
    const Route route = *RouteStorage::load(a).route;
    const SaveResult saved = RouteStorage::save(route, b);
    QVERIFY(saved.ok());
    QCOMPARE(saved.imagesLinked, 3);  // reused, not encoded again
    QCOMPARE(saved.imagesEncoded, 0);
    for (const QString& folder : {a, b}) {
      const QString png = folder + QStringLiteral("/images/0001.png");
      QCOMPARE(std::filesystem::hard_link_count(QFile::encodeName(png).toStdString()),
               std::uintmax_t(1));
    }
    QVERIFY(*RouteStorage::load(b).route == route);
  }

  void anOriginWhoseFileChangedIsNotTrusted() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(2), folder).ok());
    const Route route = *RouteStorage::load(folder).route;
    // Someone replaced the file on disk after it was loaded: the save must encode the pixels in
    // memory, not link the foreign file.
    const QString other = dir.filePath(QStringLiteral("other.retrace"));
    QVERIFY(RouteStorage::save(test::syntheticRoute(3), other).ok());
    QFile::remove(folder + QStringLiteral("/images/0000.png"));
    QVERIFY(QFile::copy(other + QStringLiteral("/images/0001.png"),
                        folder + QStringLiteral("/images/0000.png")));
    const QString copy = dir.filePath(QStringLiteral("copy.retrace"));
    const SaveResult saved = RouteStorage::save(route, copy);
    QVERIFY(saved.ok());
    QCOMPARE(saved.imagesEncoded, 1);
    QVERIFY(*RouteStorage::load(copy).route == route);
  }

  void aRouteThatBreaksARuleIsNotSaved_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("message");
    QTest::newRow("image size") << "size"
                                << "waypoints[1].image: the image is 32x24";
    QTest::newRow("no waypoints") << "empty"
                                  << "waypoints: the route has no waypoints";
    QTest::newRow("final not last") << "final"
                                    << "waypoints[0].kind: only the last waypoint";
    QTest::newRow("NaN pose") << "nan"
                              << "waypoints[2].odometry.x_m: must be a finite number";
    QTest::newRow("no name") << "name"
                             << "name: the route has no name";
    QTest::newRow("array in teaching") << "teaching"
                                       << "teaching.bad: expected a number";
  }

  void aRouteThatBreaksARuleIsNotSaved() {
    QFETCH(QString, breakage);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    const Route good = test::syntheticRoute(3);
    QVERIFY(RouteStorage::save(good, folder).ok());
    Route bad = good;
    if (breakage == "size") bad.waypoints[1].image = test::patternImage(32, 24, 1);
    if (breakage == "empty") bad.waypoints.clear();
    if (breakage == "final") bad.waypoints[0].kind = WaypointKind::Final;
    if (breakage == "nan") bad.waypoints[2].odometry.x_m = std::nan("");
    if (breakage == "name") bad.name = QStringLiteral("  ");
    if (breakage == "teaching") bad.teaching.insert(QStringLiteral("bad"), QJsonArray{1, 2});
    const SaveResult saved = RouteStorage::save(bad, folder);
    QVERIFY(!saved.ok());
    const QString text = saved.error->toString();
    QVERIFY2(text.contains(message), qPrintable(text));
    QVERIFY2(text.startsWith(QDir::cleanPath(folder)), qPrintable(text));
    QVERIFY(*RouteStorage::load(folder).route == good);
  }

  void kindNamesRoundTrip() {
    for (WaypointKind kind :
         {WaypointKind::Intermediate, WaypointKind::Stop, WaypointKind::Final}) {
      QCOMPARE(parseWaypointKind(waypointKindName(kind)), kind);
    }
    QVERIFY(!parseWaypointKind(QStringLiteral("Final")).has_value());
  }

  void taughtLengthFollowsTheOdometry() {
    Route route = test::syntheticRoute(3);
    route.waypoints[0].odometry = Pose2D{0.0, 0.0, 0.0};
    route.waypoints[1].odometry = Pose2D{3.0, 4.0, 10.0};
    route.waypoints[2].odometry = Pose2D{3.0, 5.5, 90.0};
    QCOMPARE(route.taughtLength_m(), 6.5);
    QCOMPARE(route.count(WaypointKind::Stop), 1);
  }
};

QTEST_GUILESS_MAIN(TestRouteRoundTrip)
#include "tst_route_roundtrip.moc"
