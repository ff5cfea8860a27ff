// Writing a world and loading it again gives the same world: nothing is lost or altered by the
// writer, for the built-in worlds and for a world that sets every optional key.
#include <QDir>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hardware/sim/WorldLoader.h"
#include "tests/support/RetraceProcess.h"

using namespace retrace::sim;

namespace {

std::optional<World> reload(const World& world, const QString& baseDir, WorldError* error) {
  const QByteArray text = QJsonDocument(worldToJson(world, baseDir)).toJson();
  return loadWorldFromJson(text, world.sourcePath, baseDir, error);
}

}  // namespace

class TestWorldRoundTrip : public QObject {
  Q_OBJECT

 private slots:
  void builtinWorldSurvivesWriteAndLoad_data() {
    QTest::addColumn<QString>("world");
    for (const QString& name : builtinWorldNames()) {
      QTest::newRow(qPrintable(name)) << QStringLiteral("builtin:") + name;
    }
    QTest::newRow("valid-room") << retrace::test::sourceDir() +
                                       "/tests/data/worlds/valid-room.json";
  }

  void builtinWorldSurvivesWriteAndLoad() {
    QFETCH(QString, world);
    WorldError error;
    const auto loaded = loadWorld(world, &error);
    QVERIFY2(loaded, qPrintable(error.message()));
    const auto again = reload(*loaded, QString(), &error);
    QVERIFY2(again, qPrintable(error.message()));
    QVERIFY(*again == *loaded);
  }

  void everyOptionalKeySurvives() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString photo = dir.filePath(QStringLiteral("poster.jpg"));
    QVERIFY(cv::imwrite(photo.toStdString(), cv::Mat(40, 60, CV_8UC3, cv::Scalar(10, 200, 90))));

    WorldError error;
    auto base =
        loadWorld(retrace::test::sourceDir() + "/tests/data/worlds/valid-room.json", &error);
    QVERIFY2(base, qPrintable(error.message()));
    World world = *base;
    world.sourcePath = dir.filePath(QStringLiteral("changed.json"));
    world.seed = 4000000000u;
    world.camera = {640, 480, 90.5, 70.25, 0.3, 0.0, 0.4, -0.12, true, 12.5, -3.25};
    world.robot = {0.8, 0.5, 45, 200, 0.1, 0.02, 0.3, 0.25};
    world.ceiling = {3.1, {TextureKind::Noise, 77, {}, 0.75, -1}};
    world.floor.texture = {TextureKind::Image, 5, photo, 2.0, -1};
    world.walls[1].texture.tile_m = 0.3333333333333333;
    world.walls[2].height_m = 3.05;
    world.boxes[0].yaw_deg = -33.3;
    world.actors[0] = {"person", {{0.5, 0.5}, {2, 3}, {5.5, 0.7}},      0.7, 1.25, false, 0.3,
                       1.6,      {TextureKind::Posters, 9, {}, 0.0, -1}};
    world.doors[0].opens_at_s = -1.0;
    world.doors[0].height_m = 2.0;
    world.doors[0].texture = {TextureKind::Paint, 12, {}, 0.0, -1};
    world.lighting.push_back({61.5, 1.3});
    world.markers.push_back({-1.0, 2.5, 7.0, 0.05});
    world.route->start.heading_deg = -135.0;

    // With baseDir the image path is written relative to it and resolved again on loading.
    const QJsonObject json = worldToJson(world, dir.path());
    QCOMPARE(json.value("floor").toObject().value("texture").toObject().value("path").toString(),
             QStringLiteral("poster.jpg"));
    auto again = reload(world, dir.path(), &error);
    QVERIFY2(again, qPrintable(error.message()));
    QVERIFY(again->camera == world.camera);
    QVERIFY(again->robot == world.robot);
    QVERIFY(again->floor == world.floor);
    QVERIFY(again->ceiling == world.ceiling);
    QVERIFY(again->walls == world.walls);
    QVERIFY(again->actors == world.actors);
    QVERIFY(again->doors == world.doors);
    QVERIFY(again->lighting == world.lighting);
    QVERIFY(again->markers == world.markers);
    QVERIFY(*again == world);

    // Without baseDir the image path is absolute.
    again = reload(world, QString(), &error);
    QVERIFY2(again, qPrintable(error.message()));
    QVERIFY(*again == world);
  }

  void writtenWorldHasTheFormatHeader() {
    const auto world = loadWorld(QStringLiteral("builtin:homing-arena"));
    QVERIFY(world);
    const QJsonObject json = worldToJson(*world);
    QCOMPARE(json.value("format").toString(), QStringLiteral("retrace-world"));
    QCOMPARE(json.value("version").toInt(), 1);
    QCOMPARE(json.value("name").toString(), world->name);
  }
};

QTEST_GUILESS_MAIN(TestWorldRoundTrip)
#include "tst_world_roundtrip.moc"
