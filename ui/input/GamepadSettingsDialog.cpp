#include "ui/input/GamepadSettingsDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/input/Gamepad.h"

namespace retrace::ui {

GamepadSettingsDialog::GamepadSettingsDialog(const GamepadMapping& mapping, const Gamepad* gamepad,
                                             QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("gamepadSettings"));
  setWindowTitle(tr("Gamepad"));
  deadzone_ = new QDoubleSpinBox;
  deadzone_->setObjectName(QStringLiteral("gamepadDeadzone"));
  deadzone_->setRange(0.0, 0.9);
  deadzone_->setSingleStep(0.05);
  deadzone_->setDecimals(2);
  deadzone_->setValue(mapping.deadzone);
  deadzone_->setToolTip(
      tr("Deflections below this fraction of the full range count as centred "
         "(stop)."));
  forward_ = axisBox(mapping.forwardAxis);
  forward_->setObjectName(QStringLiteral("gamepadForwardAxis"));
  turn_ = axisBox(mapping.turnAxis);
  turn_->setObjectName(QStringLiteral("gamepadTurnAxis"));
  invertForward_ = new QCheckBox(tr("Invert"));
  invertForward_->setChecked(mapping.invertForward);
  invertTurn_ = new QCheckBox(tr("Invert"));
  invertTurn_->setChecked(mapping.invertTurn);

  auto* form = new QFormLayout;
  form->addRow(tr("Deadzone:"), deadzone_);
  form->addRow(tr("Forward speed:"), forward_);
  form->addRow(QString(), invertForward_);
  form->addRow(tr("Turn:"), turn_);
  form->addRow(QString(), invertTurn_);

  live_ = new QLabel(gamepad ? gamepad->statusText() : tr("No gamepad"));
  live_->setObjectName(QStringLiteral("gamepadLive"));
  live_->setWordWrap(true);
  if (gamepad) {
    connect(gamepad, &Gamepad::driveChanged, this, [this, gamepad](double forward, double turn) {
      live_->setText(tr("%1: forward %2, turn %3 (with the saved mapping)")
                         .arg(gamepad->statusText())
                         .arg(forward, 0, 'f', 2)
                         .arg(turn, 0, 'f', 2));
    });
    connect(gamepad, &Gamepad::connectionChanged, this,
            [this, gamepad] { live_->setText(gamepad->statusText()); });
  }

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel |
                                       QDialogButtonBox::RestoreDefaults);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this, [this] {
    const GamepadMapping d;
    deadzone_->setValue(d.deadzone);
    forward_->setCurrentIndex(forward_->findData(int(d.forwardAxis)));
    turn_->setCurrentIndex(turn_->findData(int(d.turnAxis)));
    invertForward_->setChecked(d.invertForward);
    invertTurn_->setChecked(d.invertTurn);
  });

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(live_);
  layout->addWidget(buttons);
}

QComboBox* GamepadSettingsDialog::axisBox(GamepadAxis current) {
  auto* box = new QComboBox;
  for (int i = 0; i < kGamepadAxisCount; ++i) box->addItem(gamepadAxisLabel(GamepadAxis(i)), i);
  box->setCurrentIndex(box->findData(int(current)));
  return box;
}

GamepadMapping GamepadSettingsDialog::mapping() const {
  GamepadMapping m;
  m.deadzone = deadzone_->value();
  m.forwardAxis = GamepadAxis(forward_->currentData().toInt());
  m.turnAxis = GamepadAxis(turn_->currentData().toInt());
  m.invertForward = invertForward_->isChecked();
  m.invertTurn = invertTurn_->isChecked();
  return m;
}

}  // namespace retrace::ui
