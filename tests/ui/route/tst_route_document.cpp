// The Route mode's document: every edit, done, undone and redone, gives back the exact route
// (route.json bytes and every image's pixels); refused edits change nothing; the clean state
// follows saving and undoing; a save loads back as the same document, images and feature cache
// kept consistent; and an interrupted teaching's journal (with notes) still recovers.
#include <QJsonDocument>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/route/FeatureCache.h"
#include "core/route/RouteJournal.h"
#include "core/route/RouteJson.h"
#include "core/route/RouteStorage.h"
#include "tests/support/SyntheticRoutes.h"
#include "ui/route/RouteDocument.h"

using namespace retrace;

namespace {
/// Everything a saved route holds: route.json as written, then each image's pixel hash.
QByteArray serialized(const route::Route& route) {
  QByteArray bytes = QJsonDocument(route::routeToJson(route)).toJson(QJsonDocument::Compact);
  for (const route::Waypoint& w : route.waypoints) {
    bytes += '\n' + route::imageContentHash(w.image).toHex();
  }
  return bytes;
}

route::Waypoint retake(int seed) {
  route::Waypoint w;
  w.image = test::patternImage(64, 48, seed);
  w.odometry = Pose2D{1.25, -0.5, 33.0};
  w.t_s = 1e6;  // clamped between the neighbours
  w.notes = QStringLiteral("retaken");
  return w;
}

enum Edit {
  DeleteFirst,
  DeleteMiddle,
  DeleteFinal,
  InsertFirst,
  InsertMiddle,
  InsertBeforeFinal,
  MoveUp,
  MoveDown,
  MoveFirstToMiddle,
  MoveMiddleToFirst,
  KindToStop,
  KindToIntermediate,
  KindLastToStop,
  Rename,
  NotesAdded,
  NotesCleared,
};

bool apply(ui::RouteDocument& doc, int edit, QString* error) {
  switch (Edit(edit)) {
    case DeleteFirst:
      return doc.deleteWaypoint(0, error);
    case DeleteMiddle:
      return doc.deleteWaypoint(2, error);
    case DeleteFinal:
      return doc.deleteWaypoint(4, error);
    case InsertFirst:
      return doc.insertWaypoint(0, retake(100), error);
    case InsertMiddle:
      return doc.insertWaypoint(3, retake(101), error);
    case InsertBeforeFinal:
      return doc.insertWaypoint(4, retake(102), error);
    case MoveUp:
      return doc.moveWaypoint(3, 2, error);
    case MoveDown:
      return doc.moveWaypoint(1, 2, error);
    case MoveFirstToMiddle:
      return doc.moveWaypoint(0, 3, error);
    case MoveMiddleToFirst:
      return doc.moveWaypoint(3, 0, error);
    case KindToStop:
      return doc.setWaypointKind(0, route::WaypointKind::Stop, error);
    case KindToIntermediate:
      return doc.setWaypointKind(2, route::WaypointKind::Intermediate, error);
    case KindLastToStop:
      return doc.setWaypointKind(4, route::WaypointKind::Stop, error);
    case Rename:
      return doc.rename(QStringLiteral("hall, second try"), error);
    case NotesAdded:
      return doc.setWaypointNotes(3, QStringLiteral("glass door: keep it closed"), error);
    case NotesCleared:
      return doc.setWaypointNotes(1, QString(), error);
  }
  return false;
}
}  // namespace

class TestRouteDocument : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void everyEditUndoesAndRedoesExactly_data();
  void everyEditUndoesAndRedoesExactly();
  void editsThatBreakARouteRuleAreRefused_data();
  void editsThatBreakARouteRuleAreRefused();
  void movesKeepTimestampsInOrder();
  void cleanStateFollowsSavingAndUndoing();
  void saveThenLoadGivesTheSameDocument();
  void deletedImageSurvivesASaveUntilUndone();
  void featureCacheStaysConsistentWithEdits();
  void journalRecoveryKeepsNotesAndOpensForEditing();

 private:
  QString savedRoute(const QString& name);
  QTemporaryDir dir_;
  route::Route route_;
};

void TestRouteDocument::init() {
  QVERIFY(dir_.isValid());
  route_ = test::syntheticRoute(5);  // 0, 1 (notes), 2 stop, 3, 4 final
}

QString TestRouteDocument::savedRoute(const QString& name) {
  const QString path = dir_.filePath(name);
  const route::SaveResult saved = route::RouteStorage::save(route_, path);
  if (!saved.ok()) qWarning() << test::why(saved);
  return saved.ok() ? path : QString();
}

void TestRouteDocument::everyEditUndoesAndRedoesExactly_data() {
  QTest::addColumn<int>("edit");
  QTest::addColumn<int>("waypointsAfter");
  const std::pair<const char*, std::pair<Edit, int>> rows[] = {
      {"delete first", {DeleteFirst, 4}},
      {"delete middle (the stop)", {DeleteMiddle, 4}},
      {"delete final", {DeleteFinal, 4}},
      {"insert first", {InsertFirst, 6}},
      {"insert middle", {InsertMiddle, 6}},
      {"insert before final", {InsertBeforeFinal, 6}},
      {"move up", {MoveUp, 5}},
      {"move down", {MoveDown, 5}},
      {"move first to middle", {MoveFirstToMiddle, 5}},
      {"move middle to first", {MoveMiddleToFirst, 5}},
      {"kind to stop", {KindToStop, 5}},
      {"kind to intermediate", {KindToIntermediate, 5}},
      {"final to stop", {KindLastToStop, 5}},
      {"rename", {Rename, 5}},
      {"notes added", {NotesAdded, 5}},
      {"notes cleared", {NotesCleared, 5}},
  };
  for (const auto& [name, row] : rows) QTest::newRow(name) << int(row.first) << row.second;
}

void TestRouteDocument::everyEditUndoesAndRedoesExactly() {
  QFETCH(int, edit);
  QFETCH(int, waypointsAfter);
  const QString path = savedRoute(QStringLiteral("edit.retrace"));
  QVERIFY(!path.isEmpty());
  ui::RouteDocument doc;
  QString error;
  QVERIFY2(doc.load(path, &error), qPrintable(error));
  const QByteArray before = serialized(doc.route());
  const route::Route original = doc.route();
  QSignalSpy changed(&doc, &ui::RouteDocument::changed);

  QVERIFY2(apply(doc, edit, &error), qPrintable(error));
  QCOMPARE(doc.undoStack()->count(), 1);  // one command per edit
  QVERIFY(doc.isModified());
  QCOMPARE(int(doc.route().waypoints.size()), waypointsAfter);
  const QByteArray after = serialized(doc.route());
  QVERIFY(after != before);
  QVERIFY(!route::validateRoute(doc.route(), path));  // still a route that saves
  QCOMPARE(changed.count(), 1);

  doc.undoStack()->undo();
  QCOMPARE(serialized(doc.route()), before);
  QVERIFY(doc.route() == original);
  QVERIFY(!doc.isModified());
  doc.undoStack()->redo();
  QCOMPARE(serialized(doc.route()), after);
  QVERIFY(doc.isModified());
  doc.undoStack()->undo();
  QCOMPARE(serialized(doc.route()), before);
  QCOMPARE(changed.count(), 4);
}

void TestRouteDocument::editsThatBreakARouteRuleAreRefused_data() {
  QTest::addColumn<QString>("what");
  QTest::newRow("final in the middle") << "final";
  QTest::newRow("insert after the final") << "insert";
  QTest::newRow("move the final away from the end") << "move";
  QTest::newRow("empty name") << "name";
  QTest::newRow("image of another size") << "size";
  QTest::newRow("no such waypoint") << "index";
}

void TestRouteDocument::editsThatBreakARouteRuleAreRefused() {
  QFETCH(QString, what);
  ui::RouteDocument doc;
  doc.reset(dir_.filePath(QStringLiteral("r.retrace")), route_);
  const QByteArray before = serialized(doc.route());
  QString error;
  bool ok = true;
  if (what == QLatin1String("final"))
    ok = doc.setWaypointKind(1, route::WaypointKind::Final, &error);
  if (what == QLatin1String("insert")) ok = doc.insertWaypoint(5, retake(7), &error);
  if (what == QLatin1String("move")) ok = doc.moveWaypoint(4, 1, &error);
  if (what == QLatin1String("name")) ok = doc.rename(QStringLiteral("   "), &error);
  if (what == QLatin1String("size")) {
    route::Waypoint w = retake(8);
    w.image = test::patternImage(32, 24, 8);
    ok = doc.insertWaypoint(1, w, &error);
  }
  if (what == QLatin1String("index")) ok = doc.deleteWaypoint(9, &error);
  QVERIFY(!ok);
  QVERIFY(!error.isEmpty());
  qInfo().noquote() << "refused:" << error;
  QCOMPARE(doc.undoStack()->count(), 0);
  QCOMPARE(serialized(doc.route()), before);
  QVERIFY(!doc.isModified());
}

void TestRouteDocument::movesKeepTimestampsInOrder() {
  ui::RouteDocument doc;
  doc.reset(dir_.filePath(QStringLiteral("r.retrace")), route_);
  QVERIFY(doc.moveWaypoint(3, 0));  // taught last but one, now first
  QVERIFY(doc.moveWaypoint(1, 3));
  QVERIFY(doc.insertWaypoint(2, retake(9)));
  const auto& w = doc.route().waypoints;
  for (size_t i = 1; i < w.size(); ++i) QVERIFY(w[i - 1].t_s <= w[i].t_s);
  QCOMPARE(w[2].t_s, w[3].t_s);  // the retake's t_s (1e6) clamped to its neighbours'
  QVERIFY(doc.insertWaypoint(0, [] {
    route::Waypoint early = retake(10);
    early.t_s = -5.0;
    return early;
  }()));
  QCOMPARE(doc.route().waypoints[0].t_s, 0.0);
  QVERIFY(!route::validateRoute(doc.route(), doc.path()));
}

void TestRouteDocument::cleanStateFollowsSavingAndUndoing() {
  const QString path = savedRoute(QStringLiteral("clean.retrace"));
  ui::RouteDocument doc;
  QVERIFY(doc.load(path));
  QSignalSpy modified(&doc, &ui::RouteDocument::modifiedChanged);
  QVERIFY(!doc.isModified());
  QVERIFY(doc.setWaypointNotes(0, QStringLiteral("first")));
  QVERIFY(doc.isModified());
  QCOMPARE(modified.count(), 1);
  QCOMPARE(modified.last().at(0).toBool(), true);
  QVERIFY(doc.setWaypointNotes(0, QStringLiteral("first")));  // no change: nothing pushed
  QCOMPARE(doc.undoStack()->count(), 1);
  QString error;
  QVERIFY2(doc.save(&error), qPrintable(error));
  QVERIFY(!doc.isModified());
  QCOMPARE(modified.last().at(0).toBool(), false);
  doc.undoStack()->undo();  // differs from the disk again
  QVERIFY(doc.isModified());
  doc.undoStack()->redo();
  QVERIFY(!doc.isModified());
  QVERIFY(doc.rename(QStringLiteral("other")));
  QVERIFY(doc.isModified());
  QVERIFY(doc.load(path));  // a newly opened route is clean, with no history
  QVERIFY(!doc.isModified());
  QCOMPARE(doc.undoStack()->count(), 0);
  QCOMPARE(doc.route().waypoints[0].notes, QStringLiteral("first"));
}

void TestRouteDocument::saveThenLoadGivesTheSameDocument() {
  const QString path = savedRoute(QStringLiteral("round.retrace"));
  ui::RouteDocument doc;
  QVERIFY(doc.load(path));
  QVERIFY(doc.deleteWaypoint(1));
  QVERIFY(doc.insertWaypoint(2, retake(11)));
  QVERIFY(doc.moveWaypoint(0, 2));
  QVERIFY(doc.setWaypointKind(1, route::WaypointKind::Stop));
  QVERIFY(doc.setWaypointNotes(3, QStringLiteral("Notizen: Tür links, 門在左邊\nsecond line")));
  QVERIFY(doc.rename(QStringLiteral("edited")));
  const QString other = dir_.filePath(QStringLiteral("edited.retrace"));
  QSignalSpy opened(&doc, &ui::RouteDocument::opened);
  QString error;
  QVERIFY2(doc.saveAs(other, &error), qPrintable(error));
  QCOMPARE(opened.count(), 1);
  QCOMPARE(doc.path(), QFileInfo(other).absoluteFilePath());
  QVERIFY(!doc.isModified());

  ui::RouteDocument loaded;
  QVERIFY(loaded.load(other, &error));
  QVERIFY(loaded.route() == doc.route());
  QCOMPARE(serialized(loaded.route()), serialized(doc.route()));
  QCOMPARE(loaded.route().waypoints[3].notes, doc.route().waypoints[3].notes);
  // The original folder is untouched by Save As.
  ui::RouteDocument first;
  QVERIFY(first.load(path));
  QVERIFY(first.route() == route_);
}

void TestRouteDocument::deletedImageSurvivesASaveUntilUndone() {
  const QString path = savedRoute(QStringLiteral("undel.retrace"));
  ui::RouteDocument doc;
  QVERIFY(doc.load(path));
  const QByteArray original = serialized(doc.route());
  QVERIFY(doc.deleteWaypoint(2));
  QVERIFY(doc.save());  // images/0002.png now holds what was waypoint 3
  QVERIFY(doc.moveWaypoint(0, 1));
  QVERIFY(doc.save());
  doc.undoStack()->undo();
  doc.undoStack()->undo();
  QCOMPARE(serialized(doc.route()), original);
  QVERIFY(doc.save());
  ui::RouteDocument loaded;
  QVERIFY(loaded.load(path));
  QCOMPARE(serialized(loaded.route()), original);
  QVERIFY(loaded.route() == route_);
}

void TestRouteDocument::featureCacheStaysConsistentWithEdits() {
  const QString path = savedRoute(QStringLiteral("cache.retrace"));
  int computed = 0;
  const auto compute = [&computed](const cv::Mat& image) {
    ++computed;
    vision::FeatureSet set;
    set.keypoints.push_back(cv::KeyPoint(float(image.at<uchar>(0, 0)), 1.0f, 3.0f));
    set.descriptors = cv::Mat(1, 128, CV_32F, cv::Scalar(1.0f));
    return set;
  };
  route::FeatureCache(path, route_.features, QStringLiteral("test"), compute).build(route_);
  QCOMPARE(computed, 5);
  ui::RouteDocument doc;
  QVERIFY(doc.load(path));
  QVERIFY(doc.deleteWaypoint(0));
  QVERIFY(doc.moveWaypoint(2, 0));
  QVERIFY(doc.save());
  auto summary = route::FeatureCache::inspect(path, doc.route());
  QCOMPARE(summary.cached, 4);  // every remaining image keeps its features, wherever it moved
  QCOMPARE(summary.missing, 0);
  QVERIFY(doc.insertWaypoint(1, retake(12)));
  QVERIFY(doc.save());
  summary = route::FeatureCache::inspect(path, doc.route());
  QCOMPARE(summary.cached, 4);
  QCOMPARE(summary.missing, 1);  // the new image: computed when first needed
  route::FeatureCache cache(path, route_.features, QStringLiteral("test"), compute);
  QCOMPARE(cache.build(doc.route()), 1);
  // The cached features are those of each image (the compute function marks its pixel).
  for (const route::Waypoint& w : doc.route().waypoints) {
    QCOMPARE(cache.features(w.image).keypoints.at(0).pt.x, float(w.image.at<uchar>(0, 0)));
  }
}

void TestRouteDocument::journalRecoveryKeepsNotesAndOpensForEditing() {
  const QString journalFolder = dir_.filePath(QStringLiteral("journal"));
  {
    route::RouteJournal journal(journalFolder);
    route::Route header = route_;
    header.waypoints.clear();
    QVERIFY(!journal.begin(header));
    for (int i = 0; i < 3; ++i) {
      route::Waypoint w = route_.waypoints[size_t(i)];
      if (w.kind == route::WaypointKind::Final) w.kind = route::WaypointKind::Intermediate;
      w.notes = QStringLiteral("journaled %1").arg(i);
      QVERIFY(!journal.append(w));
    }
    // No finish(): the teaching was interrupted here.
  }
  QVERIFY(route::RouteJournal::hasRecoverableRoute(journalFolder));
  const route::LoadResult recovered = route::RouteJournal::recover(journalFolder);
  QVERIFY2(recovered.ok(), test::why(recovered).constData());
  QCOMPARE(int(recovered.route->waypoints.size()), 3);
  for (int i = 0; i < 3; ++i) {
    QCOMPARE(recovered.route->waypoints[size_t(i)].notes, QStringLiteral("journaled %1").arg(i));
  }
  const QString path = dir_.filePath(QStringLiteral("recovered.retrace"));
  ui::RouteDocument doc;
  doc.reset(path, *recovered.route);
  QVERIFY(doc.setWaypointKind(2, route::WaypointKind::Final));
  QVERIFY(doc.setWaypointNotes(0, QStringLiteral("edited after recovery")));
  QString error;
  QVERIFY2(doc.save(&error), qPrintable(error));
  ui::RouteDocument loaded;
  QVERIFY(loaded.load(path));
  QCOMPARE(loaded.route().waypoints[0].notes, QStringLiteral("edited after recovery"));
  QCOMPARE(loaded.route().waypoints[1].notes, QStringLiteral("journaled 1"));
  QCOMPARE(loaded.route().waypoints[2].kind, route::WaypointKind::Final);
  QVERIFY(loaded.route() == doc.route());
}

QTEST_MAIN(TestRouteDocument)
#include "tst_route_document.moc"
