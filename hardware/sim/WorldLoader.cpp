#include "hardware/sim/WorldLoader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include "core/InputFile.h"
#include "core/JsonFieldReader.h"
#include "hardware/Logging.h"
#include "hardware/sim/WorldReader.h"

namespace retrace::sim {

namespace {

std::optional<World> loadParsed(const QByteArray& json, const QString& errorName,
                                const QString& sourcePath, const QString& baseDir,
                                WorldError* error) {
  try {
    World world = detail::WorldReader(baseDir).read(parseJsonFile(json));
    world.sourcePath = sourcePath;
    return world;
  } catch (const JsonFieldError& e) {
    if (error) *error = WorldError{errorName, e.path, e.problem};
    qCDebug(lcSim) << "refused world" << errorName << e.path << e.problem;
    return std::nullopt;
  }
}

}  // namespace

QString WorldError::message() const {
  if (path.isEmpty()) return QStringLiteral("%1: %2").arg(file, problem);
  return QStringLiteral("%1: %2: %3").arg(file, path, problem);
}

std::optional<World> loadWorldFromJson(const QByteArray& json, const QString& sourceName,
                                       const QString& baseDir, WorldError* error) {
  return loadParsed(json, sourceName, sourceName, baseDir, error);
}

QStringList builtinWorldNames() {
  QStringList names;
  const QStringList files =
      QDir(QStringLiteral(":/worlds")).entryList({QStringLiteral("*.json")}, QDir::Files);
  for (const QString& file : files) names << file.chopped(5);
  names.sort();
  return names;
}

std::optional<World> loadWorld(const QString& fileOrBuiltin, WorldError* error) {
  auto refuse = [&](const QString& problem) -> std::optional<World> {
    if (error) *error = WorldError{fileOrBuiltin, QString(), problem};
    return std::nullopt;
  };
  if (fileOrBuiltin.startsWith(kBuiltinWorldPrefix)) {
    const QString name = fileOrBuiltin.mid(kBuiltinWorldPrefix.size());
    static const QRegularExpression valid(QStringLiteral("^[a-z0-9][a-z0-9-]*$"));
    QFile file(QStringLiteral(":/worlds/%1.json").arg(name));
    if (!valid.match(name).hasMatch() || !file.open(QIODevice::ReadOnly)) {
      return refuse(QCoreApplication::translate("WorldLoader",
                                                "no built-in world of this name (there are: %1)")
                        .arg(builtinWorldNames().join(", ")));
    }
    return loadParsed(file.readAll(), fileOrBuiltin, fileOrBuiltin, QStringLiteral(":/worlds"),
                      error);
  }
  const QFileInfo info(fileOrBuiltin);
  if (!info.exists()) return refuse(QCoreApplication::translate("WorldLoader", "no such file"));
  QString problem;
  const auto bytes = readInputFile(fileOrBuiltin, input_limits::kWorldJsonBytes, &problem);
  if (!bytes) return refuse(problem);
  return loadParsed(*bytes, fileOrBuiltin, info.absoluteFilePath(), info.absolutePath(), error);
}

}  // namespace retrace::sim
