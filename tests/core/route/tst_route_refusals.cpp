// Every kind of broken route folder is refused with one line naming the file, the field and the
// problem.
#include <QJsonArray>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/imgcodecs.hpp>

#include "core/route/RouteStorage.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;

namespace {

QJsonObject waypoint(const QJsonObject& json, int i) {
  return json.value("waypoints").toArray().at(i).toObject();
}

QJsonObject withWaypoint(QJsonObject json, int i, const QJsonObject& w) {
  QJsonArray array = json.value("waypoints").toArray();
  array.replace(i, w);
  json.insert("waypoints", array);
  return json;
}

QByteArray encodePng(const cv::Mat& image) {
  std::vector<uchar> png;
  cv::imencode(".png", image, png);
  return QByteArray(reinterpret_cast<const char*>(png.data()), qsizetype(png.size()));
}

/// Breaks the saved route in `folder` the way `breakage` names.
void breakRoute(const QString& folder, const QString& breakage) {
  const QString jsonPath = folder + QStringLiteral("/route.json");
  QJsonObject json = test::readJsonObject(jsonPath);
  const QByteArray bytes = test::readAll(jsonPath);
  auto put = [&](const QJsonObject& o) { QVERIFY(test::writeJsonObject(jsonPath, o)); };

  if (breakage == "truncated") {
    QVERIFY(test::writeAll(jsonPath, bytes.left(bytes.size() / 2)));
  } else if (breakage == "not an object") {
    QVERIFY(test::writeAll(jsonPath, "[1, 2, 3]"));
  } else if (breakage == "no route.json") {
    QVERIFY(QFile::remove(jsonPath));
  } else if (breakage == "no folder") {
    QVERIFY(QDir(folder).removeRecursively());
  } else if (breakage == "wrong format") {
    json.insert("format", "retrace-world");
    put(json);
  } else if (breakage == "wrong version") {
    json.insert("version", 2);
    put(json);
  } else if (breakage == "missing image") {
    QVERIFY(QFile::remove(folder + QStringLiteral("/images/0001.png")));
  } else if (breakage == "unreadable image") {
    QVERIFY(test::writeAll(folder + QStringLiteral("/images/0001.png"), "not a png at all"));
  } else if (breakage == "16-bit image") {
    cv::Mat deep(48, 64, CV_16UC1, cv::Scalar(1000));
    QVERIFY(test::writeAll(folder + QStringLiteral("/images/0002.png"), encodePng(deep)));
  } else if (breakage == "image size mismatch") {
    QVERIFY(test::writeAll(folder + QStringLiteral("/images/0002.png"),
                           encodePng(test::patternImage(32, 24, 2))));
  } else if (breakage == "out of order") {
    QJsonArray array = json.value("waypoints").toArray();
    const QJsonValue second = array[1];
    array.replace(1, array[2]);
    array.replace(2, second);
    json.insert("waypoints", array);
    put(json);
  } else if (breakage == "final not last") {
    QJsonObject w = waypoint(json, 0);
    w.insert("kind", "final");
    put(withWaypoint(json, 0, w));
  } else if (breakage == "unknown kind") {
    QJsonObject w = waypoint(json, 3);
    w.insert("kind", "foo");
    put(withWaypoint(json, 3, w));
  } else if (breakage == "unknown key") {
    json.insert("colour", "blue");
    put(json);
  } else if (breakage == "unknown nested key") {
    QJsonObject w = waypoint(json, 2);
    QJsonObject odometry = w.value("odometry").toObject();
    odometry.insert("y_m", 0.0);
    w.insert("odometry", odometry);
    put(withWaypoint(json, 2, w));
  } else if (breakage == "string for a number") {
    QJsonObject w = waypoint(json, 0);
    QJsonObject odometry = w.value("odometry").toObject();
    odometry.insert("x_m", "1.5");
    w.insert("odometry", odometry);
    put(withWaypoint(json, 0, w));
  } else if (breakage == "fractional width") {
    QJsonObject camera = json.value("camera").toObject();
    camera.insert("width", 64.5);
    json.insert("camera", camera);
    put(json);
  } else if (breakage == "missing key") {
    QJsonObject w = waypoint(json, 1);
    w.remove("t_s");
    put(withWaypoint(json, 1, w));
  } else if (breakage == "empty waypoints") {
    json.insert("waypoints", QJsonArray());
    put(json);
  } else if (breakage == "negative timestamp") {
    QJsonObject w = waypoint(json, 0);
    w.insert("t_s", -1.0);
    put(withWaypoint(json, 0, w));
  } else if (breakage == "decreasing timestamp") {
    QJsonObject w = waypoint(json, 2);
    w.insert("t_s", 0.5);
    put(withWaypoint(json, 2, w));
  } else if (breakage == "image outside the folder") {
    QJsonObject w = waypoint(json, 1);
    w.insert("image", "../elsewhere.png");
    put(withWaypoint(json, 1, w));
  } else if (breakage == "unknown features") {
    json.insert("features", "surf");
    put(json);
  } else if (breakage == "bad created") {
    json.insert("created", "yesterday");
    put(json);
  } else if (breakage == "zero focal length") {
    QJsonObject camera = json.value("camera").toObject();
    camera.insert("fx_px", 0);
    json.insert("camera", camera);
    put(json);
  } else if (breakage == "waypoint not an object") {
    QJsonArray array = json.value("waypoints").toArray();
    array.replace(1, 42);
    json.insert("waypoints", array);
    put(json);
  } else {
    QFAIL(qPrintable(QStringLiteral("unknown breakage ") + breakage));
  }
}

}  // namespace

class TestRouteRefusals : public QObject {
  Q_OBJECT

 private slots:
  void brokenRouteIsRefused_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("file");  // relative to the route folder; empty: the folder
    QTest::addColumn<QString>("message");
    const QString json = QStringLiteral("/route.json");
    QTest::newRow("truncated route.json") << "truncated" << json << ": not valid JSON at line ";
    QTest::newRow("not an object") << "not an object" << json << ": expected a JSON object";
    QTest::newRow("no route.json") << "no route.json" << json << ": the file does not exist";
    QTest::newRow("no folder") << "no folder"
                               << ""
                               << ": the route folder does not exist";
    QTest::newRow("wrong format") << "wrong format" << json
                                  << ": format: expected \"retrace-route\", got \"retrace-world\"";
    QTest::newRow("wrong version")
        << "wrong version" << json
        << ": version: version 2 is not supported; this build reads version 1";
    QTest::newRow("missing image") << "missing image" << json
                                   << ": waypoints[1].image: the image file \"images/0001.png\" "
                                      "does not exist";
    QTest::newRow("unreadable image") << "unreadable image"
                                      << "/images/0001.png"
                                      << ": waypoints[1].image: not a readable image";
    QTest::newRow("16-bit image") << "16-bit image"
                                  << "/images/0002.png"
                                  << ": waypoints[2].image: expected an 8-bit grey or BGR image";
    QTest::newRow("image size mismatch")
        << "image size mismatch"
        << "/images/0002.png"
        << ": waypoints[2].image: the image is 32x24 but the camera is 64x48";
    QTest::newRow("waypoints out of order")
        << "out of order" << json << ": waypoints[1].index: expected 1, got 2";
    QTest::newRow("final not last")
        << "final not last" << json
        << ": waypoints[0].kind: only the last waypoint (waypoint 5) may be "
           "\"final\"";
    QTest::newRow("unknown kind")
        << "unknown kind" << json
        << ": waypoints[3].kind: expected \"intermediate\", \"stop\" or \"final\", got \"foo\"";
    QTest::newRow("unknown key") << "unknown key" << json << ": colour: unknown key";
    QTest::newRow("unknown nested key")
        << "unknown nested key" << json << ": waypoints[2].odometry.y_m: unknown key";
    QTest::newRow("wrong type") << "string for a number" << json
                                << ": waypoints[0].odometry.x_m: expected a number, got a "
                                   "string (\"1.5\")";
    QTest::newRow("fractional width")
        << "fractional width" << json << ": camera.width: expected a whole number, got 64.5";
    QTest::newRow("missing key") << "missing key" << json
                                 << ": waypoints[1].t_s: required key is missing";
    QTest::newRow("empty waypoints")
        << "empty waypoints" << json << ": waypoints: the route has no waypoints";
    QTest::newRow("negative timestamp")
        << "negative timestamp" << json << ": waypoints[0].t_s: expected a time of 0 s or later";
    QTest::newRow("decreasing timestamp")
        << "decreasing timestamp" << json
        << ": waypoints[2].t_s: 0.5 s is earlier than the 2.6 s of waypoint 2";
    QTest::newRow("image outside the folder")
        << "image outside the folder" << json
        << ": waypoints[1].image: expected a relative path inside the route folder";
    QTest::newRow("unknown features") << "unknown features" << json
                                      << ": features: expected \"sift\", \"orb\" or \"akaze\", "
                                         "got \"surf\"";
    QTest::newRow("bad created") << "bad created" << json
                                 << ": created: expected an ISO 8601 date and time";
    QTest::newRow("zero focal length")
        << "zero focal length" << json << ": camera.fx_px: must be positive, got 0";
    QTest::newRow("waypoint not an object")
        << "waypoint not an object" << json << ": waypoints[1]: expected an object, got a number";
  }

  void brokenRouteIsRefused() {
    QFETCH(QString, breakage);
    QFETCH(QString, file);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("broken.retrace"));
    const SaveResult saved = RouteStorage::save(test::syntheticRoute(5), folder);
    QVERIFY2(saved.ok(), test::why(saved).constData());
    QVERIFY(RouteStorage::load(folder).ok());
    breakRoute(folder, breakage);
    if (QTest::currentTestFailed()) return;

    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY(!loaded.ok());
    QVERIFY(loaded.error.has_value());
    const QString line = loaded.error->toString();
    QVERIFY2(!line.contains(QLatin1Char('\n')), qPrintable(line));
    QVERIFY2(line.startsWith(folder + file + QStringLiteral(": ")), qPrintable(line));
    QVERIFY2(line.contains(message), qPrintable(line));
    QCOMPARE(loaded.error->file, folder + file);
  }
};

QTEST_GUILESS_MAIN(TestRouteRefusals)
#include "tst_route_refusals.moc"
