#pragma once

#include <QMainWindow>
#include <QString>

#include "core/route/Route.h"
#include "ui/controllers/RigTypes.h"

class QButtonGroup;
class QLabel;
class QMenu;
class QPushButton;
class QStackedWidget;

namespace retrace::ui {

class DemoRouteBuilder;
class EventLoopStallMeter;
class StatusPanel;
class ReplayController;
class ReplayModeWidget;
class RetakeSource;
class RouteDocument;
class RouteModeWidget;
class SafetySupervisor;
class TeachController;
class TeachModeWidget;

/// What `retrace gui` was asked to open; empty fields come from the settings or the demo.
struct MainWindowOptions {
  QString world;
  QString route;
  QString robotUri;
  QString cameraUri;
  bool offerRecovery = true;  ///< ask about an interrupted teaching at start
};

/// The operator's window: Teach, Route and Replay one click apart, an always-visible emergency
/// stop (also Space and Esc from every widget and dialog; the rules are SafetySupervisor's), the
/// status bar (robot link, camera, homing loop rate, clock), menus, the connection dialog, and the
/// settings kept in QSettings. The modes' work runs in TeachController and ReplayController; this
/// class only wires and draws.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  enum class Mode { Teach = 0, Route = 1, Replay = 2 };

  explicit MainWindow(const MainWindowOptions& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  void setMode(Mode mode);
  Mode mode() const;
  /// Opens a route folder in the Route and Replay modes; false with *error when it does not load
  /// (or the operator cancelled closing a route with unsaved changes).
  bool openRoute(const QString& path, QString* error = nullptr);
  /// As openRoute(), for the operator's File > Open and Recent routes: a route that does not
  /// load is refused in a dialog naming the folder and the problem.
  bool openRouteOrRefuse(const QString& path);
  bool hasRoute() const;
  const QString& routePath() const;
  RouteDocument* routeDocument() const { return document_; }
  /// Simulated seconds per wall second for the next connections (<= 0: as fast as possible).
  void setSimulationRate(double rate);
  /// Steps the simulator only when the controllers' advance() asks (tests step it themselves).
  void setManualStepping(bool manual);
  const RigSettings& rig() const { return rig_; }

  TeachController* teachController() const { return teach_; }
  ReplayController* replayController() const { return replay_; }
  TeachModeWidget* teachMode() const { return teachMode_; }
  RouteModeWidget* routeMode() const { return routeMode_; }
  ReplayModeWidget* replayMode() const { return replayMode_; }
  EventLoopStallMeter* stallMeter() const { return stallMeter_; }
  SafetySupervisor* safety() const { return safety_; }

 public slots:
  void emergencyStop();
  void releaseEmergencyStop();
  /// Stops the robot and lets go of it, asking nothing (a termination signal, the end of the
  /// session): the emergency stop, then both modes' workers shut down, each stopping the robot
  /// before its link closes. Unsaved route edits are not saved.
  /// `by` names the cause in the safety log (e.g. "SIGTERM", "the application quitting").
  void releaseRobot(const QString& by);

 signals:
  void routeOpened(const QString& path);
  void message(const QString& text);

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  /// A folder under the application's data folder (routes, the teaching journal).
  static QString dataFolder(const QString& sub);
  void buildMenus();
  void buildStatusBar();
  void loadSettings(const MainWindowOptions& options);
  void saveSettings() const;
  void prepareRoute(const MainWindowOptions& options);
  void useDemoRoute();
  void connectDialog();
  void openDialog();
  void save();
  void saveAs();
  void rebuildRecentMenu();
  void startTeaching();
  void finishTeaching();
  void offerRecovery();
  void applyRig(const RigSettings& rig);
  void onModeChanged(int index);
  void onRouteOpened(const QString& path);
  void handRouteToReplay();
  void connectTeachRig();
  void wireSafety();
  void showMessage(const QString& text);

  RigSettings rig_;
  TeachController* teach_;
  ReplayController* replay_;
  DemoRouteBuilder* demo_;
  EventLoopStallMeter* stallMeter_;
  SafetySupervisor* safety_;
  RouteDocument* document_;
  RetakeSource* retake_;
  int replayRevision_ = -1;  ///< the document revision the Replay mode has
  QStackedWidget* stack_;
  QButtonGroup* modes_;
  TeachModeWidget* teachMode_;
  RouteModeWidget* routeMode_;
  ReplayModeWidget* replayMode_;
  QPushButton* estop_;
  QPushButton* release_;
  QMenu* recentMenu_ = nullptr;
  StatusPanel* status_ = nullptr;
};

}  // namespace retrace::ui
