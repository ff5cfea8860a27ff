// Multi-waypoint visual homing end to end: the scripted operator teaches a built-in world's
// route, then MVH replays it from the taught start, people and doors moving as they do. Every
// waypoint must be reached within the paper's 17 cm, and the final heading within 3°.
// By default it runs hall-rectangle (13 waypoints, about 4 minutes under the sanitizers); with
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
    QTest::newRow("hall-rectangle") << "builtin:hall-rectangle";
    if (qEnvironmentVariable("RETRACE_ROUTE_REPLAY_WORLDS") == QLatin1String("all")) {
      QTest::newRow("hallway-l35-similar") << "builtin:hallway-l35-similar";
      QTest::newRow("hallway-l28") << "builtin:hallway-l28";
    }
  }

  void replaysTheTaughtRoute() {
    QFETCH(QString, world);
    sim::WorldError worldError;
    const auto loaded = sim::loadWorld(world, &worldError);
    QVERIFY2(loaded, qPrintable(worldError.message()));
    QString why;
    const auto route = sim::runMvhTeach(*loaded, {}, "route", &why);
    QVERIFY2(route, qPrintable(why));
    QVERIFY(route->waypoints.size() >= 5);
    QCOMPARE(route->waypoints.back().kind, route::WaypointKind::Final);

    const homing::ReplayReport report = sim::runSimReplay(*loaded, *route, {});
    double worst_m = 0.0;
    double sum_m = 0.0;
    for (const homing::WaypointResult& w : report.waypoints) {
      QVERIFY2(w.reached,
               qPrintable(QString("waypoint %1 not reached: %2").arg(w.index).arg(report.failure)));
      QVERIFY(w.lateral_error_m && w.forward_error_m);
      const double error_m = std::hypot(*w.lateral_error_m, *w.forward_error_m);
      QVERIFY2(error_m < 0.17, qPrintable(QString("waypoint %1: %2 cm from the taught pose")
                                              .arg(w.index)
                                              .arg(error_m * 100, 0, 'f', 1)));
      worst_m = std::max(worst_m, error_m);
      sum_m += error_m;
    }
    QVERIFY2(report.success, qPrintable(report.failure));
    QCOMPARE(report.collisions, 0);
    const homing::WaypointResult& last = report.waypoints.back();
    QVERIFY(last.heading_error_deg);
    QVERIFY2(std::abs(*last.heading_error_deg) < 3.0,
             qPrintable(QString("final heading off by %1°").arg(*last.heading_error_deg)));
    qInfo(
        "%s: %d waypoints, %.1f m in %.0f s; waypoint error mean %.1f cm, worst %.1f cm; final "
        "heading %.2f deg",
        qPrintable(world), int(report.waypoints.size()), report.distance_m, report.duration_s,
        100.0 * sum_m / double(report.waypoints.size()), 100.0 * worst_m, *last.heading_error_deg);
  }
};

QTEST_GUILESS_MAIN(TestSimRouteReplay)
#include "tst_sim_route_replay.moc"
