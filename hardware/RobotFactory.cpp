#include "hardware/RobotFactory.h"

#include <QCoreApplication>
#include <QRegularExpression>
#include <QUrl>
#include <cmath>

#include "hardware/Robot.h"
#include "hardware/serial/ArduinoDialect.h"
#include "hardware/serial/Create2Dialect.h"
#include "hardware/serial/KobukiDialect.h"
#include "hardware/serial/SerialRobot.h"
#include "hardware/sim/SimRobot.h"
#include "hardware/sim/SimRobotLink.h"
#include "hardware/sim/Simulation.h"

namespace retrace::hw {

namespace {

void setError(QString* error, const QString& message) {
  if (error) *error = message;
}

std::unique_ptr<Robot> makeSimRobot(const RobotUri& uri, const RobotContext& ctx, QString* error) {
  if (!uri.path.isEmpty()) {
    setError(error,
             QCoreApplication::translate("RobotFactory", "sim: takes no path, got '%1' in '%2'")
                 .arg(uri.path, uri.text));
    return nullptr;
  }
  if (!uri.checkKeys({QStringLiteral("seed"), QStringLiteral("wheel_base_m")}, error))
    return nullptr;
  sim::SimRobotSettings settings;
  settings.uri = uri.text;
  int seed = int(settings.odometry_seed);
  if (!uri.readInt(QStringLiteral("seed"), &seed, 0, 2147483647, error)) return nullptr;
  if (!uri.readDouble(QStringLiteral("wheel_base_m"), &settings.wheel_base_m, 0.01, 10.0, error))
    return nullptr;
  settings.odometry_seed = std::uint64_t(seed);

  if (ctx.simulation) {
    sim::SimRobot& robot = ctx.simulation->robot();
    if (uri.has(QStringLiteral("seed"))) robot.setOdometrySeed(settings.odometry_seed);
    if (uri.has(QStringLiteral("wheel_base_m"))) robot.setWheelBase(settings.wheel_base_m);
    return std::make_unique<sim::SimRobotLink>(robot, uri.text);
  }
  if (ctx.world && ctx.clock)
    return std::make_unique<sim::SimRobot>(*ctx.world, *ctx.clock, settings);
  setError(error, QCoreApplication::translate("RobotFactory",
                                              "'%1' needs a simulated world, and none is loaded")
                      .arg(uri.text));
  return nullptr;
}

std::unique_ptr<Robot> makeSerialRobot(const RobotUri& uri, QString* error) {
  if (uri.path.isEmpty()) {
    setError(error, QCoreApplication::translate("RobotFactory",
                                                "'%1' names no serial port (e.g. %2:/dev/ttyUSB0)")
                        .arg(uri.text, uri.scheme));
    return nullptr;
  }
  const bool arduino = uri.scheme == QLatin1String("arduino");
  QStringList keys{QStringLiteral("baud")};
  if (arduino) {
    keys << QStringLiteral("ticks_per_m") << QStringLiteral("base_m")
         << QStringLiteral("pid_rate_hz") << QStringLiteral("max_wheel_mps");
  }
  if (!uri.checkKeys(keys, error)) return nullptr;
  serial::SerialRobotSettings settings;
  settings.uri = uri.text;
  settings.portName = uri.path;
  settings.baud = arduino ? serial::arduino::kDefaultBaud : serial::create2::kDefaultBaud;
  if (!uri.readInt(QStringLiteral("baud"), &settings.baud, 300, 4000000, error)) return nullptr;
  std::unique_ptr<serial::SerialDialect> dialect;
  if (uri.scheme == QLatin1String("create2")) {
    dialect = std::make_unique<serial::Create2Dialect>();
  } else if (uri.scheme == QLatin1String("kobuki")) {
    dialect = std::make_unique<serial::KobukiDialect>();
  } else {
    for (const char* key : {"ticks_per_m", "base_m"}) {
      if (!uri.has(QString::fromLatin1(key))) {
        setError(error, QCoreApplication::translate(
                            "RobotFactory",
                            "'%1' needs %2 (e.g. arduino:/dev/ttyACM0?ticks_per_m=1000&base_m=0.3)")
                            .arg(uri.text, QString::fromLatin1(key)));
        return nullptr;
      }
    }
    serial::ArduinoBaseSettings base;
    if (!uri.readDouble(QStringLiteral("ticks_per_m"), &base.ticks_per_m, 1.0, 1e7, error) ||
        !uri.readDouble(QStringLiteral("base_m"), &base.base_m, 0.01, 10.0, error) ||
        !uri.readDouble(QStringLiteral("pid_rate_hz"), &base.pid_rate_hz, 1.0, 1000.0, error) ||
        !uri.readDouble(QStringLiteral("max_wheel_mps"), &base.max_wheel_mps, 0.01, 10.0, error))
      return nullptr;
    dialect = std::make_unique<serial::ArduinoDialect>(base);
  }
  return std::make_unique<serial::SerialRobot>(std::move(dialect), settings);
}

}  // namespace

bool RobotUri::has(const QString& key) const {
  for (const auto& item : query)
    if (item.first == key) return true;
  return false;
}

QString RobotUri::value(const QString& key) const {
  for (const auto& item : query)
    if (item.first == key) return item.second;
  return {};
}

bool RobotUri::readDouble(const QString& key, double* out, double min, double max,
                          QString* error) const {
  if (!has(key)) return true;
  const QString text = value(key);
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) {
    setError(error, QCoreApplication::translate("RobotFactory",
                                                "bad value '%1' for %2 in '%3' (expected a number)")
                        .arg(text, key, this->text));
    return false;
  }
  if (v < min || v > max) {
    setError(error, QCoreApplication::translate("RobotFactory",
                                                "%1=%2 is out of range in '%3' (expected %4 to %5)")
                        .arg(key, text, this->text)
                        .arg(min)
                        .arg(max));
    return false;
  }
  *out = v;
  return true;
}

bool RobotUri::readInt(const QString& key, int* out, int min, int max, QString* error) const {
  if (!has(key)) return true;
  const QString text = value(key);
  bool ok = false;
  const qlonglong v = text.trimmed().toLongLong(&ok);
  if (!ok) {
    setError(error, QCoreApplication::translate(
                        "RobotFactory", "bad value '%1' for %2 in '%3' (expected a whole number)")
                        .arg(text, key, this->text));
    return false;
  }
  if (v < min || v > max) {
    setError(error, QCoreApplication::translate("RobotFactory",
                                                "%1=%2 is out of range in '%3' (expected %4 to %5)")
                        .arg(key, text, this->text)
                        .arg(min)
                        .arg(max));
    return false;
  }
  *out = int(v);
  return true;
}

bool RobotUri::checkKeys(const QStringList& known, QString* error) const {
  for (const auto& item : query) {
    if (!known.contains(item.first)) {
      setError(error,
               QCoreApplication::translate("RobotFactory", "unknown key '%1' for %2: (known: %3)")
                   .arg(item.first, scheme, known.join(QStringLiteral(", "))));
      return false;
    }
  }
  return true;
}

std::optional<RobotUri> parseRobotUri(const QString& text, QString* error) {
  const qsizetype colon = text.indexOf(QLatin1Char(':'));
  if (colon < 0) {
    setError(error, QCoreApplication::translate(
                        "RobotFactory",
                        "'%1' is not a robot URI (expected scheme:path?key=value, e.g. sim: or "
                        "create2:/dev/ttyUSB0)")
                        .arg(text));
    return std::nullopt;
  }
  RobotUri uri;
  uri.text = text;
  uri.scheme = text.left(colon).toLower();
  static const QRegularExpression schemePattern(QStringLiteral("^[a-z][a-z0-9+.-]*$"));
  if (!schemePattern.match(uri.scheme).hasMatch()) {
    setError(error, QCoreApplication::translate("RobotFactory", "bad robot scheme '%1' in '%2'")
                        .arg(text.left(colon), text));
    return std::nullopt;
  }
  const QString rest = text.mid(colon + 1);
  const qsizetype question = rest.indexOf(QLatin1Char('?'));
  uri.path = QUrl::fromPercentEncoding(rest.left(question).toUtf8());
  if (question < 0) return uri;
  const QString query = rest.mid(question + 1);
  if (query.isEmpty()) return uri;
  for (const QString& item : query.split(QLatin1Char('&'))) {
    const qsizetype eq = item.indexOf(QLatin1Char('='));
    const QString key = QUrl::fromPercentEncoding(item.left(eq).toUtf8());
    if (eq <= 0 || key.trimmed().isEmpty()) {
      setError(error, QCoreApplication::translate(
                          "RobotFactory", "bad query item '%1' in '%2' (expected key=value)")
                          .arg(item, text));
      return std::nullopt;
    }
    if (uri.has(key)) {
      setError(error, QCoreApplication::translate("RobotFactory", "key '%1' given twice in '%2'")
                          .arg(key, text));
      return std::nullopt;
    }
    uri.query.append({key, QUrl::fromPercentEncoding(item.mid(eq + 1).toUtf8())});
  }
  return uri;
}

QStringList knownRobotSchemes() {
  return {QStringLiteral("sim"), QStringLiteral("create2"), QStringLiteral("kobuki"),
          QStringLiteral("arduino")};
}

std::unique_ptr<Robot> makeRobot(const QString& text, const RobotContext& ctx, QString* error) {
  const std::optional<RobotUri> uri = parseRobotUri(text, error);
  if (!uri) return nullptr;
  if (uri->scheme == QLatin1String("sim")) return makeSimRobot(*uri, ctx, error);
  if (uri->scheme == QLatin1String("create2") || uri->scheme == QLatin1String("kobuki") ||
      uri->scheme == QLatin1String("arduino"))
    return makeSerialRobot(*uri, error);
  setError(error,
           QCoreApplication::translate("RobotFactory", "unknown robot scheme '%1' (known: %2)")
               .arg(uri->scheme, knownRobotSchemes().join(QStringLiteral(", "))));
  return nullptr;
}

}  // namespace retrace::hw
