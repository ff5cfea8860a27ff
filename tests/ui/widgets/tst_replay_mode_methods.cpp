// The Replay mode offers every method (mvh first), refuses to start a route that does not suit
// the chosen method with a message naming the route and how to make one, and replays a QVN route
// through the widget: the state in words, the summary notice, and plots that leave the fields QVN
// does not have (inliers, φ, the |Δv| arrival threshold) empty rather than zero.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>

#include "core/route/RouteStorage.h"
#include "hardware/sim/QvnTeachRun.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/ArenaRoute.h"
#include "ui/controllers/ReplayController.h"
#include "ui/widgets/ReplayModeWidget.h"
#include "ui/widgets/TelemetryPlots.h"

using namespace retrace;

namespace {
QLineSeries* series(ui::TelemetryPlots* plots, const QString& name) {
  for (QChartView* view : plots->findChildren<QChartView*>()) {
    for (QAbstractSeries* s : view->chart()->series()) {
      if (s->name() == name) return qobject_cast<QLineSeries*>(s);
    }
  }
  return nullptr;
}
}  // namespace

class TestReplayModeMethods : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void listsEveryMethodWithMvhFirst();
  void routeThatDoesNotSuitTheMethodIsRefusedAtStart();
  void qvnReplayThroughTheWidget();
  void startButtonAsksBeforeReplayingARouteThatWarns();

 private:
  QString save(const route::Route& route, const QString& name);
  QTemporaryDir dir_;
  route::Route mvhRoute_, qvnRoute_;
  QString mvhPath_, qvnPath_;
};

void TestReplayModeMethods::initTestCase() {
  QVERIFY(dir_.isValid());
  const auto world = sim::loadWorld(QStringLiteral("builtin:homing-arena"));
  QVERIFY(world);
  QString error;
  mvhPath_ = dir_.filePath(QStringLiteral("arena.retrace"));
  const auto mvh = test::loadArenaRoute(mvhPath_);
  QVERIFY(mvh);
  const auto qvn = sim::runQvnTeach(*world, {}, QStringLiteral("arena-qvn"), &error);
  QVERIFY2(qvn, qPrintable(error));
  mvhRoute_ = *mvh;
  qvnRoute_ = *qvn;
  qvnPath_ = save(qvnRoute_, QStringLiteral("arena-qvn.retrace"));
  QVERIFY(!qvnPath_.isEmpty());
}

QString TestReplayModeMethods::save(const route::Route& route, const QString& name) {
  const QString path = dir_.filePath(name);
  const route::SaveResult saved = route::RouteStorage::save(route, path);
  if (!saved.ok()) return {};
  return path;
}

void TestReplayModeMethods::listsEveryMethodWithMvhFirst() {
  ui::ReplayController controller;
  ui::ReplayModeWidget widget(&controller);
  auto* box = widget.findChild<QComboBox*>(QStringLiteral("replayMethod"));
  QVERIFY(box);
  QStringList names;
  for (int i = 0; i < box->count(); ++i) names << box->itemData(i).toString();
  QCOMPARE(names, (QStringList{"mvh", "mvh-disp", "evh", "qvn"}));
  QCOMPARE(widget.method(), QStringLiteral("mvh"));
  QVERIFY(!box->itemData(3, Qt::ToolTipRole).toString().isEmpty());
  QVERIFY(widget.setMethod(QStringLiteral("evh")));
  QCOMPARE(widget.method(), QStringLiteral("evh"));
  QVERIFY(!widget.setMethod(QStringLiteral("nonsense")));
  QCOMPARE(widget.method(), QStringLiteral("evh"));
}

void TestReplayModeMethods::routeThatDoesNotSuitTheMethodIsRefusedAtStart() {
  ui::ReplayController controller;
  ui::ReplayModeWidget widget(&controller);
  ui::RigSettings rig;
  rig.world = QStringLiteral("builtin:homing-arena");
  rig.manualStepping = true;
  widget.setRig(rig);
  auto* notice = widget.findChild<QLabel*>(QStringLiteral("replayNotice"));
  QVERIFY(notice);

  widget.setRoute(mvhPath_, mvhRoute_);
  QVERIFY(widget.setMethod(QStringLiteral("qvn")));
  QSignalSpy started(&widget, &ui::ReplayModeWidget::replayStarted);
  widget.startReplay();
  QVERIFY(started.isEmpty());
  QVERIFY(!controller.isLoaded());
  QVERIFY(!notice->isHidden());
  QVERIFY2(notice->text().contains(QStringLiteral("arena.retrace")), qPrintable(notice->text()));
  QVERIFY(notice->text().contains(QStringLiteral("retrace teach --method qvn")));

  widget.setRoute(qvnPath_, qvnRoute_);
  QVERIFY(widget.setMethod(QStringLiteral("mvh")));
  widget.startReplay();
  QVERIFY(started.isEmpty());
  QVERIFY(!controller.isLoaded());
  QVERIFY(notice->text().contains(QStringLiteral("arena-qvn.retrace")));
  QVERIFY(notice->text().contains(QStringLiteral("QVN")));
}

void TestReplayModeMethods::qvnReplayThroughTheWidget() {
  ui::ReplayController controller;
  ui::ReplayModeWidget widget(&controller);
  ui::RigSettings rig;
  rig.world = QStringLiteral("builtin:homing-arena");
  rig.rate = 0.0;  // simulated time, as fast as the host can
  widget.setRig(rig);
  widget.setRoute(qvnPath_, qvnRoute_);
  QVERIFY(widget.setMethod(QStringLiteral("qvn")));
  QSignalSpy started(&widget, &ui::ReplayModeWidget::replayStarted);
  QSignalSpy finished(&widget, &ui::ReplayModeWidget::replayFinished);
  QStringList states;
  auto* state = widget.findChild<QLabel*>(QStringLiteral("replayState"));
  QVERIFY(state);
  connect(
      &controller, &ui::ReplayController::telemetry, this, [&] { states << state->text(); },
      Qt::QueuedConnection);
  widget.startReplay();
  QCOMPARE(started.size(), 1);
  QVERIFY(finished.wait(120000));
  const auto report = finished.first().at(0).value<homing::ReplayReport>();
  QVERIFY2(report.success, qPrintable(report.failure));
  QCOMPARE(report.method, QStringLiteral("qvn"));
  QCOMPARE(state->text(), QStringLiteral("Route finished"));
  QVERIFY(states.join('\n').contains(QStringLiteral("milestone")));
  QVERIFY(!states.join('\n').contains(QStringLiteral("Searching")));

  ui::TelemetryPlots* plots = widget.plots();
  QVERIFY(plots->sampleCount() > 10);
  plots->refresh();
  QVERIFY(series(plots, QStringLiteral("matches")));
  QVERIFY(series(plots, QStringLiteral("matches"))->count() > 10);
  QVERIFY(series(plots, QStringLiteral("speed (cm/s)"))->count() > 10);
  QCOMPARE(series(plots, QStringLiteral("inliers"))->count(), 0);
  QCOMPARE(series(plots, QStringLiteral("φ (deg)"))->count(), 0);
  QCOMPARE(series(plots, QStringLiteral("arrival threshold"))->count(), 0);
  // Saved beside the route, as for MVH.
  const QString folder = finished.first().at(1).toString();
  QVERIFY(folder.startsWith(dir_.filePath(QStringLiteral("arena-qvn.replays"))));
  QVERIFY(QFile::exists(folder + QStringLiteral("/telemetry.csv")));
  QVERIFY(QFile::exists(folder + QStringLiteral("/report.json")));

  // The next replay by MVH of an MVH route shows every series again.
  QSignalSpy again(&widget, &ui::ReplayModeWidget::replayFinished);
  widget.setRoute(mvhPath_, mvhRoute_);
  QVERIFY(widget.setMethod(QStringLiteral("mvh")));
  widget.startReplay();
  QVERIFY(again.wait(120000));
  plots->refresh();
  QVERIFY(series(plots, QStringLiteral("inliers"))->count() > 0);
  QVERIFY(series(plots, QStringLiteral("φ (deg)"))->count() > 0);
  QCOMPARE(series(plots, QStringLiteral("arrival threshold"))->count(), 2);
}

void TestReplayModeMethods::startButtonAsksBeforeReplayingARouteThatWarns() {
  ui::ReplayController controller;
  ui::ReplayModeWidget widget(&controller);
  ui::RigSettings rig;
  rig.world = QStringLiteral("builtin:homing-arena");
  rig.manualStepping = true;  // nothing runs unless stepped
  widget.setRig(rig);
  auto* start = widget.findChild<QPushButton*>(QStringLiteral("replayStart"));
  QVERIFY(start);
  QSignalSpy started(&widget, &ui::ReplayModeWidget::replayStarted);

  // No final waypoint: the check warns, and Cancel keeps the replay from starting.
  route::Route noFinal = mvhRoute_;
  noFinal.waypoints.back().kind = route::WaypointKind::Stop;
  widget.setRoute(mvhPath_, noFinal);
  QString asked;
  QTimer::singleShot(0, [&asked] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (!box) return;
    asked = box->objectName() + QLatin1Char('|') + box->detailedText();
    box->button(QMessageBox::Cancel)->click();
  });
  start->click();
  QVERIFY2(asked.startsWith(QStringLiteral("replayWarningsBox|")), qPrintable(asked));
  QVERIFY2(asked.contains(QStringLiteral("final")), qPrintable(asked));
  QVERIFY(started.isEmpty());
  QVERIFY(!controller.isLoaded());

  // The taught route warns of nothing: Start starts at once, without a question.
  widget.setRoute(mvhPath_, mvhRoute_);
  bool anyBox = false;
  QTimer::singleShot(0, [&anyBox] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      anyBox = true;
      box->button(QMessageBox::Cancel)->click();
    }
  });
  start->click();
  QVERIFY(!anyBox);
  QCOMPARE(started.size(), 1);
  controller.stop();
  // The worker may still be building the simulated world (seconds under ASan on a loaded
  // machine): the bound guards against a hang, it is not a timing requirement.
  QVERIFY(controller.shutdown(60000));
}

QTEST_MAIN(TestReplayModeMethods)
#include "tst_replay_mode_methods.moc"
