// Teach the homing arena's single waypoint with the scripted operator, then home to it by MVH
// from offset starts (the paper's Table II set-up): every run arrives, within the paper's bound.
#include <QTest>
#include <cmath>
#include <numbers>

#include "core/route/Route.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimTeachRun.h"
#include "hardware/sim/WorldLoader.h"

using namespace retrace;

class TestSimLocalHoming : public QObject {
  Q_OBJECT

 private:
  sim::World world_;
  route::Route route_;

 private slots:
  void initTestCase() {
    sim::WorldError error;
    const auto world = sim::loadWorld("builtin:homing-arena", &error);
    QVERIFY2(world, qPrintable(error.message()));
    world_ = *world;
    QString why;
    const auto route = sim::runSimTeach(world_, {}, "arena", &why);
    QVERIFY2(route, qPrintable(why));
    route_ = *route;
    QCOMPARE(route_.waypoints.size(), size_t(1));
    QCOMPARE(route_.waypoints.back().kind, route::WaypointKind::Final);
    QVERIFY(route_.waypoints.back().groundTruth.has_value());
  }

  void homesFromOffsetStarts_data() {
    QTest::addColumn<double>("lateral_m");
    QTest::addColumn<double>("behind_m");
    QTest::addColumn<double>("heading_deg");
    QTest::newRow("straight behind") << 0.0 << 1.5 << 0.0;
    QTest::newRow("left, turned right") << -0.4 << 1.2 << 10.0;
    QTest::newRow("right, turned left") << 0.45 << 1.8 << -12.0;
  }

  void homesFromOffsetStarts() {
    QFETCH(double, lateral_m);
    QFETCH(double, behind_m);
    QFETCH(double, heading_deg);
    const Pose2D w = *route_.waypoints.back().groundTruth;
    const double h = w.heading_deg * std::numbers::pi / 180.0;
    // Right of heading h is (cos h, -sin h); forward is (sin h, cos h).
    sim::SimReplaySettings settings;
    settings.start = Pose2D{w.x_m + lateral_m * std::cos(h) - behind_m * std::sin(h),
                            w.z_m - lateral_m * std::sin(h) - behind_m * std::cos(h),
                            w.heading_deg + heading_deg};
    const homing::ReplayReport report = sim::runSimReplay(world_, route_, settings);
    QVERIFY2(report.success, qPrintable(report.failure));
    QCOMPARE(report.collisions, 0);
    const homing::WaypointResult& r = report.waypoints.back();
    qInfo(
        "start lateral %.2f m, behind %.2f m, heading %.0f deg: lateral %.1f cm, forward %.1f "
        "cm, heading %.1f deg",
        lateral_m, behind_m, heading_deg, *r.lateral_error_m * 100, *r.forward_error_m * 100,
        *r.heading_error_deg);
    QVERIFY2(std::abs(*r.lateral_error_m) < 0.17, "lateral error beyond the paper's 17 cm");
    QVERIFY2(std::abs(*r.forward_error_m) < 0.17, "forward error beyond the paper's 17 cm");
    QVERIFY2(std::abs(*r.heading_error_deg) < 5.0, "final heading not aligned");
  }
};

QTEST_GUILESS_MAIN(TestSimLocalHoming)
#include "tst_sim_local_homing.moc"
