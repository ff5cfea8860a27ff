// retrace experiment unseen: MVH in buildings it has never seen (issue 17). Generates worlds
// (hardware/sim/WorldGenerator.h), teaches each with the scripted operator, replays it in the
// teaching conditions and again under changed conditions (light, boxes, people).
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
#include "hardware/sim/WorldGenerator.h"

namespace retrace::app {

namespace {
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(Unseen)
};

constexpr double kBar_m = 0.17;       ///< the paper's bound on every waypoint
constexpr double kTightBar_m = 0.10;  ///< issue 17's tighter bound

/// One replay of one generated world.
struct UnseenReplay {
  bool replayed = false;
  homing::ReplayReport report;
  std::optional<double> worst_m;
  double mean_m = 0.0;
  bool within(double bar) const { return replayed && report.success && worst_m && *worst_m <= bar; }
};

struct UnseenWorld {
  std::uint32_t worldSeed = 0;
  QString name;
  sim::GeneratedPlan plan;
  QString error;  ///< generating or teaching failed
  int waypoints = 0;
  UnseenReplay taught, changed;
};

UnseenReplay replay(const sim::World& world, const route::Route& route, std::uint64_t seed) {
  UnseenReplay r;
  sim::SimReplaySettings s;
  s.method = QStringLiteral("mvh");
  s.timing = paperPlatformTiming("mvh");
  s.seed = seed;
  r.report = sim::runSimReplay(world, route, s);
  r.replayed = true;
  r.worst_m = r.report.maxPositionError_m();
  int n = 0;
  for (const homing::WaypointResult& w : r.report.waypoints) {
    if (!w.lateral_error_m || !w.forward_error_m) continue;
    r.mean_m += std::hypot(*w.lateral_error_m, *w.forward_error_m);
    ++n;
  }
  if (n > 0) r.mean_m /= n;
  return r;
}

QString failureOf(const UnseenWorld& w, const UnseenReplay& r) {
  if (!w.error.isEmpty()) return w.error;
  if (!r.report.success) return r.report.failure;
  if (r.worst_m && *r.worst_m > kBar_m) {
    return QStringLiteral("a waypoint missed by %1 cm").arg(*r.worst_m * 100, 0, 'f', 1);
  }
  return {};
}

QJsonObject rowOf(const UnseenWorld& w, const UnseenReplay& r, const char* condition) {
  return QJsonObject{{"world", w.name},
                     {"seed", qint64(w.worldSeed)},
                     {"condition", condition},
                     {"shape", w.plan.shape},
                     {"turns", w.plan.turns},
                     {"length_m", w.plan.routeLength_m},
                     {"width_m", w.plan.width_m},
                     {"waypoints", w.waypoints},
                     {"success", r.within(kBar_m)},
                     {"within_10cm", r.within(kTightBar_m)},
                     {"failure", failureOf(w, r)},
                     {"worst_error_m", r.worst_m ? QJsonValue(*r.worst_m) : QJsonValue()},
                     {"mean_error_m", r.replayed ? QJsonValue(r.mean_m) : QJsonValue()},
                     {"duration_s", r.report.duration_s}};
}

QString cm(const std::optional<double>& m) {
  return m ? QString::number(*m * 100, 'f', 1) : QStringLiteral("–");
}
}  // namespace

ExperimentResult runUnseen(const ExperimentOptions& options) {
  ExperimentResult result;
  const int count = options.worlds > 0 ? options.worlds : 50;
  std::vector<UnseenWorld> worlds(static_cast<size_t>(count));
  TrialPool pool(options.jobs, *options.progress, options.terminal);
  pool.run(QStringLiteral("unseen"), count, [&](int i) {
    UnseenWorld& u = worlds[size_t(i)];
    const std::uint64_t trial = sim::trialSeed(options.seed, std::uint64_t(i));
    u.worldSeed = std::uint32_t(trial >> 32);
    const auto world = sim::generateWorld(u.worldSeed, {}, &u.error, &u.plan);
    if (!world) return;
    u.name = world->name;
    sim::MvhTeachSettings teach;
    teach.seed = trial;
    teach.timing = paperPlatformTiming("mvh");
    const auto route = sim::runMvhTeach(*world, teach, QStringLiteral("route"), &u.error);
    if (!route) {
      u.error = QStringLiteral("teaching failed: %1").arg(u.error);
      return;
    }
    u.waypoints = int(route->waypoints.size());
    u.taught = replay(*world, *route, trial);
    u.changed = replay(sim::changedConditions(*world, trial), *route, trial);
  });
  for (const UnseenWorld& u : worlds) {
    // The photos are missing: nothing was measured, and that is an input problem, not a result.
    if (u.name.isEmpty() && u.error.contains(QLatin1String("photo"))) {
      result.badInput = true;
      result.error = u.error;
      return result;
    }
  }

  QJsonArray rows;
  int taught17 = 0, taught10 = 0, changed17 = 0;
  QString md;
  QTextStream m(&md);
  m << "# Unseen worlds\n\n"
    << Tr::tr(
           "MVH in %1 generated buildings (run seed %2): each taught once by the scripted "
           "operator at 10 cm/s, replayed in the teaching conditions and under changed ones "
           "(exposure gain ×0.5–1.5, boxes moved or added, more people). Success: the replay "
           "finished with every waypoint within 17 cm (|lateral| and |forward|).")
           .arg(count)
           .arg(options.seed)
    << "\n\n| world seed | shape | turns | length (m) | width (m) | waypoints | taught: worst "
       "(cm) | taught: mean (cm) | changed: worst (cm) | changed: mean (cm) | failure "
       "|\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const UnseenWorld& u : worlds) {
    rows.append(rowOf(u, u.taught, "taught"));
    rows.append(rowOf(u, u.changed, "changed"));
    taught17 += u.taught.within(kBar_m);
    taught10 += u.taught.within(kTightBar_m);
    changed17 += u.changed.within(kBar_m);
    QStringList failures;
    if (const QString f = failureOf(u, u.taught); !f.isEmpty()) failures << "taught: " + f;
    if (u.error.isEmpty()) {
      if (const QString f = failureOf(u, u.changed); !f.isEmpty()) failures << "changed: " + f;
    }
    m << "| " << u.worldSeed << " | " << u.plan.shape << " | " << u.plan.turns << " | "
      << QString::number(u.plan.routeLength_m, 'f', 1) << " | "
      << QString::number(u.plan.width_m, 'f', 2) << " | " << u.waypoints << " | "
      << cm(u.taught.worst_m) << " | "
      << (u.taught.replayed ? QString::number(u.taught.mean_m * 100, 'f', 1) : "–") << " | "
      << cm(u.changed.worst_m) << " | "
      << (u.changed.replayed ? QString::number(u.changed.mean_m * 100, 'f', 1) : "–") << " | "
      << failures.join("; ").replace('|', '/') << " |\n";
  }
  const double n = count;
  const QJsonObject rates{{"taught_within_17cm", taught17 / n},
                          {"taught_within_10cm", taught10 / n},
                          {"changed_within_17cm", changed17 / n}};
  m << "\n"
    << Tr::tr(
           "Taught conditions: %1 of %2 within 17 cm (%3 %), %4 within 10 cm (%5 %). Changed "
           "conditions: %6 within 17 cm (%7 %).")
           .arg(taught17)
           .arg(count)
           .arg(100.0 * taught17 / n, 0, 'f', 0)
           .arg(taught10)
           .arg(100.0 * taught10 / n, 0, 'f', 0)
           .arg(changed17)
           .arg(100.0 * changed17 / n, 0, 'f', 0)
    << "\n";

  // The worst waypoint of every world in both conditions, against the two bars.
  LinePlot plot;
  plot.title = "unseen worlds: worst waypoint error per world";
  plot.xLabel = "world (index in the run)";
  plot.yLabel = "worst waypoint error (cm, failed replays at the top)";
  PlotSeries taught{"taught conditions", {200, 60, 0}, {}, true, 0};
  PlotSeries changed{"changed conditions", {0, 120, 220}, {}, true, 0};
  for (int i = 0; i < count; ++i) {
    const UnseenWorld& u = worlds[size_t(i)];
    auto y = [](const UnseenReplay& r) {
      return r.report.success && r.worst_m ? std::min(*r.worst_m * 100, 40.0) : 40.0;
    };
    taught.points.emplace_back(i, y(u.taught));
    changed.points.emplace_back(i + 0.3, y(u.changed));
  }
  plot.series = {taught, changed};
  plot.horizontalLines = {kTightBar_m * 100, kBar_m * 100};
  const QString png = QDir(options.outDir).filePath(QStringLiteral("unseen.png"));
  if (!plot.save(png, &result.error)) return result;
  result.files << png;

  const QJsonObject json{
      {"experiment", "unseen"}, {"seed", QString::number(options.seed)},
      {"worlds", count},        {"timing", timingToJson(paperPlatformTiming("mvh"))},
      {"rows", rows},           {"success_rate", rates}};
  finishExperiment(options, "unseen", json, md, result.files, &result);
  return result;
}

}  // namespace retrace::app
