// retrace replay: replays a taught route in the simulator and writes report.json and
// telemetry.csv.
#include <QCoreApplication>
#include <QDir>

#include "app/Arguments.h"
#include "app/Command.h"
#include "core/dataset/DatasetRecorder.h"
#include "core/homing/CachedReferences.h"
#include "core/homing/MvhParameterTable.h"
#include "core/route/CameraMatch.h"
#include "core/route/RouteStorage.h"
#include "core/run/ReplayMethods.h"
#include "core/run/ReplayRun.h"
#include "hardware/sim/SimReplayRun.h"
#include "hardware/sim/SimulatedRig.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

namespace {

class ReplayCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(ReplayCommand)

 public:
  QString name() const override { return QStringLiteral("replay"); }
  QString summary() const override {
    return tr("Replay a taught route in the simulator and report the waypoint errors.");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption(
        {"world", tr("World file or builtin:NAME (default: the route's world)."), tr("world")});
    parser.addOption({"route", tr("Route folder (NAME.retrace)."), tr("route")});
    parser.addOption({"method",
                      tr("mvh (default), mvh-disp, evh or qvn (qvn needs a route taught "
                         "with --method qvn)."),
                      tr("method")});
    parser.addOption({"max-speed-mps",
                      tr("Maximal replay speed of mvh, mvh-disp and evh (default 0.5, 0.5, 0.3); "
                         "the fixed speed of qvn (default 0.1)."),
                      tr("m/s")});
    parser.addOption(
        {"start", tr("Start pose (default: where the route was taught from)."), tr("x,z,heading")});
    parser.addOption({"seed", tr("Seed of the odometry and sensor noise (default 1)."), tr("n")});
    parser.addOption({"out", tr("Folder for report.json and telemetry.csv."), tr("dir")});
    parser.addOption({"param",
                      tr("Set a parameter of the method, e.g. arrival_dv_px=4 (repeatable)."),
                      tr("name=value")});
    parser.addOption({"record",
                      tr("Also record the run as a dataset in this new folder "
                         "(docs/dataset-format.md), for replay-offline."),
                      tr("dir")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!noPositionalArguments(parser, console)) return kExitUsage;
    const auto routePath = requiredOption(parser, "route", console);
    if (!routePath) return kExitUsage;
    const auto out = requiredOption(parser, "out", console);
    if (!out) return kExitUsage;
    const auto maxSpeed = numberOption(parser, "max-speed-mps", -1.0, 0.01, 5.0, console);
    const auto seed = integerOption(parser, "seed", 1, 0, 4294967295, console);
    if (!maxSpeed || !seed) return kExitUsage;

    sim::SimReplaySettings settings;
    if (parser.isSet("max-speed-mps")) settings.speed_mps = *maxSpeed;
    settings.seed = std::uint64_t(*seed);
    const QString method = optionOr(parser, "method", QStringLiteral("mvh"));
    if (!run::replayMethodNames().contains(method)) {
      return console.fail(kExitUsage, tr("--method: expected one of %1, got '%2'")
                                          .arg(run::replayMethodNames().join(", "), method));
    }
    settings.method = method;
    for (const QString& assignment : parser.values("param")) {
      QString error;
      if (!run::setReplayMethodParameter(settings, method, assignment, &error)) {
        return console.fail(kExitUsage, tr("--param: %1").arg(error));
      }
    }
    if (parser.isSet("start")) {
      settings.start = parsePose(parser.value("start"));
      if (!settings.start) {
        return console.fail(kExitUsage, tr("--start: expected X,Z,HEADING in metres and degrees, "
                                           "got '%1'")
                                            .arg(parser.value("start")));
      }
    }

    const route::LoadResult loaded = route::RouteStorage::load(*routePath);
    if (!loaded.ok()) return console.fail(kExitUsage, loaded.error->toString());
    const route::Route& route = *loaded.route;
    if (run::replayMethodInfo(method)->usesReferenceFeatures) {
      // Reference features from the route's feature cache, written back where missing.
      int computed = 0;
      settings.references =
          homing::cachedReferences(*routePath, route, settings.engine.vision.features, &computed);
      if (computed > 0) {
        console.err() << tr("extracted the features of %n reference image(s) into the route's "
                            "feature cache",
                            nullptr, computed)
                      << Qt::endl;
      }
    }
    {
      // The route must suit the method before the world is loaded (route check refuses the same).
      QString why;
      if (!run::makeReplayMethod(method, route, settings, &why)) {
        return console.fail(kExitUsage, tr("%1: %2").arg(*routePath, why));
      }
    }
    const QString worldName = optionOr(parser, "world", route.world);
    if (worldName.isEmpty()) {
      return console.fail(kExitUsage, tr("--world is required: the route names no world"));
    }
    sim::WorldError worldError;
    const auto world = sim::loadWorld(worldName, &worldError);
    if (!world) return console.fail(kExitUsage, worldError.message());
    {
      // The simulator's camera is the world's: it must be the camera the route was taught with.
      QString why;
      if (!route::checkCameraMatchesRoute(world->camera.model(), route, false, &why)) {
        return console.fail(
            kExitUsage,
            tr("%1: the world's camera does not suit the route: %2").arg(worldName, why));
      }
    }

    if (!createOutputFolder(*out, console)) return kExitUsage;
    QDir dir(*out);
    // Simulated time: waiting for the disk stalls no robot, and the dataset keeps every frame.
    dataset::DatasetRecorderSettings recorderSettings;
    recorderSettings.wait_when_full = true;
    dataset::DatasetRecorder recorder(recorderSettings);
    QString error;
    if (parser.isSet("record")) {
      dataset::DatasetInfo info;
      info.source = QStringLiteral("sim-replay");
      info.camera_uri = QStringLiteral("sim:");
      info.camera = route.camera;
      info.world = worldName;
      info.route = *routePath;
      if (!recorder.open(parser.value("record"), info, &error)) {
        return console.fail(kExitUsage, tr("--record: %1").arg(error));
      }
      settings.recorder = &recorder;
    }
    sim::SimRobotSettings robotSettings;
    robotSettings.odometry_seed = settings.seed;
    sim::SimulatedRig rig(*world, robotSettings);
    settings.start = settings.start.value_or(sim::defaultReplayStart(*world, route));
    settings.routeName = *routePath;
    settings.outputFolder = *out;
    run::ReplayRun replay(rig, route, settings);
    if (!replay.ready())
      return console.fail(kExitUsage, tr("%1: %2").arg(*routePath, replay.error()));
    replay.start();
    if (!replay.outputError().isEmpty()) return console.fail(kExitUsage, replay.outputError());
    run::runToEnd(replay);
    const homing::ReplayReport& report = replay.report();
    if (!replay.outputError().isEmpty()) return console.fail(kExitTaskFailed, replay.outputError());
    QString recordingError;
    const bool recorded = !settings.recorder || recorder.finish(&recordingError);

    QTextStream& o = console.out();
    o << (report.success ? tr("success") : tr("failed: %1").arg(report.failure)) << '\n';
    o << tr("duration %1 s, distance %2 m, collisions %3")
             .arg(report.duration_s, 0, 'f', 1)
             .arg(report.distance_m, 0, 'f', 2)
             .arg(report.collisions)
      << '\n';
    for (const homing::WaypointResult& w : report.waypoints) {
      if (!w.reached) {
        o << tr("waypoint %1 (%2): not reached").arg(w.index + 1).arg(w.kind) << '\n';
      } else if (w.lateral_error_m) {
        o << tr("waypoint %1 (%2): lateral %3 cm, forward %4 cm, heading %5 deg, at %6 s")
                 .arg(w.index + 1)
                 .arg(w.kind)
                 .arg(*w.lateral_error_m * 100, 0, 'f', 1)
                 .arg(*w.forward_error_m * 100, 0, 'f', 1)
                 .arg(*w.heading_error_deg, 0, 'f', 1)
                 .arg(w.arrival_time_s, 0, 'f', 1)
          << '\n';
      } else {
        o << tr("waypoint %1 (%2): reached at %3 s")
                 .arg(w.index + 1)
                 .arg(w.kind)
                 .arg(w.arrival_time_s)
          << '\n';
      }
    }
    o << tr("wrote %1 and %2").arg(dir.filePath("report.json"), dir.filePath("telemetry.csv"))
      << Qt::endl;
    if (settings.recorder && recorded) {
      o << tr("recorded %1 frames (%2 dropped) in %3")
               .arg(recorder.framesWritten())
               .arg(recorder.framesDropped())
               .arg(parser.value("record"))
        << Qt::endl;
    } else if (settings.recorder) {
      // The run is what counts: a failed recording is a warning, not a failed replay.
      console.err() << tr("warning: the recording stopped: %1").arg(recordingError) << Qt::endl;
    }
    return report.success ? kExitSuccess : kExitTaskFailed;
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::ReplayCommand;
RETRACE_REGISTER_COMMAND(ReplayCommand)
