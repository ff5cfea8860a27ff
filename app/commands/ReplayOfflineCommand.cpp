// `retrace replay-offline --dataset D --route R --out DIR`: what MVH would have decided on a
// recorded image sequence, frame by frame, without driving.
#include <QCoreApplication>
#include <QDir>

#include <opencv2/imgproc.hpp>

#include "app/Arguments.h"
#include "app/Command.h"
#include "core/AtomicFile.h"
#include "core/dataset/Dataset.h"
#include "core/homing/MvhEngine.h"
#include "core/homing/TelemetryCsv.h"
#include "core/route/CameraMatch.h"
#include "core/route/RouteStorage.h"

namespace retrace::app {

namespace {

class ReplayOfflineCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(ReplayOfflineCommand)

 public:
  QString name() const override { return QStringLiteral("replay-offline"); }
  QString summary() const override {
    return tr("Run the homing core over a recorded dataset without driving; write its telemetry.");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption(
        {"dataset", tr("Recorded dataset folder (docs/dataset-format.md)."), tr("dir")});
    parser.addOption({"route", tr("Route folder (NAME.retrace)."), tr("route")});
    parser.addOption({"method", tr("mvh (default) or mvh-disp."), tr("method")});
    parser.addOption(
        {"allow-rescale", tr("Accept a dataset camera of another resolution or calibration.")});
    parser.addOption({"out",
                      tr("Folder for telemetry.csv, arrivals.csv and the trajectories in TUM "
                         "format (odometry.tum, ground_truth.tum)."),
                      tr("dir")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!noPositionalArguments(parser, console)) return kExitUsage;
    const auto datasetPath = requiredOption(parser, "dataset", console);
    if (!datasetPath) return kExitUsage;
    const auto routePath = requiredOption(parser, "route", console);
    if (!routePath) return kExitUsage;
    const auto out = requiredOption(parser, "out", console);
    if (!out) return kExitUsage;

    homing::MvhEngineSettings settings;
    const QString method = optionOr(parser, "method", QStringLiteral("mvh"));
    if (method == QLatin1String("mvh-disp")) {
      settings.mvh.arrival_signal = homing::ArrivalSignal::MeanAbsDuv;
    } else if (method != QLatin1String("mvh")) {
      return console.fail(kExitUsage,
                          tr("--method: expected mvh or mvh-disp, got '%1'").arg(method));
    }
    QString error;
    const auto dataset = dataset::readDataset(*datasetPath, &error);
    if (!dataset) return console.fail(kExitUsage, error);
    if (dataset->frames.empty()) {
      return console.fail(kExitUsage, tr("%1: the dataset holds no frames").arg(*datasetPath));
    }
    const route::LoadResult loaded = route::RouteStorage::load(*routePath);
    if (!loaded.ok()) return console.fail(kExitUsage, loaded.error->toString());
    const route::Route& route = *loaded.route;
    if (!route::checkCameraMatchesRoute(dataset->info.camera, route, parser.isSet("allow-rescale"),
                                        &error, QStringLiteral("--allow-rescale"))) {
      return console.fail(kExitUsage, tr("%1: %2").arg(*datasetPath, error));
    }

    if (!createOutputFolder(*out, console)) return kExitUsage;
    const QDir dir(*out);
    homing::TelemetryCsvWriter telemetry;
    if (!telemetry.open(dir.filePath("telemetry.csv"), &error)) {
      return console.fail(kExitUsage, error);
    }
    QByteArray arrivals = "waypoint,frame_seq,t_s\n";

    homing::MvhEngine engine(route, settings);
    QTextStream& o = console.out();
    int steps = 0;
    for (size_t i = 0; i < dataset->frames.size(); ++i) {
      const dataset::FrameRecord& f = dataset->frames[i];
      cv::Mat image = dataset->loadImage(i, &error);
      if (image.empty()) return console.fail(kExitUsage, error);
      if (image.cols != route.camera.width || image.rows != route.camera.height) {
        cv::Mat scaled;
        cv::resize(image, scaled, cv::Size(route.camera.width, route.camera.height), 0, 0,
                   cv::INTER_AREA);
        image = scaled;
      }
      const std::optional<Pose2D> odometry = dataset::poseAt(dataset->odometry, f.t_s);
      const homing::HomingStep step = engine.step(image, f.t_s, odometry);
      ++steps;
      homing::TelemetryRow row;
      row.record = step.record;
      row.groundTruth = dataset::poseAt(dataset->groundTruth, f.t_s);
      row.odometry = odometry;
      telemetry.write(row);
      if (step.decision.arrived) {
        arrivals += QStringLiteral("%1,%2,%3\n")
                        .arg(step.decision.arrivedWaypoint)
                        .arg(f.seq)
                        .arg(f.t_s, 0, 'g', 17)
                        .toUtf8();
        o << tr("arrived at waypoint %1 at frame %2 (%3 s)")
                 .arg(step.decision.arrivedWaypoint + 1)
                 .arg(f.seq)
                 .arg(f.t_s, 0, 'f', 2)
          << '\n';
      }
      const homing::HomingState state = step.decision.state;
      if (state == homing::HomingState::Finished || state == homing::HomingState::Lost) break;
    }
    if (!telemetry.close(&error)) return console.fail(kExitTaskFailed, error);
    if (!writeFileAtomically(dir.filePath("arrivals.csv"), arrivals, &error)) {
      return console.fail(kExitTaskFailed, error);
    }
    // The recorded trajectories, for evo and similar tools.
    QStringList written = {dir.filePath("telemetry.csv"), dir.filePath("arrivals.csv")};
    const std::pair<const std::vector<dataset::PoseSample>*, const char*> trajectories[] = {
        {&dataset->odometry, "odometry.tum"}, {&dataset->groundTruth, "ground_truth.tum"}};
    for (const auto& [samples, name] : trajectories) {
      if (samples->empty()) continue;
      if (!dataset::writeTumTrajectory(dir.filePath(name), *samples, &error)) {
        return console.fail(kExitTaskFailed, error);
      }
      written << dir.filePath(name);
    }
    o << tr("%1 of %2 frames processed, final state %3")
             .arg(steps)
             .arg(dataset->frames.size())
             .arg(QString::fromLatin1(homing::homingStateName(engine.state())))
      << '\n';
    o << tr("wrote %1").arg(written.join(QStringLiteral(", "))) << Qt::endl;
    return engine.state() == homing::HomingState::Finished ? kExitSuccess : kExitTaskFailed;
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::ReplayOfflineCommand;
RETRACE_REGISTER_COMMAND(ReplayOfflineCommand)
