// Honest connection state, on the real window: File > Connect refuses what cannot work before it
// closes (a simulated robot with a device camera, a serial robot with a camera that does not
// open), names the robot, the camera and why, and saves nothing; what it accepts is saved and
// the status bar shows what is really connected; a rig that does not connect reads "not
// connected" with the reason; a camera that stops delivering reads "no frames" within a second
// of the rig's time. Waiting is for events only (pumpUntil); the stall timing runs on injected
// snapshot times.
#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QMainWindow>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <opencv2/imgcodecs.hpp>

#include "core/route/RouteStorage.h"
#include "core/run/Rig.h"
#include "hardware/RigFactory.h"
#include "hardware/serial/emulators/Create2Emulator.h"
#include "tests/support/EventPump.h"
#include "tests/support/SyntheticRoutes.h"
#include "ui/ConnectionDialog.h"
#include "ui/MainWindow.h"
#include "ui/StatusPanel.h"
#include "ui/controllers/RigTypes.h"

using namespace retrace;
using retrace::test::pumpUntil;

namespace {

/// What happened in the Connect dialog.
struct DialogOutcome {
  bool shown = false;
  bool stayedOpen = false;  ///< still open after OK
  QString refusal;          ///< the reason shown in the dialog
  bool refusalVisible = false;
};

void typeInto(QComboBox* box, const QString& text) {
  QLineEdit* edit = box->lineEdit();
  edit->setFocus();
  QTest::keyClick(edit, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClick(edit, Qt::Key_Delete);
  QTest::keyClicks(edit, text);
}

/// Once the Connect dialog is up: types the robot and the camera, clicks OK and records what
/// the dialog did; if it stayed open, clicks Cancel.
void driveConnectDialog(const QString& robot, const QString& camera, DialogOutcome* out) {
  QTimer::singleShot(0, [=] {
    auto* dialog = qobject_cast<ui::ConnectionDialog*>(QApplication::activeModalWidget());
    if (!dialog) return;
    out->shown = true;
    typeInto(dialog->findChild<QComboBox*>(QStringLiteral("connectionRobot")), robot);
    typeInto(dialog->findChild<QComboBox*>(QStringLiteral("connectionCamera")), camera);
    auto* buttons = dialog->findChild<QDialogButtonBox*>();
    QTest::mouseClick(buttons->button(QDialogButtonBox::Ok), Qt::LeftButton);
    out->stayedOpen = dialog->isVisible();
    auto* refusal = dialog->findChild<QLabel*>(QStringLiteral("connectionRefusal"));
    out->refusal = refusal->text();
    out->refusalVisible = refusal->isVisible();
    if (out->stayedOpen)
      QTest::mouseClick(buttons->button(QDialogButtonBox::Cancel), Qt::LeftButton);
  });
}

QString statusText(QWidget* window, const char* name) {
  auto* label = window->findChild<QLabel*>(QString::fromLatin1(name));
  return label ? label->text() : QString();
}

QStringList rigSettings() {
  QSettings s;
  return {s.value("rig/world").toString(), s.value("rig/robot").toString(),
          s.value("rig/camera").toString()};
}

/// Snapshots as a rig's worker sends them, with a time the test decides.
class SnapshotSource : public QObject {
  Q_OBJECT
 signals:
  void snapshot(const retrace::ui::RobotSnapshot& snapshot);
  void ready(const retrace::ui::CameraInfo& camera);
};

}  // namespace

class TestSafetyConnection : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void init();
  void refusesTheSimulatedRobotWithADeviceCamera();
  void refusesACameraThatDoesNotOpenWithASerialRobot();
  void acceptsASerialRobotWithAnImageFolderAndShowsItsCameraStopping();
  void doesNotReopenThePortTheConnectionHolds();
  void showsTheSimulatorsDeliveredFrameRate();
  void showsWhyTheRigDidNotConnect();
  void showsACameraThatStopsDeliveringWithinASecond();

 private:
  std::unique_ptr<ui::MainWindow> openWindow(const QString& robot = {}, const QString& camera = {});
  void openConnectDialog(ui::MainWindow& window);

  QTemporaryDir dir_;
  QString routePath_;
  QString frames_;
};

void TestSafetyConnection::initTestCase() {
  QStandardPaths::setTestModeEnabled(true);
  QVERIFY(dir_.isValid());
  routePath_ = dir_.filePath(QStringLiteral("connect.retrace"));
  route::Route route = test::syntheticRoute(4, 320, 240);
  route.world.clear();
  QVERIFY(route::RouteStorage::save(route, routePath_).ok());
  frames_ = dir_.filePath(QStringLiteral("frames"));
  QDir().mkpath(frames_);
  for (int i = 0; i < 3; ++i) {
    cv::Mat image(240, 320, CV_8UC3, cv::Scalar(40 * i, 90, 200 - 40 * i));
    QVERIFY(cv::imwrite(QDir(frames_).filePath(QString("img%1.png").arg(i)).toStdString(), image));
  }
}

void TestSafetyConnection::init() {
  QSettings s;
  s.clear();
  s.setValue("rig/world", "builtin:homing-arena");
  s.setValue("rig/robot", "sim:");
  s.setValue("rig/camera", "sim:");
}

std::unique_ptr<ui::MainWindow> TestSafetyConnection::openWindow(const QString& robot,
                                                                 const QString& camera) {
  ui::MainWindowOptions options;
  options.route = routePath_;  // opens in Replay mode: nothing connects until asked
  options.robotUri = robot;
  options.cameraUri = camera;
  options.offerRecovery = false;
  auto window = std::make_unique<ui::MainWindow>(options);
  window->show();
  window->activateWindow();
  if (!QTest::qWaitForWindowActive(window.get())) qWarning("the window did not become active");
  return window;
}

void TestSafetyConnection::openConnectDialog(ui::MainWindow& window) {
  // driveConnectDialog()'s timer fires in the dialog's own event loop.
  QTest::keyClick(&window, Qt::Key_K, Qt::ControlModifier);  // File > Connect…
}

void TestSafetyConnection::refusesTheSimulatedRobotWithADeviceCamera() {
  auto window = openWindow();
  const QStringList before = rigSettings();
  DialogOutcome outcome;
  driveConnectDialog("sim:", "device:0", &outcome);
  openConnectDialog(*window);
  QVERIFY(outcome.shown);
  QVERIFY2(outcome.stayedOpen, "OK closed the dialog on a connection that cannot work");
  QVERIFY(outcome.refusalVisible);
  QVERIFY2(outcome.refusal.contains("device:0") && outcome.refusal.contains("sim:") &&
               outcome.refusal.contains("simulator's camera only sees the simulated robot"),
           qPrintable(outcome.refusal));
  QCOMPARE(window->rig().cameraUri, QString("sim:"));
  QCOMPARE(rigSettings(), before);
}

void TestSafetyConnection::refusesACameraThatDoesNotOpenWithASerialRobot() {
  hw::serial::Create2Emulator emulator(Pose2D{});
  QString error;
  QVERIFY2(emulator.start(&error), qPrintable(error));
  auto window = openWindow();
  const QStringList before = rigSettings();
  const QString camera = "device:" + dir_.filePath("no-such-video9");
  DialogOutcome outcome;
  driveConnectDialog("create2:" + emulator.slavePath(), camera, &outcome);
  openConnectDialog(*window);
  QVERIFY(outcome.shown);
  QVERIFY(outcome.stayedOpen);
  QVERIFY2(outcome.refusal.contains(camera) && outcome.refusal.contains("did not open") &&
               outcome.refusal.contains("cannot be opened"),
           qPrintable(outcome.refusal));
  QCOMPARE(window->rig().robotUri, QString("sim:"));
  QCOMPARE(rigSettings(), before);
}

void TestSafetyConnection::acceptsASerialRobotWithAnImageFolderAndShowsItsCameraStopping() {
  hw::serial::Create2Emulator emulator(Pose2D{});
  QString error;
  QVERIFY2(emulator.start(&error), qPrintable(error));
  auto window = openWindow();
  const QString robot = "create2:" + emulator.slavePath();
  const QString camera = "images:" + frames_;
  DialogOutcome outcome;
  driveConnectDialog(robot, camera, &outcome);
  openConnectDialog(*window);
  QVERIFY(outcome.shown);
  QVERIFY2(!outcome.stayedOpen, qPrintable(outcome.refusal));
  QCOMPARE(window->rig().robotUri, robot);
  QCOMPARE(rigSettings().mid(1), QStringList({robot, camera}));

  // The Teach mode connects: the status bar names what is connected; the folder's three images
  // are used up in three steps, after which the camera reads as delivering nothing.
  QTest::mouseClick(window->findChild<QToolButton*>("modeTeach"), Qt::LeftButton);
  QVERIFY2(pumpUntil([&] {
             return statusText(window.get(), "statusRobot").contains(robot + " connected");
           }),
           qPrintable(statusText(window.get(), "statusRobot")));
  QVERIFY2(
      pumpUntil([&] { return statusText(window.get(), "statusCamera").contains("no frames"); }),
      qPrintable(statusText(window.get(), "statusCamera")));
  QVERIFY(statusText(window.get(), "statusCamera").contains(camera));
  QVERIFY(!statusText(window.get(), "statusCamera").contains("fps"));
  window.reset();  // stops the robot before the emulator goes
}

void TestSafetyConnection::doesNotReopenThePortTheConnectionHolds() {
  // Changing only the camera while the serial robot is connected: the port, which the running
  // connection keeps open, is not opened a second time (it would be busy).
  hw::serial::Create2Emulator emulator(Pose2D{});
  QString error;
  QVERIFY2(emulator.start(&error), qPrintable(error));
  ui::RigSettings inUse;
  inUse.robotUri = "create2:" + emulator.slavePath();
  inUse.cameraUri = "images:" + frames_;
  auto held = hw::makeRig(ui::rigSpecOf(inUse), &error);
  QVERIFY2(held, qPrintable(error));
  ui::RigSettings chosen = inUse;
  chosen.cameraUri = "images:" + frames_ + "/";
  QVERIFY2(!hw::probeRig(ui::rigSpecOf(chosen), hw::RigSpec{}, &error), "the port opened twice");
  QVERIFY2(error.contains(inUse.robotUri) && error.contains("did not open"), qPrintable(error));
  error.clear();
  QVERIFY2(hw::probeRig(ui::rigSpecOf(chosen), ui::rigSpecOf(inUse), &error), qPrintable(error));
  // A camera that does not open is still refused.
  chosen.cameraUri = "images:" + dir_.filePath("no-such-folder");
  QVERIFY(!hw::probeRig(ui::rigSpecOf(chosen), ui::rigSpecOf(inUse), &error));
  QVERIFY2(error.contains("no-such-folder"), qPrintable(error));
}

void TestSafetyConnection::showsTheSimulatorsDeliveredFrameRate() {
  auto window = openWindow();
  window->setSimulationRate(0.0);  // simulated time, as fast as the host steps
  QTest::mouseClick(window->findChild<QToolButton*>("modeTeach"), Qt::LeftButton);
  QVERIFY2(
      pumpUntil([&] { return statusText(window.get(), "statusCamera").contains("fps"); }, 60000),
      qPrintable(statusText(window.get(), "statusCamera")));
  const QString text = statusText(window.get(), "statusCamera");
  QVERIFY2(text.contains("sim:") && text.contains("320×240") && text.contains("at 10 fps"),
           qPrintable(text));
  QVERIFY(!text.contains("no frames"));
  QVERIFY(statusText(window.get(), "statusRobot").contains("sim: connected"));
}

void TestSafetyConnection::showsWhyTheRigDidNotConnect() {
  const QString camera = "device:" + dir_.filePath("no-such-video9");
  auto window = openWindow("sim:", camera);  // as `retrace gui --camera` would
  QTest::mouseClick(window->findChild<QToolButton*>("modeTeach"), Qt::LeftButton);
  auto* robot = window->findChild<QLabel*>("statusRobot");
  QVERIFY(pumpUntil([&] { return !robot->toolTip().isEmpty(); }));
  QVERIFY2(robot->text().startsWith("Robot: not connected: robot sim: with camera"),
           qPrintable(robot->text()));
  QVERIFY2(robot->toolTip().contains(camera) && robot->toolTip().contains("simulator's camera"),
           qPrintable(robot->toolTip()));
  QCOMPARE(statusText(window.get(), "statusCamera"), QString("Camera: not connected"));
}

void TestSafetyConnection::showsACameraThatStopsDeliveringWithinASecond() {
  QMainWindow window;
  ui::StatusPanel panel(window.statusBar(), &window);
  SnapshotSource source;
  connect(&source, &SnapshotSource::snapshot, &panel, &ui::StatusPanel::showSnapshot);
  connect(&source, &SnapshotSource::ready, &panel, &ui::StatusPanel::showCamera);
  window.show();
  auto* label = window.findChild<QLabel*>("statusCamera");
  QVERIFY(label);
  ui::CameraInfo info;
  info.uri = "device:0";
  info.width_px = 640;
  info.height_px = 480;
  emit source.ready(info);

  // A control step every 0.1 s: the frame is asked for at the step's start, the snapshot
  // comes at its end. Frames come for 2 s, then stop.
  ui::RobotSnapshot s;
  s.connected = true;
  s.robotUri = "create2:/dev/ttyUSB0";
  s.cameraUri = "device:0";
  const double lastFrame_s = 2.0;
  double shownAt_s = -1.0;
  for (int step = 0; step < 40; ++step) {
    const double grab_s = 0.1 * step;
    s.lastGrab_t_s = grab_s;
    if (grab_s <= lastFrame_s + 1e-9) {
      s.lastFrame_t_s = grab_s;
      ++s.frames;
    }
    s.t_s = grab_s + 0.1;
    s.step = step;
    emit source.snapshot(s);
    const bool shown = label->text().contains("no frames");
    if (s.t_s < lastFrame_s + 0.5) {
      QVERIFY2(!shown, qPrintable(QString("%1 s: %2").arg(s.t_s).arg(label->text())));
    }
    if (step == 15) {
      QVERIFY2(label->text().contains("device:0") && label->text().contains("640×480") &&
                   label->text().contains("at 10 fps"),
               qPrintable(label->text()));
    }
    if (shown && shownAt_s < 0.0) shownAt_s = s.t_s;
  }
  QVERIFY2(shownAt_s > 0.0, qPrintable(label->text()));
  QVERIFY2(shownAt_s - lastFrame_s <= 1.0 + 1e-9, qPrintable(QString::number(shownAt_s)));
  QVERIFY(panel.cameraStalled());
  QVERIFY2(label->text().contains("device:0") && !label->text().contains("fps"),
           qPrintable(label->text()));

  // It delivers again: the stall clears at the next snapshot.
  s.lastGrab_t_s = s.lastFrame_t_s = 4.0;
  ++s.frames;
  s.t_s = 4.1;
  emit source.snapshot(s);
  QVERIFY2(!label->text().contains("no frames"), qPrintable(label->text()));
  QVERIFY(!panel.cameraStalled());
}

QTEST_MAIN(TestSafetyConnection)
#include "tst_safety_connection.moc"
