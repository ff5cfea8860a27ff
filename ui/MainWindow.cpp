#include "ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QButtonGroup>
#include <QCloseEvent>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "hardware/sim/WorldLoader.h"
#include "ui/ConnectionDialog.h"
#include "ui/EventLoopStallMeter.h"
#include "ui/Logging.h"
#include "ui/RefusalBox.h"
#include "ui/SafetySupervisor.h"
#include "ui/StatusPanel.h"
#include "ui/calibration/CalibrationLauncher.h"
#include "ui/controllers/DemoRouteBuilder.h"
#include "ui/controllers/ReplayController.h"
#include "ui/controllers/TeachController.h"
#include "ui/route/RetakeSource.h"
#include "ui/route/RouteDocument.h"
#include "ui/route/RouteModeWidget.h"
#include "ui/route/RoutePrompts.h"
#include "ui/widgets/PastReplayDialog.h"
#include "ui/widgets/ReplayModeWidget.h"
#include "ui/widgets/TeachModeWidget.h"

namespace retrace::ui {

namespace {
constexpr int kMaxRecent = 8;
}  // namespace

QString MainWindow::dataFolder(const QString& sub) {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(sub);
}

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent),
      teach_(new TeachController(dataFolder(QStringLiteral("teach-journal")), this)),
      replay_(new ReplayController(this)),
      demo_(new DemoRouteBuilder(this)),
      stallMeter_(new EventLoopStallMeter(5, this)),
      safety_(new SafetySupervisor(this)),
      document_(new RouteDocument(this)),
      retake_(new RetakeSource(this)) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowTitle(tr("Retrace"));

  teachMode_ = new TeachModeWidget(teach_);
  teachMode_->setSafety(safety_);
  routeMode_ = new RouteModeWidget;
  routeMode_->setDocument(document_);
  retake_->follow(teach_);
  routeMode_->setRetakeSource(retake_);
  replayMode_ = new ReplayModeWidget(replay_);
  replayMode_->setSafety(safety_);
  stack_ = new QStackedWidget;
  stack_->setObjectName(QStringLiteral("modeStack"));
  stack_->addWidget(teachMode_);
  stack_->addWidget(routeMode_);
  stack_->addWidget(replayMode_);

  auto* bar = new QHBoxLayout;
  modes_ = new QButtonGroup(this);
  const QStringList names{tr("Teach"), tr("Route"), tr("Replay")};
  const QStringList ids{QStringLiteral("modeTeach"), QStringLiteral("modeRoute"),
                        QStringLiteral("modeReplay")};
  for (int i = 0; i < 3; ++i) {
    auto* button = new QToolButton;
    button->setObjectName(ids[i]);
    button->setText(names[i]);
    button->setCheckable(true);
    button->setMinimumWidth(110);
    button->setFocusPolicy(Qt::NoFocus);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    modes_->addButton(button, i);
    bar->addWidget(button);
  }
  bar->addStretch(1);
  release_ = new QPushButton(tr("Release stop"));
  release_->setObjectName(QStringLiteral("releaseStop"));
  release_->setFocusPolicy(Qt::NoFocus);
  release_->setEnabled(false);
  estop_ = new QPushButton(tr("EMERGENCY STOP (Space / Esc)"));
  estop_->setObjectName(QStringLiteral("emergencyStop"));
  estop_->setFocusPolicy(Qt::NoFocus);
  estop_->setMinimumHeight(44);
  estop_->setStyleSheet(QStringLiteral(
      "QPushButton { background: #c62828; color: white; font-weight: bold; padding: 6px 18px; "
      "border-radius: 6px; } QPushButton:pressed { background: #8e0000; }"));
  bar->addWidget(release_);
  bar->addWidget(estop_);
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->addLayout(bar);
  layout->addWidget(stack_, 1);
  setCentralWidget(central);

  wireSafety();
  connect(modes_, &QButtonGroup::idClicked, this, [this](int id) { setMode(Mode(id)); });

  connect(teachMode_, &TeachModeWidget::startRequested, this, &MainWindow::startTeaching);
  connect(teachMode_, &TeachModeWidget::finishRequested, this, &MainWindow::finishTeaching);
  connect(teach_, &TeachController::saved, this, [this](const QString& path, int n) {
    showMessage(tr("Route saved: %n waypoint(s) in %1", nullptr, n).arg(path));
    openRouteOrRefuse(path);
  });
  connect(teach_, &TeachController::saveFailed, this, [this](const QString& why) {
    showRefusal(this, tr("Not saved"), tr("The taught route was not saved: %1").arg(why));
  });
  connect(document_, &RouteDocument::opened, this, &MainWindow::onRouteOpened);
  connect(document_, &RouteDocument::modifiedChanged, this, &QWidget::setWindowModified);
  connect(document_, &RouteDocument::changed, this,
          [this] { setWindowTitle(tr("Retrace – %1[*]").arg(document_->displayName())); });
  connect(routeMode_, &RouteModeWidget::message, this, &MainWindow::showMessage);
  connect(replayMode_, &ReplayModeWidget::openRouteRequested, this, &MainWindow::openDialog);
  connect(replayMode_, &ReplayModeWidget::replayStarted, stallMeter_, &EventLoopStallMeter::start);
  connect(replayMode_, &ReplayModeWidget::replayFinished, this, [this] {
    stallMeter_->stop();
    qCInfo(lcUi).noquote() << QStringLiteral("worst GUI event-loop stall during the replay: %1 ms")
                                  .arg(stallMeter_->worstStall_ms(), 0, 'f', 1);
    status_->showLoopRate(-1.0);                      // no loop runs now
    if (mode() == Mode::Replay) handRouteToReplay();  // edits made during the run
    showMessage(tr("Replay ended."));
    if (mode() == Mode::Teach) connectTeachRig();  // the robot is free for teaching again
  });
  connect(demo_, &DemoRouteBuilder::progress, this, [this](int done, int total) {
    replayMode_->showPreparing(
        tr("Teaching the demo route: %1 of %2 waypoints driven").arg(done).arg(total), done, total);
  });
  connect(demo_, &DemoRouteBuilder::finished, this, [this](const QString& path) {
    replayMode_->setNotice({});
    replayMode_->showPreparing({}, 0, 0);
    openRoute(path);
  });
  connect(demo_, &DemoRouteBuilder::failed, this, [this](const QString& why) {
    replayMode_->showPreparing({}, 0, 0);
    replayMode_->setNotice(tr("The demo route could not be taught: %1").arg(why), false);
  });

  buildMenus();
  buildStatusBar();
  loadSettings(options);
  applyRig(rig_);
  prepareRoute(options);
  setMode(hasRoute() || demo_->isBuilding() ? Mode::Replay : Mode::Teach);
  if (options.offerRecovery) QTimer::singleShot(0, this, &MainWindow::offerRecovery);
}

MainWindow::~MainWindow() {
  safety_->detach();  // the widgets its probe reads go away now
  replay_->shutdown();
  teach_->shutdown();
}

void MainWindow::wireSafety() {
  safety_->installKeyFilter();
  safety_->setMotionProbe([this] {
    const RunState s = replay_->state();
    const bool replayMoving =
        replayMode_->isActive() && s != RunState::Paused && s != RunState::EmergencyStopped;
    return replayMoving || teach_->isDriving();
  });
  connect(estop_, &QPushButton::clicked, this,
          [this] { safety_->engage(QStringLiteral("the emergency stop button")); });
  connect(release_, &QPushButton::clicked, safety_, &SafetySupervisor::release);
  connect(safety_, &SafetySupervisor::engaged, this, [this] {
    teachMode_->letGo();
    teach_->emergencyStop();
    replay_->emergencyStop();
    release_->setEnabled(true);
    showMessage(
        tr("Emergency stop: the robot is stopped. Press Release stop before it may move "
           "again."));
  });
  connect(safety_, &SafetySupervisor::released, this, [this] {
    teach_->clearEmergencyStop();
    replay_->clearEmergencyStop();  // a stopped replay still waits for Resume
    release_->setEnabled(false);
    showMessage(tr("Stop released: the robot may move again (Resume continues a replay)."));
  });
  connect(safety_, &SafetySupervisor::refused, this,
          [this](const QString& why) { showRefusal(this, tr("Refused"), why); });
  connect(safety_, &SafetySupervisor::spaceIsTypedChanged, this, [this](bool typed) {
    estop_->setText(typed ? tr("EMERGENCY STOP (Esc; Space types while the robot is still)")
                          : tr("EMERGENCY STOP (Space / Esc)"));
  });
  connect(teach_, &TeachController::teachingChanged, this, [this](bool teaching) {
    if (!teaching) safety_->relinquish(RobotDriver::Teaching);
  });
}

void MainWindow::connectTeachRig() {
  if (safety_->driver() == RobotDriver::Replay) {
    teachMode_->showStatus(
        tr("A replay is commanding the robot: stop it in the Replay mode to "
           "drive or teach."));
    return;
  }
  if (!replayMode_->isActive()) replay_->shutdown();  // one rig at a time holds the robot
  if (teach_->isConnected()) return;
  teach_->connectRig(rig_);
  if (safety_->isLatched()) teach_->emergencyStop();  // a new link is stopped as well
}

void MainWindow::prepareRoute(const MainWindowOptions& options) {
  QString error;
  if (!options.route.isEmpty()) {
    if (!openRoute(options.route, &error)) replayMode_->setNotice(error, false);
    return;
  }
  const QString last = QSettings().value(QStringLiteral("route/last")).toString();
  if (options.world.isEmpty() && !last.isEmpty() && QFileInfo::exists(last) &&
      openRoute(last, &error)) {
    return;
  }
  useDemoRoute();
}

void MainWindow::useDemoRoute() {
  const auto world = sim::loadWorld(rig_.world);
  if (!world || !world->route) return;  // nothing to teach: the operator teaches one
  const QString path = DemoRouteBuilder::cachedRoutePath(rig_.world);
  if (QFileInfo::exists(path) && openRoute(path)) return;
  replayMode_->setNotice(tr("Teaching the demo route of %1 with the scripted operator (once; it is "
                            "kept for the next start)…")
                             .arg(rig_.world));
  demo_->build(rig_.world, path);
}

bool MainWindow::hasRoute() const { return document_->isOpen(); }
const QString& MainWindow::routePath() const { return document_->path(); }

bool MainWindow::openRoute(const QString& path, QString* error) {
  QString why = tr("the open route has unsaved changes");
  if (!settleUnsavedChanges(this, *document_) || !document_->load(path, &why)) {
    if (error) *error = why;
    showMessage(tr("Cannot open the route: %1").arg(why));
    return false;
  }
  return true;  // onRouteOpened() did the rest
}

void MainWindow::onRouteOpened(const QString& path) {
  const route::Route& route = document_->route();
  if (!route.world.isEmpty() && route.world != rig_.world) {
    RigSettings rig = rig_;
    rig.world = route.world;
    applyRig(rig);
  }
  replayRevision_ = -1;  // a new path, even when the route is the same (Save As)
  handRouteToReplay();
  QSettings s;
  QStringList recent = s.value(QStringLiteral("route/recent")).toStringList();
  recent.removeAll(path);
  recent.prepend(path);
  while (recent.size() > kMaxRecent) recent.removeLast();
  s.setValue(QStringLiteral("route/recent"), recent);
  s.setValue(QStringLiteral("route/last"), path);
  rebuildRecentMenu();
  emit routeOpened(path);
}

void MainWindow::handRouteToReplay() {
  // A running replay keeps the route it started with; the edits reach the Replay mode when it
  // ends (a note typed during a replay used to reset its state to "Ready to replay").
  if (replayMode_->isActive() || replayRevision_ == document_->revision()) return;
  replayRevision_ = document_->revision();
  replayMode_->setRoute(document_->path(), document_->route());
}

void MainWindow::applyRig(const RigSettings& rig) {
  const bool teachWasConnected = teach_->isConnected();
  rig_ = rig;
  replayMode_->setRig(rig_);
  if (teachWasConnected) {
    teach_->shutdown();
    connectTeachRig();
  }
}

void MainWindow::setSimulationRate(double rate) {
  rig_.rate = rate;
  applyRig(rig_);
}

void MainWindow::setManualStepping(bool manual) {
  rig_.manualStepping = manual;
  applyRig(rig_);
}

void MainWindow::setMode(Mode mode) {
  stack_->setCurrentIndex(int(mode));
  modes_->button(int(mode))->setChecked(true);
  onModeChanged(int(mode));
}

MainWindow::Mode MainWindow::mode() const { return Mode(stack_->currentIndex()); }

void MainWindow::onModeChanged(int index) {
  if (Mode(index) == Mode::Replay) handRouteToReplay();  // with the edits made since
  if (Mode(index) == Mode::Teach) {
    connectTeachRig();
    teachMode_->setFocus();
  } else {
    teachMode_->letGo();
    if (!teach_->isTeaching()) teach_->shutdown();  // frees the CPU for the replay
  }
}

void MainWindow::emergencyStop() { safety_->engage(QStringLiteral("the window")); }

void MainWindow::releaseEmergencyStop() { safety_->release(); }

void MainWindow::releaseRobot(const QString& by) {
  safety_->engage(by);
  replay_->shutdown();  // the worker stops the robot before anything else
  teach_->shutdown();
}

void MainWindow::startTeaching() {
  if (!safety_->claim(RobotDriver::Teaching, tr("Start teaching"))) return;  // says why
  if (!teach_->isConnected()) {
    safety_->relinquish(RobotDriver::Teaching);
    showRefusal(this, tr("Cannot teach"),
                tr("No robot is connected for teaching (robot %1, camera %2).")
                    .arg(rig_.robotUri, rig_.cameraUri));
    return;
  }
  if (teach_->hasRecoverableRoute()) offerRecovery();
  const QString name =
      QStringLiteral("route-%1")
          .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  teach_->startTeaching(name);
}

void MainWindow::connectDialog() {
  ConnectionDialog dialog(rig_, this);
  if (dialog.exec() != QDialog::Accepted) return;
  const RigSettings chosen = dialog.settings();
  QString error;
  if (!sim::loadWorld(chosen.world)) {
    QMessageBox::warning(this, tr("Cannot connect"), tr("No such world: %1").arg(chosen.world));
    return;
  }
  applyRig(chosen);
  saveSettings();
  showMessage(tr("Connected to %1").arg(chosen.world));
}

void MainWindow::showMessage(const QString& text) {
  statusBar()->showMessage(text, 8000);
  emit message(text);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!settleUnsavedChanges(this, *document_)) {
    event->ignore();
    return;
  }
  saveSettings();
  safety_->note(QStringLiteral("the window closed: the robot is stopped"));
  replay_->shutdown();  // the worker stops the robot before anything else
  teach_->shutdown();
  event->accept();
}

}  // namespace retrace::ui
