// Helpers for the tst_safety_* tests: the main window on a taught homing-arena route, stepped in
// simulated time by the test, and the operator's clicks and keys on its real widgets.
#pragma once

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <memory>

#include "core/route/RouteStorage.h"
#include "hardware/sim/WorldLoader.h"
#include "tests/support/ArenaRoute.h"
#include "tests/support/EventPump.h"
#include "tests/ui/controllers/ControllerStepping.h"
#include "ui/MainWindow.h"
#include "ui/SafetySupervisor.h"
#include "ui/controllers/ReplayController.h"
#include "ui/controllers/TeachController.h"
#include "ui/widgets/ReplayModeWidget.h"

namespace retrace::test {

/// Settings and data folders of the test's own (QStandardPaths test mode), emptied.
inline void isolateSettings() {
  QStandardPaths::setTestModeEnabled(true);
  QSettings().clear();
  QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).removeRecursively();
}

/// The main window on homing-arena with `route` open (if given), stepped only by the test.
inline std::unique_ptr<ui::MainWindow> openWindow(const QString& route) {
  ui::MainWindowOptions options;
  options.world = QStringLiteral("builtin:homing-arena");
  options.route = route;
  options.offerRecovery = false;
  auto window = std::make_unique<ui::MainWindow>(options);
  window->setManualStepping(true);
  window->show();
  window->activateWindow();
  (void)QTest::qWaitForWindowActive(window.get());
  return window;
}

template <typename T>
T* child(QWidget* parent, const QString& name) {
  return parent->findChild<T*>(name);
}

/// Clicks the mode button (Teach, Route, Replay) as the operator does.
inline void clickMode(ui::MainWindow& window, const QString& name) {
  QTest::mouseClick(child<QToolButton>(&window, name), Qt::LeftButton);
}

/// Answers the route-warnings prompt with Yes should Start ask it (the arena route warns of
/// nothing, but a prompt must not hang the test).
inline void answerReplayWarnings() {
  QTimer::singleShot(0, [] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box && box->objectName() == QLatin1String("replayWarningsBox")) {
      box->button(QMessageBox::Yes)->click();
    }
  });
}

/// The visible refusal box of the window, if any.
inline QMessageBox* refusalBox(QWidget* window) {
  for (QMessageBox* box : window->findChildren<QMessageBox*>(QStringLiteral("refusalBox"))) {
    if (box->isVisible()) return box;
  }
  return nullptr;
}

/// Closes every refusal box (the operator clicks OK).
inline void dismissRefusals(QWidget* window) {
  for (QMessageBox* box : window->findChildren<QMessageBox*>(QStringLiteral("refusalBox"))) {
    if (box->isVisible()) box->button(QMessageBox::Ok)->click();
  }
}

/// Clicks Start in the Replay mode and runs `steps` control steps of the replay.
inline bool startReplay(ui::MainWindow& window, int steps) {
  clickMode(window, QStringLiteral("modeReplay"));
  answerReplayWarnings();
  QTest::mouseClick(child<QPushButton>(&window, QStringLiteral("replayStart")), Qt::LeftButton);
  ui::ReplayController& replay = *window.replayController();
  if (!pumpUntil([&] { return replay.isLoaded(); }, 60000)) return false;
  return stepAndWait(replay, steps);
}

}  // namespace retrace::test
