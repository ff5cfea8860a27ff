// Floor-plane geometry of the robot's footprint against walls, doors, boxes and actors.
#include <QTest>
#include <cmath>

#include "hardware/sim/Collision.h"

using namespace retrace::sim;

class TestCollision : public QObject {
  Q_OBJECT

 private slots:
  void circleVersusSegment_data();
  void circleVersusSegment();
  void circleVersusRotatedRect_data();
  void circleVersusRotatedRect();
  void closestPointOnRectInsideIsThePoint();
  void circleVersusCircle();
  void doorsCutWallsIntoSolidSegments();
  void doorOutsideItsWallIsClipped();
  void contactNamesTheDeepestObstacle();
  void actorsCollideWhereTheyAreAtThatTime();
};

void TestCollision::circleVersusSegment_data() {
  QTest::addColumn<double>("cx");
  QTest::addColumn<double>("cz");
  QTest::addColumn<bool>("hits");
  // Segment (0,0)-(2,0), radius 0.5.
  QTest::newRow("overlapping the middle") << 1.0 << 0.4 << true;
  QTest::newRow("just touching: no hit") << 1.0 << 0.5 << false;
  QTest::newRow("just inside") << 1.0 << 0.4999 << true;
  QTest::newRow("beyond the end, within reach of the end point") << 2.3 << 0.3 << true;
  QTest::newRow("beyond the end, out of reach") << 2.4 << 0.4 << false;
  QTest::newRow("below") << 0.5 << -0.3 << true;
  QTest::newRow("far") << 5.0 << 5.0 << false;
}

void TestCollision::circleVersusSegment() {
  QFETCH(double, cx);
  QFETCH(double, cz);
  QFETCH(bool, hits);
  QCOMPARE(circleHitsSegment({cx, cz}, 0.5, {0.0, 0.0}, {2.0, 0.0}), hits);
  QCOMPARE(circleHitsSegment({cx, cz}, 0.5, {2.0, 0.0}, {0.0, 0.0}), hits);  // either direction
}

void TestCollision::circleVersusRotatedRect_data() {
  QTest::addColumn<double>("yaw_deg");
  QTest::addColumn<double>("cx");
  QTest::addColumn<double>("cz");
  QTest::addColumn<bool>("hits");
  // A 2 x 0.5 box (x by z) at the origin, radius 0.3.
  QTest::newRow("unrotated, off the short end") << 0.0 << 1.2 << 0.0 << true;
  QTest::newRow("unrotated, above the long side") << 0.0 << 0.0 << 0.6 << false;
  QTest::newRow("unrotated, corner reach") << 0.0 << 1.2 << 0.4 << true;
  QTest::newRow("unrotated, past the corner") << 0.0 << 1.25 << 0.5 << false;
  // Yawed 90 degrees the box's x extent lies along z.
  QTest::newRow("yaw 90, along z") << 90.0 << 0.0 << 1.2 << true;
  QTest::newRow("yaw 90, beside x") << 90.0 << 1.2 << 0.0 << false;
  QTest::newRow("yaw 90, near the thin side") << 90.0 << 0.5 << 0.0 << true;
  // Yawed +45 the box's +x end points to (cos 45, -sin 45): down-right on the map.
  QTest::newRow("yaw 45, off the +x end") << 45.0 << 0.9 << -0.9 << true;
  QTest::newRow("yaw 45, the other diagonal") << 45.0 << 0.9 << 0.9 << false;
  QTest::newRow("inside") << 30.0 << 0.1 << 0.0 << true;
}

void TestCollision::circleVersusRotatedRect() {
  QFETCH(double, yaw_deg);
  QFETCH(double, cx);
  QFETCH(double, cz);
  QFETCH(bool, hits);
  const OrientedRect rect{{0.0, 0.0}, 2.0, 0.5, yaw_deg};
  QCOMPARE(circleHitsRect({cx, cz}, 0.3, rect), hits);
  // The same with everything moved: only relative positions matter.
  const OrientedRect moved{{10.0, -3.0}, 2.0, 0.5, yaw_deg};
  QCOMPARE(circleHitsRect({cx + 10.0, cz - 3.0}, 0.3, moved), hits);
}

void TestCollision::closestPointOnRectInsideIsThePoint() {
  const OrientedRect rect{{1.0, 1.0}, 1.0, 1.0, 17.0};
  const Vec2 p{1.1, 0.9};
  const Vec2 q = closestPointOnRect(p, rect);
  QVERIFY(std::hypot(q.x - p.x, q.z - p.z) < 1e-12);
  const Vec2 outside = closestPointOnRect({1.0, 5.0}, OrientedRect{{1.0, 1.0}, 1.0, 1.0, 0.0});
  QCOMPARE(outside, (Vec2{1.0, 1.5}));
}

void TestCollision::circleVersusCircle() {
  QVERIFY(circleHitsCircle({0.0, 0.0}, 0.25, {0.4, 0.0}, 0.2));
  QVERIFY(!circleHitsCircle({0.0, 0.0}, 0.25, {0.45, 0.0}, 0.2));  // touching
  QVERIFY(!circleHitsCircle({0.0, 0.0}, 0.25, {0.4, 0.4}, 0.2));
}

void TestCollision::doorsCutWallsIntoSolidSegments() {
  World world;
  world.walls.push_back(Wall{{0.0, 0.0}, {10.0, 0.0}, 2.6, {}});
  world.walls.push_back(Wall{{0.0, 0.0}, {0.0, 5.0}, 2.6, {}});
  world.doors.push_back(Door{0, 2.0, 1.0, 2.1, 5.0, {}});   // opens at 5 s
  world.doors.push_back(Door{0, 6.0, 0.8, 2.1, -1.0, {}});  // never opens

  const std::vector<SolidSegment> before = solidSegmentsAt(world, 1.0);
  // Wall 0 in three pieces, both door panels, wall 1 whole.
  int wallPieces = 0, doors = 0;
  for (const SolidSegment& s : before) {
    if (s.kind == ObstacleKind::Wall && s.index == 0) ++wallPieces;
    if (s.kind == ObstacleKind::Door) ++doors;
  }
  QCOMPARE(wallPieces, 3);
  QCOMPARE(doors, 2);
  QCOMPARE(before.size(), size_t(6));

  // Once door 0 is open, the robot passes at x = 2.5 but still hits the closed door 1 at 6.4.
  QVERIFY(deepestContact(world, {2.5, 0.1}, 0.25, 1.0));
  QCOMPARE(deepestContact(world, {2.5, 0.1}, 0.25, 1.0)->name(world), QStringLiteral("door 0"));
  QVERIFY(!deepestContact(world, {2.5, 0.1}, 0.25, 6.0));
  QCOMPARE(deepestContact(world, {6.4, 0.1}, 0.25, 6.0)->name(world), QStringLiteral("door 1"));
  // The jamb: the wall piece ending at the opening's edge.
  const auto jamb = deepestContact(world, {2.0 - 0.1, 0.2}, 0.25, 6.0);
  QVERIFY(jamb);
  QCOMPARE(jamb->name(world), QStringLiteral("wall 0"));
  QVERIFY(!deepestContact(world, {2.5, 0.2}, 0.25, 6.0));
  QCOMPARE(solidSegmentsAt(world, 6.0).size(), size_t(5));
}

void TestCollision::doorOutsideItsWallIsClipped() {
  World world;
  world.walls.push_back(Wall{{0.0, 0.0}, {2.0, 0.0}, 2.6, {}});
  world.doors.push_back(Door{0, 1.5, 2.0, 2.1, 0.0, {}});  // runs past the end: open to x=2
  const std::vector<SolidSegment> segs = solidSegmentsAt(world, 1.0);
  QCOMPARE(segs.size(), size_t(1));
  QCOMPARE(segs[0].a, (Vec2{0.0, 0.0}));
  QCOMPARE(segs[0].b, (Vec2{1.5, 0.0}));
}

void TestCollision::contactNamesTheDeepestObstacle() {
  World world;
  world.walls.push_back(Wall{{-5.0, 1.0}, {5.0, 1.0}, 2.6, {}});
  world.boxes.push_back(Box{{3.0, 3.0}, 0.5, 0.5, 1.0, 0.0, {}});
  world.boxes.push_back(Box{{0.0, 0.5}, 0.4, 0.4, 1.0, 0.0, {}});
  QVERIFY(!deepestContact(world, {0.0, -1.0}, 0.25, 0.0));
  // 0.2 m from the wall (depth 0.05), 0.1 m from box 1 (depth 0.15): the box is deeper.
  const auto c = deepestContact(world, {0.0, 0.8}, 0.25, 0.0);
  QVERIFY(c);
  QCOMPARE(c->kind, ObstacleKind::Box);
  QCOMPARE(c->index, 1);
  QCOMPARE(c->name(world), QStringLiteral("box 1"));
  QVERIFY(std::abs(c->depth_m - 0.15) < 1e-12);
  QVERIFY(std::abs(c->point.x) < 1e-12 && std::abs(c->point.z - 0.7) < 1e-12);
}

void TestCollision::actorsCollideWhereTheyAreAtThatTime() {
  World world;
  world.actors.push_back(
      Actor{QStringLiteral("person"), {{0.0, 0.0}, {10.0, 0.0}}, 1.0, 2.0, false, 0.3});
  world.actors.push_back(Actor{QStringLiteral("cart"), {{-3.0, -3.0}}, 1.0, 0.0, false, 0.4});
  // The person waits at x = 0 until 2 s, then walks +x at 1 m/s.
  QVERIFY(deepestContact(world, {0.0, 0.4}, 0.25, 1.0));
  QVERIFY(!deepestContact(world, {0.0, 0.4}, 0.25, 3.0));
  const auto later = deepestContact(world, {5.0, 0.4}, 0.25, 7.0);
  QVERIFY(later);
  QCOMPARE(later->name(world), QStringLiteral("person 0"));
  QVERIFY(std::abs(later->point.z - 0.3) < 1e-12);
  QCOMPARE(deepestContact(world, {-3.0, -2.5}, 0.25, 0.0)->name(world), QStringLiteral("cart 1"));
}

QTEST_GUILESS_MAIN(TestCollision)
#include "tst_collision.moc"
