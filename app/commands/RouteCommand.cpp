// retrace route check|info ROUTE: validates a route folder and summarises it, or lists its
// waypoints.
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include "app/Command.h"
#include "core/CameraMountText.h"
#include "core/route/FeatureCache.h"
#include "core/route/RouteStorage.h"
#include "core/run/ReplayMethods.h"

namespace retrace::app {

namespace {

QString formatPose(const Pose2D& p) {
  return QStringLiteral("(%1, %2, %3)")
      .arg(p.x_m, 0, 'f', 3)
      .arg(p.z_m, 0, 'f', 3)
      .arg(p.heading_deg, 0, 'f', 1);
}

class RouteCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(RouteCommand)

 public:
  QString name() const override { return QStringLiteral("route"); }
  QString summary() const override {
    return tr("Check a route folder (route check R) or list its waypoints (route info R).");
  }
  void addOptions(QCommandLineParser& parser) const override {
    parser.addPositionalArgument(
        QStringLiteral("action"),
        tr("check: validate the route and print a summary; info: list the waypoints."),
        QStringLiteral("check|info"));
    parser.addPositionalArgument(QStringLiteral("route"), tr("The route folder (NAME.retrace)."),
                                 QStringLiteral("ROUTE"));
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const QStringList args = parser.positionalArguments();
    if (args.size() != 2) {
      return console.fail(kExitUsage,
                          tr("expected 'check ROUTE' or 'info ROUTE', got %n argument(s)", nullptr,
                             int(args.size())));
    }
    const QString action = args[0];
    if (action != QLatin1String("check") && action != QLatin1String("info")) {
      return console.fail(kExitUsage,
                          tr("unknown action '%1'; expected check or info").arg(action));
    }
    const QString folder = QDir::cleanPath(args[1]);
    const route::LoadResult loaded = route::RouteStorage::load(folder);
    if (!loaded.ok()) return console.fail(kExitUsage, loaded.error->toString());
    for (const QString& notice : loaded.notices)
      console.out() << tr("note: %1").arg(notice) << '\n';
    if (action == QLatin1String("check")) {
      // Everything `replay` needs, checked the way it checks it.
      if (const QString problem = run::replayRouteProblem(*loaded.route); !problem.isEmpty()) {
        return console.fail(kExitUsage, tr("%1: %2").arg(folder, problem));
      }
      printSummary(*loaded.route, folder, console.out());
    } else {
      printWaypoints(*loaded.route, folder, console.out());
    }
    console.out().flush();
    return kExitSuccess;
  }

 private:
  static void printSummary(const route::Route& r, const QString& folder, QTextStream& out) {
    using route::WaypointKind;
    const CameraModel& c = r.camera;
    out << tr("route:         %1 (%2)").arg(r.name, QDir::toNativeSeparators(folder)) << '\n';
    out << tr("created:       %1").arg(r.created.toUTC().toString(Qt::ISODate)) << '\n';
    out << tr("camera:        %1x%2 px, fx %3 px, fy %4 px, cx %5 px, cy %6 px, k1 %7, k2 %8")
               .arg(c.width)
               .arg(c.height)
               .arg(c.fx_px, 0, 'f', 2)
               .arg(c.fy_px, 0, 'f', 2)
               .arg(c.cx_px, 0, 'f', 2)
               .arg(c.cy_px, 0, 'f', 2)
               .arg(c.k1)
               .arg(c.k2);
    if (c.p1 != 0.0 || c.p2 != 0.0 || c.k3 != 0.0) {
      out << tr(", p1 %1, p2 %2, k3 %3").arg(c.p1).arg(c.p2).arg(c.k3);
    }
    out << '\n' << tr("camera mount:  %1").arg(describeMount(c.mount)) << '\n';
    out << tr("features:      %1").arg(vision::featureTypeName(r.features)) << '\n';
    if (!r.world.isEmpty()) out << tr("world:         %1").arg(r.world) << '\n';
    if (!r.teaching.isEmpty()) {
      QStringList parts;
      for (auto it = r.teaching.begin(); it != r.teaching.end(); ++it) {
        const QJsonValue v = it.value();
        const QString text = v.isString() ? v.toString()
                             : v.isBool()
                                 ? (v.toBool() ? QStringLiteral("true") : QStringLiteral("false"))
                                 : QString::number(v.toDouble());
        parts << it.key() + QLatin1Char('=') + text;
      }
      out << tr("teaching:      %1").arg(parts.join(QStringLiteral(", "))) << '\n';
    }
    out << tr("waypoints:     %1 (%2 intermediate, %3 stop, %4 final)")
               .arg(r.waypoints.size())
               .arg(r.count(WaypointKind::Intermediate))
               .arg(r.count(WaypointKind::Stop))
               .arg(r.count(WaypointKind::Final))
        << '\n';
    out << tr("taught length: %1 m (odometry), over %2 s")
               .arg(r.taughtLength_m(), 0, 'f', 2)
               .arg(r.waypoints.back().t_s, 0, 'f', 1)
        << '\n';
    const route::FeatureCache::Summary cache = route::FeatureCache::inspect(folder, r);
    if (cache.cached == 0) {
      out << tr("feature cache: empty (%1; built on first use)")
                 .arg(vision::featureTypeName(r.features))
          << '\n';
    } else {
      out << tr("feature cache: %1 of %2 images (%3; parameters: %4)")
                 .arg(cache.cached)
                 .arg(r.waypoints.size())
                 .arg(vision::featureTypeName(r.features),
                      cache.parameters.join(QStringLiteral(" | ")))
          << '\n';
    }
    for (const QString& damaged : cache.damaged) {
      out << tr("warning: feature cache file %1; its features are computed again on first use")
                 .arg(damaged)
          << '\n';
    }
    if (!r.notes.isEmpty()) out << tr("notes:         %1").arg(r.notes.simplified()) << '\n';
    if (r.count(WaypointKind::Final) == 0) {
      out << tr("warning: the route has no final waypoint; a replay will not align the heading "
                "at its end")
          << '\n';
    }
  }

  static void printWaypoints(const route::Route& r, const QString& folder, QTextStream& out) {
    const QDir dir(QFileInfo(folder).absoluteFilePath());
    out << tr("%1: %n waypoint(s)", nullptr, int(r.waypoints.size())).arg(r.name) << '\n';
    out << tr("camera mount:  %1").arg(describeMount(r.camera.mount)) << '\n';
    for (size_t i = 0; i < r.waypoints.size(); ++i) {
      const route::Waypoint& w = r.waypoints[i];
      QString line = QStringLiteral("%1  %2  ")
                         .arg(i, 4)
                         .arg(route::waypointKindName(w.kind).leftJustified(12));
      line += tr("odometry %1").arg(formatPose(w.odometry));
      if (w.groundTruth)
        line += QStringLiteral("  ") + tr("truth %1").arg(formatPose(*w.groundTruth));
      line += QStringLiteral("  ") + tr("t %1 s").arg(w.t_s, 0, 'f', 2);
      if (w.imageOrigin) line += QStringLiteral("  ") + dir.relativeFilePath(w.imageOrigin->path);
      if (!w.notes.isEmpty()) line += QStringLiteral("  ") + w.notes.simplified();
      out << line << '\n';
    }
    out << tr("poses are (x_m, z_m, heading_deg)") << '\n';
  }
};

}  // namespace
}  // namespace retrace::app

using retrace::app::RouteCommand;
RETRACE_REGISTER_COMMAND(RouteCommand)
