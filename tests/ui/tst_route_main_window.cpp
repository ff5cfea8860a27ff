// The route document in the main window: the title names the route and marks unsaved changes,
// Edit > Undo and Redo act on the document's stack, and closing with unsaved changes asks
// (Cancel keeps the window open, Discard closes it).
#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "core/route/RouteStorage.h"
#include "tests/support/SyntheticRoutes.h"
#include "ui/MainWindow.h"
#include "ui/route/RouteDocument.h"

using namespace retrace;

namespace {
QAction* menuAction(QWidget* window, const QString& prefix) {
  for (QAction* a : window->findChildren<QAction*>()) {
    if (a->text().startsWith(prefix)) return a;
  }
  return nullptr;
}

void answerNextBox(QMessageBox::StandardButton button, bool* shown) {
  *shown = false;
  QTimer::singleShot(0, [button, shown] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box || box->objectName() != QLatin1String("unsavedChangesBox")) return;
    *shown = true;
    box->button(button)->click();
  });
}
}  // namespace

class TestRouteMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void titleUndoAndClosing();
};

void TestRouteMainWindow::titleUndoAndClosing() {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("main.retrace"));
  route::Route route = test::syntheticRoute(5, 320, 240);
  route.world.clear();
  QVERIFY(route::RouteStorage::save(route, path).ok());
  ui::MainWindowOptions options;
  options.world = QStringLiteral("builtin:homing-arena");
  options.route = path;
  options.offerRecovery = false;
  ui::MainWindow window(options);
  window.show();
  QVERIFY(window.hasRoute());
  ui::RouteDocument* doc = window.routeDocument();
  QVERIFY(window.windowTitle().contains(QStringLiteral("synthetic[*]")));
  QVERIFY(!window.isWindowModified());

  QVERIFY(doc->deleteWaypoint(1));
  QVERIFY(window.isWindowModified());
  QAction* undo = menuAction(&window, QStringLiteral("&Undo"));
  QAction* redo = menuAction(&window, QStringLiteral("&Redo"));
  QVERIFY(undo && redo);
  QVERIFY(undo->text().contains(QStringLiteral("Delete waypoint 2")));
  QCOMPARE(redo->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
  undo->trigger();
  QCOMPARE(int(doc->route().waypoints.size()), 5);
  QVERIFY(!window.isWindowModified());
  redo->trigger();
  QCOMPARE(int(doc->route().waypoints.size()), 4);
  QVERIFY(doc->rename(QStringLiteral("renamed")));
  QVERIFY(window.windowTitle().contains(QStringLiteral("renamed[*]")));

  bool shown = false;
  answerNextBox(QMessageBox::Cancel, &shown);
  QVERIFY(!window.close());
  QVERIFY(shown);
  QVERIFY(window.isVisible());
  answerNextBox(QMessageBox::Discard, &shown);
  QVERIFY(window.close());
  QVERIFY(shown);
  // Discarded: the folder still holds the route as it was.
  const route::LoadResult loaded = route::RouteStorage::load(path);
  QVERIFY(loaded.ok());
  QCOMPARE(int(loaded.route->waypoints.size()), 5);
}

QTEST_MAIN(TestRouteMainWindow)
#include "tst_route_main_window.moc"
