// retrace experiment table1: multi-waypoint replays of the paper's three routes (Table I), with a
// figure like the paper's Fig. 12 for each route.
#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
#include <algorithm>
#include <cmath>

#include "app/experiments/Experiments.h"
#include "app/experiments/Plot.h"
#include "app/experiments/StartOffset.h"
#include "app/experiments/TrialPool.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/SimReplayRun.h"

namespace retrace::app {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(Table1)
};

struct Table1World {
  const char* world;
  const char* shape;
  double paperLength_m;
  double paperRuntime_s;
};
const Table1World kWorlds[] = {{"builtin:hall-rectangle", "rectangle", 25, 217},
                               {"builtin:hallway-l28", "L shape", 28, 204},
                               {"builtin:hallway-l35-similar", "L shape", 35, 245}};

struct Table1Run {
  QString error;
  double length_m = 0;
  int waypoints = 0;
  TrialOutcome outcome;
  std::optional<double> maxError_m;
};
}  // namespace

ExperimentResult runTable1(const ExperimentOptions& options) {
  ExperimentResult result;
  const int perWorld = options.trials > 0 ? options.trials : 1;
  const int worldCount = int(std::size(kWorlds));
  std::vector<sim::World> worlds;
  for (const Table1World& w : kWorlds) {
    QString error;
    auto world = loadExperimentWorld(w.world, &error);
    if (!world) {
      result.error = error;
      return result;
    }
    worlds.push_back(*world);
  }
  const int total = worldCount * perWorld;
  std::vector<Table1Run> runs(static_cast<size_t>(total));
  TrialPool pool(options.jobs, *options.progress, options.terminal);
  pool.run(QStringLiteral("table1"), total, [&](int i) {
    Table1Run& run = runs[size_t(i)];
    const sim::World& world = worlds[size_t(i / perWorld)];
    const std::uint64_t seed = sim::trialSeed(options.seed, std::uint64_t(i % perWorld));
    sim::MvhTeachSettings teach;
    teach.seed = seed;
    teach.timing = paperPlatformTiming("mvh");
    const auto route = sim::runMvhTeach(world, teach, QStringLiteral("route"), &run.error);
    if (!route) return;
    run.length_m = route->taughtLength_m();
    run.waypoints = int(route->waypoints.size());
    sim::SimReplaySettings s;
    s.method = QStringLiteral("mvh");
    s.timing = paperPlatformTiming("mvh");
    s.seed = seed;
    std::vector<homing::TelemetryRow> rows;
    const homing::ReplayReport report = sim::runSimReplay(
        world, *route, s, [&rows](const homing::TelemetryRow& r) { rows.push_back(r); });
    run.outcome = outcomeOf(report);
    run.outcome.telemetry = std::move(rows);
    run.maxError_m = report.maxPositionError_m();
  });

  QJsonArray rows, trialRows;
  QString md;
  QTextStream m(&md);
  m << "# Table I: multi-waypoint replays\n\n"
    << Tr::tr(
           "MVH, taught by the scripted operator at 10 cm/s and 4°/s, replayed from the teaching "
           "start at up to 0.5 m/s; %1 trial(s) per route, seed %2. Largest waypoint error: the "
           "largest |lateral| or |forward| error over all waypoints.")
           .arg(perWorld)
           .arg(options.seed)
    << "\n\n| world | shape | length (m) | waypoints | runtime (s) | largest waypoint error (cm) "
       "| success | paper length (m) | paper runtime (s) "
       "|\n|---|---|---|---|---|---|---|---|---|\n";
  QDir dir(options.outDir);
  for (int w = 0; w < worldCount; ++w) {
    int successes = 0;
    double length = 0, runtime = 0, maxError = 0;
    int waypoints = 0;
    for (int k = 0; k < perWorld; ++k) {
      const Table1Run& run = runs[size_t(w * perWorld + k)];
      trialRows.append(QJsonObject{
          {"world", kWorlds[w].world},
          {"trial", k},
          {"length_m", run.length_m},
          {"runtime_s", run.outcome.runtime_s},
          {"max_waypoint_error_m", run.maxError_m ? QJsonValue(*run.maxError_m) : QJsonValue()},
          {"success", run.outcome.report.success},
          {"failure", run.error.isEmpty() ? run.outcome.report.failure : run.error}});
      length += run.length_m / perWorld;
      runtime += run.outcome.runtime_s / perWorld;
      waypoints = std::max(waypoints, run.waypoints);
      if (run.maxError_m) maxError = std::max(maxError, *run.maxError_m);
      if (run.outcome.report.success) ++successes;
    }
    const bool success = successes == perWorld;
    rows.append(QJsonObject{{"world", kWorlds[w].world},
                            {"length_m", length},
                            {"runtime_s", runtime},
                            {"max_waypoint_error_m", maxError},
                            {"success", success},
                            {"successes", successes},
                            {"trials", perWorld}});
    m << "| " << kWorlds[w].world << " | " << kWorlds[w].shape << " | "
      << QString::number(length, 'f', 1) << " | " << waypoints << " | "
      << QString::number(runtime, 'f', 0) << " | " << QString::number(maxError * 100, 'f', 1)
      << " | " << successes << "/" << perWorld << " | " << kWorlds[w].paperLength_m << " | "
      << kWorlds[w].paperRuntime_s << " |\n";

    // Fig. 12: matches and mean |Δv| over time in the first trial, arrivals marked.
    const Table1Run& first = runs[size_t(w * perWorld)];
    LinePlot plot;
    plot.title = QStringLiteral("%1: matches and mean |dv| (cf. the paper's Fig. 12)")
                     .arg(kWorlds[w].world)
                     .toStdString();
    plot.xLabel = "time (s)";
    plot.yLabel = "matched features";
    plot.y2Label = "mean |v - v'| (px)";
    PlotSeries matches{"matches", {200, 60, 0}, {}, false, 0};
    PlotSeries dv{"mean |dv| (px, right axis)", {0, 120, 220}, {}, false, 1};
    for (const homing::TelemetryRow& r : first.outcome.telemetry) {
      matches.points.emplace_back(r.record.t_s, r.record.matches);
      dv.points.emplace_back(r.record.t_s, std::min(r.record.mean_dv_px, 60.0));
      if (r.record.arrived) plot.verticalMarkers.push_back(r.record.t_s);
    }
    plot.markerName = "waypoint arrival";
    plot.series = {matches, dv};
    const QString name = QString::fromLatin1(kWorlds[w].world).mid(8);
    const QString png = dir.filePath(QStringLiteral("table1-%1.png").arg(name));
    if (!plot.save(png, &result.error)) return result;
    result.files << png;
  }
  const QJsonObject paper{
      {"source", "Table I of the paper; every waypoint error below 17 cm"},
      {"rows", QJsonArray{QJsonObject{{"shape", "rectangle"}, {"length_m", 25}, {"runtime_s", 217}},
                          QJsonObject{{"shape", "L shape"}, {"length_m", 28}, {"runtime_s", 204}},
                          QJsonObject{{"shape", "L shape"}, {"length_m", 35}, {"runtime_s", 245}}}},
      {"max_waypoint_error_m", 0.17}};
  const QJsonObject json{{"experiment", "table1"},
                         {"seed", QString::number(options.seed)},
                         {"timing", timingToJson(paperPlatformTiming("mvh"))},
                         {"rows", rows},
                         {"trials", trialRows},
                         {"paper", paper}};
  finishExperiment(options, "table1", json, md, result.files, &result);
  return result;
}

}  // namespace retrace::app
