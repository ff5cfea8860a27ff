#include "app/Arguments.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <cmath>

#include "app/Command.h"
#include "core/Elide.h"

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

namespace {

/// Prints "--NAME: expected WHAT from MIN to MAX, got 'TEXT'" (`expected` holds %1 … %4).
void refuseNumber(Console& console, const char* expected, const QString& name, const QString& min,
                  const QString& max, const QString& text) {
  console.fail(kExitUsage,
               QCoreApplication::translate("Arguments", expected).arg(name, min, max, elide(text)));
}

}  // namespace

std::optional<double> numberOption(const QCommandLineParser& parser, const QString& name,
                                   double defaultValue, double min, double max, Console& console) {
  if (!parser.isSet(name)) return defaultValue;
  bool ok = false;
  const QString text = parser.value(name);
  const double value = text.toDouble(&ok);
  if (!ok || !std::isfinite(value) || value < min || value > max) {
    refuseNumber(console,
                 QT_TRANSLATE_NOOP("Arguments", "--%1: expected a number from %2 to %3, got '%4'"),
                 name, QString::number(min), QString::number(max), text);
    return std::nullopt;
  }
  return value;
}

std::optional<qint64> integerOption(const QCommandLineParser& parser, const QString& name,
                                    qint64 defaultValue, qint64 min, qint64 max, Console& console) {
  if (!parser.isSet(name)) return defaultValue;
  bool ok = false;
  const QString text = parser.value(name);
  const qint64 value = text.trimmed().toLongLong(&ok);
  if (!ok || value < min || value > max) {
    refuseNumber(
        console,
        QT_TRANSLATE_NOOP("Arguments", "--%1: expected a whole number from %2 to %3, got '%4'"),
        name, QString::number(min), QString::number(max), text);
    return std::nullopt;
  }
  return value;
}

std::optional<std::vector<double>> numberListOption(const QCommandLineParser& parser,
                                                    const QString& name, double min, double max,
                                                    Console& console) {
  std::vector<double> values;
  if (!parser.isSet(name)) return values;
  const QString text = parser.value(name);
  for (const QString& part : text.split(QLatin1Char(','))) {
    bool ok = false;
    const double value = part.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(value) || value < min || value > max) {
      refuseNumber(console,
                   QT_TRANSLATE_NOOP("Arguments",
                                     "--%1: expected numbers from %2 to %3 separated by commas, "
                                     "got '%4'"),
                   name, QString::number(min), QString::number(max), text);
      return std::nullopt;
    }
    values.push_back(value);
  }
  return values;
}

QString outputFolderProblem(const QString& path) {
  const QFileInfo folder(QFileInfo(path).absolutePath());
  const QString name = QDir::toNativeSeparators(folder.filePath());
  if (!folder.exists()) {
    return QCoreApplication::translate("Arguments", "the folder %1 does not exist").arg(name);
  }
  if (!folder.isDir()) {
    return QCoreApplication::translate("Arguments", "%1 is not a folder").arg(name);
  }
  if (!folder.isWritable()) {
    return QCoreApplication::translate("Arguments", "the folder %1 cannot be written").arg(name);
  }
  return {};
}

bool noPositionalArguments(const QCommandLineParser& parser, Console& console) {
  const QStringList arguments = parser.positionalArguments();
  if (arguments.isEmpty()) return true;
  console.fail(
      kExitUsage,
      QCoreApplication::translate("Arguments", "unexpected argument '%1'").arg(arguments.first()));
  return false;
}

QString optionOr(const QCommandLineParser& parser, const QString& name, const QString& fallback) {
  return parser.isSet(name) ? parser.value(name) : fallback;
}

bool createOutputFolder(const QString& path, Console& console) {
  if (QDir().mkpath(path)) return true;
  console.fail(
      kExitUsage,
      QCoreApplication::translate("Arguments", "--out: cannot create the folder %1").arg(path));
  return false;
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
