// Local homing in the homing arena, the paper's Table II set-up: random scenes, random starts
// within ±0.5 m laterally and 1.0–2.0 m behind the waypoint, turned up to ±15° off the
// waypoint direction. Each trial teaches the arena's single waypoint with the scripted operator,
// then homes to it by MVH. Every run must arrive within the paper's 17 cm, and the mean errors
// must beat the paper's real robot (5.76 cm lateral, 7.36 cm forward) by reaching our targets of
// 3 cm and 4 cm. Then the same starts with a camera pitched 10°, rolled 3° and distorting
// (issue 16): within 1 cm of those figures.
#include <QTest>
#include <cmath>
#include <optional>
#include <random>

#include "app/experiments/StartOffset.h"
#include "core/route/Route.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/WorldLoader.h"

using namespace retrace;

namespace {
constexpr int kStartsPerScene = 5;  ///< each random scene is taught once

/// 6 starts by default, so that the suite stays within its time under the sanitizers;
/// RETRACE_HOMING_TRIALS=30 runs the 30 (docs/benchmarks.md quotes that run).
int trialCount() {
  const int n = qEnvironmentVariableIntValue("RETRACE_HOMING_TRIALS");
  return n > 0 ? n : 6;
}

struct Start {
  std::uint32_t sceneSeed;
  double lateral_m, behind_m, heading_deg;
};

std::vector<Start> randomStarts() {
  std::mt19937 rng(2026);
  std::uniform_int_distribution<std::uint32_t> seed(1, 1000000);
  std::uniform_real_distribution<double> lateral(-0.5, 0.5), behind(1.0, 2.0), heading(-15, 15);
  std::vector<Start> starts;
  std::uint32_t scene = 0;
  for (int i = 0; i < trialCount(); ++i) {
    if (i % kStartsPerScene == 0) scene = seed(rng);
    const double l = lateral(rng), b = behind(rng), h = heading(rng);
    starts.push_back({scene, l, b, h});
  }
  return starts;
}

struct Figures {
  int trials = 0;
  double lateral_cm = 0.0;  ///< mean |lateral error|
  double forward_cm = 0.0;  ///< mean |forward error|
  double worstHeading_deg = 0.0;
};

/// Teaches and homes from every start in `arena` (its camera as given); each trial within 17 cm
/// and 3°.
void homeFromRandomStarts(const sim::World& arena, const char* camera, Figures* out) {
  double sumLateral_m = 0.0, sumForward_m = 0.0;
  int trial = 0;
  sim::World world = arena;
  std::optional<route::Route> route;
  for (const Start& s : randomStarts()) {
    if (!route || world.seed != s.sceneSeed) {
      world.seed = s.sceneSeed;
      QString why;
      route = sim::runMvhTeach(world, {}, "arena", &why);
      QVERIFY2(route, qPrintable(why));
      // Single-waypoint trials: a scene poor in texture may have made the teacher capture an
      // intermediate waypoint on the way too; home to the final one alone.
      QCOMPARE(route->waypoints.back().kind, route::WaypointKind::Final);
      route->waypoints.erase(route->waypoints.begin(), route->waypoints.end() - 1);
    }
    QCOMPARE(route->waypoints.size(), size_t(1));
    QVERIFY(route->waypoints.back().groundTruth.has_value());

    sim::SimReplaySettings settings;
    settings.seed = s.sceneSeed + std::uint64_t(trial);
    settings.start = sim::offsetPose(*route->waypoints.back().groundTruth,
                                     {s.lateral_m, s.behind_m, s.heading_deg});
    const homing::ReplayReport report = sim::runSimReplay(world, *route, settings);
    const QByteArray label =
        QString("%1 camera, trial %2 (scene %3, lateral %4 m, behind %5 m, %6°)")
            .arg(QLatin1String(camera))
            .arg(trial)
            .arg(s.sceneSeed)
            .arg(s.lateral_m, 0, 'f', 2)
            .arg(s.behind_m, 0, 'f', 2)
            .arg(s.heading_deg, 0, 'f', 1)
            .toUtf8();
    QVERIFY2(report.success, (label + ": " + report.failure.toUtf8()).constData());
    QCOMPARE(report.collisions, 0);
    const homing::WaypointResult& r = report.waypoints.back();
    qInfo("%s: lateral %.1f cm, forward %.1f cm, heading %.1f deg", label.constData(),
          *r.lateral_error_m * 100, *r.forward_error_m * 100, *r.heading_error_deg);
    QVERIFY2(std::abs(*r.lateral_error_m) < 0.17, label + ": lateral error beyond 17 cm");
    QVERIFY2(std::abs(*r.forward_error_m) < 0.17, label + ": forward error beyond 17 cm");
    QVERIFY2(std::abs(*r.heading_error_deg) < 3.0, label + ": final heading not aligned");
    sumLateral_m += std::abs(*r.lateral_error_m);
    sumForward_m += std::abs(*r.forward_error_m);
    out->worstHeading_deg = std::max(out->worstHeading_deg, std::abs(*r.heading_error_deg));
    ++trial;
  }
  out->trials = trial;
  out->lateral_cm = 100.0 * sumLateral_m / trial;
  out->forward_cm = 100.0 * sumForward_m / trial;
  qInfo(
      "%s camera, %d trials: mean |lateral| %.2f cm, mean |forward| %.2f cm, worst heading "
      "%.2f deg",
      camera, trial, out->lateral_cm, out->forward_cm, out->worstHeading_deg);
}

}  // namespace

class TestSimLocalHoming : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    sim::WorldError error;
    const auto arena = sim::loadWorld("builtin:homing-arena", &error);
    QVERIFY2(arena, qPrintable(error.message()));
    arena_ = *arena;
  }

  void homesFromRandomStarts() {
    homeFromRandomStarts(arena_, "level", &level_);
    if (QTest::currentTestFailed()) return;
    QVERIFY2(level_.lateral_cm <= 3.0,
             qPrintable(QString("mean lateral %1 cm").arg(level_.lateral_cm)));
    QVERIFY2(level_.forward_cm <= 4.0,
             qPrintable(QString("mean forward %1 cm").arg(level_.forward_cm)));
  }

  void aTiltedDistortingCameraHomesAsWell() {
    // The camera pitched 10° down, rolled 3° and with a barrel lens. Its mount is not reported:
    // each teaching run estimates it, and homing levels the views by that estimate. The same
    // starts must give mean errors within 1 cm of the level camera's.
    QVERIFY(level_.trials > 0);
    sim::World tilted = arena_;
    tilted.camera.pitch_deg = 10.0;
    tilted.camera.roll_deg = 3.0;
    tilted.camera.radial_k1 = -0.15;
    Figures figures;
    homeFromRandomStarts(tilted, "tilted", &figures);
    if (QTest::currentTestFailed()) return;
    // 2.16 cm against 0.59 cm over 10 starts before poor views were detected again and matched
    // under the first fit's geometry (docs/methods.md); 0.14 cm against 0.15 cm after, 6 starts.
    // The 30 starts (Release build, with the floor-alias check): 0.19 cm against 0.18 cm
    // lateral, 0.18 cm against 0.24 cm forward.
    QVERIFY2(std::abs(figures.lateral_cm - level_.lateral_cm) <= 1.0,
             qPrintable(QString("mean lateral %1 cm, level %2 cm")
                            .arg(figures.lateral_cm)
                            .arg(level_.lateral_cm)));
    QVERIFY2(std::abs(figures.forward_cm - level_.forward_cm) <= 1.0,
             qPrintable(QString("mean forward %1 cm, level %2 cm")
                            .arg(figures.forward_cm)
                            .arg(level_.forward_cm)));
  }

 private:
  sim::World arena_;
  Figures level_;
};

QTEST_GUILESS_MAIN(TestSimLocalHoming)
#include "tst_sim_local_homing.moc"
