// The built-in worlds are faithful to the paper's test sites (section 4.3-4.5) and drivable: the
// route lengths and waypoint counts, the U-BOT limits, clearance around the route, free space
// ahead of every waypoint, the similar-looking stretches, people and doors.
#include <QTest>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hardware/sim/WorldLoader.h"
#include "hardware/sim/WorldTitle.h"

using namespace retrace::sim;

namespace {

double distance(const Vec2& a, const Vec2& b) { return std::hypot(b.x - a.x, b.z - a.z); }

double pointToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double dx = b.x - a.x;
  const double dz = b.z - a.z;
  const double len2 = dx * dx + dz * dz;
  const double t =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.z - a.z) * dz) / len2, 0.0, 1.0) : 0.0;
  return distance(p, {a.x + t * dx, a.z + t * dz});
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.z - o.z) - (a.z - o.z) * (b.x - o.x);
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return cross(a, b, c) * cross(a, b, d) < 0 && cross(c, d, a) * cross(c, d, b) < 0;
}

double segmentToSegment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segmentsCross(a, b, c, d)) return 0.0;
  return std::min({pointToSegment(a, c, d), pointToSegment(b, c, d), pointToSegment(c, a, b),
                   pointToSegment(d, a, b)});
}

/// The outline of a box on the floor as four segments.
std::vector<std::pair<Vec2, Vec2>> boxEdges(const Box& box) {
  const double yaw = box.yaw_deg * M_PI / 180.0;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  std::vector<Vec2> corners;
  for (const auto& [lx, lz] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
    const double x = lx * box.size_x_m;
    const double z = lz * box.size_z_m;
    corners.push_back({box.center.x + x * c + z * s, box.center.z - x * s + z * c});
  }
  return {{corners[0], corners[1]},
          {corners[1], corners[2]},
          {corners[2], corners[3]},
          {corners[3], corners[0]}};
}

/// Every obstacle outline of a world: walls and box edges.
std::vector<std::pair<Vec2, Vec2>> obstacles(const World& world) {
  std::vector<std::pair<Vec2, Vec2>> result;
  for (const Wall& w : world.walls) result.emplace_back(w.from, w.to);
  for (const Box& b : world.boxes) {
    for (const auto& edge : boxEdges(b)) result.push_back(edge);
  }
  return result;
}

/// Distance from `p` along the unit direction `d` to the first obstacle (infinity if none).
double freeAhead(const World& world, const Vec2& p, const Vec2& d) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : obstacles(world)) {
    const Vec2 e{b.x - a.x, b.z - a.z};
    const double denom = d.x * e.z - d.z * e.x;
    if (std::abs(denom) < 1e-12) continue;
    const Vec2 ap{a.x - p.x, a.z - p.z};
    const double t = (ap.x * e.z - ap.z * e.x) / denom;  // along the ray
    const double u = (ap.x * d.z - ap.z * d.x) / denom;  // along the segment
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

std::vector<Vec2> routePoints(const RouteSpec& route) {
  std::vector<Vec2> points{{route.start.x_m, route.start.z_m}};
  points.insert(points.end(), route.waypoints.begin(), route.waypoints.end());
  return points;
}

World load(const QString& name) {
  WorldError error;
  auto world = loadWorld(QStringLiteral("builtin:") + name, &error);
  if (!world) qFatal("%s", qPrintable(error.message()));
  return *world;
}

}  // namespace

class TestWorldBuiltins : public QObject {
  Q_OBJECT

 private slots:
  void theFiveSitesAreShipped() {
    QCOMPARE(builtinWorldNames(), (QStringList{"hall-rectangle", "hallway-l28",
                                               "hallway-l35-similar", "homing-arena", "office-u"}));
  }

  void everyBuiltinNameIsTranslatable() {
    // Their names live in JSON files, which lupdate does not read: WorldTitle.cpp lists them.
    const QStringList listed = translatableBuiltinWorldNames();
    for (const QString& name : builtinWorldNames()) {
      const World world = load(name);
      QVERIFY2(listed.contains(world.name), qPrintable(name + QStringLiteral(": ") + world.name));
      QCOMPARE(worldTitle(world), world.name);  // no translator installed: English
    }
  }

  void routeMatchesThePaper_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<double>("length_m");
    QTest::addColumn<int>("waypoints");  // -1: any number
    QTest::newRow("hall-rectangle") << "hall-rectangle" << 25.0 << -1;
    QTest::newRow("hallway-l28") << "hallway-l28" << 28.0 << -1;
    QTest::newRow("hallway-l35-similar") << "hallway-l35-similar" << 35.0 << 18;
    QTest::newRow("office-u") << "office-u" << 6.4 << -1;
    QTest::newRow("homing-arena") << "homing-arena" << -1.0 << 1;
  }

  void routeMatchesThePaper() {
    QFETCH(QString, name);
    QFETCH(double, length_m);
    QFETCH(int, waypoints);
    const World world = load(name);
    QVERIFY(world.route);
    if (length_m > 0) {
      QVERIFY2(std::abs(world.route->length_m() - length_m) <= 0.1 * length_m,
               qPrintable(QString::number(world.route->length_m())));
    }
    if (waypoints >= 0) QCOMPARE(int(world.route->waypoints.size()), waypoints);
    // The paper's robot (U-BOT) and calibrated camera.
    QCOMPARE(world.robot.max_speed_mps, 1.2);
    QCOMPARE(world.robot.max_accel_mps2, 1.0);
    QCOMPARE(world.robot.max_turn_dps, 90.0);
    QCOMPARE(world.camera, CameraSpec{});
    QCOMPARE(world.ceiling.texture.kind, TextureKind::CeilingTiles);
    QCOMPARE(world.floor.texture.kind, TextureKind::Carpet);
  }

  void routeKeepsClearOfWallsAndBoxes_data() {
    QTest::addColumn<QString>("name");
    for (const QString& name : builtinWorldNames()) QTest::newRow(qPrintable(name)) << name;
  }

  void routeKeepsClearOfWallsAndBoxes() {
    QFETCH(QString, name);
    const World world = load(name);
    const std::vector<Vec2> points = routePoints(*world.route);
    for (size_t i = 1; i < points.size(); ++i) {
      for (const auto& [a, b] : obstacles(world)) {
        const double clearance = segmentToSegment(points[i - 1], points[i], a, b);
        QVERIFY2(
            clearance >= 0.5 - 1e-9,
            qPrintable(QStringLiteral("segment to waypoint %1 passes %2 m from (%3,%4)-(%5,%6)")
                           .arg(i)
                           .arg(clearance)
                           .arg(a.x)
                           .arg(a.z)
                           .arg(b.x)
                           .arg(b.z)));
      }
      // The robot stops and turns on a waypoint: leave room ahead of it.
      const double length = distance(points[i - 1], points[i]);
      const Vec2 d{(points[i].x - points[i - 1].x) / length,
                   (points[i].z - points[i - 1].z) / length};
      const double ahead = freeAhead(world, points[i], d);
      QVERIFY2(ahead >= 1.2,
               qPrintable(QStringLiteral("only %1 m free ahead of waypoint %2").arg(ahead).arg(i)));
    }
  }

  void peopleWalkBesideTheRoute() {
    const World world = load(QStringLiteral("hallway-l35-similar"));
    QVERIFY(world.actors.size() >= 2 && world.actors.size() <= 3);
    const std::vector<Vec2> points = routePoints(*world.route);
    for (const Actor& actor : world.actors) {
      QCOMPARE(actor.kind, QStringLiteral("person"));
      QVERIFY(actor.loop);
      QVERIFY(actor.speed_mps > 0.3);
      for (size_t i = 1; i < points.size(); ++i) {
        for (size_t k = 1; k < actor.path.size(); ++k) {
          QVERIFY(segmentToSegment(points[i - 1], points[i], actor.path[k - 1], actor.path[k]) >=
                  world.robot.radius_m + actor.radius_m);
        }
      }
    }
  }

  void similarHallwayRepeatsTexturesAndOpensDoors() {
    const World world = load(QStringLiteral("hallway-l35-similar"));
    const auto repeats = std::count_if(world.walls.begin(), world.walls.end(),
                                       [](const Wall& w) { return w.texture.repeatOfWall >= 0; });
    QVERIFY2(repeats >= 4, qPrintable(QString::number(repeats)));
    std::vector<double> openings;
    for (const Door& d : world.doors) {
      if (d.opens_at_s >= 0) openings.push_back(d.opens_at_s);
    }
    std::sort(openings.begin(), openings.end());
    QCOMPARE(openings.size(), size_t(2));
    QVERIFY(openings[0] >= 30 && openings[0] <= 50);
    QVERIFY(openings[1] >= 110 && openings[1] <= 130);
  }

  void mostWallsAreRichlyTextured_data() { routeKeepsClearOfWallsAndBoxes_data(); }

  void mostWallsAreRichlyTextured() {
    QFETCH(QString, name);
    const World world = load(name);
    const auto paint = std::count_if(world.walls.begin(), world.walls.end(), [](const Wall& w) {
      return w.texture.kind == TextureKind::Paint;
    });
    QVERIFY(paint >= 1);
    QVERIFY2(
        paint * 4 <= static_cast<qsizetype>(world.walls.size()),
        qPrintable(QStringLiteral("%1 of %2 walls are paint").arg(paint).arg(world.walls.size())));
  }

  void hallwaysHaveThePapersProportions_data() {
    QTest::addColumn<QString>("name");
    QTest::newRow("hallway-l28") << "hallway-l28";
    QTest::newRow("hallway-l35-similar") << "hallway-l35-similar";
  }

  void hallwaysHaveThePapersProportions() {
    QFETCH(QString, name);
    const World world = load(name);
    QCOMPARE(world.ceiling.height_m, 2.6);
    // The start sits in the hallway: the free width across it is 2 to 2.5 m.
    const Vec2 start{world.route->start.x_m, world.route->start.z_m};
    const double h = world.route->start.heading_deg * M_PI / 180.0;
    const Vec2 right{std::cos(h), -std::sin(h)};
    const double width =
        freeAhead(world, start, right) + freeAhead(world, start, {-right.x, -right.z});
    QVERIFY2(width >= 2.0 && width <= 2.5, qPrintable(QString::number(width)));
  }

  void homingArenaHasFeaturesBeyondTheWaypoint() {
    const World world = load(QStringLiteral("homing-arena"));
    QCOMPARE(world.route->waypoints.size(), size_t(1));
    const Vec2 waypoint = world.route->waypoints.front();
    for (const auto& [a, b] : obstacles(world)) {
      QVERIFY2(pointToSegment(waypoint, a, b) >= 1.5,
               qPrintable(QStringLiteral("(%1,%2)-(%3,%4) is closer than 1.5 m")
                              .arg(a.x)
                              .arg(a.z)
                              .arg(b.x)
                              .arg(b.z)));
    }
    // Textured surfaces fill the view ahead of the waypoint: boxes and non-paint walls.
    const Vec2 start{world.route->start.x_m, world.route->start.z_m};
    const double length = distance(start, waypoint);
    const Vec2 d{(waypoint.x - start.x) / length, (waypoint.z - start.z) / length};
    const double ahead = freeAhead(world, waypoint, d);
    QVERIFY(ahead >= 1.5 && ahead < 6.0);
    QVERIFY(world.boxes.size() >= 2);
    const double extentX = 6.0;
    const double extentZ = 8.0;
    double minX = 1e9, maxX = -1e9, minZ = 1e9, maxZ = -1e9;
    for (const Wall& w : world.walls) {
      minX = std::min({minX, w.from.x, w.to.x});
      maxX = std::max({maxX, w.from.x, w.to.x});
      minZ = std::min({minZ, w.from.z, w.to.z});
      maxZ = std::max({maxZ, w.from.z, w.to.z});
    }
    QVERIFY(std::abs((maxX - minX) - extentX) <= 1.0);
    QVERIFY(std::abs((maxZ - minZ) - extentZ) <= 1.0);
  }

  void officeHasTwoDesksBesideTheU() {
    const World world = load(QStringLiteral("office-u"));
    const auto desks = std::count_if(world.boxes.begin(), world.boxes.end(), [](const Box& b) {
      return b.height_m >= 0.7 && b.height_m <= 0.8 && b.size_x_m * b.size_z_m >= 0.9;
    });
    QCOMPARE(desks, 2);
    // U-shaped: the route turns the same way twice and ends facing back.
    const std::vector<Vec2> p = routePoints(*world.route);
    QCOMPARE(p.size(), size_t(4));
    const double turn1 = cross(p[0], p[1], p[2]);
    const double turn2 = cross(p[1], p[2], p[3]);
    QVERIFY(turn1 * turn2 > 0);
    const Vec2 first{p[1].x - p[0].x, p[1].z - p[0].z};
    const Vec2 last{p[3].x - p[2].x, p[3].z - p[2].z};
    QVERIFY(first.x * last.x + first.z * last.z < 0);
  }
};

QTEST_GUILESS_MAIN(TestWorldBuiltins)
#include "tst_world_builtins.moc"
