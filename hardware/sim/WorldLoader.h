#pragma once

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QStringView>
#include <optional>

#include "hardware/sim/World.h"

namespace retrace::sim {

/// Why a world file was refused: the file, the JSON path of the bad value (`walls[3].to`, empty
/// when the whole file is at fault) and the problem, all translated for the user.
struct WorldError {
  QString file;
  QString path;
  QString problem;
  /// One line: "FILE: PATH: PROBLEM" (or "FILE: PROBLEM" without a path).
  QString message() const;
};

/// The prefix that names a world shipped inside Retrace: "builtin:NAME".
inline constexpr QStringView kBuiltinWorldPrefix = u"builtin:";

/// Loads and validates a world file (docs/world-format.md), or a built-in world given as
/// "builtin:NAME". On failure returns nothing and fills `error` when it is not null.
std::optional<World> loadWorld(const QString& fileOrBuiltin, WorldError* error = nullptr);

/// Loads and validates a world from its JSON text. `sourceName` names it in errors and becomes
/// World::sourcePath; relative image paths are resolved against `baseDir`.
std::optional<World> loadWorldFromJson(const QByteArray& json, const QString& sourceName,
                                       const QString& baseDir, WorldError* error = nullptr);

/// The names of the built-in worlds (use them as "builtin:NAME"), sorted.
QStringList builtinWorldNames();

/// Writes a world in the file format; loading the result gives an equal World. Image paths are
/// written relative to `baseDir` when it is given, else absolute.
QJsonObject worldToJson(const World& world, const QString& baseDir = QString());

/// The file format's name of a texture kind ("posters", "ceiling-tiles", ...).
QString textureKindName(TextureKind kind);
/// The texture kind of a name in the file format, or nothing for an unknown name.
std::optional<TextureKind> textureKindFromName(QStringView name);

}  // namespace retrace::sim
