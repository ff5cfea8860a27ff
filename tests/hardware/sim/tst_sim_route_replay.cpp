// Multi-waypoint visual homing end to end: the scripted operator teaches a built-in world's
// route, then MVH replays it from the taught start, people and doors moving as they do. Every
// waypoint must be reached within the paper's 17 cm, and the final heading within 3°. office-u is
// taught and replayed with a barrel lens on a level, a 5° and a 10° pitched mount (issue 16): every
// waypoint within 10 cm.
// CTest runs each row as a test of its own (tests/hardware/sim/CMakeLists.txt, CASES): a row added
// here must be added there. By default it runs hall-rectangle (13 waypoints, about 2 minutes
// under the sanitizers) and office-u's three mounts; with
// RETRACE_ROUTE_REPLAY_WORLDS=all it also runs the two L-shaped hallways, which would take the
// suite past its time budget (`retrace experiment table1` replays all three in about a minute in
// a Release build).
#include <QTest>
#include <algorithm>
#include <cmath>

#include "core/route/Route.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/WorldLoader.h"

using namespace retrace;

class TestSimRouteReplay : public QObject {
  Q_OBJECT

 private slots:
  void replaysTheTaughtRoute_data() {
    QTest::addColumn<QString>("world");
    QTest::addColumn<double>("pitch_deg");
    QTest::addColumn<double>("roll_deg");
    QTest::addColumn<double>("k1");
    QTest::addColumn<double>("within_m");
    QTest::addColumn<QString>("knownFailure");
    QTest::newRow("hall-rectangle")
        << "builtin:hall-rectangle" << 0.0 << 0.0 << 0.0 << 0.17 << QString();
    // Issue 16: a distorting lens on a tilted mount, which the teaching run estimates; every
    // waypoint within 10 cm (worst waypoint 4.5, 4.0 and 3.4 cm for the level, 5° and 10°
    // mounts, ASan build): guided matching and the poor-view SIFT threshold, the floor-alias
    // check, the arrival on passing and the backtrack at stop waypoints; and (issue 17) the
    // taught odometry's check on φ, which mended the level mount's last leg: its one poster's
    // planar fit traded 6° of yaw for sideways travel, and the robot missed the final waypoint
    // by 10.8 cm.
    QTest::newRow("office-u-level-lens")
        << "builtin:office-u" << 0.0 << 0.0 << -0.15 << 0.10 << QString();
    QTest::newRow("office-u-pitch5-roll1.5-lens")
        << "builtin:office-u" << 5.0 << 1.5 << -0.15 << 0.10 << QString();
    QTest::newRow("office-u-pitch10-roll3-lens")
        << "builtin:office-u" << 10.0 << 3.0 << -0.15 << 0.10 << QString();
    if (qEnvironmentVariable("RETRACE_ROUTE_REPLAY_WORLDS") == QLatin1String("all")) {
      QTest::newRow("hallway-l35-similar")
          << "builtin:hallway-l35-similar" << 0.0 << 0.0 << 0.0 << 0.17;
      QTest::newRow("hallway-l28") << "builtin:hallway-l28" << 0.0 << 0.0 << 0.0 << 0.17;
    }
  }

  void replaysTheTaughtRoute() {
    QFETCH(QString, world);
    QFETCH(double, pitch_deg);
    QFETCH(double, roll_deg);
    QFETCH(double, k1);
    QFETCH(double, within_m);
    QFETCH(QString, knownFailure);
    sim::WorldError worldError;
    auto loaded = sim::loadWorld(world, &worldError);
    QVERIFY2(loaded, qPrintable(worldError.message()));
    loaded->camera.pitch_deg = pitch_deg;
    loaded->camera.roll_deg = roll_deg;
    loaded->camera.radial_k1 = k1;
    QString why;
    const auto route = sim::runMvhTeach(*loaded, {}, "route", &why);
    QVERIFY2(route, qPrintable(why));
    QVERIFY(route->waypoints.size() >= 5);
    QCOMPARE(route->waypoints.back().kind, route::WaypointKind::Final);

    const homing::ReplayReport report = sim::runSimReplay(*loaded, *route, {});
    double worst_m = 0.0;
    double sum_m = 0.0;
    QStringList problems;
    for (const homing::WaypointResult& w : report.waypoints) {
      if (!w.reached || !w.lateral_error_m || !w.forward_error_m) {
        problems << QString("waypoint %1 not reached: %2").arg(w.index).arg(report.failure);
        break;
      }
      const double error_m = std::hypot(*w.lateral_error_m, *w.forward_error_m);
      if (error_m >= within_m) {
        problems << QString("waypoint %1: %2 cm from the taught pose")
                        .arg(w.index)
                        .arg(error_m * 100, 0, 'f', 1);
      }
      worst_m = std::max(worst_m, error_m);
      sum_m += error_m;
    }
    if (!report.success) problems << report.failure;
    if (report.collisions != 0) problems << QString("%1 collisions").arg(report.collisions);
    const homing::WaypointResult& last = report.waypoints.back();
    if (!last.heading_error_deg || std::abs(*last.heading_error_deg) >= 3.0) {
      problems << QString("final heading off by %1°").arg(last.heading_error_deg.value_or(180.0));
    }
    const CameraMount& mount = route->camera.mount;
    qInfo(
        "%s (camera pitch %.1f°, roll %.1f°, k1 %.2f; estimated mount %.2f°, %.2f°): %d "
        "waypoints, %.1f m in %.0f s; waypoint error mean %.1f cm, worst %.1f cm; %s",
        qPrintable(world), pitch_deg, roll_deg, k1, mount.pitch_deg, mount.roll_deg,
        int(report.waypoints.size()), report.distance_m, report.duration_s,
        100.0 * sum_m / double(std::max<size_t>(1, report.waypoints.size())), 100.0 * worst_m,
        problems.isEmpty() ? "all within the bar" : qPrintable(problems.join("; ")));
    // Open findings of issue 16 stay in the suite as expected failures: they run in full, and
    // the day they pass (XPASS) the suite fails until the mark is removed.
    if (!knownFailure.isEmpty()) QEXPECT_FAIL("", qPrintable(knownFailure), Abort);
    QVERIFY2(problems.isEmpty(), qPrintable(problems.join("; ")));
  }
};

QTEST_GUILESS_MAIN(TestSimRouteReplay)
#include "tst_sim_route_replay.moc"
