// The world generator (issue 17): every seed gives a valid world whose route keeps clear of
// walls, boxes and people; the same seed gives the same world; the distribution holds every shape
// and texture kind it documents; the changed conditions keep the route and its clearances.
#include <QFileInfo>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <map>
#include <set>

#include "hardware/sim/WorldGenerator.h"
#include "hardware/sim/WorldLoader.h"

using namespace retrace::sim;

namespace {

constexpr int kSeeds = 120;

double pointSegment(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dz = b.z - a.z;
  const double l2 = dx * dx + dz * dz;
  const double t = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.z - a.z) * dz) / l2, 0.0, 1.0) : 0;
  return std::hypot(p.x - (a.x + t * dx), p.z - (a.z + t * dz));
}

std::vector<Vec2> routeLine(const World& w) {
  std::vector<Vec2> points{{w.route->start.x_m, w.route->start.z_m}};
  points.insert(points.end(), w.route->waypoints.begin(), w.route->waypoints.end());
  return points;
}

/// The distance from the route's polyline to a segment, by sampling the segment every 2 cm.
double routeToSegment(const std::vector<Vec2>& route, Vec2 a, Vec2 b) {
  const double len = std::hypot(b.x - a.x, b.z - a.z);
  const int steps = std::max(1, int(len / 0.02));
  double best = 1e9;
  for (int s = 0; s <= steps; ++s) {
    const Vec2 p{a.x + (b.x - a.x) * s / steps, a.z + (b.z - a.z) * s / steps};
    for (size_t i = 1; i < route.size(); ++i) {
      best = std::min(best, pointSegment(p, route[i - 1], route[i]));
    }
  }
  return best;
}

/// The footprint's corners of a box (any yaw).
std::vector<Vec2> corners(const Box& b) {
  const double c = std::cos(b.yaw_deg * M_PI / 180), s = std::sin(b.yaw_deg * M_PI / 180);
  std::vector<Vec2> out;
  for (auto [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double x = 0.5 * u * b.size_x_m, z = 0.5 * v * b.size_z_m;
    // A heading turn: +z goes to (sin, cos).
    out.push_back({b.center.x + x * c + z * s, b.center.z - x * s + z * c});
  }
  return out;
}

double routeToBox(const std::vector<Vec2>& route, const Box& b) {
  const auto k = corners(b);
  double best = 1e9;
  for (size_t i = 0; i < 4; ++i) best = std::min(best, routeToSegment(route, k[i], k[(i + 1) % 4]));
  return best;
}

void checkClearances(const World& w, const QString& what) {
  const auto route = routeLine(w);
  for (size_t i = 0; i < w.walls.size(); ++i) {
    const double d = routeToSegment(route, w.walls[i].from, w.walls[i].to);
    QVERIFY2(
        d >= 0.549,
        qPrintable(QStringLiteral("%1: wall %2 is %3 m from the route").arg(what).arg(i).arg(d)));
  }
  for (size_t i = 0; i < w.boxes.size(); ++i) {
    const double d = routeToBox(route, w.boxes[i]);
    QVERIFY2(
        d >= 0.549,
        qPrintable(QStringLiteral("%1: box %2 is %3 m from the route").arg(what).arg(i).arg(d)));
  }
  for (size_t i = 0; i < w.actors.size(); ++i) {
    for (const Vec2& p : w.actors[i].path) {
      double d = 1e9;
      for (size_t k = 1; k < route.size(); ++k)
        d = std::min(d, pointSegment(p, route[k - 1], route[k]));
      QVERIFY2(
          d >= 0.79,
          qPrintable(
              QStringLiteral("%1: person %2 walks %3 m from the route").arg(what).arg(i).arg(d)));
    }
  }
}

}  // namespace

class TestWorldGenerator : public QObject {
  Q_OBJECT

 private slots:
  void everySeedGivesAValidWorldClearOfTheRoute() {
    std::set<QString> shapes;
    std::map<TextureKind, int> kinds;
    int repeats = 0, doors = 0, people = 0, tilted = 0, lens = 0, turnsMax = 0;
    double shortest = 1e9, longest = 0, narrowest = 1e9, widest = 0;
    for (std::uint32_t seed = 0; seed < kSeeds; ++seed) {
      QString error;
      GeneratedPlan plan;
      const auto world = generateWorld(seed, {}, &error, &plan);
      QVERIFY2(world, qPrintable(QStringLiteral("seed %1: %2").arg(seed).arg(error)));
      QVERIFY(world->route);
      checkClearances(*world, QStringLiteral("seed %1").arg(seed));
      if (QTest::currentTestFailed()) return;
      // 10–40 m drawn along the centreline; the offsets of the legs change it by centimetres.
      QVERIFY2(plan.routeLength_m > 9.0 && plan.routeLength_m < 41.0,
               qPrintable(QString::number(plan.routeLength_m)));
      QCOMPARE(int(world->route->waypoints.size()), plan.turns + 1);
      shapes.insert(plan.shape);
      turnsMax = std::max(turnsMax, plan.turns);
      shortest = std::min(shortest, plan.routeLength_m);
      longest = std::max(longest, plan.routeLength_m);
      narrowest = std::min(narrowest, plan.width_m);
      widest = std::max(widest, plan.width_m);
      for (const Wall& wall : world->walls) {
        ++kinds[wall.texture.kind];
        repeats += wall.texture.repeatOfWall >= 0;
        if (wall.texture.kind == TextureKind::Image) {
          QVERIFY2(QFileInfo(wall.texture.imagePath).isFile(), qPrintable(wall.texture.imagePath));
        }
      }
      doors += int(world->doors.size());
      people += int(world->actors.size());
      tilted += world->camera.pitch_deg != 0.0;
      lens += world->camera.radial_k1 != 0.0;
    }
    QCOMPARE(shapes, (std::set<QString>{"straight", "L", "T", "U", "Z", "winding"}));
    QCOMPARE(turnsMax, 4);
    QVERIFY2(shortest >= 9.5 && shortest < 13, qPrintable(QString::number(shortest)));
    QVERIFY2(longest <= 40.5 && longest > 35, qPrintable(QString::number(longest)));
    QVERIFY(narrowest >= 1.6 && narrowest < 1.8);
    QVERIFY(widest <= 3.0 && widest > 2.8);
    for (TextureKind k :
         {TextureKind::Paint, TextureKind::Wood, TextureKind::Brick, TextureKind::Noise,
          TextureKind::Glass, TextureKind::Posters, TextureKind::Image}) {
      QVERIFY2(kinds[k] > 0, qPrintable(textureKindName(k)));
    }
    QVERIFY(repeats > 0);
    QVERIFY(doors > 0);
    QVERIFY(people > 0);
    QVERIFY(tilted > kSeeds / 3 && tilted < kSeeds * 5 / 6);
    QVERIFY(lens > kSeeds / 4 && lens < kSeeds * 3 / 4);
  }

  void theSameSeedGivesTheSameWorld() {
    QString error;
    const auto a = generateWorld(4242, {}, &error);
    const auto b = generateWorld(4242, {}, &error);
    const auto c = generateWorld(4243, {}, &error);
    QVERIFY(a && b && c);
    QCOMPARE(worldToJson(*a), worldToJson(*b));
    QVERIFY(worldToJson(*a) != worldToJson(*c));
  }

  void theCommandWritesAWorldThatLoads() {
    QTemporaryDir dir;
    const QString path = dir.filePath("w.json");
    QString error;
    const auto world = generateWorld(7, {}, &error);
    QVERIFY(world);
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(QJsonDocument(worldToJson(*world)).toJson());
    file.close();
    WorldError problem;
    const auto loaded = loadWorld(path, &problem);
    QVERIFY2(loaded, qPrintable(problem.message()));
    QCOMPARE(loaded->walls, world->walls);
    QCOMPARE(*loaded->route, *world->route);
  }

  void aMissingPhotoFolderIsNamed() {
    WorldGeneratorSettings settings;
    settings.photoFolder = QStringLiteral("/nonexistent/photos");
    // Some seeds hang no photo; of the first twenty, most do.
    int refused = 0;
    for (std::uint32_t seed = 0; seed < 20; ++seed) {
      QString error;
      const auto world = generateWorld(seed, settings, &error);
      if (world) {
        for (const Wall& w : world->walls) QVERIFY(w.texture.kind != TextureKind::Image);
        continue;
      }
      ++refused;
      QVERIFY2(error.startsWith("/nonexistent/photos/") && error.contains("no such photo"),
               qPrintable(error));
    }
    QVERIFY(refused > 10);
  }

  void changedConditionsKeepTheRouteAndItsClearances() {
    int moved = 0, addedBoxes = 0, addedPeople = 0, morePeople = 0;
    for (std::uint32_t seed = 0; seed < 40; ++seed) {
      QString error;
      const auto world = generateWorld(seed, {}, &error);
      QVERIFY(world);
      const World changed = changedConditions(*world, seed * 7 + 1);
      QCOMPARE(*changed.route, *world->route);
      QCOMPARE(changed.walls, world->walls);
      QCOMPARE(changed.lighting.size(), world->lighting.size());
      const double factor = changed.lighting[0].gain / world->lighting[0].gain;
      QVERIFY2(factor >= 0.5 && factor <= 1.5, qPrintable(QString::number(factor)));
      for (size_t k = 0; k < changed.lighting.size(); ++k) {
        QVERIFY(std::abs(changed.lighting[k].gain / world->lighting[k].gain - factor) < 1e-9);
      }
      QVERIFY(changed.boxes.size() > world->boxes.size());
      // A corridor too narrow to pass the robot at 0.8 m gets none.
      morePeople += changed.actors.size() > world->actors.size();
      addedBoxes += int(changed.boxes.size() - world->boxes.size());
      addedPeople += int(changed.actors.size() - world->actors.size());
      for (size_t i = 0; i < world->boxes.size(); ++i)
        moved += !(changed.boxes[i] == world->boxes[i]);
      checkClearances(changed, QStringLiteral("changed %1").arg(seed));
      if (QTest::currentTestFailed()) return;
      // The same seed, the same change.
      QCOMPARE(worldToJson(changedConditions(*world, seed * 7 + 1)), worldToJson(changed));
    }
    QVERIFY(moved > 0);
    QVERIFY(addedBoxes >= 40);
    QVERIFY2(morePeople >= 25, qPrintable(QString::number(morePeople)));
    QVERIFY(addedPeople >= 40);
  }
};

QTEST_GUILESS_MAIN(TestWorldGenerator)
#include "tst_world_generator.moc"
