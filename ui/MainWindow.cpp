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
#include <QShortcut>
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
QString dataFolder(const QString& sub) {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(sub);
}
}  // namespace

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent),
      teach_(new TeachController(dataFolder(QStringLiteral("teach-journal")), this)),
      replay_(new ReplayController(this)),
      demo_(new DemoRouteBuilder(this)),
      stallMeter_(new EventLoopStallMeter(5, this)),
      document_(new RouteDocument(this)),
      retake_(new RetakeSource(this)) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowTitle(tr("Retrace"));

  teachMode_ = new TeachModeWidget(teach_);
  routeMode_ = new RouteModeWidget;
  routeMode_->setDocument(document_);
  retake_->follow(teach_);
  routeMode_->setRetakeSource(retake_);
  replayMode_ = new ReplayModeWidget(replay_);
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

  for (const QKeySequence& key : {QKeySequence(Qt::Key_Space), QKeySequence(Qt::Key_Escape)}) {
    auto* shortcut = new QShortcut(key, this);
    shortcut->setContext(Qt::ApplicationShortcut);
    connect(shortcut, &QShortcut::activated, this, &MainWindow::emergencyStop);
  }
  connect(estop_, &QPushButton::clicked, this, &MainWindow::emergencyStop);
  connect(release_, &QPushButton::clicked, this, &MainWindow::releaseEmergencyStop);
  connect(modes_, &QButtonGroup::idClicked, this, [this](int id) { setMode(Mode(id)); });

  connect(teachMode_, &TeachModeWidget::startRequested, this, &MainWindow::startTeaching);
  connect(teachMode_, &TeachModeWidget::finishRequested, this, &MainWindow::finishTeaching);
  connect(teach_, &TeachController::saved, this, [this](const QString& path, int n) {
    showMessage(tr("Route saved: %1 waypoints in %2").arg(n).arg(path));
    openRoute(path);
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
    showMessage(
        tr("Replay ended; worst GUI stall %1 ms").arg(stallMeter_->worstStall_ms(), 0, 'f', 1));
  });
  connect(demo_, &DemoRouteBuilder::finished, this, [this](const QString& path) {
    replayMode_->setNotice({});
    openRoute(path);
  });
  connect(demo_, &DemoRouteBuilder::failed, this, [this](const QString& why) {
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
  replay_->shutdown();
  teach_->shutdown();
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Connect…"), QKeySequence(tr("Ctrl+K")), this, &MainWindow::connectDialog);
  file->addAction(tr("&Open route…"), QKeySequence::Open, this, &MainWindow::openDialog);
  file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
  file->addAction(tr("Save &as…"), QKeySequence::SaveAs, this, &MainWindow::saveAs);
  recentMenu_ = file->addMenu(tr("&Recent routes"));
  file->addAction(tr("Open past &replay…"), this,
                  [this] { PastReplayDialog::chooseAndShow(this, routePath()); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence(tr("Ctrl+Shift+Z")));
  edit->addAction(undo);
  edit->addAction(redo);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(tr("&Teach"), QKeySequence(tr("Ctrl+1")), this, [this] { setMode(Mode::Teach); });
  view->addAction(tr("&Route"), QKeySequence(tr("Ctrl+2")), this, [this] { setMode(Mode::Route); });
  view->addAction(tr("Re&play"), QKeySequence(tr("Ctrl+3")), this,
                  [this] { setMode(Mode::Replay); });
  QMenu* language = view->addMenu(tr("&Language"));
  const QString current = QSettings().value(QStringLiteral("language")).toString();
  for (const auto& [code, name] : {std::pair{QStringLiteral(""), tr("System default")},
                                   {QStringLiteral("en"), QStringLiteral("English")},
                                   {QStringLiteral("de"), QStringLiteral("Deutsch")},
                                   {QStringLiteral("zh_TW"), QStringLiteral("繁體中文")}}) {
    const QString chosen = code;
    QAction* action = language->addAction(name, this, [this, chosen] {
      QSettings().setValue(QStringLiteral("language"), chosen);
      showMessage(tr("The language changes when Retrace starts again."));
    });
    action->setCheckable(true);
    action->setChecked(code == current);
  }
  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addAction(tr("&Calibrate camera…"), this, [this] {
    const QString attached = runCalibrationWizard(this, rig_.cameraUri);
    if (attached.isEmpty()) return;
    rig_.cameraUri = attached;  // used from the next connection on, and kept in the settings
    QSettings().setValue(QStringLiteral("rig/camera"), attached);
    showMessage(tr("Camera calibrated: %1").arg(attached));
  });
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Retrace"), this, [this] {
    QMessageBox::about(this, tr("About Retrace"),
                       tr("<b>Retrace %1</b><p>Visual teach-and-replay navigation for mobile "
                          "robots by multi-waypoint visual homing.</p>")
                           .arg(QCoreApplication::applicationVersion()));
  });
}

void MainWindow::buildStatusBar() {
  status_ = new StatusPanel(statusBar(), this);
  connect(teach_, &TeachController::snapshot, status_, &StatusPanel::showSnapshot);
  connect(replay_, &ReplayController::snapshot, status_, &StatusPanel::showSnapshot);
  connect(teach_, &TeachController::ready, status_, &StatusPanel::showCamera);
  connect(replay_, &ReplayController::ready, status_, &StatusPanel::showCamera);
  connect(replayMode_, &ReplayModeWidget::loopRateChanged, status_, &StatusPanel::showLoopRate);
}

void MainWindow::loadSettings(const MainWindowOptions& options) {
  QSettings s;
  restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  if (!s.contains(QStringLiteral("window/geometry"))) resize(1360, 860);
  rig_.world = s.value(QStringLiteral("rig/world"), QStringLiteral("builtin:hallway-l35-similar"))
                   .toString();
  rig_.robotUri = s.value(QStringLiteral("rig/robot"), rig_.robotUri).toString();
  rig_.cameraUri = s.value(QStringLiteral("rig/camera"), rig_.cameraUri).toString();
  if (!options.world.isEmpty()) rig_.world = options.world;
  if (!options.robotUri.isEmpty()) rig_.robotUri = options.robotUri;
  if (!options.cameraUri.isEmpty()) rig_.cameraUri = options.cameraUri;
  teachMode_->setLimits(s.value(QStringLiteral("teach/speed_mps"), 0.2).toDouble(),
                        s.value(QStringLiteral("teach/turn_dps"), 20.0).toDouble());
  replayMode_->setMaxSpeed_mps(s.value(QStringLiteral("replay/max_speed_mps"), 0.5).toDouble());
  rebuildRecentMenu();
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  s.setValue(QStringLiteral("rig/world"), rig_.world);
  s.setValue(QStringLiteral("rig/robot"), rig_.robotUri);
  s.setValue(QStringLiteral("rig/camera"), rig_.cameraUri);
  s.setValue(QStringLiteral("teach/speed_mps"), teachMode_->maxSpeed_mps());
  s.setValue(QStringLiteral("teach/turn_dps"), teachMode_->maxTurn_dps());
  s.setValue(QStringLiteral("replay/max_speed_mps"), replayMode_->maxSpeed_mps());
  if (hasRoute()) s.setValue(QStringLiteral("route/last"), routePath());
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
  if (replayRevision_ == document_->revision()) return;
  replayRevision_ = document_->revision();
  replayMode_->setRoute(document_->path(), document_->route());
}

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("route/recent")).toStringList();
  for (const QString& path : recent) {
    recentMenu_->addAction(path, this, [this, path] { openRoute(path); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::applyRig(const RigSettings& rig) {
  const bool teachWasConnected = teach_->isConnected();
  rig_ = rig;
  replayMode_->setRig(rig_);
  if (teachWasConnected) teach_->connectRig(rig_);
}

void MainWindow::setSimulationRate(double rate) {
  rig_.rate = rate;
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
    if (!teach_->isConnected()) teach_->connectRig(rig_);
    teachMode_->setFocus();
  } else {
    teachMode_->letGo();
    if (!teach_->isTeaching()) teach_->shutdown();  // frees the CPU for the replay
  }
}

void MainWindow::emergencyStop() {
  teachMode_->letGo();
  teach_->emergencyStop();
  replay_->emergencyStop();
  release_->setEnabled(true);
  showMessage(tr("Emergency stop: the robot is stopped."));
}

void MainWindow::releaseRobot() {
  emergencyStop();
  replay_->shutdown();  // the worker stops the robot before anything else
  teach_->shutdown();
}

void MainWindow::releaseEmergencyStop() {
  teach_->clearEmergencyStop();
  release_->setEnabled(false);
  showMessage(tr("Stop released: the robot may move again (Resume continues a replay)."));
}

void MainWindow::startTeaching() {
  if (teach_->hasRecoverableRoute()) offerRecovery();
  const QString name =
      QStringLiteral("route-%1")
          .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  teach_->startTeaching(name);
}

void MainWindow::finishTeaching() {
  const QString folder = dataFolder(QStringLiteral("routes"));
  QDir().mkpath(folder);
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save the taught route"), QDir(folder).filePath(QStringLiteral("route.retrace")),
      tr("Routes (*.retrace)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".retrace"))) path += QStringLiteral(".retrace");
  teach_->finish(path);
}

void MainWindow::offerRecovery() {
  if (!teach_->hasRecoverableRoute()) return;
  const auto answer = QMessageBox::question(
      this, tr("Recover the route?"),
      tr("Teaching a route was interrupted. Recover the waypoints taught so far?"),
      QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
  if (answer != QMessageBox::Yes) {
    teach_->dropRecoverableRoute();
    return;
  }
  const QString folder = dataFolder(QStringLiteral("routes"));
  QDir().mkpath(folder);
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save the recovered route"),
      QDir(folder).filePath(QStringLiteral("recovered.retrace")), tr("Routes (*.retrace)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".retrace"))) path += QStringLiteral(".retrace");
  QString error;
  if (teach_->recoverRoute(path, &error)) {
    openRoute(path);
  } else {
    QMessageBox::warning(this, tr("Not recovered"), error);
  }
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

void MainWindow::openDialog() {
  const QString path = QFileDialog::getExistingDirectory(
      this, tr("Open a route folder (NAME.retrace)"), QFileInfo(routePath()).absolutePath());
  if (!path.isEmpty()) openRoute(path);
}

void MainWindow::save() {
  QString error;
  if (!hasRoute()) return;
  showMessage(document_->save(&error) ? tr("Saved %1").arg(routePath())
                                      : tr("Not saved: %1").arg(error));
}

void MainWindow::saveAs() {
  if (!hasRoute()) return;
  QString path = QFileDialog::getSaveFileName(this, tr("Save the route as"), routePath(),
                                              tr("Routes (*.retrace)"));
  if (path.isEmpty()) return;
  if (!path.endsWith(QLatin1String(".retrace"))) path += QStringLiteral(".retrace");
  QString error;
  showMessage(document_->saveAs(path, &error) ? tr("Saved %1").arg(routePath())
                                              : tr("Not saved: %1").arg(error));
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
  replay_->shutdown();  // the worker stops the robot before anything else
  teach_->shutdown();
  event->accept();
}

}  // namespace retrace::ui
