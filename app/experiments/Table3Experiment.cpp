// retrace experiment table3: office-u at several speeds, MVH against QVN (the paper's Table III).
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
#include "hardware/sim/QvnTeachRun.h"
#include "hardware/sim/SimReplayRun.h"

namespace retrace::app {

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(Table3)
};

struct PaperCell {
  const char* method;
  double speed_cmps;
  double lat[2], fwd[2], run[2];
  bool failed;
};
const PaperCell kPaper[] = {
    {"mvh", 4, {-1, 1.5}, {-0.5, 1.5}, {174, 189}, false},
    {"mvh", 8, {-2.5, 1}, {1, 3.5}, {108, 121}, false},
    {"mvh", 10, {-1, 1.5}, {1, 3}, {96, 101}, false},
    {"mvh", 20, {-3, 2.5}, {-4.5, 1.5}, {70, 74}, false},
    {"mvh", 50, {-1.5, 2}, {2, 4.5}, {61, 64}, false},
    {"qvn", 4, {-2.5, 1}, {0.5, 1}, {135, 141}, false},
    {"qvn", 8, {-4.5, 3}, {2, 4.5}, {68, 71}, false},
    {"qvn", 10, {-9.5, -6.5}, {7, 11}, {55, 57}, false},
    {"qvn", 20, {}, {}, {}, true},
    {"qvn", 50, {}, {}, {}, true},
};

const PaperCell* paperCell(const QString& method, double speed_mps) {
  for (const PaperCell& c : kPaper) {
    if (method == QLatin1String(c.method) && std::abs(c.speed_cmps - speed_mps * 100) < 1e-6)
      return &c;
  }
  return nullptr;
}

QJsonObject paperTable3() {
  QJsonArray rows;
  for (const PaperCell& c : kPaper) {
    QJsonObject r{{"method", c.method}, {"speed_mps", c.speed_cmps / 100.0}};
    if (c.failed) {
      r.insert("result", "failed");
    } else {
      r.insert("lateral_error_m", QJsonArray{c.lat[0] / 100, c.lat[1] / 100});
      r.insert("forward_error_m", QJsonArray{c.fwd[0] / 100, c.fwd[1] / 100});
      r.insert("runtime_s", QJsonArray{c.run[0], c.run[1]});
    }
    rows.append(r);
  }
  return QJsonObject{
      {"source", "Table III of the paper: U-shaped office route, MVH 6.4 m, QVN 5.3 m"},
      {"rows", rows}};
}

QString range(double lo, double hi, double scale, int decimals) {
  return QStringLiteral("%1 ~ %2")
      .arg(lo * scale, 0, 'f', decimals)
      .arg(hi * scale, 0, 'f', decimals);
}

struct Cell {
  QString method;
  double speed_mps;
};
}  // namespace

ExperimentResult runTable3(const ExperimentOptions& options) {
  ExperimentResult result;
  const int perCell = options.trials > 0 ? options.trials : 3;
  QString error;
  const auto world = loadExperimentWorld("builtin:office-u", &error);
  if (!world) {
    result.error = error;
    return result;
  }
  // Teaching, once per method: MVH as usual, QVN at 10 cm/s with milestones.
  sim::MvhTeachSettings mvhTeach;
  mvhTeach.seed = options.seed;
  mvhTeach.timing = paperPlatformTiming("mvh");
  sim::QvnTeachSettings qvnTeach;
  qvnTeach.seed = options.seed;
  qvnTeach.timing = paperPlatformTiming("qvn");
  std::optional<route::Route> mvhRoute, qvnRoute;
  QString mvhError, qvnError;
  TrialPool teachPool(options.jobs, *options.progress, options.terminal);
  teachPool.run(QStringLiteral("table3 teaching"), 2, [&](int i) {
    if (i == 0)
      mvhRoute = sim::runMvhTeach(*world, mvhTeach, QStringLiteral("office-mvh"), &mvhError);
    if (i == 1)
      qvnRoute = sim::runQvnTeach(*world, qvnTeach, QStringLiteral("office-qvn"), &qvnError);
  });
  if (!mvhRoute || !qvnRoute) {
    result.error = Tr::tr("teaching failed: %1").arg(!mvhRoute ? mvhError : qvnError);
    return result;
  }

  const std::vector<double> speeds = options.speeds_mps.empty()
                                         ? std::vector<double>{0.04, 0.08, 0.10, 0.20, 0.50, 1.00}
                                         : options.speeds_mps;
  std::vector<Cell> cells;
  for (const QString& method : {QStringLiteral("mvh"), QStringLiteral("qvn")}) {
    for (double v : speeds) cells.push_back({method, v});
  }
  const int total = int(cells.size()) * perCell;
  std::vector<TrialOutcome> outcomes(static_cast<size_t>(total));
  const sim::StartOffsetRange small{0.05, -0.05, 0.05, 2.0};
  TrialPool pool(options.jobs, *options.progress, options.terminal);
  pool.run(QStringLiteral("table3"), total, [&](int i) {
    const Cell& cell = cells[size_t(i / perCell)];
    const route::Route& route = cell.method == QLatin1String("qvn") ? *qvnRoute : *mvhRoute;
    const std::uint64_t seed = sim::trialSeed(options.seed, std::uint64_t(i % perCell));
    sim::SimReplaySettings s;
    s.method = cell.method;
    s.speed_mps = cell.speed_mps;
    s.timing = paperPlatformTiming(cell.method);
    s.seed = seed;
    s.start = sim::offsetPose(sim::defaultReplayStart(*world, route),
                              sim::drawStartOffset(small, sim::trialSeed(seed, 2)));
    s.timeout_s = 60.0 + 4.0 * route.taughtLength_m() / cell.speed_mps + 30.0 * 4;
    outcomes[size_t(i)] = outcomeOf(sim::runSimReplay(*world, route, s));
  });

  QJsonArray rows, trialRows;
  QString md;
  QTextStream m(&md);
  m << "# Table III: MVH against QVN in office-u\n\n"
    << Tr::tr(
           "MVH route %1 m (%2 waypoints), QVN route %3 m (%4 milestones, corners rounded on "
           "%5 m). %6 trials per cell, seed %7, start offsets within ±5 cm and ±2°. MVH takes the "
           "speed as its maximum, QVN as its fixed speed. Errors at the final waypoint, in its "
           "frame; failures: the replay did not finish or ended more than 17 cm away.")
           .arg(mvhRoute->taughtLength_m(), 0, 'f', 2)
           .arg(mvhRoute->waypoints.size())
           .arg(qvnRoute->taughtLength_m(), 0, 'f', 2)
           .arg(qvnRoute->waypoints.size())
           .arg(qvnTeach.qvn.corner_radius_m)
           .arg(perCell)
           .arg(options.seed)
    << "\n\n| method | speed (cm/s) | failures | lateral (cm) | forward (cm) | runtime (s) | "
       "paper lateral | paper forward | paper runtime |\n|---|---|---|---|---|---|---|---|---|\n";
  LinePlot plot;
  plot.title = "Table III: runtime against speed (office-u), failures not drawn";
  plot.xLabel = "replay speed (cm/s)";
  plot.yLabel = "runtime (s)";
  PlotSeries mvhSeries{"mvh", {200, 60, 0}, {}, true, 0},
      qvnSeries{"qvn", {0, 120, 220}, {}, true, 0};
  for (size_t c = 0; c < cells.size(); ++c) {
    int failures = 0;
    double lat[2] = {1e9, -1e9}, fwd[2] = {1e9, -1e9}, run[2] = {1e9, -1e9};
    for (int k = 0; k < perCell; ++k) {
      const TrialOutcome& o = outcomes[c * size_t(perCell) + size_t(k)];
      trialRows.append(QJsonObject{{"method", cells[c].method},
                                   {"speed_mps", cells[c].speed_mps},
                                   {"trial", k},
                                   {"success", o.success},
                                   {"failure", o.report.failure},
                                   {"lateral_error_m", o.lateral_m},
                                   {"forward_error_m", o.forward_m},
                                   {"runtime_s", o.runtime_s}});
      if (!o.success) {
        ++failures;
        continue;
      }
      lat[0] = std::min(lat[0], o.lateral_m), lat[1] = std::max(lat[1], o.lateral_m);
      fwd[0] = std::min(fwd[0], o.forward_m), fwd[1] = std::max(fwd[1], o.forward_m);
      run[0] = std::min(run[0], o.runtime_s), run[1] = std::max(run[1], o.runtime_s);
      (cells[c].method == QLatin1String("qvn") ? qvnSeries : mvhSeries)
          .points.emplace_back(cells[c].speed_mps * 100, o.runtime_s);
    }
    const bool any = failures < perCell;
    QJsonObject row{{"method", cells[c].method},
                    {"speed_mps", cells[c].speed_mps},
                    {"trials", perCell},
                    {"failures", failures}};
    const auto pair = [&](const double* v) {
      return any ? QJsonValue(QJsonArray{v[0], v[1]}) : QJsonValue(QJsonValue::Null);
    };
    row.insert("lateral_error_m", pair(lat));
    row.insert("forward_error_m", pair(fwd));
    row.insert("runtime_s", pair(run));
    rows.append(row);
    const PaperCell* p = paperCell(cells[c].method, cells[c].speed_mps);
    const QString paperLat = !p          ? QStringLiteral("–")
                             : p->failed ? QStringLiteral("failed")
                                         : range(p->lat[0], p->lat[1], 1, 1);
    const QString paperFwd = !p          ? QStringLiteral("–")
                             : p->failed ? QStringLiteral("failed")
                                         : range(p->fwd[0], p->fwd[1], 1, 1);
    const QString paperRun = !p          ? QStringLiteral("(beyond the paper)")
                             : p->failed ? QStringLiteral("failed")
                                         : range(p->run[0], p->run[1], 1, 0);
    m << "| " << cells[c].method << " | " << cells[c].speed_mps * 100 << " | " << failures << "/"
      << perCell << " | " << (any ? range(lat[0], lat[1], 100, 1) : QStringLiteral("failed"))
      << " | " << (any ? range(fwd[0], fwd[1], 100, 1) : QStringLiteral("failed")) << " | "
      << (any ? range(run[0], run[1], 1, 0) : QStringLiteral("failed")) << " | " << paperLat
      << " | " << paperFwd << " | " << paperRun << " |\n";
  }
  plot.series = {mvhSeries, qvnSeries};
  const QJsonObject json{{"experiment", "table3"},
                         {"world", "builtin:office-u"},
                         {"seed", QString::number(options.seed)},
                         {"timing", QJsonObject{{"mvh", timingToJson(paperPlatformTiming("mvh"))},
                                                {"qvn", timingToJson(paperPlatformTiming("qvn"))}}},
                         {"mvh_route_length_m", mvhRoute->taughtLength_m()},
                         {"qvn_route_length_m", qvnRoute->taughtLength_m()},
                         {"rows", rows},
                         {"trials", trialRows},
                         {"paper", paperTable3()}};
  m << "\n" << Tr::tr("Per-trial results and failure reasons are in table3.json.") << "\n";
  const QString pngPath = QDir(options.outDir).filePath("table3-runtime.png");
  if (plot.save(pngPath, &result.error)) {
    finishExperiment(options, "table3", json, md, {pngPath}, &result);
  }
  return result;
}

}  // namespace retrace::app
