#include "ui/widgets/TeachModeWidget.h"

#include <QColor>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QVBoxLayout>

#include "ui/SafetySupervisor.h"
#include "ui/controllers/TeachController.h"
#include "ui/input/Gamepad.h"
#include "ui/input/GamepadSettingsDialog.h"
#include "ui/widgets/ImageView.h"
#include "ui/widgets/JoystickPad.h"

namespace retrace::ui {

TeachModeWidget::TeachModeWidget(TeachController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  setObjectName(QStringLiteral("teachMode"));
  setFocusPolicy(Qt::StrongFocus);
  live_ = new ImageView(tr("Connecting to the camera…"));
  live_->setObjectName(QStringLiteral("teachCamera"));
  reference_ = new ImageView(tr("The current reference appears when teaching starts."));
  reference_->setObjectName(QStringLiteral("teachReference"));
  matches_ = new QLabel(tr("Matches with the reference: –"));
  matches_->setObjectName(QStringLiteral("teachMatches"));
  status_ = new QLabel(tr("Drive to the start of the route, then press Start teaching."));
  status_->setObjectName(QStringLiteral("teachStatus"));
  status_->setWordWrap(true);
  // A fixed height: the buttons above do not move when the text changes length.
  status_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  status_->setFixedHeight(status_->fontMetrics().lineSpacing() * 5 + 4);
  strip_ = new QListWidget;
  strip_->setObjectName(QStringLiteral("thumbnailStrip"));
  strip_->setViewMode(QListView::IconMode);
  strip_->setFlow(QListView::LeftToRight);
  strip_->setWrapping(false);
  strip_->setIconSize(QSize(96, 72));
  strip_->setFixedHeight(120);
  strip_->setFocusPolicy(Qt::NoFocus);

  pad_ = new JoystickPad;
  pad_->setObjectName(QStringLiteral("joystick"));
  speed_ = new QSlider(Qt::Horizontal);
  speed_->setObjectName(QStringLiteral("teachSpeed"));
  speed_->setRange(2, 50);  // cm/s
  speed_->setValue(20);
  turn_ = new QSlider(Qt::Horizontal);
  turn_->setObjectName(QStringLiteral("teachTurn"));
  turn_->setRange(2, 60);  // deg/s
  turn_->setValue(20);
  auto* speedLabel = new QLabel;
  auto* turnLabel = new QLabel;
  const auto showLimits = [this, speedLabel, turnLabel] {
    speedLabel->setText(tr("Speed limit: %1 m/s").arg(maxSpeed_mps(), 0, 'f', 2));
    turnLabel->setText(tr("Turn limit: %1 deg/s").arg(maxTurn_dps(), 0, 'f', 0));
  };
  connect(speed_, &QSlider::valueChanged, this, showLimits);
  connect(turn_, &QSlider::valueChanged, this, showLimits);
  showLimits();

  start_ = new QPushButton(tr("Start teaching"));
  start_->setObjectName(QStringLiteral("teachStart"));
  mark_ = new QPushButton(tr("Mark waypoint"));
  mark_->setObjectName(QStringLiteral("teachMark"));
  mark_->setToolTip(tr("The robot stops here; its view becomes a stop waypoint (turn after it)."));
  finish_ = new QPushButton(tr("Finish"));
  finish_->setObjectName(QStringLiteral("teachFinish"));
  discard_ = new QPushButton(tr("Discard"));
  discard_->setObjectName(QStringLiteral("teachDiscard"));
  gamepad_ = new Gamepad(this);
  gamepad_->setMapping(GamepadMapping::load(QSettings()));
  gamepadStatus_ = new QLabel;
  gamepadStatus_->setObjectName(QStringLiteral("teachGamepad"));
  gamepadStatus_->setWordWrap(true);
  auto* gamepadButton = new QPushButton(tr("Gamepad…"));
  gamepadButton->setObjectName(QStringLiteral("teachGamepadSettings"));
  gamepadButton->setToolTip(tr("Deadzone and axis mapping of the gamepad"));
  for (QWidget* w : std::initializer_list<QWidget*>{start_, mark_, finish_, discard_, speed_, turn_,
                                                    gamepadButton}) {
    w->setFocusPolicy(Qt::NoFocus);
  }

  auto* drive = new QGroupBox(tr("Drive (joystick, gamepad, arrows or WASD, Shift: fast)"));
  auto* driveLayout = new QVBoxLayout(drive);
  driveLayout->addWidget(pad_, 1);
  driveLayout->addWidget(speedLabel);
  driveLayout->addWidget(speed_);
  driveLayout->addWidget(turnLabel);
  driveLayout->addWidget(turn_);
  auto* gamepadRow = new QHBoxLayout;
  gamepadRow->addWidget(gamepadStatus_, 1);
  gamepadRow->addWidget(gamepadButton);
  driveLayout->addLayout(gamepadRow);
  auto* buttons = new QGridLayout;
  buttons->addWidget(start_, 0, 0);
  buttons->addWidget(mark_, 0, 1);
  buttons->addWidget(finish_, 1, 0);
  buttons->addWidget(discard_, 1, 1);
  driveLayout->addLayout(buttons);
  driveLayout->addWidget(status_);

  auto* views = new QGridLayout;
  views->addWidget(new QLabel(tr("Live camera")), 0, 0);
  views->addWidget(new QLabel(tr("Current reference")), 0, 1);
  views->addWidget(live_, 1, 0);
  views->addWidget(reference_, 1, 1);
  views->addWidget(matches_, 2, 1);
  views->setRowStretch(1, 1);
  auto* left = new QVBoxLayout;
  left->addLayout(views, 1);
  left->addWidget(new QLabel(tr("Captured references")));
  left->addWidget(strip_);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 3);
  layout->addWidget(drive, 1);

  connect(pad_, &JoystickPad::moved, this, [this](double x, double y) { sendDrive(y, x); });
  connect(gamepad_, &Gamepad::driveChanged, this, &TeachModeWidget::onGamepadDrive);
  connect(gamepad_, &Gamepad::connectionChanged, this,
          [this] { gamepadStatus_->setText(gamepad_->statusText()); });
  connect(gamepadButton, &QPushButton::clicked, this, &TeachModeWidget::editGamepadSettings);
  connect(start_, &QPushButton::clicked, this, &TeachModeWidget::startRequested);
  connect(mark_, &QPushButton::clicked, controller_, &TeachController::markWaypoint);
  connect(finish_, &QPushButton::clicked, this, &TeachModeWidget::finishRequested);
  connect(discard_, &QPushButton::clicked, this, &TeachModeWidget::confirmDiscard);
  connect(controller_, &TeachController::frame, this, [this](const QImage& image, int matches) {
    live_->setImage(image);
    if (controller_->isTeaching()) {
      matches_->setText(matches >= 0 ? tr("Matches with the reference: %1").arg(matches)
                                     : tr("Matches with the reference: –"));
    }
  });
  connect(controller_, &TeachController::referenceChanged, reference_, &ImageView::setImage);
  connect(controller_, &TeachController::waypointCaptured, this,
          [this](int index, const QImage& image, const QString& kind) {
            auto* item =
                new QListWidgetItem(QIcon(QPixmap::fromImage(image.scaled(
                                        96, 72, Qt::KeepAspectRatio, Qt::SmoothTransformation))),
                                    tr("%1 %2").arg(index + 1).arg(kind));
            item->setData(Qt::UserRole, index);
            strip_->addItem(item);
            strip_->scrollToItem(item);
            status_->setText(tr("Waypoint %1 captured (%2).").arg(index + 1).arg(kind));
          });
  connect(controller_, &TeachController::viewWarning, this, [this](int index, const QString& text) {
    // Flag the waypoint in the strip and say at once what to do.
    for (int row = strip_->count() - 1; row >= 0; --row) {
      QListWidgetItem* item = strip_->item(row);
      if (item->data(Qt::UserRole).toInt() != index) continue;
      // Marked, not hidden: the operator still sees the view that was flagged.
      item->setForeground(QColor(150, 0, 0));
      item->setBackground(QColor(255, 236, 179));
      item->setToolTip(item->toolTip().isEmpty() ? text : item->toolTip() + '\n' + text);
      break;
    }
    status_->setText(tr("Warning: %1").arg(text));
  });
  connect(controller_, &TeachController::teachingChanged, this, [this](bool teaching) {
    if (teaching) {
      strip_->clear();
      status_->setText(
          tr("Teaching: drive the route; Mark waypoint where the robot must stop and "
             "turn; Finish at its end."));
    } else {
      reference_->setImage({});
      matches_->setText(tr("Matches with the reference: –"));
    }
    updateButtons();
  });
  connect(controller_, &TeachController::saved, this, [this](const QString& path, int n) {
    status_->setText(tr("Saved %n waypoint(s) to %1.", nullptr, n).arg(path));
  });
  connect(controller_, &TeachController::saveFailed, this,
          [this](const QString& message) { status_->setText(tr("Not saved: %1").arg(message)); });
  connect(controller_, &TeachController::failed, this, [this](const QString& message) {
    live_->setPlaceholder(tr("No camera: %1").arg(message));
  });
  updateButtons();
  gamepad_->start();  // without SDL or a gamepad it stays inactive: not an error
  gamepadStatus_->setText(gamepad_->statusText());
}

double TeachModeWidget::maxSpeed_mps() const { return speed_->value() / 100.0; }
double TeachModeWidget::maxTurn_dps() const { return turn_->value(); }

void TeachModeWidget::setLimits(double speed_mps, double turn_dps) {
  speed_->setValue(int(std::lround(speed_mps * 100)));
  turn_->setValue(int(std::lround(turn_dps)));
}

void TeachModeWidget::letGo() {
  keys_.clear();
  gamepadDriving_ = false;
  sendDrive(0.0, 0.0);
}

void TeachModeWidget::onGamepadDrive(double forward, double turn) {
  const bool moving = forward != 0.0 || turn != 0.0;
  // The gamepad drives in Teach mode only; letting go (or unplugging) always stops it.
  if (moving && !isVisible()) return;
  if (!moving && !gamepadDriving_) return;  // the keyboard or the pad may be driving
  gamepadDriving_ = moving;
  sendDrive(forward, turn);
}

void TeachModeWidget::editGamepadSettings() {
  GamepadSettingsDialog dialog(gamepad_->mapping(), gamepad_, this);
  if (dialog.exec() != QDialog::Accepted) return;
  QSettings settings;
  dialog.mapping().save(settings);
  gamepad_->setMapping(dialog.mapping());
}

void TeachModeWidget::showStatus(const QString& text) { status_->setText(text); }

void TeachModeWidget::confirmDiscard() {
  if (!controller_->isTeaching()) return;
  QMessageBox box(QMessageBox::Question, tr("Discard the route?"),
                  tr("Discard the route being taught? Its %n waypoint(s) will be lost.", nullptr,
                     controller_->waypointCount()),
                  QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName(QStringLiteral("discardTeachingBox"));
  box.setDefaultButton(QMessageBox::Cancel);
  if (box.exec() != QMessageBox::Discard) return;
  controller_->discard();
  status_->setText(tr("The route was discarded. Press Start teaching to begin again."));
}

void TeachModeWidget::sendDrive(double forward, double turn) {
  QString refusal;
  if ((forward != 0.0 || turn != 0.0) && safety_ &&
      !safety_->permitMotion(RobotDriver::Teaching, tr("Driving"), true, &refusal)) {
    controller_->setDrive(0.0, 0.0);
    status_->setText(refusal);
    return;
  }
  controller_->setDrive(forward * maxSpeed_mps(), turn * maxTurn_dps());
}

void TeachModeWidget::updateKeyboardDrive(bool shift) {
  double forward = 0.0, turn = 0.0;
  if (keys_.contains(Qt::Key_Up) || keys_.contains(Qt::Key_W)) forward += 1.0;
  if (keys_.contains(Qt::Key_Down) || keys_.contains(Qt::Key_S)) forward -= 1.0;
  if (keys_.contains(Qt::Key_Right) || keys_.contains(Qt::Key_D)) turn += 1.0;
  if (keys_.contains(Qt::Key_Left) || keys_.contains(Qt::Key_A)) turn -= 1.0;
  const double scale = shift ? 1.0 : 0.5;
  sendDrive(forward * scale, turn * scale);
}

void TeachModeWidget::keyPressEvent(QKeyEvent* event) {
  static const QSet<int> driving{Qt::Key_Up, Qt::Key_Down, Qt::Key_Left, Qt::Key_Right,
                                 Qt::Key_W,  Qt::Key_A,    Qt::Key_S,    Qt::Key_D};
  if (driving.contains(event->key())) {
    if (!event->isAutoRepeat()) keys_.insert(event->key());
    updateKeyboardDrive(event->modifiers() & Qt::ShiftModifier);
    return;
  }
  if (event->key() == Qt::Key_Shift) {
    updateKeyboardDrive(true);
    return;
  }
  QWidget::keyPressEvent(event);
}

void TeachModeWidget::keyReleaseEvent(QKeyEvent* event) {
  if (event->isAutoRepeat()) return;
  keys_.remove(event->key());
  updateKeyboardDrive(event->modifiers() & Qt::ShiftModifier);
}

void TeachModeWidget::focusOutEvent(QFocusEvent* event) {
  letGo();  // keys released elsewhere would never reach us: letting go means stop
  QWidget::focusOutEvent(event);
}

void TeachModeWidget::updateButtons() {
  const bool teaching = controller_->isTeaching();
  start_->setEnabled(!teaching);
  mark_->setEnabled(teaching);
  finish_->setEnabled(teaching);
  discard_->setEnabled(teaching);
}

}  // namespace retrace::ui
