#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QWidget>

#include "core/homing/ReplayReport.h"
#include "core/route/Route.h"
#include "ui/controllers/RigTypes.h"

class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace retrace::homing {
struct TelemetryRow;
}

namespace retrace::ui {

class ImageView;
class ReplayController;
class SafetySupervisor;
class SimMapView;
class SpeedSpinBox;
class TelemetryPlots;

/// The Replay mode: route, method (mvh, mvh-disp, evh, qvn) and maximum speed; Start, Pause,
/// Resume, Stop; the state in words and the progress along the route; live plots, the camera beside
/// the target reference, the top-down map; a notice with the summary when the replay ends. Every
/// replay writes telemetry.csv and report.json into NAME.replays/TIME/ beside the route.
class ReplayModeWidget : public QWidget {
  Q_OBJECT

 public:
  explicit ReplayModeWidget(ReplayController* controller, QWidget* parent = nullptr);

  /// Start and Resume ask `safety` first (a latched stop, teaching in progress); it logs the
  /// replay's safety events into the replay's folder. Null: nothing is asked.
  void setSafety(SafetySupervisor* safety) { safety_ = safety; }
  void setRig(const RigSettings& rig);
  void setRoute(const QString& path, const route::Route& route);
  bool hasRoute() const { return !routePath_.isEmpty(); }
  const QString& routePath() const { return routePath_; }
  double maxSpeed_mps() const;
  void setMaxSpeed_mps(double v);
  QString method() const;
  /// Chooses a method of replayMethods(); false for an unknown name.
  bool setMethod(const QString& name);
  /// Shows a notice above the plots (empty: none).
  void setNotice(const QString& text, bool good = true);
  /// While a route is being made for this mode (the demo's scripted teaching): says so, with the
  /// progress, instead of "Ready"; total <= 0 clears it.
  void showPreparing(const QString& text, int done, int total);
  /// From the first click on Start until the replay ends (starting, running, paused, stopped).
  bool isActive() const;
  TelemetryPlots* plots() const { return plots_; }
  SimMapView* map() const { return map_; }

  /// Where a replay started now would write its files.
  static QString outputFolderFor(const QString& routePath);
  /// The next replays write into `folder` instead of a new one beside the route (empty: beside
  /// the route again); `retrace gui --replay-and-quit --out DIR`.
  void setOutputFolder(const QString& folder) { outputFolder_ = folder; }

 public slots:
  void startReplay();
  void pauseOrResume();
  void stopReplay();

 signals:
  void openRouteRequested();
  void loopRateChanged(double hz);
  void replayStarted();
  void replayFinished(const retrace::homing::ReplayReport& report, const QString& folder);

 private:
  void requestStart();
  void onMethodChanged();
  void endRun(const QString& event);
  void onTelemetry(const homing::TelemetryRow& row);
  void onState(RunState state);
  void onFinished(const homing::ReplayReport& report, const QString& folder);
  void updateButtons();
  QString stateText(const homing::TelemetryRow& row) const;

  ReplayController* controller_;
  RigSettings rig_;
  QString routePath_;
  route::Route route_;
  QLabel* routeLabel_;
  QComboBox* methodBox_;
  SpeedSpinBox* speedBox_;
  QLabel* speedHint_;
  QPushButton *openButton_, *startButton_, *pauseButton_, *stopButton_;
  QLabel* stateLabel_;
  QProgressBar* progress_;
  QLabel* notice_;
  TelemetryPlots* plots_;
  ImageView* camera_;
  SimMapView* map_;
  SafetySupervisor* safety_ = nullptr;
  RunState state_ = RunState::Idle;
  bool starting_ = false;    ///< Start was accepted; the worker has not said Running yet
  bool confirming_ = false;  ///< the Start button is asking about the route's warnings
  QString runningMethod_;
  QString outputFolder_;
  QElapsedTimer rateClock_;
  int rateSteps_ = 0;
  int reached_ = 0;
};

}  // namespace retrace::ui
