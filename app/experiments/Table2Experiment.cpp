// retrace experiment table2: single-waypoint homing in homing-arena, the paper's Table II.
#include <QCoreApplication>
#include <QDir>
#include <QJsonArray>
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
  Q_DECLARE_TR_FUNCTIONS(Table2)
};

const QStringList kMethods = {"mvh", "evh", "mvh-disp"};

struct Table2Trial {
  bool taught = false;
  QString teachError;
  sim::StartOffset offset;
  std::uint32_t sceneSeed = 0;
  std::vector<TrialOutcome> outcomes;  ///< per method
};

QJsonObject paperTable2() {
  return QJsonObject{
      {"source",
       "Table II of the paper: 30 trials, lateral offset within 50 cm, forward 100-200 cm"},
      {"rows", QJsonArray{QJsonObject{{"method", "mvh"},
                                      {"mean_lateral_error_m", 0.0576},
                                      {"mean_forward_error_m", 0.0736}},
                          QJsonObject{{"method", "evh"},
                                      {"mean_lateral_error_m", 0.0163},
                                      {"mean_forward_error_m", 0.0596}},
                          QJsonObject{{"method", "mvh-disp"}, {"result", "failed"}}}}};
}

QString cm(double m) { return QString::number(m * 100.0, 'f', 2); }
}  // namespace

ExperimentResult runTable2(const ExperimentOptions& options) {
  ExperimentResult result;
  const int trials = options.trials > 0 ? options.trials : 30;
  QString error;
  const auto baseWorld = loadExperimentWorld("builtin:homing-arena", &error);
  if (!baseWorld) {
    result.error = error;
    return result;
  }
  std::vector<Table2Trial> runs(static_cast<size_t>(trials));
  TrialPool pool(options.jobs, *options.progress, options.terminal);
  pool.run(QStringLiteral("table2"), trials, [&](int i) {
    Table2Trial& run = runs[size_t(i)];
    const std::uint64_t seed = sim::trialSeed(options.seed, std::uint64_t(i));
    sim::World world = *baseWorld;
    run.sceneSeed = std::uint32_t(seed & 0xffffffffu);
    world.seed = run.sceneSeed;  // a new scene: every texture is drawn anew
    sim::MvhTeachSettings teach;
    teach.seed = seed;
    teach.timing = paperPlatformTiming("mvh");
    const auto route = sim::runMvhTeach(world, teach, QStringLiteral("arena"), &run.teachError);
    if (!route || route->waypoints.empty() || !route->waypoints.back().groundTruth) {
      if (run.teachError.isEmpty()) run.teachError = Tr::tr("the taught route has no waypoint");
      return;
    }
    run.taught = true;
    run.offset = sim::drawStartOffset({}, sim::trialSeed(seed, 1));
    const Pose2D start = sim::offsetPose(*route->waypoints.back().groundTruth, run.offset);
    for (const QString& method : kMethods) {
      sim::SimReplaySettings s;
      s.method = method;
      s.timing = paperPlatformTiming(method);
      s.start = start;
      s.seed = seed;
      s.timeout_s = 240.0;
      run.outcomes.push_back(outcomeOf(sim::runSimReplay(world, *route, s)));
    }
  });

  QJsonArray rows, trialRows;
  QString md;
  QTextStream m(&md);
  m << "# Table II: single-waypoint homing (homing-arena)\n\n"
    << Tr::tr(
           "%1 trials, seed %2. Start: lateral offset within ±0.5 m, forward 1.0–2.0 m behind the "
           "waypoint, heading within ±15°, a new scene seed per trial. Success: the replay "
           "finished and the final position is within 17 cm. Means of |error| over the "
           "successful trials.")
           .arg(trials)
           .arg(options.seed)
    << "\n\n| method | trials | success rate | mean lateral error (cm) | mean forward error (cm) | "
       "paper lateral (cm) | paper forward (cm) |\n|---|---|---|---|---|---|---|\n";
  const QStringList paperLateral = {"5.76", "1.63", "failed"};
  const QStringList paperForward = {"7.36", "5.96", "failed"};
  LinePlot plot;
  plot.title = "Table II: final position error per trial (homing-arena)";
  plot.xLabel = "lateral error (cm, > 0 right of the waypoint)";
  plot.yLabel = "forward error (cm, > 0 past the waypoint)";
  const cv::Scalar colours[] = {{200, 60, 0}, {0, 120, 220}, {60, 160, 60}};
  for (int k = 0; k < int(kMethods.size()); ++k) {
    int successes = 0, measured = 0;
    double lateral = 0, forward = 0, signedLateral = 0, signedForward = 0;
    PlotSeries series{kMethods[k].toStdString(), colours[k], {}, true, 0};
    for (const Table2Trial& run : runs) {
      if (!run.taught) continue;
      const TrialOutcome& o = run.outcomes[size_t(k)];
      if (o.report.waypoints.back().lateral_error_m) {
        series.points.emplace_back(o.lateral_m * 100, o.forward_m * 100);
        ++measured;
      }
      if (!o.success) continue;
      ++successes;
      lateral += std::abs(o.lateral_m);
      forward += std::abs(o.forward_m);
      signedLateral += o.lateral_m;
      signedForward += o.forward_m;
    }
    plot.series.push_back(series);
    QJsonObject row{{"method", kMethods[k]},
                    {"trials", trials},
                    {"successes", successes},
                    {"success_rate", double(successes) / trials}};
    if (successes > 0) {
      row.insert("mean_lateral_error_m", lateral / successes);
      row.insert("mean_forward_error_m", forward / successes);
      row.insert("mean_signed_lateral_error_m", signedLateral / successes);
      row.insert("mean_signed_forward_error_m", signedForward / successes);
    } else {
      row.insert("mean_lateral_error_m", QJsonValue::Null);
      row.insert("mean_forward_error_m", QJsonValue::Null);
    }
    rows.append(row);
    m << "| " << kMethods[k] << " | " << trials << " | "
      << QString::number(100.0 * successes / trials, 'f', 0) << " % | "
      << (successes ? cm(lateral / successes) : QStringLiteral("–")) << " | "
      << (successes ? cm(forward / successes) : QStringLiteral("–")) << " | " << paperLateral[k]
      << " | " << paperForward[k] << " |\n";
  }
  for (int i = 0; i < trials; ++i) {
    const Table2Trial& run = runs[size_t(i)];
    QJsonObject t{{"trial", i},
                  {"scene_seed", qint64(run.sceneSeed)},
                  {"start_lateral_m", run.offset.lateral_m},
                  {"start_behind_m", run.offset.behind_m},
                  {"start_heading_deg", run.offset.heading_deg}};
    if (!run.taught) {
      t.insert("teach_error", run.teachError);
    } else {
      QJsonArray methods;
      for (int k = 0; k < int(kMethods.size()); ++k) {
        const TrialOutcome& o = run.outcomes[size_t(k)];
        methods.append(QJsonObject{{"method", kMethods[k]},
                                   {"success", o.success},
                                   {"failure", o.report.failure},
                                   {"lateral_error_m", o.lateral_m},
                                   {"forward_error_m", o.forward_m},
                                   {"heading_error_deg", o.heading_deg},
                                   {"runtime_s", o.runtime_s}});
      }
      t.insert("methods", methods);
    }
    trialRows.append(t);
  }
  QJsonObject timing;
  for (const QString& method : kMethods)
    timing.insert(method, timingToJson(paperPlatformTiming(method)));
  const QJsonObject json{{"experiment", "table2"},
                         {"world", "builtin:homing-arena"},
                         {"seed", QString::number(options.seed)},
                         {"timing", timing},
                         {"rows", rows},
                         {"trials", trialRows},
                         {"paper", paperTable2()}};
  m << "\n"
    << Tr::tr("Per-trial results are in table2.json; the plot is table2-errors.png.") << "\n";

  const QString pngPath = QDir(options.outDir).filePath("table2-errors.png");
  if (plot.save(pngPath, &result.error)) {
    finishExperiment(options, "table2", json, md, {pngPath}, &result);
  }
  return result;
}

}  // namespace retrace::app
