// retrace experiment NAME: reruns one of the paper's experiments in the simulator and writes
// NAME.json, NAME.md and PNG plots.
#include <unistd.h>

#include <QCoreApplication>
#include <QElapsedTimer>

#include "app/Arguments.h"
#include "app/Command.h"
#include "app/experiments/Experiments.h"
#include "app/experiments/TrialPool.h"

namespace retrace::app {

namespace {

class ExperimentCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(ExperimentCommand)

 public:
  QString name() const override { return QStringLiteral("experiment"); }
  QString summary() const override {
    return tr(
        "Rerun one of the paper's experiments (table1, table2, table3, fig6) in the "
        "simulator, or homing in generated worlds (unseen).");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addPositionalArgument(QStringLiteral("name"),
                                 tr("table1, table2, table3, fig6 or unseen."));
    parser.addOption({"out", tr("Folder for NAME.json, NAME.md and the plots."), tr("dir")});
    parser.addOption({"trials",
                      tr("Trials (table2: 30, table3: 3 per cell, table1: 1 per world, fig6: "
                         "landmark sets, 1)."),
                      tr("n")});
    parser.addOption({"worlds", tr("unseen: generated worlds (default 50)."), tr("n")});
    parser.addOption({"seed", tr("Seed of the whole run (default 1)."), tr("n")});
    parser.addOption({"jobs", tr("Trials run in parallel (default: all cores)."), tr("n")});
    parser.addOption({"speeds",
                      tr("table3: comma-separated replay speeds in m/s (default "
                         "0.04,0.08,0.1,0.2,0.5,1)."),
                      tr("list")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const QStringList args = parser.positionalArguments();
    if (args.size() != 1) {
      return console.fail(kExitUsage, tr("expected one experiment name (%1)")
                                          .arg(experimentNames().join(QStringLiteral(", "))));
    }
    const auto experiment = experimentByName(args.first());
    if (!experiment) {
      return console.fail(kExitUsage, tr("unknown experiment '%1' (known: %2)")
                                          .arg(args.first(), experimentNames().join(", ")));
    }
    const auto out = requiredOption(parser, "out", console);
    if (!out) return kExitUsage;
    const auto trials = integerOption(parser, "trials", -1, 1, 10000, console);
    if (!trials) return kExitUsage;
    const auto worlds = integerOption(parser, "worlds", -1, 1, 10000, console);
    if (!worlds) return kExitUsage;
    if (parser.isSet("worlds") && args.first() != QLatin1String("unseen")) {
      return console.fail(kExitUsage, tr("--worlds is for the unseen experiment"));
    }
    const auto seed = integerOption(parser, "seed", 1, 0, 4294967295, console);
    if (!seed) return kExitUsage;
    const auto jobs = integerOption(parser, "jobs", TrialPool::defaultJobs(), 1, 256, console);
    if (!jobs) return kExitUsage;
    const auto speeds = numberListOption(parser, "speeds", 0.01, 1.2, console);
    if (!speeds) return kExitUsage;

    ExperimentOptions options;
    options.outDir = *out;
    options.trials = int(*trials);
    options.worlds = int(*worlds);
    options.seed = std::uint64_t(*seed);
    options.jobs = int(*jobs);
    options.speeds_mps = *speeds;
    if (!createOutputFolder(options.outDir, console)) return kExitUsage;
    QTextStream progress(stderr);
    options.progress = &progress;
    options.terminal = isatty(fileno(stderr)) != 0;
    options.out = &console.out();

    QElapsedTimer clock;
    clock.start();
    const ExperimentResult result = (*experiment)(options);
    if (!result.ok) {
      return console.fail(result.badInput ? kExitUsage : kExitTaskFailed, result.error);
    }
    console.out() << tr("%1 done in %2 s with %3 jobs; wrote %4")
                         .arg(args.first())
                         .arg(clock.elapsed() / 1000.0, 0, 'f', 1)
                         .arg(options.jobs)
                         .arg(result.files.join(QStringLiteral(", ")))
                  << Qt::endl;
    return kExitSuccess;
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::ExperimentCommand;
RETRACE_REGISTER_COMMAND(ExperimentCommand)
