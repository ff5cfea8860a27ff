// Saving never destroys the last good copy: a save that fails at any step leaves the previous
// route loadable and identical, a "crash" at any step leaves the old or the new route, and the
// leftovers of a crash are recovered or cleaned up.
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include "core/route/RouteStorage.h"
#include "tests/core/route/ScriptedFileSystem.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;
using retrace::test::ScriptedFileSystem;

namespace {

Route oldRoute() { return test::syntheticRoute(4); }

/// A different route to save over the old one: one image changed (encoded), the rest reordered
/// (linked), a waypoint more and another name.
Route newRoute(const Route& loadedOld) {
  Route r = loadedOld;
  r.name = QStringLiteral("edited");
  std::swap(r.waypoints[0], r.waypoints[1]);
  r.waypoints[0].kind = WaypointKind::Intermediate;
  r.waypoints[1].t_s = r.waypoints[0].t_s;
  r.waypoints[1].image = test::patternImage(64, 48, 42);
  Waypoint extra = r.waypoints.back();
  r.waypoints.back().kind = WaypointKind::Stop;
  extra.t_s += 1.0;
  extra.image = test::patternImage(64, 48, 43);
  extra.imageOrigin.reset();
  r.waypoints.push_back(extra);
  return r;
}

/// The number of file operations a successful save of newRoute() over oldRoute() takes.
int operationsOfASave() {
  QTemporaryDir dir;
  const QString folder = dir.filePath(QStringLiteral("r.retrace"));
  if (!RouteStorage::save(oldRoute(), folder).ok()) return -1;
  ScriptedFileSystem fs;
  SaveOptions options;
  options.fileSystem = &fs;
  if (!RouteStorage::save(newRoute(*RouteStorage::load(folder).route), folder, options).ok())
    return -1;
  return fs.operations;
}

QStringList leftovers(const QString& folder) {
  QStringList paths = RouteStorage::temporaryPaths(folder);
  if (QFileInfo::exists(RouteStorage::backupPath(folder)))
    paths << RouteStorage::backupPath(folder);
  return paths;
}

}  // namespace

class TestRouteAtomicSave : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    steps_ = operationsOfASave();
    // mkdir tmp, mkdir images, 5 images, route.json, 2 renames, remove backup at least.
    QVERIFY2(steps_ >= 11, qPrintable(QString::number(steps_)));
  }

  void failedStepLeavesThePreviousCopy_data() {
    QTest::addColumn<int>("failAt");
    for (int i = 0; i < operationsOfASave(); ++i) {
      QTest::addRow("step %d", i) << i;
    }
  }

  void failedStepLeavesThePreviousCopy() {
    QFETCH(int, failAt);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(oldRoute(), folder).ok());
    const Route before = *RouteStorage::load(folder).route;
    const Route edited = newRoute(before);

    ScriptedFileSystem fs;
    fs.failAt = failAt;
    SaveOptions options;
    options.fileSystem = &fs;
    const SaveResult saved = RouteStorage::save(edited, folder, options);
    const LoadResult after = RouteStorage::load(folder);
    QVERIFY2(after.ok(), test::why(after).constData());
    if (saved.ok()) {
      // Only the removal of the previous copy may fail without failing the save.
      QVERIFY2(fs.log[failAt].startsWith(QStringLiteral("remove ")), qPrintable(fs.log[failAt]));
      QCOMPARE(saved.notices.size(), 1);
      QVERIFY(*after.route == edited);
    } else {
      const QString line = saved.error->toString();
      QVERIFY2(line.contains(QStringLiteral("injected failure of step %1").arg(failAt)),
               qPrintable(line));
      QVERIFY2(line.contains(QStringLiteral("the previous copy is unchanged")), qPrintable(line));
      QVERIFY(*after.route == before);
      QVERIFY(after.notices.isEmpty());
      QCOMPARE(leftovers(folder), QStringList());
    }
  }

  void crashAtAnyStepLeavesTheOldOrTheNewRoute_data() {
    QTest::addColumn<int>("crashAt");
    for (int i = 0; i < operationsOfASave(); ++i) QTest::addRow("step %d", i) << i;
  }

  void crashAtAnyStepLeavesTheOldOrTheNewRoute() {
    QFETCH(int, crashAt);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(oldRoute(), folder).ok());
    const Route before = *RouteStorage::load(folder).route;
    const Route edited = newRoute(before);

    ScriptedFileSystem fs;
    fs.failAt = crashAt;
    fs.mode = ScriptedFileSystem::Mode::Crash;
    SaveOptions options;
    options.fileSystem = &fs;
    RouteStorage::save(edited, folder, options);
    QVERIFY(fs.crashed());

    // The next start: the real file system, whatever the crash left.
    const LoadResult after = RouteStorage::load(folder);
    QVERIFY2(after.ok(), test::why(after).constData());
    QVERIFY(*after.route == before || *after.route == edited);
    // Only an interrupted swap may leave the new route (the crash came after it was in place).
    if (*after.route == edited) QVERIFY(fs.log[crashAt].startsWith(QStringLiteral("remove ")));

    // And the next save cleans every leftover up.
    const SaveResult again = RouteStorage::save(edited, folder);
    QVERIFY2(again.ok(), test::why(again).constData());
    QCOMPARE(leftovers(folder), QStringList());
    QVERIFY(*RouteStorage::load(folder).route == edited);
  }

  void backupLeftBetweenTheRenamesIsRecovered() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    const Route route = oldRoute();
    QVERIFY(RouteStorage::save(route, folder).ok());
    // A crash right after "previous copy aside": the folder is gone, the backup holds it, and a
    // complete new copy waits in a temporary folder.
    QVERIFY(QDir().rename(folder, RouteStorage::backupPath(folder)));
    QVERIFY(RouteStorage::save(test::syntheticRoute(2), dir.filePath("other.retrace")).ok());
    QVERIFY(QDir().rename(dir.filePath("other.retrace"),
                          dir.filePath(QStringLiteral(".r.retrace.tmp-abc123"))));

    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    QVERIFY(*loaded.route == route);
    QVERIFY2(loaded.notices.join('\n').contains(QStringLiteral("recovered the last good copy")),
             qPrintable(loaded.notices.join('\n')));
    QVERIFY(QFileInfo(folder).isDir());
    QVERIFY(!QFileInfo::exists(RouteStorage::backupPath(folder)));
    QCOMPARE(RouteStorage::temporaryPaths(folder).size(), 1);
  }

  void saveRecoversTheBackupFirst() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(oldRoute(), folder).ok());
    QVERIFY(QDir().rename(folder, RouteStorage::backupPath(folder)));
    const Route edited = newRoute(oldRoute());
    const SaveResult saved = RouteStorage::save(edited, folder);
    QVERIFY2(saved.ok(), test::why(saved).constData());
    QVERIFY(saved.notices.join('\n').contains(QStringLiteral("recovered the last good copy")));
    QCOMPARE(leftovers(folder), QStringList());
    QVERIFY(*RouteStorage::load(folder).route == edited);
  }

  void completeFolderIsPreferredToLeftovers() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    const Route route = oldRoute();
    QVERIFY(RouteStorage::save(route, folder).ok());
    // A crash after the swap but before the backup was removed, and an unfinished tmp folder.
    QVERIFY(RouteStorage::save(test::syntheticRoute(2), RouteStorage::backupPath(folder)).ok());
    QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral(".r.retrace.tmp-zzzzzz/images"))));

    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY(loaded.ok());
    QVERIFY(*loaded.route == route);
    QCOMPARE(loaded.notices.size(), 2);
    QVERIFY(loaded.notices[0].contains(QStringLiteral("the next save removes it")));

    QVERIFY(RouteStorage::save(*loaded.route, folder).ok());
    QCOMPARE(leftovers(folder), QStringList());
  }

  void onlyAnUnfinishedSaveIsNotARoute() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("new.retrace"));
    QVERIFY(QDir().mkpath(dir.filePath(QStringLiteral(".new.retrace.tmp-q1w2e3/images"))));
    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY(!loaded.ok());
    const QString line = loaded.error->toString();
    QVERIFY2(line.contains(QStringLiteral("the route folder does not exist (an unfinished save "
                                          "left")),
             qPrintable(line));
  }

  /// A save replaces the whole folder, so it replaces only an empty folder or a route: a folder
  /// of someone's files is refused and left exactly as it was (issue 14: `teach --out` deleted
  /// them).
  void folderThatIsNotARouteIsRefusedAndKept_data() {
    QTest::addColumn<QByteArray>("routeJson");  // empty: no route.json
    QTest::newRow("other files only") << QByteArray();
    QTest::newRow("a route.json that is not JSON") << QByteArray("precious\n");
    QTest::newRow("a route.json that is not a route") << QByteArray("{\"thesis\": 1}\n");
  }

  void folderThatIsNotARouteIsRefusedAndKept() {
    QFETCH(QByteArray, routeJson);
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("important"));
    QVERIFY(QDir().mkpath(folder + QStringLiteral("/chapters")));
    QVERIFY(test::writeAll(folder + QStringLiteral("/thesis.txt"), "precious\n"));
    QVERIFY(test::writeAll(folder + QStringLiteral("/chapters/1.txt"), "one\n"));
    if (!routeJson.isEmpty())
      QVERIFY(test::writeAll(folder + QStringLiteral("/route.json"), routeJson));
    const QStringList before = QDir(folder).entryList(QDir::AllEntries | QDir::NoDotAndDotDot);

    const SaveResult saved = RouteStorage::save(oldRoute(), folder);
    QVERIFY(!saved.ok());
    const QString line = saved.error->toString();
    QVERIFY2(line.startsWith(folder + QStringLiteral(": not a route folder")), qPrintable(line));
    QVERIFY(saved.refused);
    QCOMPARE(QDir(folder).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), before);
    QCOMPARE(test::readAll(folder + QStringLiteral("/thesis.txt")), QByteArray("precious\n"));
    QCOMPARE(test::readAll(folder + QStringLiteral("/chapters/1.txt")), QByteArray("one\n"));
    if (!routeJson.isEmpty())
      QCOMPARE(test::readAll(folder + QStringLiteral("/route.json")), routeJson);
    QCOMPARE(leftovers(folder), QStringList());
    QVERIFY(RouteStorage::checkDestination(folder).has_value());
  }

  /// The backup name of an interrupted save beside a route is only removed when it is a route.
  void foreignFolderWithTheBackupNameIsKept() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("r.retrace"));
    QVERIFY(RouteStorage::save(oldRoute(), folder).ok());
    const QString backup = RouteStorage::backupPath(folder);
    QVERIFY(QDir().mkpath(backup));
    QVERIFY(test::writeAll(backup + QStringLiteral("/notes.txt"), "mine\n"));
    const SaveResult saved = RouteStorage::save(test::syntheticRoute(2), folder);
    QVERIFY(!saved.ok());
    QVERIFY(saved.refused);
    QCOMPARE(test::readAll(backup + QStringLiteral("/notes.txt")), QByteArray("mine\n"));
    QVERIFY(*RouteStorage::load(folder, {nullptr, false}).route == oldRoute());
  }

  void emptyFolderIsUsed() {
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("empty.retrace"));
    QVERIFY(QDir().mkpath(folder));
    QVERIFY(!RouteStorage::checkDestination(folder).has_value());
    const SaveResult saved = RouteStorage::save(oldRoute(), folder);
    QVERIFY2(saved.ok(), test::why(saved).constData());
    const LoadResult loaded = RouteStorage::load(folder);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    QCOMPARE(loaded.route->waypoints.size(), oldRoute().waypoints.size());
    QCOMPARE(leftovers(folder), QStringList());
  }

  void missingParentFolderIsRefused() {
    QTemporaryDir dir;
    const SaveResult saved =
        RouteStorage::save(oldRoute(), dir.filePath(QStringLiteral("no/such/r.retrace")));
    QVERIFY(!saved.ok());
    QVERIFY2(saved.error->toString().contains(QStringLiteral("does not exist")),
             test::why(saved).constData());
  }

 private:
  int steps_ = 0;
};

QTEST_GUILESS_MAIN(TestRouteAtomicSave)
#include "tst_route_atomic_save.moc"
