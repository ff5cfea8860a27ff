#include "ui/widgets/ReplayModeWidget.h"
#include "core/run/ReplayMethods.h"

#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QVBoxLayout>

#include "core/homing/TelemetryCsv.h"
#include "hardware/sim/WorldLoader.h"
#include "ui/RefusalBox.h"
#include "ui/SafetySupervisor.h"
#include "ui/controllers/ReplayController.h"
#include "ui/route/RoutePrompts.h"
#include "ui/widgets/ImageView.h"
#include "ui/widgets/ReplaySummary.h"
#include "ui/widgets/SimMapView.h"
#include "ui/widgets/SpeedSpinBox.h"
#include "ui/widgets/TelemetryPlots.h"

namespace retrace::ui {

ReplayModeWidget::ReplayModeWidget(ReplayController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  setObjectName(QStringLiteral("replayMode"));
  auto* top = new QHBoxLayout;
  routeLabel_ = new QLabel(tr("No route"));
  routeLabel_->setObjectName(QStringLiteral("replayRoute"));
  openButton_ = new QPushButton(tr("Open route…"));
  methodBox_ = new QComboBox;
  methodBox_->setObjectName(QStringLiteral("replayMethod"));
  for (const QString& name : replayMethods()) {
    methodBox_->addItem(name, name);
    methodBox_->setItemData(methodBox_->count() - 1, run::replayMethodDescription(name),
                            Qt::ToolTipRole);
  }
  methodBox_->setCurrentIndex(0);  // mvh
  speedBox_ = new SpeedSpinBox;
  speedBox_->setObjectName(QStringLiteral("replayMaxSpeed"));
  speedHint_ = new QLabel;
  speedHint_->setObjectName(QStringLiteral("replaySpeedHint"));
  speedHint_->setWordWrap(true);
  speedHint_->hide();
  startButton_ = new QPushButton(tr("Start"));
  startButton_->setObjectName(QStringLiteral("replayStart"));
  pauseButton_ = new QPushButton(tr("Pause"));
  pauseButton_->setObjectName(QStringLiteral("replayPause"));
  stopButton_ = new QPushButton(tr("Stop"));
  stopButton_->setObjectName(QStringLiteral("replayStop"));
  top->addWidget(new QLabel(tr("Route:")));
  top->addWidget(routeLabel_, 1);
  top->addWidget(openButton_);
  top->addWidget(new QLabel(tr("Method:")));
  top->addWidget(methodBox_);
  top->addWidget(new QLabel(tr("Max speed:")));
  top->addWidget(speedBox_);
  top->addWidget(startButton_);
  top->addWidget(pauseButton_);
  top->addWidget(stopButton_);

  stateLabel_ = new QLabel(tr("Ready"));
  stateLabel_->setObjectName(QStringLiteral("replayState"));
  QFont big = stateLabel_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  stateLabel_->setFont(big);
  progress_ = new QProgressBar;
  progress_->setObjectName(QStringLiteral("replayProgress"));
  progress_->setFormat(tr("%v of %m waypoints"));
  notice_ = new QLabel;
  notice_->setObjectName(QStringLiteral("replayNotice"));
  notice_->setWordWrap(true);
  notice_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  notice_->hide();

  plots_ = new TelemetryPlots;
  plots_->setObjectName(QStringLiteral("replayPlots"));
  camera_ = new ImageView(tr("The camera view beside the target reference appears here."));
  camera_->setObjectName(QStringLiteral("replayCamera"));
  map_ = new SimMapView;
  map_->setObjectName(QStringLiteral("replayMap"));
  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(camera_);
  right->addWidget(map_);
  auto* split = new QSplitter(Qt::Horizontal);
  // The plots scroll rather than make the window taller than a 1366×768 screen.
  auto* plotScroll = new QScrollArea;
  plotScroll->setObjectName(QStringLiteral("replayPlotScroll"));
  plotScroll->setWidget(plots_);
  plotScroll->setWidgetResizable(true);
  plotScroll->setFrameShape(QFrame::NoFrame);
  plotScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  split->addWidget(plotScroll);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({640, 640});

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  auto* stateRow = new QHBoxLayout;
  stateRow->addWidget(stateLabel_, 1);
  stateRow->addWidget(progress_, 1);
  layout->addLayout(stateRow);
  layout->addWidget(speedHint_);
  layout->addWidget(notice_);
  layout->addWidget(split, 1);

  connect(openButton_, &QPushButton::clicked, this, &ReplayModeWidget::openRouteRequested);
  // The operator's Start checks the route first (a missing final waypoint, images too far
  // apart, no intrinsics) and asks before replaying a route that warns; startReplay() itself,
  // which scripts and tests call, does not ask.
  connect(startButton_, &QPushButton::clicked, this, &ReplayModeWidget::requestStart);
  connect(methodBox_, &QComboBox::currentIndexChanged, this, &ReplayModeWidget::onMethodChanged);
  connect(speedBox_, &SpeedSpinBox::refused, this, [this](const QString& why) {
    speedHint_->setText(why);
    speedHint_->show();
  });
  connect(speedBox_, &QDoubleSpinBox::valueChanged, speedHint_, &QWidget::hide);
  connect(pauseButton_, &QPushButton::clicked, this, &ReplayModeWidget::pauseOrResume);
  connect(stopButton_, &QPushButton::clicked, this, &ReplayModeWidget::stopReplay);
  connect(controller_, &ReplayController::telemetry, this, &ReplayModeWidget::onTelemetry);
  connect(controller_, &ReplayController::stateChanged, this, &ReplayModeWidget::onState);
  connect(controller_, &ReplayController::pausedByFault, this, [this](const QString& message) {
    if (safety_) safety_->note(QStringLiteral("replay paused on a robot fault: %1").arg(message));
    stateLabel_->setText(tr("Paused: %1").arg(message));
    setNotice(tr("<b>Paused:</b> %1. The robot is stopped. Resume goes on towards the same "
                 "waypoint once the robot answers again.")
                  .arg(message.toHtmlEscaped()),
              false);
  });
  connect(controller_, &ReplayController::finished, this, &ReplayModeWidget::onFinished);
  connect(controller_, &ReplayController::matchPicture, this,
          [this](const QImage& picture, int) { camera_->setImage(picture); });
  connect(controller_, &ReplayController::snapshot, this, [this](const RobotSnapshot& s) {
    map_->setRobot(s.groundTruth, s.hasGroundTruth, s.odometry);
  });
  connect(controller_, &ReplayController::failed, this, [this](const QString& message) {
    stateLabel_->setText(tr("Cannot start"));
    setNotice(tr("Cannot replay: %1").arg(message), false);
    showRefusal(this, tr("Cannot replay"), tr("Cannot replay %1: %2").arg(routePath_, message));
    if (starting_ || state_ != RunState::Finished) endRun(QStringLiteral("replay failed to start"));
  });
  onMethodChanged();
  updateButtons();
}

void ReplayModeWidget::setRig(const RigSettings& rig) {
  rig_ = rig;
  if (const auto world = sim::loadWorld(rig.world)) map_->setWorld(*world);
  if (!route_.waypoints.empty()) map_->setRoute(route_);
}

void ReplayModeWidget::setRoute(const QString& path, const route::Route& route) {
  routePath_ = path;
  route_ = route;
  routeLabel_->setText(tr("%1 (%n waypoint(s))", nullptr, int(route.waypoints.size()))
                           .arg(QFileInfo(path).fileName()));
  routeLabel_->setToolTip(path);
  progress_->setRange(0, int(route.waypoints.size()));
  progress_->setValue(0);
  map_->setRoute(route);
  stateLabel_->setText(tr("Ready to replay"));
  updateButtons();
}

double ReplayModeWidget::maxSpeed_mps() const { return speedBox_->value(); }
void ReplayModeWidget::setMaxSpeed_mps(double v) { speedBox_->setValue(v); }

void ReplayModeWidget::onMethodChanged() {
  speedBox_->setMethod(method());
  speedHint_->hide();
}

void ReplayModeWidget::showPreparing(const QString& text, int done, int total) {
  if (total <= 0) {
    progress_->setFormat(tr("%v of %m waypoints"));
    progress_->setRange(0, int(route_.waypoints.size()));
    progress_->setValue(0);
    updateButtons();
    return;
  }
  stateLabel_->setText(text);
  progress_->setFormat(tr("taught %v of %m"));
  progress_->setRange(0, total);
  progress_->setValue(done);
  updateButtons();
}

bool ReplayModeWidget::isActive() const {
  return starting_ || state_ == RunState::Running || state_ == RunState::Paused ||
         state_ == RunState::EmergencyStopped;
}

void ReplayModeWidget::requestStart() {
  // One click, one run: the button stays disabled from the first click until the run ends.
  if (confirming_ || isActive() || !hasRoute()) return;
  confirming_ = true;
  updateButtons();
  const bool go = confirmReplayDespiteWarnings(this, route_);
  confirming_ = false;
  if (go) startReplay();
  updateButtons();
}
QString ReplayModeWidget::method() const { return methodBox_->currentData().toString(); }

bool ReplayModeWidget::setMethod(const QString& name) {
  const int i = methodBox_->findData(name);
  if (i < 0) return false;
  methodBox_->setCurrentIndex(i);
  return true;
}

void ReplayModeWidget::setNotice(const QString& text, bool good) {
  notice_->setText(text);
  notice_->setStyleSheet(good ? QStringLiteral("QLabel { background: #dff3df; padding: 6px; }")
                              : QStringLiteral("QLabel { background: #f8dcdc; padding: 6px; }"));
  notice_->setVisible(!text.isEmpty());
}

QString ReplayModeWidget::outputFolderFor(const QString& routePath) {
  const QFileInfo info(routePath);
  QString base = info.fileName();
  if (base.endsWith(QLatin1String(".retrace"))) base.chop(8);
  const QString stem = QDir(info.absolutePath())
                           .filePath(QStringLiteral("%1.replays/%2")
                                         .arg(base, QDateTime::currentDateTime().toString(
                                                        QStringLiteral("yyyyMMdd-HHmmss"))));
  // Two replays in one second get folders of their own.
  QString folder = stem;
  for (int n = 2; QFileInfo::exists(folder); ++n) folder = QStringLiteral("%1-%2").arg(stem).arg(n);
  return folder;
}

void ReplayModeWidget::startReplay() {
  if (!hasRoute() || isActive()) return;
  const QString problem = replayRouteProblem(method(), route_, QFileInfo(routePath_).fileName());
  if (!problem.isEmpty()) {
    stateLabel_->setText(tr("Cannot start"));
    setNotice(tr("Cannot replay: %1").arg(problem), false);
    showRefusal(this, tr("Cannot replay"), problem);
    return;
  }
  QString refusal;
  if (safety_ && !safety_->claim(RobotDriver::Replay, tr("Start"), &refusal)) {
    stateLabel_->setText(tr("Cannot start"));
    setNotice(refusal, false);
    return;
  }
  ReplayOptions options;
  options.method = method();
  runningMethod_ = options.method;
  options.max_speed_mps = maxSpeed_mps();
  options.routeFolder = routePath_;
  options.outputFolder = outputFolder_.isEmpty() ? outputFolderFor(routePath_) : outputFolder_;
  starting_ = true;
  if (safety_) {
    safety_->beginRunLog(options.outputFolder);
    safety_->note(QStringLiteral("replay started: %1 by %2 at up to %3 m/s, files in %4")
                      .arg(routePath_, options.method)
                      .arg(options.max_speed_mps)
                      .arg(options.outputFolder));
  }
  controller_->load(rig_, route_, options);
  controller_->start();
  const run::TelemetryFields fields = run::replayMethodInfo(options.method)->fields;
  plots_->setShownFields(fields.inliers, fields.phi, fields.arrivalThreshold);
  plots_->clear();
  map_->clearTrail();
  map_->setRoute(route_);
  reached_ = 0;
  progress_->setValue(0);
  setNotice({});
  rateClock_.start();
  rateSteps_ = 0;
  stateLabel_->setText(tr("Starting…"));
  updateButtons();
  emit replayStarted();
}

void ReplayModeWidget::pauseOrResume() {
  if (state_ == RunState::Running) {
    if (safety_) safety_->note(QStringLiteral("replay paused by the operator"));
    controller_->pause();
  } else if (state_ == RunState::Paused || state_ == RunState::EmergencyStopped) {
    QString refusal;
    if (safety_ && !safety_->permitMotion(RobotDriver::Replay, tr("Resume"), false, &refusal)) {
      setNotice(refusal, false);
      return;
    }
    if (safety_) safety_->note(QStringLiteral("replay resumed by the operator"));
    controller_->resume();
  }
}

void ReplayModeWidget::stopReplay() {
  if (safety_ && isActive()) safety_->note(QStringLiteral("replay stopped by the operator"));
  controller_->stop();
}

void ReplayModeWidget::endRun(const QString& event) {
  starting_ = false;
  if (safety_) {
    safety_->note(event);
    safety_->endRunLog();
    safety_->relinquish(RobotDriver::Replay);
  }
  updateButtons();
}

QString ReplayModeWidget::stateText(const homing::TelemetryRow& row) const {
  const int n = int(route_.waypoints.size());
  const int w = row.record.waypoint + 1;
  if (const auto* info = run::replayMethodInfo(runningMethod_); info && info->needsQvnRoute) {
    // QVN follows milestones along funnel lanes: no search, approach or alignment states.
    if (row.record.state == homing::HomingState::Finished) return tr("Arrived: route finished");
    if (row.record.state == homing::HomingState::Lost) return tr("Lost at milestone %1").arg(w);
    if (row.record.state == homing::HomingState::Stopped) return tr("Stopped");
    return tr("Following the funnel lane to milestone %1 of %2").arg(w).arg(n);
  }
  if (row.record.arrived) return tr("Arrived at waypoint %1 of %2").arg(w).arg(n);
  switch (row.record.state) {
    case homing::HomingState::Search:
      return tr("Searching for waypoint %1 of %2").arg(w).arg(n);
    case homing::HomingState::Approach:
      return tr("Approaching waypoint %1 of %2").arg(w).arg(n);
    case homing::HomingState::Align:
      return tr("Aligning heading at waypoint %1 of %2").arg(w).arg(n);
    case homing::HomingState::Odometry:
      return tr("Driving to waypoint %1 of %2 on the taught odometry (too few features in view)")
          .arg(w)
          .arg(n);
    case homing::HomingState::Recover:
      return tr("Going back to where waypoint %1 was last seen").arg(w);
    case homing::HomingState::Finished:
      return tr("Arrived: route finished");
    case homing::HomingState::Lost:
      return tr("Lost at waypoint %1").arg(w);
    case homing::HomingState::Stopped:
      return tr("Stopped");
  }
  return {};
}

void ReplayModeWidget::onTelemetry(const homing::TelemetryRow& row) {
  plots_->append(row.record);
  map_->setTarget(row.record.waypoint);
  if (row.record.arrived) progress_->setValue(++reached_);
  if (state_ == RunState::Running) stateLabel_->setText(stateText(row));
  ++rateSteps_;
  if (rateClock_.elapsed() >= 1000) {
    emit loopRateChanged(rateSteps_ * 1000.0 / double(rateClock_.restart()));
    rateSteps_ = 0;
  }
}

void ReplayModeWidget::onState(RunState state) {
  state_ = state;
  if (state != RunState::Idle) starting_ = false;
  if (state == RunState::Paused) stateLabel_->setText(tr("Paused: the robot is stopped"));
  if (state == RunState::EmergencyStopped) {
    stateLabel_->setText(tr("Emergency stop: the robot is stopped (Resume continues)"));
  }
  updateButtons();
}

void ReplayModeWidget::onFinished(const homing::ReplayReport& report, const QString& folder) {
  progress_->setValue(reached_);
  if (report.success) {
    stateLabel_->setText(tr("Route finished"));
  } else if (report.failure == ReplayWorker::operatorStopText()) {
    stateLabel_->setText(tr("Stopped by the operator"));
  } else {
    stateLabel_->setText(tr("Lost (%1)").arg(report.failure));
  }
  QString text = replaySummaryHtml(report);
  if (!folder.isEmpty())
    text += QStringLiteral("<br>") + tr("Saved in %1").arg(folder.toHtmlEscaped());
  setNotice(text, report.success);
  endRun(report.success ? QStringLiteral("replay finished: route done")
                        : QStringLiteral("replay ended: %1").arg(report.failure));
  emit replayFinished(report, folder);
}

void ReplayModeWidget::updateButtons() {
  const bool active = isActive();
  startButton_->setEnabled(hasRoute() && !active && !confirming_);
  openButton_->setEnabled(!active);
  methodBox_->setEnabled(!active);
  speedBox_->setEnabled(!active);
  pauseButton_->setEnabled(active && !starting_);
  pauseButton_->setText(state_ == RunState::Running ? tr("Pause") : tr("Resume"));
  stopButton_->setEnabled(active);
}

}  // namespace retrace::ui
