// The Route mode's widget driven like an operator would, without clicking pixels: the Delete key,
// a drag in the list, the context-menu kinds, the notes and name editors, the retake (disabled
// with a reason until the robot gives a frame) all become one command each on the document; a
// refused edit says why; the warnings panel shows the checks.
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "tests/support/SyntheticRoutes.h"
#include "ui/route/RetakeSource.h"
#include "ui/route/RouteDocument.h"
#include "ui/route/RouteModeWidget.h"
#include "ui/route/RoutePrompts.h"

using namespace retrace;

class TestRouteModeWidget : public QObject {
  Q_OBJECT

 private slots:
  void init();
  void cleanup();
  void listShowsTheDocument();
  void deleteKeyDeletesTheSelectedWaypoint();
  void dragInTheListIsOneMoveCommand();
  void kindNotesAndNameEditsAreCommands();
  void typedNotesAreKeptBeforeTheNextEdit();
  void refusedEditSaysWhy();
  void retakeIsDisabledWithAReasonUntilAFrameArrives();
  void warningsPanelShowsTheChecks();
  void unsavedChangesAskSaveDiscardOrCancel_data();
  void unsavedChangesAskSaveDiscardOrCancel();
  void replayWithWarningsAsksFirst();

 private:
  template <class T>
  T* child(const char* name) {
    T* found = widget_->findChild<T*>(QLatin1String(name));
    if (!found) qWarning("no child %s", name);
    return found;
  }
  ui::RouteDocument* doc_ = nullptr;
  ui::RouteModeWidget* widget_ = nullptr;
  QListWidget* list_ = nullptr;
};

void TestRouteModeWidget::init() {
  doc_ = new ui::RouteDocument;
  doc_->reset(QStringLiteral("/nonexistent/widget.retrace"), test::syntheticRoute(5));
  widget_ = new ui::RouteModeWidget;
  widget_->setDocument(doc_);
  widget_->resize(1000, 700);
  widget_->show();
  QVERIFY(QTest::qWaitForWindowExposed(widget_));
  list_ = child<QListWidget>("waypointList");
  QVERIFY(list_);
}

void TestRouteModeWidget::cleanup() {
  delete widget_;
  delete doc_;
}

void TestRouteModeWidget::listShowsTheDocument() {
  QCOMPARE(list_->count(), 5);
  QVERIFY(list_->item(1)->text().contains(QStringLiteral("door on the left")));
  QCOMPARE(child<QLineEdit>("routeName")->text(), QStringLiteral("synthetic"));
  widget_->selectWaypoint(2);
  QVERIFY(child<QLabel>("waypointDetails")->text().contains(QStringLiteral("Waypoint 3")));
  QCOMPARE(child<QComboBox>("waypointKind")->currentIndex(), int(route::WaypointKind::Stop));
  // The header names the camera and its mount, as `retrace route info` does.
  const QString header = child<QLabel>("routeHeader")->text();
  QVERIFY2(header.contains(QStringLiteral("5 waypoint")), qPrintable(header));
  QVERIFY2(header.contains(QStringLiteral("camera 64×48 px, mount level (assumed)")),
           qPrintable(header));
  route::Route tilted = doc_->route();
  tilted.camera.mount = {9.84, -3.06, CameraMount::Source::Estimated, 0.27};
  doc_->reset(QStringLiteral("/nonexistent/tilted.retrace"), tilted);
  const QString tiltedHeader = child<QLabel>("routeHeader")->text();
  QVERIFY2(tiltedHeader.contains(QStringLiteral(
               "mount pitch 9.8°, roll -3.1° (estimated from the teaching run, ±0.3°)")),
           qPrintable(tiltedHeader));
}

void TestRouteModeWidget::deleteKeyDeletesTheSelectedWaypoint() {
  const route::Waypoint third = doc_->route().waypoints[2];
  widget_->selectWaypoint(2);
  list_->setFocus();
  QTest::keyClick(list_, Qt::Key_Delete);
  QCOMPARE(int(doc_->route().waypoints.size()), 4);
  QCOMPARE(list_->count(), 4);
  QCOMPARE(doc_->undoStack()->count(), 1);
  QVERIFY(!(doc_->route().waypoints[2] == third));
  doc_->undoStack()->undo();
  QCOMPARE(list_->count(), 5);
  QVERIFY(doc_->route().waypoints[2] == third);
  QCOMPARE(widget_->selectedWaypoint(), 2);  // the undone waypoint is selected again
}

void TestRouteModeWidget::dragInTheListIsOneMoveCommand() {
  const route::Route before = doc_->route();
  // What a drop of item 0 below item 2 does to the list's model.
  QVERIFY(list_->model()->moveRow(QModelIndex(), 0, QModelIndex(), 3));
  QCoreApplication::processEvents();  // the list asks the document after the drop
  QCOMPARE(doc_->undoStack()->count(), 1);
  QCOMPARE(doc_->route().waypoints[2].image.data, before.waypoints[0].image.data);
  QCOMPARE(widget_->selectedWaypoint(), 2);
  doc_->undoStack()->undo();
  QVERIFY(doc_->route() == before);
  QVERIFY(list_->item(1)->text().contains(QStringLiteral("door on the left")));
}

void TestRouteModeWidget::kindNotesAndNameEditsAreCommands() {
  widget_->selectWaypoint(1);
  QAction* makeStop = widget_->findChild<QAction*>(QStringLiteral("routeMakestop"));
  QVERIFY(makeStop && makeStop->isEnabled());
  makeStop->trigger();
  QCOMPARE(doc_->route().waypoints[1].kind, route::WaypointKind::Stop);

  auto* notes = child<QLineEdit>("waypointNotes");
  QCOMPARE(notes->text(), QStringLiteral("door on the left"));
  notes->setFocus();
  notes->selectAll();
  QTest::keyClicks(notes, QStringLiteral("door on the right"));
  QTest::keyClick(notes, Qt::Key_Return);
  QCOMPARE(doc_->route().waypoints[1].notes, QStringLiteral("door on the right"));

  auto* name = child<QLineEdit>("routeName");
  name->setFocus();
  name->selectAll();
  QTest::keyClicks(name, QStringLiteral("hall B"));
  QTest::keyClick(name, Qt::Key_Return);
  QCOMPARE(doc_->route().name, QStringLiteral("hall B"));
  QCOMPARE(doc_->undoStack()->count(), 3);
  for (int i = 0; i < 3; ++i) doc_->undoStack()->undo();
  QVERIFY(doc_->route() == test::syntheticRoute(5));
  QCOMPARE(name->text(), QStringLiteral("synthetic"));
  QCOMPARE(notes->text(), QStringLiteral("door on the left"));
}

void TestRouteModeWidget::typedNotesAreKeptBeforeTheNextEdit() {
  widget_->selectWaypoint(1);
  auto* notes = child<QLineEdit>("waypointNotes");
  notes->setText(QStringLiteral("typed, not yet confirmed"));  // no Enter, focus elsewhere
  QAction* down = widget_->findChild<QAction*>(QStringLiteral("routeMoveDown"));
  QVERIFY(down && down->isEnabled());
  down->trigger();
  QCOMPARE(doc_->undoStack()->count(), 2);  // the notes, then the move
  QCOMPARE(doc_->route().waypoints[2].notes, QStringLiteral("typed, not yet confirmed"));
  QCOMPARE(widget_->selectedWaypoint(), 2);
}

void TestRouteModeWidget::refusedEditSaysWhy() {
  QSignalSpy message(widget_, &ui::RouteModeWidget::message);
  widget_->selectWaypoint(1);
  widget_->setSelectedKind(route::WaypointKind::Final);
  QCOMPARE(doc_->undoStack()->count(), 0);
  QCOMPARE(message.count(), 1);
  QVERIFY(child<QLabel>("routeEditProblem")->text().contains(QStringLiteral("final")));
  QCOMPARE(child<QComboBox>("waypointKind")->currentIndex(),
           int(route::WaypointKind::Intermediate));
}

void TestRouteModeWidget::retakeIsDisabledWithAReasonUntilAFrameArrives() {
  ui::RetakeSource retake;
  widget_->setRetakeSource(&retake);
  QAction* insert = widget_->findChild<QAction*>(QStringLiteral("routeInsert"));
  QVERIFY(insert);
  QVERIFY(!insert->isEnabled());
  QVERIFY(insert->toolTip().contains(QStringLiteral("Teach mode")));
  const cv::Mat pixels = test::patternImage(64, 48, 77);
  retake.setFrame(
      QImage(pixels.data, pixels.cols, pixels.rows, int(pixels.step), QImage::Format_Grayscale8)
          .copy());
  QVERIFY(!insert->isEnabled());  // no pose yet
  ui::RobotSnapshot snapshot;
  snapshot.odometry = Pose2D{1.5, 2.5, -30.0};
  retake.setSnapshot(snapshot);
  QVERIFY(insert->isEnabled());
  widget_->selectWaypoint(1);
  insert->trigger();
  QCOMPARE(int(doc_->route().waypoints.size()), 6);
  const route::Waypoint& added = doc_->route().waypoints[2];  // after the selected one
  QVERIFY(route::sameImage(added.image, pixels));
  QCOMPARE(added.odometry, snapshot.odometry);
  QCOMPARE(added.kind, route::WaypointKind::Intermediate);
  QCOMPARE(widget_->selectedWaypoint(), 2);
  // After the final waypoint nothing may follow: a retake there goes before it.
  widget_->selectWaypoint(5);
  insert->trigger();
  QCOMPARE(int(doc_->route().waypoints.size()), 7);
  QCOMPARE(doc_->route().waypoints.back().kind, route::WaypointKind::Final);
  retake.clear(QStringLiteral("camera unplugged"));
  QVERIFY(!insert->isEnabled());
  QCOMPARE(insert->toolTip(), QStringLiteral("camera unplugged"));
}

void TestRouteModeWidget::warningsPanelShowsTheChecks() {
  QVERIFY(doc_->setWaypointKind(4, route::WaypointKind::Stop));
  widget_->runChecks();
  auto* panel = child<QListWidget>("routeWarnings");
  QVERIFY(!widget_->warnings().empty());
  QCOMPARE(panel->count(), int(widget_->warnings().size()));
  bool noFinal = false;
  for (const auto& w : widget_->warnings()) {
    noFinal |= w.kind == ui::RouteWarning::Kind::NoFinalWaypoint;
  }
  QVERIFY(noFinal);
  doc_->undoStack()->undo();
  widget_->waitForChecks();  // the checks ran again, in the background, after the change
  QCOMPARE(panel->count(), std::max(1, int(widget_->warnings().size())));
  QVERIFY(!panel->item(0)->text().contains(QStringLiteral("Checking")));
  for (const auto& w : widget_->warnings()) {
    QVERIFY(w.kind != ui::RouteWarning::Kind::NoFinalWaypoint);
  }
}

namespace {
/// Answers the next message box named `name` with `button`, once it is shown (from its own
/// event loop); records whether one was shown.
void answerNextBox(const QString& name, QMessageBox::StandardButton button, bool* shown) {
  *shown = false;
  QTimer::singleShot(0, [name, button, shown] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() != name) return;
    *shown = true;
    box->button(button)->click();
  });
}
}  // namespace

void TestRouteModeWidget::unsavedChangesAskSaveDiscardOrCancel_data() {
  QTest::addColumn<int>("button");
  QTest::addColumn<bool>("goOn");
  QTest::addColumn<bool>("modifiedAfter");
  QTest::newRow("save") << int(QMessageBox::Save) << true << false;
  QTest::newRow("discard") << int(QMessageBox::Discard) << true << true;
  QTest::newRow("cancel") << int(QMessageBox::Cancel) << false << true;
}

void TestRouteModeWidget::unsavedChangesAskSaveDiscardOrCancel() {
  QFETCH(int, button);
  QFETCH(bool, goOn);
  QFETCH(bool, modifiedAfter);
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("ask.retrace"));
  doc_->reset(path, test::syntheticRoute(5));
  bool shown = false;
  answerNextBox(QStringLiteral("unsavedChangesBox"), QMessageBox::Cancel, &shown);
  QVERIFY(ui::settleUnsavedChanges(widget_, *doc_));  // nothing to save: no question
  QCoreApplication::processEvents();                  // the answer finds no box
  QVERIFY(!shown);
  QVERIFY(doc_->rename(QStringLiteral("changed")));
  answerNextBox(QStringLiteral("unsavedChangesBox"), QMessageBox::StandardButton(button), &shown);
  QCOMPARE(ui::settleUnsavedChanges(widget_, *doc_), goOn);
  QVERIFY(shown);
  QCOMPARE(doc_->isModified(), modifiedAfter);
  QCOMPARE(QFileInfo::exists(path + QStringLiteral("/route.json")), !modifiedAfter);
}

void TestRouteModeWidget::replayWithWarningsAsksFirst() {
  route::Route route = test::syntheticRoute(5);
  route.waypoints.back().kind = route::WaypointKind::Stop;  // no final waypoint
  bool shown = false;
  answerNextBox(QStringLiteral("replayWarningsBox"), QMessageBox::Cancel, &shown);
  QVERIFY(!ui::confirmReplayDespiteWarnings(widget_, route));
  QVERIFY(shown);
  answerNextBox(QStringLiteral("replayWarningsBox"), QMessageBox::Yes, &shown);
  QVERIFY(ui::confirmReplayDespiteWarnings(widget_, route));
  QVERIFY(shown);
}

QTEST_MAIN(TestRouteModeWidget)
#include "tst_route_mode_widget.moc"
