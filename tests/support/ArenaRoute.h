#pragma once

// The homing-arena route that `retrace teach --world builtin:homing-arena` taught once for the
// whole suite (the CTest fixture arena_route; register a test with USES_ARENA_ROUTE), and the
// other routes taught once likewise (USES_ROUTES). Teaching costs 5-17 s each under the
// sanitizers; the tests that only replay a route share one teaching.

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QTest>
#include <optional>

#include "core/route/Route.h"
#include "core/route/RouteStorage.h"

namespace retrace::test {

/// Copies the route folder `source` to `destination` (which must not exist). Empty on success,
/// else the reason.
inline QString copyRouteFolder(const QString& source, const QString& destination) {
  if (QFileInfo::exists(destination)) return destination + QStringLiteral(" exists");
  QDirIterator it(source, QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden,
                  QDirIterator::Subdirectories);
  if (!QDir().mkpath(destination)) return QStringLiteral("cannot create ") + destination;
  const QDir from(source);
  while (it.hasNext()) {
    const QString path = it.next();
    const QString target = QDir(destination).filePath(from.relativeFilePath(path));
    if (it.fileInfo().isDir()) {
      if (!QDir().mkpath(target)) return QStringLiteral("cannot create ") + target;
    } else if (!QFile::copy(path, target)) {
      return QStringLiteral("cannot copy %1 to %2").arg(path, target);
    }
  }
  return {};
}

/// Copies the suite's arena route folder to `destination` (which must not exist), so that a test
/// may edit, save or cache features in it without touching the shared copy. Empty on success,
/// else the reason.
inline QString copyArenaRoute(const QString& destination) {
  const QString source = qEnvironmentVariable("RETRACE_ARENA_ROUTE");
  if (source.isEmpty() || !QFileInfo(source).isDir()) {
    return QStringLiteral(
        "RETRACE_ARENA_ROUTE does not name the taught arena route: run the test through ctest "
        "(fixture arena_route), or set it to a folder made by `retrace teach --world "
        "builtin:homing-arena --out arena.retrace`");
  }
  return copyRouteFolder(source, destination);
}

/// Copies one of the other routes taught once for the suite (USES_ROUTES in
/// cmake/RetraceTesting.cmake: "arena-qvn", "office-u", "office-u-qvn"; "arena" is the arena
/// route above) to `destination`. Empty on success, else the reason.
inline QString copyTaughtRoute(const QString& name, const QString& destination) {
  if (name == QLatin1String("arena")) return copyArenaRoute(destination);
  const QString dir = qEnvironmentVariable("RETRACE_TEST_ROUTES");
  const QString source = QDir(dir).filePath(name + QStringLiteral(".retrace"));
  if (dir.isEmpty() || !QFileInfo(source).isDir()) {
    return QStringLiteral(
               "RETRACE_TEST_ROUTES does not hold the taught route %1: run the test through "
               "ctest (fixture route_%2, USES_ROUTES %2)")
        .arg(source, name);
  }
  return copyRouteFolder(source, destination);
}

/// The arena route, loaded from a private copy at `folder` (made by copyArenaRoute); fails the
/// test and returns nothing when that does not work.
inline std::optional<route::Route> loadArenaRoute(const QString& folder) {
  const QString copied = copyArenaRoute(folder);
  if (!copied.isEmpty()) {
    QTest::qFail(qPrintable(copied), __FILE__, __LINE__);
    return std::nullopt;
  }
  const route::LoadResult loaded = route::RouteStorage::load(folder);
  if (!loaded.ok()) {
    QTest::qFail(qPrintable(loaded.error->toString()), __FILE__, __LINE__);
    return std::nullopt;
  }
  return loaded.route;
}

}  // namespace retrace::test
