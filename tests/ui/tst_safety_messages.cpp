// What the operator reads when something is refused: a route that does not open is a dialog
// naming the folder and the problem (not a status-bar flash); a route edit that breaks a rule
// numbers waypoints as the list does (from 1); the Max speed box says why a value is refused,
// and its range is the chosen method's.
#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QScrollBar>
#include <QTemporaryDir>

#include "core/run/ReplayMethods.h"
#include "tests/support/SyntheticRoutes.h"
#include "tests/ui/MainWindowDriver.h"
#include "ui/Language.h"
#include "ui/route/RouteDocument.h"
#include "ui/route/RouteModeWidget.h"

using namespace retrace;

class TestSafetyMessages : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init() { test::isolateSettings(); }
  void aBrokenRecentRouteIsRefusedInADialog();
  void routeEditRefusalsNumberWaypointsAsTheList();
  void maxSpeedBoxSaysWhyAndFollowsTheMethod();
  void everyModeFitsA1366x768Screen();
  void theWaypointListIsNotClippedInTraditionalChinese();

 private:
  QTemporaryDir dir_;
  QString route_;
};

void TestSafetyMessages::initTestCase() {
  QVERIFY(dir_.isValid());
  route_ = dir_.filePath(QStringLiteral("synthetic.retrace"));
  route::Route route = test::syntheticRoute(5, 320, 240);
  route.world.clear();
  QVERIFY(route::RouteStorage::save(route, route_).ok());
}

void TestSafetyMessages::aBrokenRecentRouteIsRefusedInADialog() {
  const QString broken = dir_.filePath(QStringLiteral("broken.retrace"));
  QVERIFY(QDir().mkpath(broken));
  QFile json(QDir(broken).filePath(QStringLiteral("route.json")));
  QVERIFY(json.open(QIODevice::WriteOnly));
  json.write("{\"format\": \"retrace-route\", \"version\": 1, \"waypoints\": 7}");
  json.close();
  QSettings().setValue(QStringLiteral("route/recent"), QStringList{broken, route_});
  auto window = test::openWindow(route_);
  QAction* recent = nullptr;
  for (QAction* a : window->findChildren<QAction*>()) {
    if (a->text() == broken) recent = a;
  }
  QVERIFY(recent);
  recent->trigger();  // File > Recent routes > broken.retrace
  QMessageBox* box = test::refusalBox(window.get());
  QVERIFY(box);
  QVERIFY2(box->text().contains(broken), qPrintable(box->text()));
  QVERIFY2(box->text().contains(QStringLiteral("route.json")), qPrintable(box->text()));
  QVERIFY(window->routePath().endsWith(QStringLiteral("synthetic.retrace")));  // still open
  test::dismissRefusals(window.get());
}

void TestSafetyMessages::routeEditRefusalsNumberWaypointsAsTheList() {
  auto window = test::openWindow(route_);
  ui::MainWindow& w = *window;
  test::clickMode(w, QStringLiteral("modeRoute"));
  auto* list = test::child<QListWidget>(&w, QStringLiteral("waypointList"));
  QVERIFY(list);
  QCOMPARE(list->count(), 5);
  // The operator makes the first waypoint (1 in the list) final, which only the last (5) may be.
  list->setCurrentRow(0);
  QAction* makeFinal = w.routeMode()->findChild<QAction*>(QStringLiteral("routeMakefinal"));
  QVERIFY(makeFinal);
  makeFinal->trigger();
  const QString error = test::child<QLabel>(&w, QStringLiteral("routeEditProblem"))->text();
  QVERIFY2(error.contains(QStringLiteral("waypoint 1")), qPrintable(error));
  QVERIFY2(error.contains(QStringLiteral("(waypoint 5)")), qPrintable(error));
  QVERIFY2(!error.contains(QStringLiteral("waypoints[0]")), qPrintable(error));
  QCOMPARE(int(w.routeDocument()->route().waypoints.size()), 5);
  QCOMPARE(ui::RouteDocument::operatorField(QStringLiteral("waypoints[2].t_s")),
           QStringLiteral("waypoint 3, t_s"));
}

void TestSafetyMessages::maxSpeedBoxSaysWhyAndFollowsTheMethod() {
  auto window = test::openWindow(route_);
  ui::MainWindow& w = *window;
  test::clickMode(w, QStringLiteral("modeReplay"));
  auto* method = test::child<QComboBox>(&w, QStringLiteral("replayMethod"));
  auto* speed = test::child<QDoubleSpinBox>(&w, QStringLiteral("replayMaxSpeed"));
  auto* hint = test::child<QLabel>(&w, QStringLiteral("replaySpeedHint"));
  QVERIFY(method && speed && hint);
  const auto mvh = &run::replayMethodInfo(QStringLiteral("mvh"))->speed;
  QVERIFY(mvh);
  QCOMPARE(speed->maximum(), mvh->max_mps);
  QCOMPARE(speed->minimum(), mvh->min_mps);
  // Typing 2 m/s: refused, and the box says why.
  speed->setFocus();
  speed->selectAll();
  QTest::keyClicks(speed, QStringLiteral("2"));
  QVERIFY(hint->isVisible());
  QVERIFY2(hint->text().contains(QStringLiteral("refused")), qPrintable(hint->text()));
  QVERIFY2(hint->text().contains(QStringLiteral("mvh")), qPrintable(hint->text()));
  QVERIFY2(hint->text().contains(QString::number(mvh->max_mps, 'f', 2)), qPrintable(hint->text()));
  // QVN's is a fixed speed with a range of its own.
  method->setCurrentIndex(method->findData(QStringLiteral("qvn")));
  const auto qvn = &run::replayMethodInfo(QStringLiteral("qvn"))->speed;
  QCOMPARE(speed->maximum(), qvn->max_mps);
  QVERIFY(!hint->isVisible());
  // Back to mvh: the speed chosen for it before is kept.
  method->setCurrentIndex(method->findData(QStringLiteral("mvh")));
  QCOMPARE(speed->maximum(), mvh->max_mps);
}

void TestSafetyMessages::everyModeFitsA1366x768Screen() {
  auto window = test::openWindow(route_);
  // The window with its frame, menu and status bar on a 1366×768 screen's work area.
  const QSize screen(1366 - 16, 768 - 48);
  for (const QString& mode :
       {QStringLiteral("modeTeach"), QStringLiteral("modeRoute"), QStringLiteral("modeReplay")}) {
    test::clickMode(*window, mode);
    const QSize needed = window->minimumSizeHint();
    QVERIFY2(
        needed.width() <= screen.width() && needed.height() <= screen.height(),
        qPrintable(
            QStringLiteral("%1 needs %2×%3").arg(mode).arg(needed.width()).arg(needed.height())));
  }
}

void TestSafetyMessages::theWaypointListIsNotClippedInTraditionalChinese() {
  QCOMPARE(ui::installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_TW")),
           QStringLiteral("zh_TW"));
  auto window = test::openWindow(route_);
  window->resize(1350, 720);
  test::clickMode(*window, QStringLiteral("modeRoute"));
  auto* list = test::child<QListWidget>(window.get(), QStringLiteral("waypointList"));
  QVERIFY(list && list->count() == 5);
  QVERIFY(list->item(0)->text().contains(QStringLiteral("中間點")) ||
          list->item(0)->text().contains(QStringLiteral("停止點")) ||
          list->item(0)->text().contains(QStringLiteral("終點")));
  // Every item's lines fit beside the thumbnail without a horizontal scroll bar.
  QVERIFY(!list->horizontalScrollBar()->isVisible());
  int widest = 0;
  for (int i = 0; i < list->count(); ++i) {
    for (const QString& line : list->item(i)->text().split('\n')) {
      widest = std::max(widest, list->fontMetrics().horizontalAdvance(line));
    }
  }
  QVERIFY2(
      list->viewport()->width() >= widest + 96,
      qPrintable(
          QStringLiteral("%1 px for %2 px of text").arg(list->viewport()->width()).arg(widest)));
}

QTEST_MAIN(TestSafetyMessages)
#include "tst_safety_messages.moc"
