// The teaching autosave: every waypoint appended before a crash is recovered, and finishing saves
// the route and removes the journal.
#include <QFileInfo>
#include <QTemporaryDir>
#include <QTest>

#include "core/route/RouteJournal.h"
#include "tests/core/route/ScriptedFileSystem.h"
#include "tests/support/SyntheticRoutes.h"

using namespace retrace;
using namespace retrace::route;
using retrace::test::ScriptedFileSystem;

namespace {

/// The header and the waypoints a teach session would produce, the last one not yet final.
Route taught(int n) {
  Route r = test::syntheticRoute(n);
  r.waypoints.back().kind = WaypointKind::Intermediate;
  return r;
}

Route header(const Route& r) {
  Route h = r;
  h.waypoints.clear();
  return h;
}

/// `r` with only its first `n` waypoints.
Route firstWaypoints(Route r, int n) {
  r.waypoints.resize(size_t(n));
  return r;
}

}  // namespace

class TestRouteJournal : public QObject {
  Q_OBJECT

 private slots:
  void everyAppendedWaypointSurvivesACrash() {
    QTemporaryDir dir;
    const QString journalFolder = dir.filePath(QStringLiteral("autosave.retrace"));
    const Route route = taught(5);
    {
      RouteJournal journal(journalFolder);
      QVERIFY(!journal.begin(header(route)));
      QVERIFY(!RouteJournal::hasRecoverableRoute(journalFolder));
      for (const Waypoint& w : route.waypoints) {
        const auto error = journal.append(w);
        QVERIFY2(!error, error ? qPrintable(error->toString()) : "");
      }
      QCOMPARE(journal.route().waypoints.size(), size_t(5));
      // The process dies here: no finish(), no discard().
    }
    QVERIFY(RouteJournal::hasRecoverableRoute(journalFolder));
    const LoadResult recovered = RouteJournal::recover(journalFolder);
    QVERIFY2(recovered.ok(), test::why(recovered).constData());
    QVERIFY(*recovered.route == route);
    QVERIFY2(recovered.notices.join('\n').contains(QStringLiteral("recovered 5 waypoint(s)")),
             qPrintable(recovered.notices.join('\n')));
  }

  void crashDuringAnAppendLosesAtMostThatWaypoint_data() {
    QTest::addColumn<int>("crashAt");
    // An append is: write the image, write route.json.
    QTest::newRow("writing the image") << 0;
    QTest::newRow("writing route.json") << 1;
  }

  void crashDuringAnAppendLosesAtMostThatWaypoint() {
    QFETCH(int, crashAt);
    QTemporaryDir dir;
    const QString journalFolder = dir.filePath(QStringLiteral("autosave.retrace"));
    const Route route = taught(4);
    ScriptedFileSystem fs;
    RouteJournal journal(journalFolder, &fs);
    QVERIFY(!journal.begin(header(route)));
    for (int i = 0; i < 3; ++i) QVERIFY(!journal.append(route.waypoints[size_t(i)]));
    fs.mode = ScriptedFileSystem::Mode::Crash;
    fs.failAt = fs.operations + crashAt;
    const auto error = journal.append(route.waypoints[3]);
    QVERIFY(error.has_value());
    QVERIFY2(error->toString().contains(QStringLiteral("injected failure")),
             qPrintable(error->toString()));
    QCOMPARE(journal.route().waypoints.size(), size_t(3));

    const LoadResult recovered = RouteJournal::recover(journalFolder);
    QVERIFY2(recovered.ok(), test::why(recovered).constData());
    QVERIFY(*recovered.route == firstWaypoints(route, 3));
  }

  void finishSavesTheRouteAndRemovesTheJournal() {
    QTemporaryDir dir;
    const QString journalFolder = dir.filePath(QStringLiteral("autosave.retrace"));
    const QString destination = dir.filePath(QStringLiteral("hall.retrace"));
    const Route route = taught(4);
    RouteJournal journal(journalFolder);
    QVERIFY(!journal.begin(route));  // the header's waypoints are appended at once
    QVERIFY(!journal.setKind(1, WaypointKind::Stop));
    const SaveResult saved = journal.finish(destination);
    QVERIFY2(saved.ok(), test::why(saved).constData());
    QCOMPARE(saved.imagesLinked, 4);  // the journal's PNG files, not encoded again
    QCOMPARE(saved.imagesEncoded, 0);
    QVERIFY(!QFileInfo::exists(journalFolder));

    Route expected = route;
    expected.waypoints[1].kind = WaypointKind::Stop;
    expected.waypoints.back().kind = WaypointKind::Final;
    const LoadResult loaded = RouteStorage::load(destination);
    QVERIFY2(loaded.ok(), test::why(loaded).constData());
    QVERIFY(*loaded.route == expected);
  }

  void recoveredJournalCanBeSavedAsARoute() {
    QTemporaryDir dir;
    const QString journalFolder = dir.filePath(QStringLiteral("autosave.retrace"));
    const Route route = taught(3);
    {
      RouteJournal journal(journalFolder);
      QVERIFY(!journal.begin(route));
    }
    Route recovered = *RouteJournal::recover(journalFolder).route;
    recovered.waypoints.back().kind = WaypointKind::Final;
    const QString destination = dir.filePath(QStringLiteral("r.retrace"));
    const SaveResult saved = RouteStorage::save(recovered, destination);
    QVERIFY(saved.ok());
    QCOMPARE(saved.imagesLinked, 3);
    QVERIFY(*RouteStorage::load(destination).route == recovered);
  }

  void waypointBreakingARuleIsRefusedAndNothingChanges_data() {
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QString>("message");
    QTest::newRow("image size") << "size"
                                << "waypoints[2].image: the image is 32x24";
    QTest::newRow("time going back") << "time"
                                     << "waypoints[2].t_s: 0 s is earlier";
    QTest::newRow("after the final") << "final"
                                     << "waypoints[1].kind: only the last waypoint";
  }

  void waypointBreakingARuleIsRefusedAndNothingChanges() {
    QFETCH(QString, breakage);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString journalFolder = dir.filePath(QStringLiteral("autosave.retrace"));
    Route route = taught(3);
    if (breakage == "final") route.waypoints[1].kind = WaypointKind::Final;
    RouteJournal journal(journalFolder);
    QVERIFY(!journal.begin(header(route)));
    QVERIFY(!journal.append(route.waypoints[0]));
    QVERIFY(!journal.append(route.waypoints[1]));
    Waypoint bad = route.waypoints[2];
    if (breakage == "size") bad.image = test::patternImage(32, 24, 3);
    if (breakage == "time") bad.t_s = 0.0;
    const auto error = journal.append(bad);
    QVERIFY(error.has_value());
    QVERIFY2(error->toString().contains(message), qPrintable(error->toString()));
    QCOMPARE(journal.route().waypoints.size(), size_t(2));
    QVERIFY(*RouteJournal::recover(journalFolder).route == firstWaypoints(route, 2));
  }

  void beginRefusesAnExistingFolder() {
    QTemporaryDir dir;
    RouteJournal journal(dir.path());
    const auto error = journal.begin(header(taught(2)));
    QVERIFY(error.has_value());
    QVERIFY(error->toString().contains(QStringLiteral("already exists")));
  }

  void discardRemovesTheJournal() {
    QTemporaryDir dir;
    const QString journalFolder = dir.filePath(QStringLiteral("autosave.retrace"));
    RouteJournal journal(journalFolder);
    QVERIFY(!journal.begin(taught(2)));
    QVERIFY(!journal.discard());
    QVERIFY(!QFileInfo::exists(journalFolder));
    QVERIFY(!RouteJournal::recover(journalFolder).ok());
  }
};

QTEST_GUILESS_MAIN(TestRouteJournal)
#include "tst_route_journal.moc"
