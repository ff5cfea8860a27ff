// `retrace world check|list|map`: inspect world files and the built-in worlds.
#include <QCoreApplication>
#include <QFileInfo>
#include <QJsonDocument>
#include <algorithm>
#include <limits>

#include "app/Arguments.h"
#include "app/Command.h"
#include "core/AtomicFile.h"
#include "hardware/sim/WorldGenerator.h"
#include "hardware/sim/WorldLoader.h"
#include "hardware/sim/WorldMap.h"

namespace retrace::app {

namespace {

struct Extent {
  double minX = std::numeric_limits<double>::max();
  double maxX = std::numeric_limits<double>::lowest();
  double minZ = std::numeric_limits<double>::max();
  double maxZ = std::numeric_limits<double>::lowest();
  void add(const sim::Vec2& p) {
    minX = std::min(minX, p.x);
    maxX = std::max(maxX, p.x);
    minZ = std::min(minZ, p.z);
    maxZ = std::max(maxZ, p.z);
  }
  bool valid() const { return minX <= maxX; }
};

Extent wallExtent(const sim::World& world) {
  Extent e;
  for (const sim::Wall& w : world.walls) {
    e.add(w.from);
    e.add(w.to);
  }
  if (!e.valid()) {
    for (const sim::Box& b : world.boxes) e.add(b.center);
  }
  return e;
}

QString metres(double v) { return QString::number(v, 'f', 2); }

}  // namespace

class WorldCommand : public Command {
  Q_DECLARE_TR_FUNCTIONS(WorldCommand)

 public:
  QString name() const override { return QStringLiteral("world"); }
  QString summary() const override {
    return QCoreApplication::translate("WorldCommand",
                                       "Check a world file, list the built-in worlds, draw a map "
                                       "of a world or generate a random one.");
  }

  void addOptions(QCommandLineParser& parser) const override {
    parser.addPositionalArgument(
        QStringLiteral("action"),
        QCoreApplication::translate("WorldCommand",
                                    "check FILE|builtin:NAME: validate and summarise a world; "
                                    "list: the built-in worlds; map: draw a top-down map; "
                                    "generate: a random building with a route (--seed, --out)."),
        QStringLiteral("check|list|map|generate"));
    parser.addPositionalArgument(
        QStringLiteral("world"),
        QCoreApplication::translate("WorldCommand", "The world file or builtin:NAME (check)."),
        QStringLiteral("[world]"));
    parser.addOption(worldOption_);
    parser.addOption(outOption_);
    parser.addOption(scaleOption_);
    parser.addOption(seedOption_);
    parser.addOption(photosOption_);
  }

  int run(const QCommandLineParser& parser, Console& console) override {
    const QStringList args = parser.positionalArguments();
    if (args.isEmpty()) {
      return console.fail(kExitUsage, tr("give an action: check, list, map or generate"));
    }
    const QString action = args.first();
    if (action == QLatin1String("list")) {
      if (args.size() > 1) return console.fail(kExitUsage, tr("list takes no argument"));
      return list(console);
    }
    if (action == QLatin1String("generate")) {
      if (args.size() > 1) return console.fail(kExitUsage, tr("generate takes no argument"));
      return generate(parser, console);
    }
    if (action != QLatin1String("check") && action != QLatin1String("map")) {
      return console.fail(
          kExitUsage,
          tr("unknown action '%1' (expected check, list, map or generate)").arg(action));
    }
    if (args.size() > 2) {
      return console.fail(kExitUsage, tr("unexpected argument '%1'").arg(args.at(2)));
    }
    QString world = parser.value(worldOption_);
    if (args.size() == 2) {
      if (!world.isEmpty() && world != args.at(1)) {
        return console.fail(kExitUsage, tr("give the world once, as argument or with --world"));
      }
      world = args.at(1);
    }
    if (world.isEmpty()) {
      return console.fail(kExitUsage, tr("%1 needs a world: FILE or builtin:NAME").arg(action));
    }
    sim::WorldError error;
    const auto loaded = sim::loadWorld(world, &error);
    if (!loaded) return console.fail(kExitUsage, error.message());
    if (action == QLatin1String("check")) return check(*loaded, console);
    return map(*loaded, parser, console);
  }

 private:
  static int check(const sim::World& world, Console& console) {
    QTextStream& out = console.out();
    out << tr("world: %1 (%2)").arg(world.name, world.sourcePath) << '\n';
    out << tr("walls: %1, boxes: %2, actors: %3, doors: %4, markers: %5, lighting keys: %6")
               .arg(world.walls.size())
               .arg(world.boxes.size())
               .arg(world.actors.size())
               .arg(world.doors.size())
               .arg(world.markers.size())
               .arg(world.lighting.size())
        << '\n';
    if (world.route) {
      const auto& r = *world.route;
      out << tr("route: %1 m, waypoints: %2, start (%3, %4) heading %5 deg")
                 .arg(metres(r.length_m()))
                 .arg(r.waypoints.size())
                 .arg(metres(r.start.x_m), metres(r.start.z_m),
                      QString::number(r.start.heading_deg, 'f', 1))
          << '\n';
    } else {
      out << tr("route: none") << '\n';
    }
    const Extent e = wallExtent(world);
    if (e.valid()) {
      out << tr("bounding box: x %1 .. %2 m, z %3 .. %4 m (%5 x %6 m)")
                 .arg(metres(e.minX), metres(e.maxX), metres(e.minZ), metres(e.maxZ),
                      metres(e.maxX - e.minX), metres(e.maxZ - e.minZ))
          << '\n';
    }
    out << tr("camera: %1x%2 px, %3 x %4 deg; ceiling %5 m")
               .arg(world.camera.width)
               .arg(world.camera.height)
               .arg(world.camera.hfov_deg)
               .arg(world.camera.vfov_deg)
               .arg(metres(world.ceiling.height_m))
        << Qt::endl;
    return kExitSuccess;
  }

  static int list(Console& console) {
    for (const QString& name : sim::builtinWorldNames()) {
      const QString id = sim::kBuiltinWorldPrefix.toString() + name;
      sim::WorldError error;
      const auto world = sim::loadWorld(id, &error);
      if (!world) return console.fail(kExitTaskFailed, error.message());
      QString line = id.leftJustified(30) + world->name;
      if (world->route) {
        line += tr(" (route %1 m, waypoints: %2)")
                    .arg(QString::number(world->route->length_m(), 'f', 1))
                    .arg(world->route->waypoints.size());
      }
      console.out() << line << '\n';
    }
    console.out().flush();
    return kExitSuccess;
  }

  int map(const sim::World& world, const QCommandLineParser& parser, Console& console) const {
    const QString outPath = parser.value(outOption_);
    if (outPath.isEmpty()) return console.fail(kExitUsage, tr("map needs --out FILE.png"));
    if (!outPath.endsWith(QLatin1String(".png"), Qt::CaseInsensitive)) {
      return console.fail(kExitUsage,
                          tr("%1: the map is written as PNG; name it *.png").arg(outPath));
    }
    sim::WorldMapOptions options;
    // numberOption refuses NaN, which a range check alone lets through.
    const auto scale =
        numberOption(parser, scaleOption_.names().first(), options.scale_px_per_m,
                     sim::kMinMapScale_px_per_m, sim::kMaxMapScale_px_per_m, console);
    if (!scale) return kExitUsage;
    options.scale_px_per_m = *scale;
    const cv::Mat image = sim::drawWorldMap(world, options);
    if (image.empty()) {
      const cv::Size size = sim::worldMapSize(world, options);
      return console.fail(kExitUsage, tr("the map would be %1x%2 px (at most %3 on a side); "
                                         "lower --scale-px-per-m")
                                          .arg(size.width)
                                          .arg(size.height)
                                          .arg(sim::kMaxMapSide_px));
    }
    const QByteArray png = sim::encodePng(image);
    if (png.isEmpty()) return console.fail(kExitTaskFailed, tr("could not encode the map as PNG"));
    QString error;
    if (!writeFileAtomically(outPath, png, &error)) return console.fail(kExitUsage, error);
    console.out() << tr("wrote %1 (%2x%3 px)").arg(outPath).arg(image.cols).arg(image.rows)
                  << Qt::endl;
    return kExitSuccess;
  }

  int generate(const QCommandLineParser& parser, Console& console) const {
    const QString outPath = parser.value(outOption_);
    if (outPath.isEmpty()) return console.fail(kExitUsage, tr("generate needs --out FILE.json"));
    if (!parser.isSet(seedOption_)) return console.fail(kExitUsage, tr("generate needs --seed N"));
    const auto seed = integerOption(parser, seedOption_.names().first(), 0, 0, 4294967295, console);
    if (!seed) return kExitUsage;
    sim::WorldGeneratorSettings settings;
    if (parser.isSet(photosOption_)) settings.photoFolder = parser.value(photosOption_);
    QString error;
    sim::GeneratedPlan plan;
    const auto world = sim::generateWorld(std::uint32_t(*seed), settings, &error, &plan);
    if (!world) return console.fail(kExitUsage, error);
    const QByteArray json = QJsonDocument(sim::worldToJson(*world)).toJson(QJsonDocument::Indented);
    if (!writeFileAtomically(outPath, json, &error)) return console.fail(kExitUsage, error);
    console.out() << tr("wrote %1: %2").arg(outPath, world->name) << '\n'
                  << tr("%1 turns, %2 walls, %3 doors, %4 boxes, %5 people; camera pitch %6 deg, "
                        "roll %7 deg, k1 %8")
                         .arg(plan.turns)
                         .arg(world->walls.size())
                         .arg(world->doors.size())
                         .arg(world->boxes.size())
                         .arg(world->actors.size())
                         .arg(world->camera.pitch_deg, 0, 'f', 1)
                         .arg(world->camera.roll_deg, 0, 'f', 1)
                         .arg(world->camera.radial_k1, 0, 'f', 3)
                  << Qt::endl;
    return kExitSuccess;
  }

  QCommandLineOption worldOption_{
      QStringLiteral("world"),
      QCoreApplication::translate("WorldCommand", "The world: FILE or builtin:NAME."),
      QCoreApplication::translate("WorldCommand", "world")};
  QCommandLineOption outOption_{
      QStringLiteral("out"),
      QCoreApplication::translate("WorldCommand",
                                  "Where to write the map (PNG) or the generated world (JSON)."),
      QCoreApplication::translate("WorldCommand", "file")};
  QCommandLineOption scaleOption_{
      QStringLiteral("scale-px-per-m"),
      QCoreApplication::translate("WorldCommand", "Pixels per metre of the map (default 40)."),
      QCoreApplication::translate("WorldCommand", "N")};
  QCommandLineOption seedOption_{
      QStringLiteral("seed"),
      QCoreApplication::translate("WorldCommand", "generate: the world's seed (0 to 4294967295)."),
      QCoreApplication::translate("WorldCommand", "N")};
  QCommandLineOption photosOption_{
      QStringLiteral("photos"),
      QCoreApplication::translate("WorldCommand",
                                  "generate: the folder of the wall photos (default: opencv-doc's "
                                  "examples)."),
      QCoreApplication::translate("WorldCommand", "dir")};
};

RETRACE_REGISTER_COMMAND(WorldCommand)

}  // namespace retrace::app
