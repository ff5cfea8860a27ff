// `retrace bench NAME`: timing benchmarks, one thread, reported as median and spread.
//
// Each benchmark is one entry of kBenchmarks: a name, a one-line summary and a function that
// measures and returns rows of samples. The command handles the options (--world, --frames),
// the single-thread setup and the statistics, so that every benchmark is reported the same way.
#include <QCoreApplication>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <vector>

#include "app/Arguments.h"
#include "app/Command.h"
#include "app/commands/Benchmark.h"
#include "app/commands/HomingBenchmark.h"
#include "app/commands/RouteCheckBenchmark.h"
#include "hardware/sim/Renderer.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

namespace {

/// Median and spread of a set of timings.
struct Spread {
  double median = 0, p10 = 0, p90 = 0, mad = 0, min = 0, max = 0;
};

double quantile(std::vector<double> sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * double(sorted.size() - 1);
  const std::size_t i = std::size_t(pos);
  const double f = pos - double(i);
  return i + 1 < sorted.size() ? sorted[i] * (1 - f) + sorted[i + 1] * f : sorted[i];
}

Spread spreadOf(std::vector<double> v) {
  Spread s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.median = quantile(v, 0.5);
  s.p10 = quantile(v, 0.1);
  s.p90 = quantile(v, 0.9);
  s.min = v.front();
  s.max = v.back();
  std::vector<double> dev;
  for (double x : v) dev.push_back(std::abs(x - s.median));
  std::sort(dev.begin(), dev.end());
  s.mad = quantile(dev, 0.5);
  return s;
}

std::vector<BenchRow> benchRender(const BenchInput& in) {
  using Clock = std::chrono::steady_clock;
  const std::vector<Pose2D> poses = posesAlongRoute(in.world, in.frames);
  std::vector<BenchRow> rows;
  const int sizes[][2] = {{320, 240}, {640, 480}};
  for (const auto& size : sizes) {
    BenchRow row;
    row.configuration = QStringLiteral("%1x%2").arg(size[0]).arg(size[1]);
    sim::RenderOptions options;
    options.width = size[0];
    options.height = size[1];
    const auto t0 = Clock::now();
    sim::Renderer renderer(in.world, options);
    row.setup_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    for (int i = 0; i < 3; ++i) renderer.render(poses[std::size_t(i) % poses.size()], 0.0);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const double cpu0 = threadCpu_ms();
      const auto a = Clock::now();
      const cv::Mat image = renderer.render(poses[i], 0.1 * double(i));
      const auto b = Clock::now();
      const double cpu1 = threadCpu_ms();
      if (image.empty()) continue;
      row.samples_ms.push_back(std::chrono::duration<double, std::milli>(b - a).count());
      row.cpu_ms.push_back(cpu1 - cpu0);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

struct Benchmark {
  const char* name;
  const char* summary;  ///< translated in the "BenchCommand" context
  const char* defaultWorld;
  std::vector<BenchRow> (*run)(const BenchInput&);
  int defaultFrames = 200;
};

const Benchmark kBenchmarks[] = {
    {"render",
     QT_TRANSLATE_NOOP("BenchCommand",
                       "ms per rendered camera frame at 320x240 and 640x480 along the route"),
     "builtin:hallway-l35-similar", &benchRender},
    {"homing",
     QT_TRANSLATE_NOOP("BenchCommand",
                       "ms per homing step (features, matching, geometry, decision) with SIFT and "
                       "ORB at 320x240 and 640x480 along the route"),
     "builtin:hallway-l35-similar", &benchHoming},
    {"route-check",
     QT_TRANSLATE_NOOP("BenchCommand",
                       "ms per 'route check' of a route of --waypoints waypoints (default 1000), "
                       "without and with a feature cache; --frames checks each (default 5)"),
     "builtin:hall-rectangle", &benchRouteCheck, 5},
};

}  // namespace

class BenchCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(BenchCommand)

 public:
  QString name() const override { return QStringLiteral("bench"); }
  QString summary() const override {
    return QCoreApplication::translate("BenchCommand",
                                       "Time a part of Retrace on one thread (median and spread).");
  }

  void addOptions(QCommandLineParser& parser) const override {
    QString names;
    for (const Benchmark& b : kBenchmarks) {
      names +=
          QStringLiteral("%1: %2. ")
              .arg(QLatin1String(b.name), QCoreApplication::translate("BenchCommand", b.summary));
    }
    parser.addPositionalArgument(QStringLiteral("benchmark"), names.trimmed(),
                                 QStringLiteral("NAME"));
    parser.addOption(
        {QStringLiteral("world"),
         QCoreApplication::translate("BenchCommand",
                                     "The world file or builtin:NAME (default: the benchmark's)."),
         QStringLiteral("world")});
    parser.addOption({QStringLiteral("frames"),
                      QCoreApplication::translate("BenchCommand",
                                                  "Number of timed samples per configuration "
                                                  "(default 200; route-check: 5)."),
                      QStringLiteral("n")});
    parser.addOption({QStringLiteral("waypoints"),
                      QCoreApplication::translate("BenchCommand",
                                                  "Waypoints of the route (route-check; default "
                                                  "1000)."),
                      QStringLiteral("n")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const QStringList args = parser.positionalArguments();
    if (args.size() != 1) {
      return console.fail(kExitUsage, tr("give one benchmark: %1").arg(benchmarkNames()));
    }
    const Benchmark* bench = nullptr;
    for (const Benchmark& b : kBenchmarks) {
      if (args.first() == QLatin1String(b.name)) bench = &b;
    }
    if (!bench) {
      return console.fail(
          kExitUsage,
          tr("unknown benchmark '%1'; the benchmarks are: %2").arg(args.first(), benchmarkNames()));
    }
    const auto frames =
        integerOption(parser, QStringLiteral("frames"), bench->defaultFrames, 1, 100000, console);
    if (!frames) return kExitUsage;
    const auto waypoints =
        integerOption(parser, QStringLiteral("waypoints"), 1000, 1, 100000, console);
    if (!waypoints) return kExitUsage;
    const QString worldName =
        optionOr(parser, QStringLiteral("world"), QString::fromLatin1(bench->defaultWorld));
    sim::WorldError error;
    std::optional<sim::World> world = sim::loadWorld(worldName, &error);
    if (!world) return console.fail(kExitUsage, tr("--world: %1").arg(error.message()));

    cv::setNumThreads(1);
    BenchInput input{std::move(*world), int(*frames), int(*waypoints)};
    const std::vector<BenchRow> rows = bench->run(input);
    if (rows.empty()) {
      return console.fail(kExitUsage, tr("--world: %1 has nothing to measure for benchmark %2 "
                                         "(it needs a route with a leg longer than 0.75 m)")
                                          .arg(worldName, QLatin1String(bench->name)));
    }

    QTextStream& out = console.out();
    out << tr("benchmark %1, world %2, one thread").arg(QLatin1String(bench->name), worldName)
        << Qt::endl;
    out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9")
               .arg(tr("configuration"), -14)
               .arg(tr("samples"), 8)
               .arg(tr("median_ms"), 10)
               .arg(tr("p10_ms"), 8)
               .arg(tr("p90_ms"), 8)
               .arg(tr("mad_ms"), 8)
               .arg(tr("max_ms"), 8)
               .arg(tr("cpu_median_ms"), 14)
               .arg(tr("setup_ms"), 9)
        << Qt::endl;
    for (const BenchRow& row : rows) {
      const Spread s = spreadOf(row.samples_ms);
      const Spread cpu = spreadOf(row.cpu_ms);
      out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9")
                 .arg(row.configuration, -14)
                 .arg(row.samples_ms.size(), 8)
                 .arg(s.median, 10, 'f', 3)
                 .arg(s.p10, 8, 'f', 3)
                 .arg(s.p90, 8, 'f', 3)
                 .arg(s.mad, 8, 'f', 3)
                 .arg(s.max, 8, 'f', 3)
                 .arg(cpu.median, 14, 'f', 3)
                 .arg(row.setup_ms, 9, 'f', 1)
          << Qt::endl;
    }
    printDetails(rows, out);
    return kExitSuccess;
  }

 private:
  /// The medians of the rows' further quantities (stage times, counts), one column each.
  static void printDetails(const std::vector<BenchRow>& rows, QTextStream& out) {
    const auto withDetails = std::find_if(rows.begin(), rows.end(),
                                          [](const BenchRow& r) { return !r.details.empty(); });
    if (withDetails == rows.end()) return;
    out << Qt::endl << tr("medians per sample:") << Qt::endl;
    QString header = QStringLiteral("%1").arg(tr("configuration"), -14);
    for (const BenchDetail& d : withDetails->details)
      header += QStringLiteral(" %1").arg(d.name, 16);
    out << header << Qt::endl;
    for (const BenchRow& row : rows) {
      QString line = QStringLiteral("%1").arg(row.configuration, -14);
      for (const BenchDetail& d : row.details) {
        line += QStringLiteral(" %1").arg(spreadOf(d.values).median, 16, 'f', 3);
      }
      out << line << Qt::endl;
    }
  }

  static QString benchmarkNames() {
    QStringList names;
    for (const Benchmark& b : kBenchmarks) names << QLatin1String(b.name);
    return names.join(QStringLiteral(", "));
  }
};

RETRACE_REGISTER_COMMAND(BenchCommand)

}  // namespace retrace::app
