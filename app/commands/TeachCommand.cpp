// retrace teach: teaches a simulated world's route headlessly and saves it.
#include <QCoreApplication>
#include <QFileInfo>

#include "app/Arguments.h"
#include "app/Command.h"
#include "core/route/RouteStorage.h"
#include "hardware/sim/MvhTeachRun.h"
#include "hardware/sim/QvnTeachRun.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::app {

namespace {

class TeachCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(TeachCommand)

 public:
  QString name() const override { return QStringLiteral("teach"); }
  QString summary() const override {
    return tr("Teach a simulated world's route with the scripted operator and save it.");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addOption({"world", tr("World file or builtin:NAME."), tr("world")});
    parser.addOption({"out", tr("Route folder to write (NAME.retrace)."), tr("route")});
    parser.addOption({"speed-mps", tr("Teaching speed (default 0.1)."), tr("m/s")});
    parser.addOption({"turn-dps", tr("Teaching turn rate (default 4)."), tr("deg/s")});
    parser.addOption({"features", tr("sift (default), orb or akaze."), tr("type")});
    parser.addOption({"seed", tr("Seed of the odometry noise (default 1)."), tr("n")});
    parser.addOption({"method",
                      tr("mvh (default: waypoints for mvh, mvh-disp and evh) or qvn (milestones "
                         "every 0.8 s with KLT corners, corners rounded)."),
                      tr("method")});
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    if (!noPositionalArguments(parser, console)) return kExitUsage;
    const auto worldName = requiredOption(parser, "world", console);
    if (!worldName) return kExitUsage;
    const auto out = requiredOption(parser, "out", console);
    if (!out) return kExitUsage;
    const auto speed = numberOption(parser, "speed-mps", 0.1, 0.01, 2.0, console);
    const auto turn = numberOption(parser, "turn-dps", 4.0, 0.5, 90.0, console);
    const auto seed = integerOption(parser, "seed", 1, 0, 4294967295, console);
    if (!speed || !turn || !seed) return kExitUsage;

    sim::MvhTeachSettings settings;
    settings.driving.speed_mps = *speed;
    settings.driving.turn_dps = *turn;
    settings.seed = std::uint64_t(*seed);
    if (parser.isSet("features")) {
      const auto type = vision::parseFeatureType(parser.value("features"));
      if (!type) {
        return console.fail(
            kExitUsage,
            tr("--features: expected sift, orb or akaze, got '%1'").arg(parser.value("features")));
      }
      settings.session.vision.features.type = *type;
    }

    sim::WorldError worldError;
    const auto world = sim::loadWorld(*worldName, &worldError);
    if (!world) return console.fail(kExitUsage, worldError.message());
    if (const QString problem = outputFolderProblem(*out); !problem.isEmpty()) {
      return console.fail(kExitUsage, tr("--out: %1").arg(problem));
    }

    // Refused before teaching: a save replaces the whole folder, so --out must be new, empty or
    // a route.
    if (const auto inTheWay = route::RouteStorage::checkDestination(*out)) {
      return console.fail(kExitUsage, tr("--out: %1").arg(inTheWay->toString()));
    }

    const QString method = optionOr(parser, "method", QStringLiteral("mvh"));
    if (method != QLatin1String("mvh") && method != QLatin1String("qvn")) {
      return console.fail(kExitUsage, tr("--method: expected mvh or qvn, got '%1'").arg(method));
    }
    QString error;
    QString routeName = QFileInfo(*out).fileName();
    if (routeName.endsWith(QLatin1String(".retrace"))) routeName.chop(8);
    std::optional<route::Route> route;
    if (method == QLatin1String("qvn")) {
      sim::QvnTeachSettings qvn;
      qvn.qvn.teach_speed_mps = *speed;
      qvn.qvn.teach_turn_dps = *turn;
      qvn.seed = settings.seed;
      route = sim::runQvnTeach(*world, qvn, routeName, &error);
    } else {
      route = sim::runMvhTeach(*world, settings, routeName, &error);
    }
    if (!route) return console.fail(kExitTaskFailed, error);
    const route::SaveResult saved = route::RouteStorage::save(*route, *out);
    if (!saved.ok()) {
      return console.fail(saved.refused ? kExitUsage : kExitTaskFailed, saved.error->toString());
    }

    console.out() << tr("taught %n waypoint(s) (%1 intermediate, %2 stop, %3 final), %4 m, in %5 s "
                        "of simulated time",
                        nullptr, int(route->waypoints.size()))
                         .arg(route->count(route::WaypointKind::Intermediate))
                         .arg(route->count(route::WaypointKind::Stop))
                         .arg(route->count(route::WaypointKind::Final))
                         .arg(route->taughtLength_m(), 0, 'f', 2)
                         .arg(route->teaching.value("duration_s").toDouble(), 0, 'f', 1)
                  << '\n'
                  << tr("saved %1").arg(*out) << Qt::endl;
    return kExitSuccess;
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::TeachCommand;
RETRACE_REGISTER_COMMAND(TeachCommand)
