// The emergency stop in the window, driven as the operator drives it (clicks and keys on the
// real widgets, offscreen, the simulator stepped by the test):
// - Space stops a moving replay even when the Notes field of the Route mode has the focus; Space
//   is typed there only while the robot is still, and the stop button then says so;
// - a latched stop refuses Start, Resume and teaching motion, naming "Release stop";
// - every safety event lands in retrace.ui.safety and in the replay folder's safety.log.
#include <QDirIterator>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>

#include "tests/ui/MainWindowDriver.h"
#include "ui/route/RouteDocument.h"
#include "ui/widgets/TeachModeWidget.h"

using namespace retrace;

namespace {
QStringList safetyMessages;
QtMessageHandler previousHandler = nullptr;
void collect(QtMsgType type, const QMessageLogContext& context, const QString& message) {
  if (context.category && QLatin1String(context.category) == QLatin1String("retrace.ui.safety")) {
    safetyMessages << message;
  }
  if (previousHandler) previousHandler(type, context, message);
}

bool robotStill(const ui::RobotSnapshot& s) {
  return s.actual_v_mps == 0.0 && s.actual_w_dps == 0.0;
}
}  // namespace

class TestSafetyStop : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init() { test::isolateSettings(); }
  void cleanup();
  void spaceInTheNotesFieldStopsAMovingReplay();
  void spaceIsTypedWhileTheRobotIsStill();
  void aLatchedStopRefusesStartResumeAndTeaching();
  void safetyEventsAreLoggedAndKeptInTheReplayFolder();

 private:
  QTemporaryDir dir_;
  QString route_;
  std::unique_ptr<ui::MainWindow> window_;
};

void TestSafetyStop::initTestCase() {
  QVERIFY(dir_.isValid());
  route_ = dir_.filePath(QStringLiteral("arena.retrace"));
  const QString error = test::copyArenaRoute(route_);
  QVERIFY2(error.isEmpty(), qPrintable(error));
  previousHandler = qInstallMessageHandler(collect);
}

void TestSafetyStop::cleanup() {
  if (window_) test::dismissRefusals(window_.get());
  window_.reset();
}

void TestSafetyStop::spaceInTheNotesFieldStopsAMovingReplay() {
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  QVERIFY(w.hasRoute());
  QVERIFY(test::startReplay(w, 10));
  ui::ReplayController& replay = *w.replayController();
  QCOMPARE(replay.state(), ui::RunState::Running);

  // The operator switches to the Route mode and clicks the Notes field.
  test::clickMode(w, QStringLiteral("modeRoute"));
  auto* notes = test::child<QLineEdit>(&w, QStringLiteral("waypointNotes"));
  QVERIFY(notes && notes->isVisible() && notes->isEnabled());
  QTest::mouseClick(notes, Qt::LeftButton);
  QVERIFY(notes->hasFocus());
  const QString before = notes->text();
  auto* estop = test::child<QPushButton>(&w, QStringLiteral("emergencyStop"));
  QVERIFY(estop->text().contains(QStringLiteral("Space")));
  QVERIFY(!estop->text().contains(QStringLiteral("types")));  // the robot is moving

  QTest::keyClick(notes, Qt::Key_Space);
  QCOMPARE(notes->text(), before);  // no space typed
  QVERIFY(w.safety()->isLatched());
  QVERIFY(test::child<QPushButton>(&w, QStringLiteral("releaseStop"))->isEnabled());
  QVERIFY(test::stepAndWait(replay, 2));
  QCOMPARE(replay.state(), ui::RunState::EmergencyStopped);
  QVERIFY(replay.lastSnapshot().emergencyStopped);
  QVERIFY(robotStill(replay.lastSnapshot()));
  // Held still: more steps do not move it.
  const Pose2D stoppedAt = replay.lastSnapshot().groundTruth;
  QVERIFY(test::stepAndWait(replay, 10));
  QCOMPARE(replay.lastSnapshot().groundTruth, stoppedAt);
  // A note kept during the replay does not reset the Replay mode's state: the run keeps its
  // route, the edit reaches the Replay mode when the run ends.
  QTest::keyClicks(notes, QStringLiteral("x"));
  QTest::keyClick(notes, Qt::Key_Return);
  QVERIFY(w.routeDocument()->isModified());
  test::clickMode(w, QStringLiteral("modeReplay"));
  QVERIFY(w.replayMode()->isActive());
  const QString state = test::child<QLabel>(&w, QStringLiteral("replayState"))->text();
  QVERIFY2(!state.contains(QStringLiteral("Ready")), qPrintable(state));
}

void TestSafetyStop::spaceIsTypedWhileTheRobotIsStill() {
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  test::clickMode(w, QStringLiteral("modeRoute"));
  auto* notes = test::child<QLineEdit>(&w, QStringLiteral("waypointNotes"));
  QTest::mouseClick(notes, Qt::LeftButton);
  QVERIFY(notes->hasFocus());
  auto* estop = test::child<QPushButton>(&w, QStringLiteral("emergencyStop"));
  // The button says that Space types here now (the label follows the focus at once).
  QVERIFY2(estop->text().contains(QStringLiteral("Space types")), qPrintable(estop->text()));
  QTest::keyClicks(notes, QStringLiteral("a b"));
  QCOMPARE(notes->text(), QStringLiteral("a b"));
  QVERIFY(!w.safety()->isLatched());
  // Esc still stops, from the same field.
  QTest::keyClick(notes, Qt::Key_Escape);
  QVERIFY(w.safety()->isLatched());
  // Away from a text field, Space stops too.
  test::child<QPushButton>(&w, QStringLiteral("releaseStop"))->click();
  QVERIFY(!w.safety()->isLatched());
  test::clickMode(w, QStringLiteral("modeReplay"));
  w.setFocus();
  QVERIFY(!notes->hasFocus());
  QTest::keyClick(&w, Qt::Key_Space);
  QVERIFY(w.safety()->isLatched());
}

void TestSafetyStop::aLatchedStopRefusesStartResumeAndTeaching() {
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  ui::ReplayController& replay = *w.replayController();
  ui::ReplayModeWidget* mode = w.replayMode();
  QSignalSpy finished(mode, &ui::ReplayModeWidget::replayFinished);
  QVERIFY(test::startReplay(w, 10));
  QTest::keyClick(&w, Qt::Key_Space);
  QVERIFY(w.safety()->isLatched());

  // Resume is refused while latched: the replay stays stopped.
  auto* pause = test::child<QPushButton>(&w, QStringLiteral("replayPause"));
  QVERIFY(test::stepAndWait(replay, 1));
  QCOMPARE(replay.state(), ui::RunState::EmergencyStopped);
  QCOMPARE(pause->text(), QStringLiteral("Resume"));
  QTest::mouseClick(pause, Qt::LeftButton);
  QMessageBox* box = test::refusalBox(&w);
  QVERIFY(box);
  QVERIFY2(box->text().contains(QStringLiteral("Release stop")), qPrintable(box->text()));
  test::dismissRefusals(&w);
  QVERIFY(test::stepAndWait(replay, 5));
  QCOMPARE(replay.state(), ui::RunState::EmergencyStopped);
  QVERIFY(robotStill(replay.lastSnapshot()));

  // Stop ends the run; the operator sees "Stopped by the operator", not "Lost".
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("replayStop")), Qt::LeftButton);
  QVERIFY(finished.wait(30000));
  QCOMPARE(test::child<QLabel>(&w, QStringLiteral("replayState"))->text(),
           QStringLiteral("Stopped by the operator"));
  QCOMPARE(test::child<QLabel>(&w, QStringLiteral("statusLoopRate"))->text(),
           QStringLiteral("Homing loop: –"));
  QVERIFY(!w.statusBar()->currentMessage().contains(QStringLiteral("stall")));

  // Start is refused while latched: no new run, a dialog naming Release stop.
  auto* start = test::child<QPushButton>(&w, QStringLiteral("replayStart"));
  QVERIFY(start->isEnabled());
  test::answerReplayWarnings();
  QTest::mouseClick(start, Qt::LeftButton);
  box = test::refusalBox(&w);
  QVERIFY(box);
  QVERIFY2(box->text().contains(QStringLiteral("Release stop")), qPrintable(box->text()));
  test::dismissRefusals(&w);
  QVERIFY(!mode->isActive());
  QCOMPARE(finished.size(), 1);
  QVERIFY(test::child<QPushButton>(&w, QStringLiteral("releaseStop"))->isEnabled());

  // Teaching motion is refused too: the arrow key does not move the robot.
  test::clickMode(w, QStringLiteral("modeTeach"));
  ui::TeachController& teach = *w.teachController();
  QVERIFY(teach.isConnected());
  QVERIFY(test::stepAndWait(teach, 2));
  const Pose2D here = teach.lastSnapshot().groundTruth;
  QTest::keyPress(w.teachMode(), Qt::Key_Up);
  QVERIFY(test::stepAndWait(teach, 10));
  QTest::keyRelease(w.teachMode(), Qt::Key_Up);
  QCOMPARE(teach.lastSnapshot().groundTruth, here);
  QVERIFY2(test::child<QLabel>(&w, QStringLiteral("teachStatus"))
               ->text()
               .contains(QStringLiteral("Release stop")),
           qPrintable(test::child<QLabel>(&w, QStringLiteral("teachStatus"))->text()));

  // Released, the same key drives.
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("releaseStop")), Qt::LeftButton);
  QVERIFY(!w.safety()->isLatched());
  w.teachMode()->setFocus();
  QTest::keyPress(w.teachMode(), Qt::Key_Up);
  QVERIFY(test::stepAndWait(teach, 10));
  QTest::keyRelease(w.teachMode(), Qt::Key_Up);
  QVERIFY(teach.lastSnapshot().groundTruth.z_m != here.z_m ||
          teach.lastSnapshot().groundTruth.x_m != here.x_m);
}

void TestSafetyStop::safetyEventsAreLoggedAndKeptInTheReplayFolder() {
  safetyMessages.clear();
  window_ = test::openWindow(route_);
  ui::MainWindow& w = *window_;
  ui::ReplayController& replay = *w.replayController();
  QSignalSpy finished(w.replayMode(), &ui::ReplayModeWidget::replayFinished);
  QVERIFY(test::startReplay(w, 5));
  const QString folder = replay.options().outputFolder;
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("emergencyStop")), Qt::LeftButton);
  auto* pause = test::child<QPushButton>(&w, QStringLiteral("replayPause"));
  QVERIFY(test::stepAndWait(replay, 1));
  QTest::mouseClick(pause, Qt::LeftButton);  // refused: latched
  test::dismissRefusals(&w);
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("releaseStop")), Qt::LeftButton);
  QTest::mouseClick(pause, Qt::LeftButton);  // resumes
  QVERIFY(test::stepAndWait(replay, 3));
  QCOMPARE(replay.state(), ui::RunState::Running);
  QTest::mouseClick(test::child<QPushButton>(&w, QStringLiteral("replayStop")), Qt::LeftButton);
  QVERIFY(finished.wait(30000));

  QFile log(QDir(folder).filePath(QStringLiteral("safety.log")));
  QVERIFY2(log.open(QIODevice::ReadOnly), qPrintable(log.fileName()));
  const QStringList lines = QString::fromUtf8(log.readAll()).split('\n', Qt::SkipEmptyParts);
  const QStringList expected{QStringLiteral("replay started"),
                             QStringLiteral("emergency stop engaged by the emergency stop button"),
                             QStringLiteral("refused: Resume (stop latched)"),
                             QStringLiteral("emergency stop released"),
                             QStringLiteral("replay resumed by the operator"),
                             QStringLiteral("replay stopped by the operator"),
                             QStringLiteral("replay ended: stopped by the operator")};
  int at = 0;
  for (const QString& line : lines) {
    // Each line: an ISO 8601 time, two spaces, the event.
    QVERIFY2(QDateTime::fromString(line.section(QStringLiteral("  "), 0, 0), Qt::ISODateWithMs)
                 .isValid(),
             qPrintable(line));
    if (at < expected.size() && line.contains(expected[at])) ++at;
  }
  QVERIFY2(
      at == expected.size(),
      qPrintable(QStringLiteral("missing '%1' in:\n%2").arg(expected.value(at), lines.join('\n'))));
  // The same events went to the logging category.
  QVERIFY(safetyMessages.filter(QStringLiteral("emergency stop engaged")).size() == 1);
  QVERIFY(safetyMessages.filter(QStringLiteral("emergency stop released")).size() == 1);
}

QTEST_MAIN(TestSafetyStop)
#include "tst_safety_stop.moc"
