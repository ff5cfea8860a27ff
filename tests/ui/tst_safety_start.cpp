// Start in the window, driven as the operator drives it (offscreen, the simulator stepped by the
// test): one click, one run, even when Start is double-clicked; and only one of teaching and a
// replay commands the robot, the other refused with a message.
#include <QDirIterator>
#include <QSignalSpy>
#include <QTemporaryDir>

#include "tests/ui/MainWindowDriver.h"
#include "ui/widgets/TeachModeWidget.h"

using namespace retrace;

class TestSafetyStart : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init() { test::isolateSettings(); }
  void cleanup();
  void doubleClickingStartStartsOneReplay();
  void teachingIsRefusedWhileAReplayDrives();
  void aReplayIsRefusedWhileTeaching();

 private:
  QStringList replayFolders() const;
  QTemporaryDir dir_;
  QString route_;
  std::unique_ptr<ui::MainWindow> window_;
};

void TestSafetyStart::initTestCase() {
  QVERIFY(dir_.isValid());
  route_ = dir_.filePath(QStringLiteral("arena.retrace"));
  const QString error = test::copyArenaRoute(route_);
  QVERIFY2(error.isEmpty(), qPrintable(error));
}

void TestSafetyStart::cleanup() {
  if (window_) test::dismissRefusals(window_.get());
  window_.reset();
}

QStringList TestSafetyStart::replayFolders() const {
  QDir replays(dir_.filePath(QStringLiteral("arena.replays")));
  return replays.entryList(QDir::Dirs | QDir::NoDotAndDotDot);
}

void TestSafetyStart::doubleClickingStartStartsOneReplay() {
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  ui::ReplayController& replay = *w.replayController();
  QSignalSpy started(w.replayMode(), &ui::ReplayModeWidget::replayStarted);
  QSignalSpy finished(w.replayMode(), &ui::ReplayModeWidget::replayFinished);
  test::clickMode(w, QStringLiteral("modeReplay"));
  auto* start = test::child<QPushButton>(&w, QStringLiteral("replayStart"));
  // A double click as the window system delivers it: press, release, press (double), release.
  test::answerReplayWarnings();
  QTest::mouseClick(start, Qt::LeftButton);
  QVERIFY(!start->isEnabled());  // from the first click until the run ends
  QTest::mouseDClick(start, Qt::LeftButton);
  QTest::mouseRelease(start, Qt::LeftButton);
  QTest::mouseClick(start, Qt::LeftButton);  // a third, impatient click
  QCOMPARE(started.size(), 1);
  QVERIFY(test::pumpUntil([&] { return replay.isLoaded(); }));
  QVERIFY(test::stepAndWait(replay, 10));
  QCOMPARE(replay.state(), ui::RunState::Running);
  QVERIFY(finished.isEmpty());  // the run was not cut short by a second one
  QCOMPARE(replayFolders().size(), 1);
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("replayStop")), Qt::LeftButton);
  QVERIFY(finished.wait(30000));
  QCOMPARE(finished.size(), 1);
  const auto report = finished.first().at(0).value<homing::ReplayReport>();
  QCOMPARE(report.failure, ui::ReplayWorker::operatorStopText());
  QVERIFY(report.duration_s > 0.5);
  QVERIFY(start->isEnabled());
  QCOMPARE(started.size(), 1);
}

void TestSafetyStart::teachingIsRefusedWhileAReplayDrives() {
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  QSignalSpy finished(w.replayMode(), &ui::ReplayModeWidget::replayFinished);
  QVERIFY(test::startReplay(w, 5));
  test::clickMode(w, QStringLiteral("modeTeach"));
  ui::TeachController& teach = *w.teachController();
  QVERIFY(!teach.isConnected());  // the replay holds the robot
  auto* status = test::child<QLabel>(&w, QStringLiteral("teachStatus"));
  QVERIFY2(status->text().contains(QStringLiteral("replay")), qPrintable(status->text()));
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("teachStart")), Qt::LeftButton);
  QMessageBox* box = test::refusalBox(&w);
  QVERIFY(box);
  QVERIFY2(box->text().contains(QStringLiteral("replay")), qPrintable(box->text()));
  test::dismissRefusals(&w);
  QVERIFY(!teach.isTeaching());
  QCOMPARE(w.safety()->driver(), ui::RobotDriver::Replay);

  // The replay ends: the robot is free, the Teach mode connects and may teach.
  test::clickMode(w, QStringLiteral("modeReplay"));
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("replayStop")), Qt::LeftButton);
  QVERIFY(finished.wait(30000));
  QCOMPARE(w.safety()->driver(), ui::RobotDriver::None);
  test::clickMode(w, QStringLiteral("modeTeach"));
  QVERIFY(teach.isConnected());
  QSignalSpy teaching(&teach, &ui::TeachController::teachingChanged);
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("teachStart")), Qt::LeftButton);
  QVERIFY(teaching.wait(30000));
  QVERIFY(teach.isTeaching());
  QCOMPARE(w.safety()->driver(), ui::RobotDriver::Teaching);
}

void TestSafetyStart::aReplayIsRefusedWhileTeaching() {
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  test::clickMode(w, QStringLiteral("modeTeach"));
  ui::TeachController& teach = *w.teachController();
  QSignalSpy teaching(&teach, &ui::TeachController::teachingChanged);
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("teachStart")), Qt::LeftButton);
  QVERIFY(teaching.wait(30000));
  QVERIFY(teach.isTeaching());

  QSignalSpy started(w.replayMode(), &ui::ReplayModeWidget::replayStarted);
  test::clickMode(w, QStringLiteral("modeReplay"));
  test::answerReplayWarnings();
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("replayStart")), Qt::LeftButton);
  QMessageBox* box = test::refusalBox(&w);
  QVERIFY(box);
  QVERIFY2(box->text().contains(QStringLiteral("being taught")), qPrintable(box->text()));
  test::dismissRefusals(&w);
  QVERIFY(started.isEmpty());
  QVERIFY(!w.replayController()->isLoaded());
  QVERIFY(teach.isTeaching());  // teaching goes on
}

QTEST_MAIN(TestSafetyStart)
#include "tst_safety_start.moc"
