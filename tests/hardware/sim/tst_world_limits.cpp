// The world loader refuses worlds beyond the documented limits (docs/world-format.md, "Limits")
// and accepts them at the limit.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hardware/sim/WorldLimits.h"
#include "hardware/sim/WorldLoader.h"

using namespace retrace::sim;

namespace {

/// A small valid world (a 6 × 4 m room) with `count` elements in the list `key`.
QByteArray worldWith(const QString& key, int count) {
  QJsonObject world{
      {"format", "retrace-world"},
      {"version", 1},
      {"name", "limits"},
      // Camera and robot as in tests/data/worlds/valid-room.json.
      {"camera", QJsonObject{{"width", 320},
                             {"height", 240},
                             {"hfov_deg", 62.2},
                             {"vfov_deg", 46.4},
                             {"height_m", 0.45},
                             {"noise_sigma", 2.0}}},
      {"robot", QJsonObject{{"max_speed_mps", 1.2},
                            {"max_accel_mps2", 1.0},
                            {"max_turn_dps", 90},
                            {"latency_s", 0.05},
                            {"odometry_noise", 0.01}}},
  };
  auto wall = [](double x0, double z0, double x1, double z1) {
    return QJsonObject{{"from", QJsonArray{x0, z0}},
                       {"to", QJsonArray{x1, z1}},
                       {"texture", QJsonObject{{"kind", "paint"}, {"seed", 1}}}};
  };
  QJsonArray walls{wall(0, 0, 6, 0), wall(6, 0, 6, 4), wall(6, 4, 0, 4), wall(0, 4, 0, 0)};
  QJsonArray list;
  for (int i = 0; i < count; ++i) {
    const double x = 0.5 + 5.0 * i / std::max(count, 1);
    if (key == "walls") list.append(wall(x, 1, x, 1.5));
    if (key == "boxes")
      list.append(QJsonObject{{"center", QJsonArray{x, 2}},
                              {"size_m", QJsonArray{0.001, 0.001, 0.5}},
                              {"texture", QJsonObject{{"kind", "noise"}, {"seed", i}}}});
    if (key == "markers") list.append(QJsonObject{{"at", QJsonArray{x, 1.0, 2.0}}});
    if (key == "lighting") list.append(QJsonObject{{"t_s", i}, {"gain", 1.0}});
  }
  if (key == "walls") {
    for (const auto& w : list) walls.append(w);
    // The room's four walls count too: `count` walls in all.
    while (walls.size() > count) walls.removeLast();
  } else {
    world.insert(key, list);
  }
  world.insert("walls", walls);
  return QJsonDocument(world).toJson(QJsonDocument::Compact);
}

}  // namespace

class TestWorldLimits : public QObject {
  Q_OBJECT

 private slots:
  void listsAtTheLimitLoadAndBeyondItAreRefused_data() {
    QTest::addColumn<QString>("key");
    QTest::addColumn<int>("limit");
    QTest::newRow("walls") << "walls" << WorldLimits::kWalls;
    QTest::newRow("boxes") << "boxes" << WorldLimits::kBoxes;
    QTest::newRow("markers") << "markers" << WorldLimits::kMarkers;
    QTest::newRow("lighting") << "lighting" << WorldLimits::kLightingKeys;
  }

  void listsAtTheLimitLoadAndBeyondItAreRefused() {
    QFETCH(QString, key);
    QFETCH(int, limit);
    WorldError error;
    const auto atLimit = loadWorldFromJson(worldWith(key, limit), "big.json", ".", &error);
    QVERIFY2(atLimit, qPrintable(error.message()));

    QVERIFY(!loadWorldFromJson(worldWith(key, limit + 1), "big.json", ".", &error));
    QCOMPARE(error.file, QStringLiteral("big.json"));
    QCOMPARE(error.path, key);
    QVERIFY2(error.problem.contains(QStringLiteral("%1 elements").arg(limit + 1)),
             qPrintable(error.message()));
    QVERIFY2(error.problem.contains(QStringLiteral("at most %1").arg(limit)),
             qPrintable(error.message()));
  }

  void twentyThousandWallsAreRefusedQuickly() {
    // The world of the issue: it rendered for minutes in gigabytes; now it never gets that far.
    WorldError error;
    QVERIFY(!loadWorldFromJson(worldWith("walls", 20000), "huge.json", ".", &error));
    QCOMPARE(error.message(),
             QStringLiteral("huge.json: walls: 20000 elements, more than a world may have (at most "
                            "%1; see \"Limits\" in docs/world-format.md)")
                 .arg(WorldLimits::kWalls));
  }

  void tooManyImageTexturesAreRefused() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    QVERIFY(cv::imwrite((dir.path() + "/photo.png").toStdString(),
                        cv::Mat(32, 32, CV_8UC1, cv::Scalar(128))));
    QJsonObject world = QJsonDocument::fromJson(worldWith("walls", 4)).object();
    QJsonArray boxes;
    for (int i = 0; i <= WorldLimits::kImageTextures; ++i) {
      boxes.append(QJsonObject{{"center", QJsonArray{1 + 0.01 * i, 2}},
                               {"size_m", QJsonArray{0.001, 0.001, 0.5}},
                               {"texture", QJsonObject{{"kind", "image"}, {"path", "photo.png"}}}});
    }
    world.insert("boxes", boxes);
    WorldError error;
    QVERIFY(!loadWorldFromJson(QJsonDocument(world).toJson(), "photos.json", dir.path(), &error));
    QCOMPARE(error.path, QStringLiteral("boxes[%1].texture.path").arg(WorldLimits::kImageTextures));
    QVERIFY2(error.problem.contains(QStringLiteral("at most %1").arg(WorldLimits::kImageTextures)),
             qPrintable(error.message()));

    boxes.removeLast();
    world.insert("boxes", boxes);
    QVERIFY2(loadWorldFromJson(QJsonDocument(world).toJson(), "photos.json", dir.path(), &error),
             qPrintable(error.message()));
  }
};

QTEST_GUILESS_MAIN(TestWorldLimits)
#include "tst_world_limits.moc"
