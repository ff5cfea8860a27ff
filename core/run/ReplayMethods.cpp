#include "core/run/ReplayMethods.h"

#include <QCoreApplication>

#include "core/baselines/EvhReplayMethod.h"
#include "core/baselines/QvnReplayMethod.h"
#include "core/homing/MvhParameterTable.h"
#include "core/homing/MvhReplayMethod.h"
#include "core/route/Route.h"

namespace retrace::run {

using homing::ReplayMethod;

namespace {
// lupdate reads the context from Q_DECLARE_TR_FUNCTIONS; calls are Tr::tr("...").
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(ReplayMethod)
};
bool isQvnRoute(const route::Route& route) {
  return route.teaching.value("method").toString() == QLatin1String("qvn");
}

/// The milestones of a route taught for QVN, checked against its waypoints.
std::optional<baselines::QvnMilestones> qvnMilestones(const route::Route& route, QString* error) {
  const auto fail = [&](const QString& why) -> std::optional<baselines::QvnMilestones> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (!isQvnRoute(route) || !route.teaching.contains("qvn_segments")) {
    return fail(
        Tr::tr("qvn: the route has no QVN milestones; teach it with 'retrace teach --method qvn'"));
  }
  if (!route.teaching.value("qvn_segments").isString()) {
    return fail(Tr::tr("teaching.qvn_segments: expected the milestones as JSON text"));
  }
  QString why;
  auto milestones =
      baselines::QvnMilestones::fromJsonText(route.teaching.value("qvn_segments").toString(), &why);
  if (!milestones) return fail(why);
  if (milestones->segments.size() + 1 != route.waypoints.size()) {
    return fail(Tr::tr("qvn: %1 milestone segments for %2 milestones")
                    .arg(milestones->segments.size())
                    .arg(route.waypoints.size()));
  }
  return milestones;
}

}  // namespace

QString replayRouteProblem(const route::Route& route) {
  // MVH and EVH need the waypoints and their images, which loading the route checks; QVN needs
  // its milestones as well.
  QString why;
  if (isQvnRoute(route) && !qvnMilestones(route, &why)) return why;
  return {};
}

namespace {
/// The methods, in the order the window lists them (the default first).
const std::vector<ReplayMethodInfo>& methods() {
  static const std::vector<ReplayMethodInfo> table = [] {
    const homing::MvhParameters mvh;
    ReplayMethodInfo m;
    m.name = QStringLiteral("mvh");
    m.usesReferenceFeatures = true;
    m.speed = {mvh.min_speed_mps, mvh.max_speed_mps, false};
    ReplayMethodInfo disp = m;
    disp.name = QStringLiteral("mvh-disp");
    ReplayMethodInfo evh;
    evh.name = QStringLiteral("evh");
    evh.fields.arrivalThreshold = false;  // EVH arrives on mean |Δu,Δv|, not on mean |Δv|
    evh.speed = {mvh.min_speed_mps, baselines::EvhParameters{}.max_speed_mps, false};
    ReplayMethodInfo qvn;
    qvn.name = QStringLiteral("qvn");
    qvn.needsQvnRoute = true;
    qvn.fields = {false, false, false};  // it tracks features: no inliers, no φ, no threshold
    // QVN drives at a fixed speed, by default the teaching speed; the floor is MVH's.
    qvn.speed = {mvh.min_speed_mps, baselines::QvnParameters{}.speed_mps, true};
    return std::vector<ReplayMethodInfo>{m, disp, evh, qvn};
  }();
  return table;
}
}  // namespace

QStringList replayMethodNames() {
  QStringList names;
  for (const ReplayMethodInfo& m : methods()) names << m.name;
  return names;
}

const ReplayMethodInfo* replayMethodInfo(const QString& name) {
  for (const ReplayMethodInfo& m : methods()) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

QString replayMethodDescription(const QString& name) {
  if (name == QLatin1String("mvh")) return Tr::tr("MVH: multi-waypoint visual homing (the paper)");
  if (name == QLatin1String("mvh-disp")) {
    return Tr::tr("MVH with arrival by mean sqrt(du²+dv²) (the paper's ablation)");
  }
  if (name == QLatin1String("evh")) return Tr::tr("EVH: epipole-based visual homing (baseline)");
  if (name == QLatin1String("qvn")) {
    return Tr::tr("QVN: qualitative visual navigation, funnel lanes (baseline; needs a QVN route)");
  }
  return {};
}

std::unique_ptr<ReplayMethod> makeReplayMethod(const QString& name, const route::Route& route,
                                               const ReplayMethodSettings& settings,
                                               QString* error) {
  const auto fail = [&](const QString& why) -> std::unique_ptr<ReplayMethod> {
    if (error) *error = why;
    return nullptr;
  };
  const bool qvnRoute = isQvnRoute(route);
  if (name == QLatin1String("mvh") || name == QLatin1String("mvh-disp")) {
    if (qvnRoute)
      return fail(Tr::tr("%1: the route was taught for QVN; teach it for MVH").arg(name));
    homing::MvhEngineSettings engine = settings.engine;
    if (name == QLatin1String("mvh-disp"))
      engine.mvh.arrival_signal = homing::ArrivalSignal::MeanAbsDuv;
    if (settings.speed_mps > 0) engine.mvh.max_speed_mps = settings.speed_mps;
    if (!settings.references.empty() && settings.references.size() != route.waypoints.size()) {
      return fail(Tr::tr("%1: %2 reference feature sets for %3 waypoints")
                      .arg(name)
                      .arg(settings.references.size())
                      .arg(route.waypoints.size()));
    }
    return std::make_unique<homing::MvhReplayMethod>(name, route, std::move(engine),
                                                     settings.references);
  }
  if (name == QLatin1String("evh")) {
    if (qvnRoute) return fail(Tr::tr("evh: the route was taught for QVN; teach it for MVH"));
    baselines::EvhParameters p = settings.evh;
    if (settings.speed_mps > 0) p.max_speed_mps = settings.speed_mps;
    return std::make_unique<baselines::EvhReplayMethod>(route, p, settings.engine.vision);
  }
  if (name == QLatin1String("qvn")) {
    QString why;
    auto milestones = qvnMilestones(route, &why);
    if (!milestones) return fail(why);
    baselines::QvnParameters p = settings.qvn;
    if (settings.speed_mps > 0) p.speed_mps = settings.speed_mps;
    return std::make_unique<baselines::QvnReplayMethod>(route, std::move(*milestones), p);
  }
  return fail(Tr::tr("unknown method '%1' (known: %2)")
                  .arg(name, replayMethodNames().join(QStringLiteral(", "))));
}

bool setReplayMethodParameter(ReplayMethodSettings& settings, const QString& method,
                              const QString& assignment, QString* error) {
  if (method == QLatin1String("evh"))
    return baselines::setEvhParameter(settings.evh, assignment, error);
  if (method == QLatin1String("qvn"))
    return baselines::setQvnParameter(settings.qvn, assignment, error);
  return homing::setMvhParameter(settings.engine.mvh, assignment, error);
}

}  // namespace retrace::run
