// The main window's menus, its status bar and the settings it keeps in QSettings.
#include <QAction>
#include <QCoreApplication>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>

#include "ui/MainWindow.h"
#include "ui/StatusPanel.h"
#include "ui/calibration/CalibrationLauncher.h"
#include "ui/controllers/ReplayController.h"
#include "ui/controllers/TeachController.h"
#include "ui/route/RouteDocument.h"
#include "ui/widgets/PastReplayDialog.h"
#include "ui/widgets/ReplayModeWidget.h"
#include "ui/widgets/TeachModeWidget.h"

namespace retrace::ui {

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
  connect(teach_, &TeachController::failed, status_, &StatusPanel::showConnectionFailed);
  connect(replay_, &ReplayController::failed, status_, &StatusPanel::showConnectionFailed);
  connect(replayMode_, &ReplayModeWidget::loopRateChanged, status_, &StatusPanel::showLoopRate);
}

void MainWindow::loadSettings(const MainWindowOptions& options) {
  QSettings s;
  restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  if (!s.contains(QStringLiteral("window/geometry"))) {
    // Fits the screen (the status bar stays visible on 1366×768).
    QSize size(1360, 860);
    if (const QScreen* screen = this->screen()) {
      size = size.boundedTo(screen->availableGeometry().size() - QSize(16, 48));
    }
    resize(size);
  }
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

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("route/recent")).toStringList();
  for (const QString& path : recent) {
    recentMenu_->addAction(path, this, [this, path] { openRouteOrRefuse(path); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

}  // namespace retrace::ui
