#include "hardware/sim/WorldTitle.h"

#include <QCoreApplication>
#include <QStringList>

#include "hardware/sim/World.h"
#include "hardware/sim/WorldLoader.h"

namespace retrace::sim {

namespace {
// The "name" of each file in resources/worlds/; tst_world_builtins checks that none is missing.
const char* const kBuiltinNames[] = {
    QT_TRANSLATE_NOOP("BuiltinWorlds", "Hall with a rectangular route"),
    QT_TRANSLATE_NOOP("BuiltinWorlds", "L-shaped hallway, 28 m"),
    QT_TRANSLATE_NOOP("BuiltinWorlds", "L-shaped hallway with similarity, 35 m"),
    QT_TRANSLATE_NOOP("BuiltinWorlds", "Arena for single-waypoint homing"),
    QT_TRANSLATE_NOOP("BuiltinWorlds", "Office with a U-shaped route between two desks"),
};
}  // namespace

QStringList translatableBuiltinWorldNames() {
  QStringList names;
  for (const char* name : kBuiltinNames) names << QString::fromUtf8(name);
  return names;
}

QString worldTitle(const World& world) {
  if (!world.sourcePath.startsWith(kBuiltinWorldPrefix)) return world.name;
  for (const char* name : kBuiltinNames) {
    if (world.name == QLatin1String(name)) {
      return QCoreApplication::translate("BuiltinWorlds", name);
    }
  }
  return world.name;
}

}  // namespace retrace::sim
