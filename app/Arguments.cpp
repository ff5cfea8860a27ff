#include "app/Arguments.h"

#include <QCoreApplication>
#include <QStringList>
#include <cmath>

#include "app/Command.h"

namespace retrace::app {

std::optional<Pose2D> parsePose(const QString& text) {
  const QStringList parts = text.split(QLatin1Char(','));
  if (parts.size() != 3) return std::nullopt;
  double v[3];
  for (int i = 0; i < 3; ++i) {
    bool ok = false;
    v[i] = parts[i].trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v[i])) return std::nullopt;
  }
  return Pose2D{v[0], v[1], v[2]};
}

std::optional<double> numberOption(const QCommandLineParser& parser, const QString& name,
                                   double defaultValue, double min, double max, Console& console) {
  if (!parser.isSet(name)) return defaultValue;
  bool ok = false;
  const QString text = parser.value(name);
  const double value = text.toDouble(&ok);
  if (!ok || !std::isfinite(value) || value < min || value > max) {
    console.fail(kExitUsage, QCoreApplication::translate(
                                 "Arguments", "--%1: expected a number from %2 to %3, got '%4'")
                                 .arg(name)
                                 .arg(min)
                                 .arg(max)
                                 .arg(text));
    return std::nullopt;
  }
  return value;
}

std::optional<QString> requiredOption(const QCommandLineParser& parser, const QString& name,
                                      Console& console) {
  if (!parser.isSet(name) || parser.value(name).isEmpty()) {
    console.fail(kExitUsage,
                 QCoreApplication::translate("Arguments", "--%1 is required").arg(name));
    return std::nullopt;
  }
  return parser.value(name);
}

}  // namespace retrace::app
